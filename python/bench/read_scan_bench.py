#!/usr/bin/env python3
"""Reading a 4096 x 4096 .gsf (64 MiB of float32) through Python against
the C++ read, in the same process and run: telenano.read_scan(path) plus its
numpy view (.data, no copy) against the library's load_surface timed in C++
(telenano._telenano._time_read_scan). Goal: Python within 10 % of C++.

    PYTHONPATH=build/python python3 python/bench/read_scan_bench.py [--size N] [--repeats R] [--json]

Reads alternate between the two sides (R each, from the page cache); the
medians and the fastest reads are compared (on a busy machine the fastest
are the steadier figure: the others wait for the CPU). A benchmark, not
a test: timing is no pass/fail criterion on a shared machine (the exit code
is 0 whatever the ratio).
"""

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import telenano
from telenano import _telenano


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=4096)
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = str(Path(d) / "bench.gsf")
        z = np.random.default_rng(1).standard_normal((a.size, a.size), dtype=np.float32) * np.float32(1e-9)
        telenano.write_gsf(path, telenano.Channel(z, 10e-6, 10e-6))
        del z
        _telenano._time_read_scan(path, 1)  # warm the page cache and the sample storage
        t_cpp, t_py = [], []
        for _ in range(a.repeats):
            t_cpp += _telenano._time_read_scan(path, 1)
            t0 = time.perf_counter()
            data = telenano.read_scan(path)[0].data
            t_py.append(time.perf_counter() - t0)
            assert data.shape == (a.size, a.size)
            del data
    cpp, py = statistics.median(t_cpp), statistics.median(t_py)
    cpp_min, py_min = min(t_cpp), min(t_py)
    mb = a.size * a.size * 4 / 1e6
    figures = {
        "map_px": a.size,
        "cpp_read_s": cpp,
        "python_read_s": py,
        "python_vs_cpp": py / cpp,
        "cpp_read_min_s": cpp_min,
        "python_read_min_s": py_min,
        "python_vs_cpp_min": py_min / cpp_min,
        "cpp_MBps": mb / cpp,
        "python_MBps": mb / py,
        "within_10_percent": py <= 1.10 * cpp,
    }
    if a.json:
        print(json.dumps(figures, indent=2))
    else:
        print(f"{a.size} x {a.size} .gsf ({mb:.0f} MB of samples), {a.repeats} reads each, median (fastest):\n"
              f"  C++ load_surface       {1e3 * cpp:8.2f} ms ({1e3 * cpp_min:.2f} ms, {mb / cpp:6.0f} MB/s)\n"
              f"  Python read_scan+.data {1e3 * py:8.2f} ms ({1e3 * py_min:.2f} ms, {mb / py:6.0f} MB/s)\n"
              f"  Python / C++ = {py / cpp:.3f} ({py_min / cpp_min:.3f}) (goal <= 1.10)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
