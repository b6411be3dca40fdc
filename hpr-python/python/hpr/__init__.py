"""hpr: flight simulation of high-power rockets.

Describe a rocket part by part (``Rocket``), give it a motor (``Motor``), choose a launch site
(``Environment``) and fly it from a rail (``Flight``), once or many times with its inputs scattered (``MonteCarlo``). Every value is in SI units and every name
that carries one says it: ``length_m``, ``mass_kg``, ``apogee_m``, ``wind_from_deg``.

The package adds no physics: each call hands its numbers to hpr's Rust crates and returns what
they return. Errors of the library are raised as ``HprError``, a kind of ``ValueError``.
"""

from hpr._hpr import (
    Atmosphere,
    DragTable,
    Environment,
    Flight,
    FlightLog,
    HprError,
    MonteCarlo,
    Motor,
    Rocket,
    __version__,
    fit_drag,
    materials,
    models,
    solve,
)

__all__ = [
    "Atmosphere",
    "DragTable",
    "Environment",
    "Flight",
    "FlightLog",
    "HprError",
    "MonteCarlo",
    "Motor",
    "Rocket",
    "__version__",
    "fit_drag",
    "materials",
    "models",
    "solve",
]

# Imports nothing of Dask itself; after the names above, which it uses.
from hpr import dask  # noqa: E402
