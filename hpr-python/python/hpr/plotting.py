"""A flight's plots and a Monte Carlo run's pictures drawn with matplotlib, the same kinds
``Flight.plot`` and ``MonteCarlo.plot`` draw as SVG: ``plot(kind, backend="matplotlib")`` returns
the ``matplotlib.figure.Figure`` this module makes. matplotlib is optional (``pip install
hpr-sim[plot]``); without it this module's calls raise an ImportError that says so.

Each flight figure draws every body a flight follows (the whole rocket, or for a staged flight
each body's own line from the pad), with the events marked by dotted lines against time; a run's
landing map draws each body's landings and its 1, 2 and 3 sigma ellipses. Everything drawn comes
from the flight's recorded columns or the run's own figures: nothing here computes a number of
its own.
"""

from __future__ import annotations

import math
from typing import Any

KINDS = ("altitude_speed", "trajectory", "stability", "drag")
RUN_KINDS = ("landing", "apogee")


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


def _round_length(about: float) -> float:
    """A scale bar's length: 1, 2 or 5 times a power of ten, at most ``about``."""
    power = 10.0 ** math.floor(math.log10(about))
    return next(f * power for f in (5.0, 2.0, 1.0) if f * power <= about) if about > 0 else 1.0


def _landing_map(axes: Any, run: Any) -> None:
    from matplotlib.patches import Ellipse

    for index, body in enumerate(run.landings_by_body()):
        colour = f"C{index}"
        axes.plot(body["east_m"], body["north_m"], ".", color=colour,
                  label=f"{body['body']}: {len(body['east_m'])} landings")
        for k, ellipse in enumerate(body["sigma_ellipses"] or []):
            # Bearing is clockwise from north; matplotlib's angle is anticlockwise from east.
            axes.add_patch(Ellipse(
                (ellipse["center_east_m"], ellipse["center_north_m"]), 2.0 * ellipse["semi_major_m"],
                2.0 * ellipse["semi_minor_m"], angle=90.0 - ellipse["major_axis_bearing_deg"], fill=False,
                edgecolor=colour, alpha=1.0 - 0.25 * k, linewidth=1.5,
                label=f"{body['body']}: {k + 1} sigma ({100.0 * ellipse['probability']:.1f}%)"))
    axes.plot([0.0], [0.0], "k+", markersize=12, label="pad")
    axes.set_aspect("equal", adjustable="datalim")
    axes.autoscale_view()
    axes.set(title=f"Landings of {run.runs} flights ({run.failed} failed, left out)",
             xlabel="east of the pad, m", ylabel="north of the pad, m")
    (x0, x1), (y0, y1) = axes.get_xlim(), axes.get_ylim()
    bar_m = _round_length((x1 - x0) / 5.0)
    bx, by = x0 + 0.05 * (x1 - x0), y0 + 0.05 * (y1 - y0)
    axes.plot([bx, bx + bar_m], [by, by], "k-", linewidth=3)
    axes.annotate(f"{bar_m:g} m", (bx + 0.5 * bar_m, by), textcoords="offset points", xytext=(0, 5), ha="center")
    axes.annotate("N", xy=(0.95, 0.95), xytext=(0.95, 0.82), xycoords="axes fraction", ha="center",
                  arrowprops=dict(arrowstyle="->", linewidth=1.5))
    axes.legend(fontsize=8)


def _apogee_histogram(axes: Any, run: Any) -> None:
    apogees = [a for a in run["apogee_m"] if math.isfinite(a)]
    spread = run.apogee_spread
    # About the square root of the count of bins, 5 to 40 of them, as the SVG draws it.
    bins = min(max(math.ceil(math.sqrt(len(apogees))), 5), 40)
    axes.hist(apogees, bins=bins, color="tab:blue", edgecolor="white")
    axes.set(title=f"Apogee of {len(apogees)} flights: mean {spread['mean']:.1f} m, sd {spread['sd']:.1f} m "
                   f"({run.failed} failed, left out)", xlabel="apogee above the pad, m", ylabel="flights")


def monte_carlo_figure(run: Any, kind: str = "landing") -> Any:
    """The figure of one of ``run``'s pictures (one of ``RUN_KINDS``), drawn with matplotlib.

    Raises:
        ValueError: an unknown kind, with the kinds named.
        ImportError: matplotlib is not installed.
    """
    if kind not in RUN_KINDS:
        raise ValueError(f"a run's picture is one of {', '.join(RUN_KINDS)}, got `{kind}`")
    plt = _pyplot()
    if kind == "landing":
        figure, axes = plt.subplots(figsize=(8, 8), layout="constrained")
        _landing_map(axes, run)
    else:
        figure, axes = plt.subplots(figsize=(9, 5), layout="constrained")
        _apogee_histogram(axes, run)
    return figure
