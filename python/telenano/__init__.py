"""telenano's Python API: the C++ library's scans, contact mechanics,
cantilever, experiments, recordings, simulated AFM, imaging and scripted
teleoperation runs, called through the extension module telenano._telenano
(docs/python.md). Units are SI throughout; frames as docs/notation.md
names them (S the sample, D the haptic device)."""

import sys as _sys

from ._telenano import (
    Channel,
    FormatError,
    Recording,
    Scan,
    SimulatedAfm,
    __version__,
    cantilever,
    contact,
    contact_md,
    detect_objects,
    estimate_tip,
    experiment_names,
    fit_adhesion,
    level,
    read_recording,
    read_scan,
    run,
    run_experiment,
    scan,
    write_gsf,
    write_gwy,
)

# `import telenano.contact` as well as `telenano.contact` and `from telenano import contact`.
_sys.modules[__name__ + ".contact"] = contact

__all__ = [
    "Channel",
    "FormatError",
    "Recording",
    "Scan",
    "SimulatedAfm",
    "cantilever",
    "contact",
    "contact_md",
    "detect_objects",
    "estimate_tip",
    "experiment_names",
    "fit_adhesion",
    "level",
    "read_recording",
    "read_scan",
    "run",
    "run_experiment",
    "scan",
    "write_gsf",
    "write_gwy",
]
