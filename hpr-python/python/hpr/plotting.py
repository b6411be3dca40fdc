"""A flight's plots drawn with matplotlib, the same kinds ``Flight.plot`` draws as SVG:
``Flight.plot(kind, backend="matplotlib")`` returns the ``matplotlib.figure.Figure`` this module
makes. matplotlib is optional (``pip install hpr-sim[plot]``); without it this module's calls
raise an ImportError that says so.

Each figure draws every body a flight follows (the whole rocket, or for a staged flight each
body's own line from the pad), with the events marked by dotted lines against time, from the
flight's recorded columns only: nothing here computes a number of its own.
"""

from __future__ import annotations

import math
from typing import Any

KINDS = ("altitude_speed", "trajectory", "stability", "drag")


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ImportError(
            "drawing with matplotlib needs matplotlib: pip install matplotlib (or hpr-sim[plot])"
        ) from error
    return plt


def _tracks(flight: Any) -> list[tuple[str, Any]]:
    """Each body's name and a function from a column's name to its values."""
    if not flight.bodies:
        return [("rocket", lambda column: flight[column])]
    return [(body["name"], lambda column, series=body["series"]: series[column]) for body in flight.bodies]


def _label(tracks: list[tuple[str, Any]], body: str, name: str) -> str:
    return f"{body}: {name}" if len(tracks) > 1 else name


def _mark_events(axes: Any, events: list[dict[str, Any]]) -> None:
    for event in events:
        name = event["kind"] if event.get("index") is None else f"{event['kind']} {event['index']}"
        axes.axvline(event["time_s"], color="0.5", linestyle=":", linewidth=0.8)
        axes.annotate(name, (event["time_s"], 1.0), xycoords=("data", "axes fraction"),
                      rotation=90, va="top", ha="right", fontsize=7, color="0.3")


def _against_time(axes: Any, flight: Any, title: str, ylabel: str,
                  columns: list[tuple[str, str]], scale: float = 1.0) -> None:
    tracks = _tracks(flight)
    for body, values in tracks:
        for column, name in columns:
            axes.plot(values("time_s"), values(column) * scale, label=_label(tracks, body, name))
    _mark_events(axes, flight.events)
    axes.set(title=title, xlabel="time, s", ylabel=ylabel)
    axes.legend(fontsize=8)


def _path(axes: Any, flight: Any, title: str, xlabel: str, ylabel: str, columns: tuple[str, str]) -> None:
    for body, values in _tracks(flight):
        axes.plot(values(columns[0]), values(columns[1]), label=body)
    axes.set(title=title, xlabel=xlabel, ylabel=ylabel)
    axes.legend(fontsize=8)


def _drag(axes: Any, flight: Any) -> None:
    apogee_s = next((e["time_s"] for e in flight.events if e["kind"] == "apogee"), math.inf)
    tracks = _tracks(flight)
    for body, values in tracks:
        time, mach = values("time_s"), values("mach")
        cd, thrust = values("axial_drag_coefficient"), values("thrust_n")
        for name, burning in (("motor burning", True), ("coasting", False)):
            keep = (time <= apogee_s) & ((thrust > 0.0) == burning)
            axes.plot(mach[keep], cd[keep], ".", markersize=2, label=_label(tracks, body, name))
    axes.set(title="Axial drag coefficient as flown, launch to apogee", xlabel="Mach", ylabel="C_A")
    axes.legend(fontsize=8)


def flight_figure(flight: Any, kind: str = "altitude_speed") -> Any:
    """The figure of one kind of plot of ``flight`` (one of ``KINDS``), drawn with matplotlib.

    Raises:
        ValueError: an unknown kind, with the kinds named.
        ImportError: matplotlib is not installed.
    """
    if kind not in KINDS:
        raise ValueError(f"a flight plot is one of {', '.join(KINDS)}, got `{kind}`")
    plt = _pyplot()
    if kind == "altitude_speed":
        figure, (height, speed) = plt.subplots(2, 1, figsize=(9, 7), layout="constrained")
        _against_time(height, flight, "Height above the pad", "height, m", [("height_above_ground_m", "height")])
        _against_time(speed, flight, "Speed", "speed, m/s",
                      [("speed_m_s", "over the ground"), ("airspeed_m_s", "through the air")])
    elif kind == "trajectory":
        figure, (plan, south, east) = plt.subplots(3, 1, figsize=(9, 11), layout="constrained")
        _path(plan, flight, "Plan, seen from above", "east of the pad, m", "north of the pad, m",
              ("position_east_m", "position_north_m"))
        plan.set_aspect("equal", adjustable="datalim")
        _path(south, flight, "Elevation, seen from the south", "east of the pad, m", "up, m",
              ("position_east_m", "height_above_ground_m"))
        _path(east, flight, "Elevation, seen from the east", "north of the pad, m", "up, m",
              ("position_north_m", "height_above_ground_m"))
    elif kind == "stability":
        figure, (margin, alpha, mach) = plt.subplots(3, 1, figsize=(9, 10), layout="constrained")
        _against_time(margin, flight, "Static margin", "margin, calibres", [("static_margin_cal", "static margin")])
        _against_time(alpha, flight, "Angle of attack", "angle of attack, deg",
                      [("angle_of_attack_rad", "angle of attack")], 180.0 / math.pi)
        _against_time(mach, flight, "Mach number", "Mach", [("mach", "Mach")])
    else:
        figure, axes = plt.subplots(figsize=(9, 5), layout="constrained")
        _drag(axes, flight)
    return figure
