#!/usr/bin/env python3
"""A touch-z along a trajectory of your own: two taps of different depth,
run through the whole pipeline (scripted hand -> bilateral controller ->
simulated AFM -> force -> hand) by telenano.run, plotted to a PNG with
matplotlib's Agg backend (no display needed).

    PYTHONPATH=build/python python3 examples/python/touch_trajectory.py [OUT.png]
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import telenano  # noqa: E402

# t [s], x, y, z [m] of the stylus in the device frame D (y down for a
# PHANToM), scaled by alpha_p = 1e-6 at the tip: 25 mm -> 25 nm.
TRAJECTORY = np.array([
    [0.0, 0.0, 0.0, 0.0],
    [0.2, 0.0, 0.0, 0.0],
    [0.9, 0.0, -25e-3, 0.0],  # first tap: 25 nm down
    [1.1, 0.0, -25e-3, 0.0],
    [1.8, 0.0, 0.0, 0.0],
    [2.5, 0.0, -32e-3, 0.0],  # second tap: 32 nm down, a harder press
    [2.7, 0.0, -32e-3, 0.0],
    [3.5, 0.0, 0.0, 0.0],
])


def main(argv: list[str]) -> int:
    out = argv[1] if len(argv) > 1 else "touch_trajectory.png"
    trace = telenano.run(TRAJECTORY)
    t = trace["t_s"]
    fig, (ax_f, ax_s) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    ax_f.plot(t, 1e9 * trace["fz_N"], label="sensed Fz")
    ax_f.plot(t, 1e9 * trace["fed_fz_N"], label="fed back (estimate)", lw=0.8)
    ax_f.set_ylabel("force [nN]")
    ax_f.legend(loc="upper right")
    ax_s.plot(t, 1e9 * trace["base_height_m"], color="tab:green")
    ax_s.set_ylabel("tip base height [nm]")
    ax_s.set_xlabel("t [s]")
    contact = trace["contact"] > 0
    for ax in (ax_f, ax_s):
        ax.fill_between(t, 0, 1, where=contact, transform=ax.get_xaxis_transform(), alpha=0.1, color="k")
    fig.suptitle("two taps through the pipeline (shaded: in contact)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}: {len(t)} ticks, pull-off {1e9 * trace['fz_N'].min():.1f} nN, "
          f"peak {1e9 * trace['fz_N'].max():.1f} nN, {int(contact.sum())} ticks in contact")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
