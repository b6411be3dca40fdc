"""Times RocketPy's own Monte Carlo (its `MonteCarlo` class) on Calisto, per dispersed flight.

    .venv/bin/python time_rocketpy_mc.py [--flights N] [--json]

The nominal flight is the reference `wind-5-from-west` variant (calisto.py): a wind is needed
for the wind's standard deviation to scatter anything. The standard deviations are the spec's
eleven kinds (its Monte Carlo table) as far as RocketPy's Stochastic classes take them; the
values are in `DISPERSION` below, and `MAPPING` says which RocketPy argument carries each and
where RocketPy's meaning differs. The clock covers `MonteCarlo.simulate(...)` whole: each
flight's draw, its objects, the flight and RocketPy's export of its results, serially on one
process, which is what a RocketPy user waits for.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import calisto as c

# One standard deviation of each of the spec's eleven inputs (hpr.MonteCarlo's names).
DISPERSION = {
    "mass_sd_fraction": 0.02,
    "cg_sd_m": 0.01,
    "drag_sd_fraction": 0.05,
    "impulse_sd_fraction": 0.03,
    "burn_time_sd_fraction": 0.02,
    "delay_sd_s": 0.5,
    "wind_sd_fraction": 0.25,
    "wind_from_sd_deg": 15.0,
    "inclination_sd_deg": 1.0,
    "heading_sd_deg": 2.0,
    "deployment_lag_sd_s": 0.2,
}

MAPPING = {
    "mass_sd_fraction": "StochasticRocket(mass=(14.426, sd * 14.426)): the rocket without motor",
    "cg_sd_m": "StochasticRocket(center_of_mass_without_motor=(0, sd))",
    "drag_sd_fraction": "StochasticRocket(power_off_drag_factor=(1, sd), power_on_drag_factor=(1, sd)): "
    "RocketPy draws the two factors independently; hpr draws one drag_scale for both",
    "impulse_sd_fraction": "StochasticSolidMotor(total_impulse=(I, sd * I)): RocketPy reshapes the thrust "
    "curve to the drawn impulse; its propellant mass comes from the grains and does not change "
    "(hpr scales the propellant mass with the impulse)",
    "burn_time_sd_fraction": "StochasticSolidMotor(burn_out_time=(3.9, sd * 3.9)): the thrust curve is "
    "stretched in time to the drawn burn time at the drawn impulse",
    "delay_sd_s": "not applicable: Calisto's parachutes fire at apogee and at a height, not at a motor "
    "delay, and RocketPy has no ejection-delay trigger; not scattered",
    "wind_sd_fraction": "StochasticEnvironment(wind_velocity_x_factor=(1, sd), wind_velocity_y_factor=(1, sd)): "
    "RocketPy scales the east and north components by two independent factors; the nominal wind "
    "is from the west (east component only), so the x factor is the speed's",
    "wind_from_sd_deg": "not available: RocketPy's StochasticEnvironment has no wind direction; not scattered",
    "inclination_sd_deg": "StochasticFlight(inclination=(85, sd))",
    "heading_sd_deg": "StochasticFlight(heading=(0, sd))",
    "deployment_lag_sd_s": "StochasticParachute(lag=(1.5, sd)) for each parachute",
}

NOMINAL_VARIANT = "wind-5-from-west"


def build_monte_carlo(filename: str):
    from rocketpy import (
        Flight,
        MonteCarlo,
        StochasticEnvironment,
        StochasticFlight,
        StochasticNoseCone,
        StochasticParachute,
        StochasticRocket,
        StochasticSolidMotor,
        StochasticTail,
        StochasticTrapezoidalFins,
    )

    d = DISPERSION
    variant = next(v for v in c.VARIANTS if v.name == NOMINAL_VARIANT)
    environment = c.build_environment(variant)
    rocket = c.build_rocket(variant)
    motor = rocket.motor
    nose, tail, fins = (surface for surface, _ in rocket.aerodynamic_surfaces)
    buttons = rocket.rail_buttons[0]

    stochastic_environment = StochasticEnvironment(
        environment,
        wind_velocity_x_factor=(1.0, d["wind_sd_fraction"]),
        wind_velocity_y_factor=(1.0, d["wind_sd_fraction"]),
    )
    impulse_ns = float(motor.total_impulse)
    stochastic_motor = StochasticSolidMotor(
        motor,
        total_impulse=(impulse_ns, d["impulse_sd_fraction"] * impulse_ns),
        burn_out_time=(c.MOTOR["burn_time_s"], d["burn_time_sd_fraction"] * c.MOTOR["burn_time_s"]),
    )
    mass_kg = c.ROCKET["mass_kg"]
    stochastic_rocket = StochasticRocket(
        rocket,
        mass=(mass_kg, d["mass_sd_fraction"] * mass_kg),
        center_of_mass_without_motor=(c.ROCKET["center_of_mass_without_motor_m"], d["cg_sd_m"]),
        power_off_drag_factor=(1.0, d["drag_sd_fraction"]),
        power_on_drag_factor=(1.0, d["drag_sd_fraction"]),
    )
    # A bare number here would be read as a standard deviation: positions go as (value, 0).
    stochastic_rocket.add_motor(stochastic_motor, position=(c.ROCKET["motor_position_m"], 0.0))
    stochastic_rocket.add_nose(StochasticNoseCone(nose), position=(c.NOSE["position_m"], 0.0))
    stochastic_rocket.add_tail(StochasticTail(tail), position=(c.TAIL["position_m"], 0.0))
    stochastic_rocket.add_trapezoidal_fins(StochasticTrapezoidalFins(fins), position=(c.FINS["position_m"], 0.0))
    stochastic_rocket.set_rail_buttons(
        buttons.component, lower_button_position=(c.RAIL_BUTTONS["lower_button_position_m"], 0.0)
    )
    for parachute in rocket.parachutes:
        stochastic_rocket.add_parachute(StochasticParachute(parachute, lag=(parachute.lag, d["deployment_lag_sd_s"])))

    nominal_flight = Flight(
        rocket=rocket,
        environment=environment,
        rail_length=c.RAIL_LENGTH_M,
        inclination=variant.inclination_deg,
        heading=variant.heading_deg,
        terminate_on_apogee=False,
    )
    stochastic_flight = StochasticFlight(
        nominal_flight,
        inclination=(variant.inclination_deg, d["inclination_sd_deg"]),
        heading=(variant.heading_deg, d["heading_sd_deg"]),
    )
    return MonteCarlo(
        filename=filename,
        environment=stochastic_environment,
        rocket=stochastic_rocket,
        flight=stochastic_flight,
    )


def spread(values: list[float]) -> dict:
    """Mean, sample standard deviation and the 5/50/95% points (linear interpolation)."""
    import numpy

    array = numpy.asarray(values, dtype=float)
    return {
        "mean": float(array.mean()),
        "std": float(array.std(ddof=1)) if len(array) > 1 else 0.0,
        "p5": float(numpy.percentile(array, 5)),
        "p50": float(numpy.percentile(array, 50)),
        "p95": float(numpy.percentile(array, 95)),
    }


def write_record(path: Path, results: dict, flights: int, total_s: float) -> None:
    """The run's outcomes per flight and their spread. RocketPy's serial run draws from
    unseeded generators, so a rerun gives other flights with the same statistics: compare
    spreads, within sampling error, not flights."""
    import datetime
    import math

    elevation_m = c.SITE["elevation_m"]
    outcomes = {
        "apogee_agl_m": [a - elevation_m for a in results["apogee"]],
        "apogee_time_s": list(results["apogee_time"]),
        "landing_east_m": list(results["x_impact"]),
        "landing_north_m": list(results["y_impact"]),
        "landing_distance_m": [math.hypot(x, y) for x, y in zip(results["x_impact"], results["y_impact"])],
        "flight_time_s": list(results["t_final"]),
        "impact_speed_m_s": [abs(v) for v in results["impact_velocity"]],
        "rail_exit_speed_m_s": list(results["out_of_rail_velocity"]),
        "max_mach": list(results["max_mach_number"]),
    }
    record = {
        "what": f"RocketPy {c.rocketpy_version()} MonteCarlo of Calisto about the {NOMINAL_VARIANT} flight",
        "rocketpy_version": c.rocketpy_version(),
        "recorded_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "script": "validation/rocketpy/time_rocketpy_mc.py --record",
        "flights": flights,
        "flown": len(outcomes["apogee_agl_m"]),
        # Not a benchmark: the machine may have been busy; time_rocketpy_mc.py alone measures.
        "seconds_per_flight_this_run": total_s / flights,
        "seeded": False,
        "dispersion": DISPERSION,
        "mapping": MAPPING,
        "definitions": "as in calisto-*.json's metric_definitions (heights of the dry centre of mass "
        "above its start, impact speed vertical)",
        "spread": {name: spread(values) for name, values in outcomes.items()},
        "outcomes": outcomes,
    }
    path.write_text(json.dumps(record, indent=2) + "\n")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flights", type=int, default=30, help="dispersed flights (default 30)")
    parser.add_argument("--json", action="store_true", help="end with one JSON line")
    parser.add_argument("--keep", type=Path, help="keep RocketPy's input/output files in this folder")
    parser.add_argument(
        "--record", type=Path, help="write the run's outcomes and their spread to this JSON file (a reference)"
    )
    args = parser.parse_args()
    if args.flights < 1:
        parser.error(f"expected at least 1 flight, found {args.flights}")
    with tempfile.TemporaryDirectory() as temporary:
        scratch = args.keep or Path(temporary)
        scratch.mkdir(parents=True, exist_ok=True)
        monte_carlo = build_monte_carlo(str(Path(scratch) / "calisto"))
        start, cpu_start = time.perf_counter(), time.process_time()
        monte_carlo.simulate(number_of_simulations=args.flights, append=False, parallel=False)
        total_s = time.perf_counter() - start
        # This process's own CPU time (serial: one core), which the machine's load moves less.
        cpu_s = time.process_time() - cpu_start
        flown = len(monte_carlo.results.get("apogee", [])) if monte_carlo.results else 0
        errors_file = Path(scratch) / "calisto.errors.txt"
        failed = sum(1 for line in errors_file.read_text().splitlines() if line.strip()) if errors_file.exists() else 0
        if args.record:
            write_record(args.record, monte_carlo.results, args.flights, total_s)
    per_flight_s = total_s / args.flights
    print(
        f"RocketPy {c.rocketpy_version()} MonteCarlo, Calisto {NOMINAL_VARIANT}: {args.flights} flights "
        f"({flown} with results, {failed} error lines) in {total_s:.1f} s, {per_flight_s:.3f} s per flight"
    )
    if args.json:
        print(
            json.dumps(
                {
                    "tool": "rocketpy.MonteCarlo",
                    "version": c.rocketpy_version(),
                    "nominal": NOMINAL_VARIANT,
                    "flights": args.flights,
                    "flown": flown,
                    "total_s": total_s,
                    "per_flight_s": per_flight_s,
                    "cpu_s": cpu_s,
                    "dispersion": DISPERSION,
                    "mapping": MAPPING,
                }
            )
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
