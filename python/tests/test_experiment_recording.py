"""The experiments by name (the summary of `telenano experiment NAME
--json`) and the session they record, read back as the samples CSV of
`telenano export --csv` has it."""

import csv
import subprocess

import numpy as np
import pytest

import telenano
from conftest import cli, cli_json


@pytest.fixture(scope="module")
def touch_z(tmp_path_factory):
    out = tmp_path_factory.mktemp("touch-z")
    seen = []
    summary = telenano.run_experiment("touch-z", out=out, progress=seen.append)
    return out, summary, seen


def test_touch_z_matches_the_cli(touch_z, tmp_path):
    out, py, seen = touch_z
    assert py["out"] == str(out)
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)
    cli_doc = cli_json("experiment", "touch-z", "--out", str(tmp_path))
    assert cli_doc.pop("out") == str(tmp_path)
    py = dict(py)
    py.pop("out")
    assert py == cli_doc  # the same keys and, deterministic, the same values
    assert -85e-9 < py["pull_off_N"] < -75e-9  # the MD pair's -80.7 nN, through the cantilever and the sensor
    assert (out / "summary.json").exists() and (out / "force.png").exists()


def test_experiment_names_and_errors(tmp_path):
    assert telenano.experiment_names()[:2] == ["touch-z", "touch-xy"]
    with pytest.raises(ValueError, match="NAME"):
        telenano.run_experiment("touch-w", out=tmp_path)
    with pytest.raises(OSError, match="missing.toml"):
        telenano.run_experiment("touch-z", tmp_path / "missing.toml", tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_text("[tip]\nradiuss = 1\n")
    with pytest.raises(telenano.FormatError, match="radiuss"):
        telenano.run_experiment("touch-z", bad, tmp_path)
    with pytest.raises(telenano.FormatError, match="radiuss"):
        telenano.run_experiment("touch-z", {"tip": {"radiuss": 1}}, tmp_path)
    with pytest.raises(ValueError, match="config"):
        telenano.run_experiment("touch-z", {"control": {"alpha_f": float("nan")}}, tmp_path)
    with pytest.raises(ValueError, match="config"):
        telenano.run_experiment("touch-z", 42, tmp_path)


def test_config_dict_is_the_same_as_its_toml(tmp_path):
    toml = tmp_path / "c.toml"
    toml.write_text("[control]\nalpha_f = 4e6\n")
    from_file = telenano.run_experiment("touch-z", toml, tmp_path / "a")
    from_dict = telenano.run_experiment("touch-z", {"control": {"alpha_f": 4e6}}, tmp_path / "b")
    assert from_file.pop("out") != from_dict.pop("out")
    assert from_file == from_dict
    default = telenano.run_experiment("touch-z", out=tmp_path / "c")
    default.pop("out")
    assert default != from_dict  # alpha_f changed what the hand felt


def test_run_experiment_without_out_writes_a_temporary_directory():
    import pathlib
    import shutil
    summary = telenano.run_experiment("touch-z")
    out = pathlib.Path(summary["out"])
    try:
        assert out.is_dir() and (out / "summary.json").exists()
        import json
        doc = json.loads((out / "summary.json").read_text())
        assert doc["pull_off_N"] == summary["pull_off_N"]
    finally:
        shutil.rmtree(out)


def test_recording_samples_are_the_export_csv_columns(touch_z, tmp_path):
    out, _, _ = touch_z
    samples = telenano.read_recording(out / "session.tnrec")
    assert isinstance(samples, dict)
    rec = telenano.Recording(out / "session.tnrec")
    assert rec.version >= 3 and rec.sample_rate == 1000.0 and rec.tail_bytes_dropped == 0
    assert all(np.array_equal(samples[k], v) for k, v in rec.samples().items())
    assert len(rec) == len(samples["t"]) > 0
    csv_path = tmp_path / "s.csv"
    subprocess.run([cli(), "export", str(out / "session.tnrec"), "--csv", "--out", str(csv_path)], check=True,
                   capture_output=True)
    with open(csv_path) as f:
        header = next(csv.reader(f))
    assert list(samples) == header
    table = np.loadtxt(csv_path, delimiter=",", skiprows=1)
    for k, name in enumerate(header):
        assert np.array_equal(samples[name], table[:, k]), name
    assert set(telenano.Recording.sample_units()) == set(header)
    events = rec.events()
    assert events and {"t", "tick", "code", "value", "text"} == set(events[0])
    # The library's own export from Python writes the same file.
    rec.export_csv(tmp_path / "p.csv")
    assert (tmp_path / "p.csv").read_text() == csv_path.read_text()


def test_recording_errors(tmp_path):
    with pytest.raises(OSError):
        telenano.read_recording(tmp_path / "none.tnrec")
    junk = tmp_path / "junk.tnrec"
    junk.write_bytes(b"not a session file at all" * 10)
    with pytest.raises(telenano.FormatError):
        telenano.read_recording(junk)
    with pytest.raises(telenano.FormatError):
        telenano.Recording(junk)
