"""telenano's Python API: the C++ library's scans, contact mechanics,
cantilever, experiments, recordings, simulated AFM and scripted
teleoperation runs, called through the extension module telenano._telenano
(docs/python.md). Units are SI throughout; frames as docs/notation.md
names them (S the sample, D the haptic device)."""

from ._telenano import (
    Afm,
    Channel,
    FormatError,
    Recording,
    Scan,
    __version__,
    cantilever,
    contact_md,
    experiment_names,
    fit_adhesion,
    force_curve,
    md_points,
    read_recording,
    read_scan,
    run,
    run_experiment,
    write_gsf,
    write_gwy,
)

__all__ = [
    "Afm",
    "Channel",
    "FormatError",
    "Recording",
    "Scan",
    "cantilever",
    "contact_md",
    "experiment_names",
    "fit_adhesion",
    "force_curve",
    "md_points",
    "read_recording",
    "read_scan",
    "run",
    "run_experiment",
    "write_gsf",
    "write_gwy",
]
