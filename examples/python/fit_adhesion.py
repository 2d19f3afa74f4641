#!/usr/bin/env python3
"""Fit the Maugis-Dugdale pair's work of adhesion w and Lennard-Jones
distance z0 to a measured force curve's pull-off force and jump-in
separation (telenano.fit_adhesion, the library's physics::fit_adhesion).

In the Maugis-Dugdale model (docs/physics.md) the approach jumps in when the
gap reaches the Dugdale range h0 = w / sigma0 = 9 sqrt(3) z0 / 16, which
fixes z0; the pull-off force (-1.5 .. -2 pi w R, with lambda between DMT
and JKR) then fixes w.

    PYTHONPATH=build/python python3 examples/python/fit_adhesion.py [CURVE.csv]

CURVE.csv: a curve as `telenano contact md --sweep --out CURVE.csv` writes
it (leg, separation_m, force_N, contact_radius_m, state). Without one the
example measures the paper's silicon pair (R = 30 nm, E = 169 GPa,
nu = 0.3, w = 0.48 J/m^2, z0 = 0.3 nm) itself and fits it back.
"""

import csv
import sys

import numpy as np

import telenano

TIP = dict(radius=30e-9, youngs_modulus=169e9, poisson=0.3)


def measure(path: str):
    """Pull-off (most negative retract force) and jump-in (separation of the
    first attached approach sample) read off a CSV curve."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    retract = [float(r["force_N"]) for r in rows if r["leg"] == "retract"]
    attached = [float(r["separation_m"]) for r in rows if r["leg"] == "approach" and r["state"] == "attached"]
    return min(retract), attached[0]


def main(argv: list[str]) -> int:
    if len(argv) > 1:
        pull_off, jump_in = measure(argv[1])
        truth = None
    else:
        truth = dict(work_of_adhesion=0.48, z0=0.3e-9)
        curve = telenano.contact.force_curve(**TIP, **truth, start=1e-9, end=-0.5e-9, points=20001)
        pull_off = float(curve["force_N"][curve["approach"] == 0].min())
        attached = curve["separation_m"][(curve["approach"] == 1) & (curve["attached"] == 1)]
        jump_in = float(attached[0])
    fit = telenano.fit_adhesion(pull_off, jump_in, **TIP)
    print(f"measured: pull-off {1e9 * pull_off:.3f} nN, jump-in at {1e9 * jump_in:.4f} nm")
    print(f"fitted:   w = {fit['work_of_adhesion']:.4f} J/m^2, z0 = {1e9 * fit['z0']:.4f} nm "
          f"(lambda = {fit['lambda']:.3f}, {fit['iterations']} model evaluations)")
    if truth:
        print(f"true:     w = {truth['work_of_adhesion']:.4f} J/m^2, z0 = {1e9 * truth['z0']:.4f} nm")
        # The curve resolves the jump-in to its sampling step (0.075 pm here).
        assert np.isclose(fit["z0"], truth["z0"], rtol=1e-3), fit
        assert np.isclose(fit["work_of_adhesion"], truth["work_of_adhesion"], rtol=1e-3), fit
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
