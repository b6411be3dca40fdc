"""RocketPy 1.13 flying the eight real rockets of ``validation/real-flights/flights.json``.

Each rocket is built as its RocketPy notebook builds it (the notebooks are RocketPy's
``docs/examples/*.ipynb``; ``flights.json`` holds their figures, its positions aft of the nose
tip, so the rockets here use RocketPy's ``nose_to_tail`` coordinates with the origin at the nose
tip), with the team's drag curve, and flown in the day's air of ``real-flights/weather/`` (the
standard atmosphere where there is none), on the notebook's rail and site, with RocketPy's
default gravity. No parachutes: every number recorded is of the ascent.

Only RocketPy's public API is called. Run ``python real_flights.py`` inside a virtual
environment holding ``requirements.txt`` (RocketPy 1.13.0) to rewrite
``reference/real-flights.json``; it reads RocketPy's data files from
``../shared/data/rocketpy/data`` (or ``$HPR_SHARED_DATA/rocketpy/data``).
"""

from __future__ import annotations

import json
import math
import os
import sys
from importlib import metadata
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO_ROOT = HERE.parent.parent
FLIGHTS = REPO_ROOT / "validation" / "real-flights" / "flights.json"
OUTPUT = HERE / "reference" / "real-flights.json"


def shared_data_dir() -> Path:
    base = os.environ.get("HPR_SHARED_DATA")
    root = Path(base) if base else REPO_ROOT.parent / "shared" / "data"
    return root / "rocketpy" / "data"


DATA = shared_data_dir()


def drag_function(spec, Function, scale=1.0):
    """The team's curve as a RocketPy Function (or a number), times ``scale``."""
    if spec is None:
        return None
    if "constant" in spec:
        return spec["constant"] * scale
    if "file" in spec:
        f = Function(str(DATA / spec["file"]), interpolation="linear", extrapolation="constant")
    else:
        f = Function(spec["points"], interpolation="linear", extrapolation="constant")
    return f * scale if scale != 1.0 else f


def build_motor(rocket_spec):
    from rocketpy import (
        CylindricalTank,
        Fluid,
        Function,
        GenericMotor,
        HybridMotor,
        MassFlowRateBasedTank,
        SolidMotor,
    )

    kwargs = dict(rocket_spec["rocketpy_motor"])
    kind = kwargs.pop("class")
    kwargs["thrust_source"] = str(DATA / kwargs["thrust_source"])
    for key in ("dry_inertia",):
        if key in kwargs:
            kwargs[key] = tuple(kwargs[key])
    if "reshape_thrust_curve" in kwargs and kwargs["reshape_thrust_curve"]:
        kwargs["reshape_thrust_curve"] = tuple(kwargs["reshape_thrust_curve"])
    if kind == "SolidMotor":
        return SolidMotor(**kwargs)
    if kind == "GenericMotor":
        return GenericMotor(**kwargs)
    if kind == "HybridMotor":
        tank = kwargs.pop("tank")
        motor = HybridMotor(**kwargs)
        liquid = Fluid(name="N2O_l", density=tank["liquid_density"])
        gas = Fluid(name="N2O_g", density=tank["gas_density"])
        flux = tank["flux_time"]
        oxidizer = MassFlowRateBasedTank(
            name="oxidizer_tank",
            geometry=CylindricalTank(tank["radius"], tank["height"]),
            flux_time=flux,
            initial_liquid_mass=tank["initial_liquid_mass"],
            initial_gas_mass=0,
            liquid_mass_flow_rate_in=0,
            liquid_mass_flow_rate_out=tank["initial_liquid_mass"] / flux,
            gas_mass_flow_rate_in=0,
            gas_mass_flow_rate_out=0,
            liquid=liquid,
            gas=gas,
        )
        motor.add_tank(tank=oxidizer, position=tank["position"])
        return motor
    raise ValueError(f"unknown motor class {kind}")


def build_rocket(spec):
    from rocketpy import Function, Rocket

    drag = spec["drag"]
    scale = 1.0
    if drag.get("scale_to_cd_at_mach"):
        mach, cd = drag["scale_to_cd_at_mach"]
        scale = cd / drag_function(drag["power_off"], Function)(mach)
    power_off = drag_function(drag["power_off"], Function, scale)
    power_on = drag_function(drag["power_on"], Function, scale) if drag["power_on"] else power_off
    if drag.get("power_on_factor"):
        power_on = power_off * drag["power_on_factor"]
    structure = spec["structure"]
    rocket = Rocket(
        radius=spec["radius_m"],
        mass=structure["mass_kg"],
        inertia=(
            structure["inertia_transverse_kg_m2"],
            structure["inertia_transverse_kg_m2"],
            structure["inertia_axial_kg_m2"],
        ),
        power_off_drag=power_off,
        power_on_drag=power_on,
        center_of_mass_without_motor=structure["cg_m"],
        coordinate_system_orientation="nose_to_tail",
    )
    upper, lower = spec["rail_buttons_m"]
    rocket.set_rail_buttons(upper, lower, spec["rail_button_angle_deg"])
    rocket.add_motor(build_motor(spec), position=spec["motor_origin_m"])
    nose = spec["nose"]
    kind = {"tangent": "tangent", "von_karman": "vonKarman"}[nose["kind"]]
    rocket.add_nose(length=nose["length_m"], kind=kind, position=0.0)
    fins = spec["fins"]
    airfoil = None
    if fins.get("airfoil_cl_deg"):
        airfoil = (Function(fins["airfoil_cl_deg"]), "degrees")
    fin_radius = spec["radius_m"]
    for t in spec["transitions"]:
        if t["top_m"] + t["length_m"] <= fins["leading_edge_m"] + 1e-9:
            fin_radius = t["bottom_radius_m"]
    rocket.add_trapezoidal_fins(
        n=fins["count"],
        span=fins["span_m"],
        root_chord=fins["root_chord_m"],
        tip_chord=fins["tip_chord_m"],
        position=fins["leading_edge_m"],
        sweep_length=fins["sweep_m"],
        radius=fin_radius,
        airfoil=airfoil,
    )
    for t in spec["transitions"]:
        rocket.add_tail(
            top_radius=t["top_radius_m"],
            bottom_radius=t["bottom_radius_m"],
            length=t["length_m"],
            position=t["top_m"],
        )
    rocket.hpr_power_off = power_off
    return rocket


def environment(spec):
    """The site with the day's air of ``real-flights/weather/<rocket>.json`` as a custom
    atmosphere (heights above sea level), or the standard atmosphere where there is none."""
    from rocketpy import Environment

    launch = spec["launch"]
    # RocketPy's own gravity (Somigliana's with its height correction, hpr's `vertical_taylor`)
    # for every rocket, where three notebooks set a constant 9.81 or 9.80665: within 0.06% of it.
    env = Environment(
        latitude=launch["latitude_deg"],
        longitude=launch["longitude_deg"],
        elevation=launch["elevation_m"],
    )
    weather = FLIGHTS.parent / "weather" / f"{spec['file']}.json"
    if weather.exists():
        levels = json.loads(weather.read_text())["levels"]
        column = lambda key: [(level["height_m"], level[key]) for level in levels]
        env.set_atmospheric_model(
            type="custom_atmosphere",
            pressure=column("pressure_pa"),
            temperature=column("temperature_k"),
            wind_u=column("wind_east_m_s"),
            wind_v=column("wind_north_m_s"),
        )
    else:
        env.set_atmospheric_model(type="standard_atmosphere")
    env.max_expected_height = 8000
    return env


def fly(spec):
    from rocketpy import Flight

    rocket = build_rocket(spec)
    env = environment(spec)
    launch = spec["launch"]
    flight = Flight(
        rocket=rocket,
        environment=env,
        rail_length=launch["rail_length_m"],
        inclination=launch["inclination_deg"],
        heading=launch["heading_deg"],
        terminate_on_apogee=True,
    )
    elevation = launch["elevation_m"]
    motor = rocket.motor
    apogee_time = float(flight.apogee_time)
    step = 0.1
    times = [round(i * step, 6) for i in range(int(apogee_time / step) + 1)]
    altitude = [float(flight.z(t)) - elevation for t in times]
    return {
        "inputs": {
            "thrust_points": [[float(t), float(f)] for t, f in motor.thrust.source],
            "total_impulse_ns": float(motor.total_impulse),
            "propellant_initial_mass_kg": float(motor.propellant_initial_mass),
            "motor_dry_mass_kg": float(motor.dry_mass),
            "burn_out_time_s": float(motor.burn_out_time),
            "mass_at_ignition_kg": float(rocket.total_mass(0)),
            "cg_at_ignition_from_nose_tip_m": float(rocket.center_of_mass(0)),
            "power_off_mach_cd": [[float(m), float(c)] for m, c in rocket.hpr_power_off.source]
            if hasattr(rocket.hpr_power_off, "source")
            else rocket.hpr_power_off,
        },
        "results": {
            "apogee_agl_m": float(flight.apogee) - elevation,
            "apogee_time_s": apogee_time,
            "max_speed_m_s": float(flight.max_speed),
            "out_of_rail_speed_m_s": float(flight.out_of_rail_velocity),
            "static_margin_cal_t0": float(rocket.static_margin(0)),
            "altitude_agl_every_0_1_s": altitude,
        },
    }


def main() -> int:
    """Flies every rocket, or those named on the command line (the others' records kept)."""
    flights = json.loads(FLIGHTS.read_text())
    chosen = set(sys.argv[1:])
    out = json.loads(OUTPUT.read_text()) if OUTPUT.exists() and chosen else {"rockets": {}}
    out.update(
        {
            "about": "RocketPy's flights of validation/real-flights/flights.json, written by validation/rocketpy/real_flights.py",
            "rocketpy_version": metadata.version("rocketpy"),
            "python_version": sys.version.split()[0],
        }
    )
    for spec in flights["rockets"]:
        if chosen and spec["name"] not in chosen:
            continue
        print(f"flying {spec['name']}", flush=True)
        out["rockets"][spec["name"]] = fly(spec)
        r = out["rockets"][spec["name"]]["results"]
        print(f"  apogee {r['apogee_agl_m']:.1f} m at {r['apogee_time_s']:.2f} s, margin {r['static_margin_cal_t0']:.3f}", flush=True)
        OUTPUT.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(f"wrote {OUTPUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
