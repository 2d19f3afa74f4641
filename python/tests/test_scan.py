"""Scans: every shared AFM sample against the C++ tests' reference table,
the numpy view (float32, (yres, xres), row 0 on top, read-only, shared and
kept alive), processing, writers, errors and a leak check."""

import gc
import os

import numpy as np
import pytest

import telenano
from conftest import reference_table

# Which references each file's channels must match, as the C++ reader tests pair them.
FILES = {
    "nanoafmr_kpg20080408.007": ["kHeight007", "kPhase007"],
    "nanoafmr_kpg20080408.gwy": ["kHeight007", "kPhase007"],
    "nanoafmr_kpg20080408.ch0.gsf": ["kHeight007"],
    "topostats_file_landscape.gwy": ["kLandscape"],
    "matlabnanonis_Si_7x7_012.sxm": ["kSxm"],
}


def expect_channel(c, r):
    assert c.id == r["id"]
    assert c.title == r["title"]
    assert (c.xres, c.yres) == (r["xres"], r["yres"])
    assert c.xreal == pytest.approx(r["xreal"], rel=1e-12)
    assert c.yreal == pytest.approx(r["yreal"], rel=1e-12)
    assert c.xy_unit == "m" and c.z_unit == r["z_unit"]
    lo, hi = c.z_range()
    # The table's 6 significant digits.
    assert lo == pytest.approx(r["zmin"], rel=5e-6)
    assert hi == pytest.approx(r["zmax"], rel=5e-6)
    d = c.data
    assert d.dtype == np.float32 and d.shape == (r["yres"], r["xres"])
    assert float(np.nanmin(d)) == pytest.approx(r["zmin"], rel=5e-6)
    assert float(np.nanmax(d)) == pytest.approx(r["zmax"], rel=5e-6)


@pytest.mark.parametrize("name", sorted(FILES))
def test_samples_match_gwyddion(samples, name):
    table = reference_table()
    refs = [r for key in FILES[name] for r in table[key]]
    scan = telenano.read_scan(str(samples / name))
    assert len(scan) >= len(refs)
    for c, r in zip(scan.channels, refs):
        expect_channel(c, r)


def test_rows_top_first(samples):
    # Gwyddion's ASCII export writes the rows as it shows them, top first.
    text = np.loadtxt(samples / "nanoafmr_kpg20080408.ch0.txt")
    c = telenano.read_scan(str(samples / "nanoafmr_kpg20080408.ch0.gsf"))[0]
    assert text.shape == c.shape
    assert np.allclose(c.data[0], text[0], rtol=1e-4, atol=1e-4 * np.ptp(text))
    assert np.allclose(c.data[-1], text[-1], rtol=1e-4, atol=1e-4 * np.ptp(text))


def test_data_is_a_read_only_shared_view_that_keeps_the_scan_alive():
    scan = telenano.read_scan("synthetic:tips,xres=64,yres=48")
    c = scan[0]
    a = c.data
    assert a.shape == (48, 64) and a.dtype == np.float32
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    assert np.shares_memory(a, c.data)  # no copy
    assert np.shares_memory(a, scan.channels[0].data)
    expected = a.copy()
    del scan, c
    gc.collect()
    assert np.array_equal(a, expected)  # still valid: its base holds the scan


def test_channel_from_array_round_trips_through_gsf_and_gwy(tmp_path):
    z = np.arange(12, dtype=np.float64).reshape(3, 4) * 1e-9
    c = telenano.Channel(z, 4e-6, 3e-6, title="Topo")
    assert c.shape == (3, 4) and c.title == "Topo"
    assert np.array_equal(c.data, z.astype(np.float32))
    telenano.write_gsf(tmp_path / "a.gsf", c)
    back = telenano.read_scan(str(tmp_path / "a.gsf"))
    assert back.format == "gsf"
    assert np.array_equal(back[0].data, c.data)
    assert back[0].xreal == 4e-6 and back[0].yreal == 3e-6
    telenano.write_gwy(tmp_path / "a.gwy", [c, telenano.Channel(z, 4e-6, 3e-6, id=1)])
    two = telenano.read_scan(str(tmp_path / "a.gwy"))
    assert len(two) == 2 and two.channel(1).id == 1


def test_processing_returns_new_channels():
    c = telenano.read_scan("synthetic:tips,xres=32,yres=32")[0]
    before = c.data.copy()
    lev = c.level_plane()
    a, bx, by = lev.fit_plane()
    assert abs(a) < 1e-15 and abs(bx) < 1e-9 and abs(by) < 1e-9
    assert np.array_equal(c.data, before)  # the original is untouched
    flat = c.flatten_lines("mean")
    assert np.allclose(flat.data.astype(np.float64).mean(axis=1), 0.0, atol=1e-12)
    crop = c.crop(2, 3, 10, 5)
    assert crop.shape == (5, 10)
    assert np.array_equal(crop.data, c.data[3:8, 2:12])
    assert c.resample(16, 8).shape == (8, 16)
    with pytest.raises(ValueError, match="method"):
        c.flatten_lines("mode")


def test_errors_map_to_python_exceptions(tmp_path, samples):
    with pytest.raises(OSError, match="nope.gsf"):
        telenano.read_scan(str(tmp_path / "nope.gsf"))
    damaged = samples / "pyspm_bruker_data_header.002"
    with pytest.raises(telenano.FormatError, match="pyspm_bruker_data_header.002"):
        telenano.read_scan(str(damaged))
    assert issubclass(telenano.FormatError, ValueError)
    assert telenano.__version__.count(".") == 2
    with pytest.raises(ValueError):
        telenano.read_scan("synthetic:tips,xres=0")
    with pytest.raises(ValueError):
        telenano.Channel(np.zeros(5), 1e-6, 1e-6)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_read_scan_does_not_leak(tmp_path):
    # 512 x 512 float32: 1 MiB a scan. 1000 reads that leaked their samples
    # would grow the RSS by 1000 MiB; allow 64 MiB of allocator slack.
    z = np.random.default_rng(1).standard_normal((512, 512)) * 1e-9
    path = tmp_path / "leak.gsf"
    telenano.write_gsf(path, telenano.Channel(z, 1e-6, 1e-6))
    scan_bytes = 512 * 512 * 4
    for _ in range(50):  # warm-up: the allocator's pools, numpy's caches
        telenano.read_scan(str(path))[0].data.sum()
    gc.collect()
    before = rss_bytes()
    for _ in range(1000):
        telenano.read_scan(str(path))[0].data.sum()
    gc.collect()
    growth = rss_bytes() - before
    assert growth < 64 * scan_bytes, f"RSS grew by {growth / 2**20:.1f} MiB over 1000 reads"


def test_write_gsf_takes_an_array(tmp_path):
    z = np.arange(12, dtype=np.float64).reshape(3, 4) * 1e-9
    telenano.write_gsf(tmp_path / "a.gsf", z, 4e-6, 3e-6, title="Topo", z_unit="m")
    back = telenano.read_scan(str(tmp_path / "a.gsf"))[0]
    assert back.title == "Topo" and back.z_unit == "m" and back.shape == (3, 4)
    assert back.xreal == 4e-6 and back.yreal == 3e-6
    assert np.array_equal(back.data, z.astype(np.float32))
    telenano.write_gsf(tmp_path / "b.gsf", z.astype(np.float32), xreal=1e-6, yreal=1e-6)
    assert np.array_equal(telenano.read_scan(str(tmp_path / "b.gsf"))[0].data, z.astype(np.float32))
    for bad in (np.nan, np.inf):
        z2 = z.copy()
        z2[1, 1] = bad
        with pytest.raises(ValueError, match="data"):
            telenano.write_gsf(tmp_path / "c.gsf", z2, 1e-6, 1e-6)
    with pytest.raises(ValueError, match="data"):
        telenano.write_gsf(tmp_path / "c.gsf", np.zeros(4), 1e-6, 1e-6)
    with pytest.raises(ValueError, match="xreal"):
        telenano.write_gsf(tmp_path / "c.gsf", z, -1.0, 1e-6)
    with pytest.raises(OSError):
        telenano.write_gsf(tmp_path / "no" / "dir" / "c.gsf", z, 1e-6, 1e-6)


def test_level_is_the_channel_levelling():
    c = telenano.read_scan("synthetic:tips,xres=32,yres=32")[0]
    plane = telenano.level(c.data)
    assert plane.shape == (32, 32) and plane.dtype == np.float32
    assert np.allclose(plane, c.level_plane().data, atol=1e-15)
    lines = telenano.level(c.data, method="lines")
    assert np.array_equal(lines, c.flatten_lines("median").data)
    yy, xx = np.mgrid[0:8, 0:10]
    tilted = 1e-9 * (3.0 + 0.5 * xx - 0.25 * yy)
    assert np.abs(telenano.level(tilted)).max() < 1e-15
    with pytest.raises(ValueError, match="method"):
        telenano.level(c.data, method="sphere")
    with pytest.raises(ValueError, match="data"):
        telenano.level(np.zeros(5))
    with pytest.raises(ValueError, match="data"):
        telenano.level(np.array([[0.0, np.nan], [0.0, 0.0]]))


def test_stubs_name_the_public_api():
    import ast
    import inspect
    import pathlib
    stub = pathlib.Path(telenano.__file__).with_name("_telenano.pyi")
    tree = ast.parse(stub.read_text())
    names = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    names |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    for name in telenano.__all__:
        assert name in names, name
    contact = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "_ContactModule")
    assert {f.name for f in contact.body} == {"md", "md_pull_off", "force_curve"}
    for f in ("md", "md_pull_off", "force_curve"):
        assert callable(getattr(telenano.contact, f))
    # The signatures' first arguments as the docstrings give them.
    assert "lam" in telenano.contact.md.__doc__ and "load" in telenano.contact.md.__doc__
    assert "[m]" in inspect.getdoc(telenano.write_gsf)


def test_read_scan_takes_a_path_object(tmp_path):
    z = np.ones((4, 5)) * 1e-9
    telenano.write_gsf(tmp_path / "p.gsf", z, 1e-6, 1e-6)
    s = telenano.read_scan(path=tmp_path / "p.gsf")
    assert s.format == "gsf" and s.channels[0].shape == (4, 5)
    assert not s.channels[0].data.flags.writeable
    assert "path" in telenano.read_scan.__doc__ and "[m]" in telenano.read_scan.__doc__
