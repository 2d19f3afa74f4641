#!/usr/bin/env python3
"""Batch conversion: every scan in a folder, each channel in metres
plane-levelled and written as a Gwyddion Simple Field (.gsf).

    PYTHONPATH=build/python python3 examples/python/batch_convert.py IN_DIR OUT_DIR

A file no reader claims (or a damaged one) is reported and skipped. Prints
one line per written file and a count at the end; exits 1 when nothing was
converted.
"""

import pathlib
import sys

import telenano


def convert(src: pathlib.Path, out: pathlib.Path) -> list[pathlib.Path]:
    scan = telenano.read_scan(str(src))
    written = []
    for ch in scan.channels:
        if ch.z_unit != "m":  # phase, current...: not a height
            continue
        dst = out / f"{src.name}.ch{ch.id}.gsf"  # the whole name: a.007 and a.gwy may both be there
        levelled = telenano.level(ch.data, method="plane")
        telenano.write_gsf(dst, levelled, ch.xreal, ch.yreal, title=ch.title, z_unit=ch.z_unit)
        written.append(dst)
    return written


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    src_dir, out = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    out.mkdir(parents=True, exist_ok=True)
    count = 0
    for src in sorted(p for p in src_dir.iterdir() if p.is_file()):
        try:
            files = convert(src, out)
        except (OSError, ValueError) as e:  # telenano.FormatError is a ValueError
            print(f"skipped {src.name}: {e}")
            continue
        for f in files:
            print(f"{src.name} -> {f.name}")
        count += len(files)
    print(f"{count} levelled channel(s) written to {out}")
    return 0 if count else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
