"""The examples in examples/python run as a user runs them."""

import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLES = SOURCE / "examples" / "python"


def run_example(name, *args, cwd=None):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], check=True, capture_output=True,
                          text=True, env=env, cwd=cwd).stdout


def test_batch_convert(samples, tmp_path):
    import telenano
    out = run_example("batch_convert.py", samples, tmp_path / "out")
    written = sorted((tmp_path / "out").glob("*.gsf"))
    # The Height channels of the .007, .gwy, .gsf and .txt, the landscape, the two Z of the sxm.
    assert len(written) >= 7, out
    assert f"{len(written)} levelled channel(s)" in out
    for f in written:
        c = telenano.read_scan(str(f))[0]
        a, bx, by = c.fit_plane()
        assert abs(a) <= 1e-6 * (c.z_range()[1] - c.z_range()[0]) + 1e-18, f.name  # levelled
    assert "skipped pyspm_bruker_data_header.002" in out


def test_touch_trajectory_plots_a_png(tmp_path):
    png = tmp_path / "touch.png"
    out = run_example("touch_trajectory.py", png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "pull-off" in out and "ticks in contact" in out


def test_fit_adhesion_recovers_the_pair(tmp_path):
    out = run_example("fit_adhesion.py")
    assert "w = 0.48" in out and "z0 = 0.300" in out


def test_fit_adhesion_from_a_cli_curve(tmp_path):
    from conftest import cli
    curve = tmp_path / "curve.csv"
    subprocess.run([cli(), "contact", "md", "--radius", "30e-9", "--youngs-modulus", "169e9", "--poisson", "0.3",
                    "--work-of-adhesion", "0.48", "--z0", "0.3e-9", "--sweep", "--out", str(curve), "--from", "1e-9",
                    "--to", "-0.5e-9", "--points", "20001"], check=True, capture_output=True)
    out = run_example("fit_adhesion.py", curve)
    assert "fitted:   w = 0.48" in out
