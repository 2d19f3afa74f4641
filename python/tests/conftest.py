"""Shared fixtures of the Python API's tests: where the C++ tests' AFM
samples and reference table are, and the telenano command to compare
with. ctest sets TELENANO_SAMPLES, TELENANO_SOURCE_DIR and TELENANO_CLI
(python/CMakeLists.txt)."""

import json
import os
import pathlib
import re
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TELENANO_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def samples_dir():
    d = pathlib.Path(os.environ.get("TELENANO_SAMPLES", SOURCE.parent / "shared" / "afm-samples"))
    return d if d.is_dir() else None


@pytest.fixture
def samples():
    d = samples_dir()
    if d is None:
        why = "the AFM samples folder (../shared/afm-samples, TELENANO_SAMPLES) is absent"
        if os.environ.get("CI"):  # as the C++ reader tests: a failure under CI, a skip elsewhere
            pytest.fail(why)
        pytest.skip(why)
    return d


def reference_table():
    """The C++ reader tests' reference table (tests/surface/sample_refs.hpp,
    Gwyddion 2.62's values), parsed rather than copied: name -> list of
    channel references (id, title, xres, yres, xreal, yreal, zmin, zmax, unit)."""
    text = (SOURCE / "tests" / "surface" / "sample_refs.hpp").read_text()
    entry = re.compile(r'\{\s*(-?\d+),\s*"([^"]*)",\s*(\d+),\s*(\d+),\s*([-+.\deE]+),\s*([-+.\deE]+),'
                       r'\s*([-+.\deE]+),\s*([-+.\deE]+),\s*"([^"]*)"\s*\}')
    table = {}
    for m in re.finditer(r"inline const ChannelRef (\w+)(?:\[\d+\])?\s*(?:=\s*)?\{(.*?)\};", text, re.S):
        body = m.group(2)
        refs = entry.findall("{" + body + "}") if "{" not in body else entry.findall(body)
        table[m.group(1)] = [
            dict(id=int(r[0]), title=r[1], xres=int(r[2]), yres=int(r[3]), xreal=float(r[4]), yreal=float(r[5]),
                 zmin=float(r[6]), zmax=float(r[7]), z_unit=r[8]) for r in refs
        ]
    assert table, "no reference found in sample_refs.hpp"
    return table


def cli():
    exe = os.environ.get("TELENANO_CLI")
    if not exe or not os.path.exists(exe):
        pytest.skip("the telenano command (TELENANO_CLI) is not built")
    return exe


def cli_json(*args):
    out = subprocess.run([cli(), *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)
