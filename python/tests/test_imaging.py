"""The objects and imaging functions: detect_objects as `telenano objects
detect --json`, estimate_tip as `telenano tip estimate --json` and scan
as `telenano scan --json`, through the same library calls."""

import numpy as np
import pytest

import telenano
from conftest import cli_json

TIPS = "synthetic:tips,xres=64,yres=64"


def test_detect_objects_matches_the_cli():
    py = telenano.detect_objects(TIPS)
    assert py == cli_json("objects", "detect", TIPS)
    assert py["count"] == len(py["objects"]) > 0
    assert {"id", "type", "x", "y", "radius", "height", "base_z", "width"} == set(py["objects"][0])
    lines = telenano.detect_objects(TIPS, level="lines", min_height=1e-9)
    assert lines == cli_json("objects", "detect", TIPS, "--level", "lines", "--min-height", "1e-9")
    # A Channel works as its spec does.
    assert telenano.detect_objects(telenano.read_scan(TIPS)[0]) == py


def test_detect_objects_errors():
    with pytest.raises(ValueError, match="level"):
        telenano.detect_objects(TIPS, level="sphere")
    with pytest.raises(ValueError, match="min_height"):
        telenano.detect_objects(TIPS, min_height=-1.0)
    with pytest.raises(ValueError, match="min_height"):
        telenano.detect_objects(TIPS, min_height=float("nan"))
    with pytest.raises(OSError):
        telenano.detect_objects("/nonexistent/scan.gsf")


def test_estimate_tip_matches_the_cli(tmp_path):
    py = telenano.estimate_tip(TIPS, tip_px=11, out=tmp_path / "tip.gsf")
    cli = cli_json("tip", "estimate", TIPS, "--tip-px", "11", "--out", str(tmp_path / "cli.gsf"))
    tip = py.pop("tip")
    assert py.pop("out") == str(tmp_path / "tip.gsf") and cli.pop("out") == str(tmp_path / "cli.gsf")
    assert py == cli
    assert isinstance(tip, telenano.Channel) and tip.shape == (11, 11)
    assert np.array_equal(telenano.read_scan(str(tmp_path / "tip.gsf"))[0].data, tip.data)


def test_estimate_tip_errors(tmp_path):
    with pytest.raises(ValueError, match="tip_px"):
        telenano.estimate_tip(TIPS, tip_px=0)
    with pytest.raises(ValueError, match="out"):
        telenano.estimate_tip(TIPS, out=tmp_path / "tip.png")
    with pytest.raises(ValueError, match="threshold"):
        telenano.estimate_tip(TIPS, threshold=float("nan"))


def test_scan_matches_the_cli(tmp_path):
    py = telenano.scan(TIPS, tmp_path / "py.gwy", px=32, line_rate=20.0)
    cli = cli_json("scan", "--surface", TIPS, "--px", "32", "--line-rate", "20", "--out", str(tmp_path / "cli.gwy"))
    scan = py.pop("scan")
    for d in (py, cli):
        for k in ("file", "seconds_wall", "realtime_factor"):
            d.pop(k)
        for c in d["channels"]:
            c.pop("file")
    assert py == cli
    assert isinstance(scan, telenano.Scan) and len(scan) == 6
    assert scan[0].shape == (32, 32)
    back = telenano.read_scan(str(tmp_path / "py.gwy"))
    assert np.array_equal(back[0].data, scan[0].data)
    cli_scan = telenano.read_scan(str(tmp_path / "cli.gwy"))
    assert np.array_equal(cli_scan[0].data, scan[0].data)  # deterministic: the same image
    meta = scan[0].metadata
    assert meta["telenano:scan_surface"] == TIPS and meta["telenano:scan_mode"] == "contact"
    cli_meta = cli_scan[0].metadata
    for k in ("telenano:scan_window_m", "telenano:scan_tip", "telenano:scan_seed", "telenano:scan_setpoint"):
        assert meta[k] == cli_meta[k], k


def test_scan_errors(tmp_path):
    with pytest.raises(ValueError, match="mode"):
        telenano.scan(TIPS, mode="hover")
    with pytest.raises(ValueError, match="px"):
        telenano.scan(TIPS, px=1)
    with pytest.raises(ValueError, match="out"):
        telenano.scan(TIPS, tmp_path / "a.png", px=8)
    with pytest.raises(ValueError, match="^line_rate"):
        telenano.scan(TIPS, px=8, line_rate=float("nan"))
    with pytest.raises(ValueError, match="^window"):
        telenano.scan(TIPS, px=8, window=(float("nan"), 0.0, 1e-6, 1e-6))
    with pytest.raises(ValueError, match="drift"):
        telenano.scan(TIPS, px=8, drift=(float("nan"), 0.0, 0.0))
