"""Times a Monte Carlo run of Calisto in hpr and in RocketPy, in one run, and prints the time
per dispersed flight on each side and their ratio.

    python3 validation/rocketpy/speed_ratio_mc.py [--hpr-flights N] [--rocketpy-flights M]

Both sides scatter the same inputs by the same standard deviations (`DISPERSION` of
time_rocketpy_mc.py) about the `wind-5-from-west` flight, except the two RocketPy cannot scatter
(the ejection delay and the wind's direction), which hpr leaves alone too.

hpr's side, the first that works (the output says which): `hpr.MonteCarlo(...)` from the Python
package (here, in --hpr-python or in a known environment, as speed_ratio.py looks), timed whole and divided by its flights; else the command
`hpr mc DESIGN --runs N ...` with the flags its `--help` offers, the whole process timed (start-up
included). hpr spreads its flights over the machine's cores; RocketPy's is timed serially, as it
runs by default. RocketPy's side runs time_rocketpy_mc.py in validation/rocketpy/.venv.

Beside each wall time it prints the CPU time the side took (every thread of hpr's process; the
`hpr mc` child's), how many cores hpr kept busy, and what its CPU time comes to on idle cores: on
a shared machine the wall time moves with the load, the CPU time much less.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import speed_ratio as single
from time_rocketpy_mc import DISPERSION  # imports no RocketPy at module level

# The nine of the spec's eleven inputs that RocketPy can scatter too.
NOT_IN_ROCKETPY = ("delay_sd_s", "wind_from_sd_deg")
SHARED_DISPERSION = {name: sd for name, sd in DISPERSION.items() if name not in NOT_IN_ROCKETPY}
SEED = 2026


def time_hpr_package(flights: int) -> dict:
    import hpr

    power_off, power_on = single.drag_files()
    rocket = hpr.Rocket.from_file(str(single.DESIGN))
    rocket.add_parachute("drogue", cd_s_m2=1.0, lag_s=1.5, released_by=1)
    rocket.add_parachute("main", cd_s_m2=10.0, trigger="altitude", altitude_m=801.25, lag_s=1.5)
    site = hpr.Environment(
        32.990254, -106.974998, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0, gravity="vertical_taylor"
    )
    table = hpr.DragTable.from_csv(str(power_off), power_on=str(power_on))
    start, cpu_start = time.perf_counter(), time.process_time()
    run = hpr.MonteCarlo(
        rocket,
        site,
        5.2,
        runs=flights,
        seed=SEED,
        inclination_deg=85.0,
        heading_deg=0.0,
        drag_table=table,
        **SHARED_DISPERSION,
    )
    total_s = time.perf_counter() - start
    # Every thread's CPU time in this process: the flights' work, whatever share of the cores
    # the machine's load left the run.
    cpu_s = time.process_time() - cpu_start
    return {
        "tool": "hpr (Python package)",
        "flights": flights,
        "flown": int(run.flown),
        "total_s": total_s,
        "cpu_s": cpu_s,
        "per_flight_s": total_s / flights,
        "how": "hpr.MonteCarlo(...) whole, over all cores",
    }


def hpr_package_in(python: Path, flights: int) -> dict | None:
    if not python.exists():
        return None
    if (
        subprocess.run([str(python), "-c", "import hpr; hpr.MonteCarlo"], capture_output=True, check=False).returncode
        != 0
    ):
        return None
    done = subprocess.run(
        [str(python), __file__, "--hpr-package-only", "--hpr-flights", str(flights)],
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        print(f"hpr.MonteCarlo in {python} failed:\n{done.stderr.strip()}", file=sys.stderr)
        return None
    result = json.loads(done.stdout.strip().splitlines()[-1])
    result["how"] += f" ({python})"
    return result


# `hpr mc` flags: the spec names --runs, --seed, --wind, --wind-from, --mass-sd, --drag-sd,
# --impulse-sd, --wind-sd; the others are looked for under the likeliest names.
CLI_FLAGS = {
    "mass_sd_fraction": ("--mass-sd",),
    "cg_sd_m": ("--cg-sd",),
    "drag_sd_fraction": ("--drag-sd",),
    "impulse_sd_fraction": ("--impulse-sd",),
    "burn_time_sd_fraction": ("--burn-time-sd",),
    "wind_sd_fraction": ("--wind-sd",),
    "inclination_sd_deg": ("--inclination-sd",),
    "heading_sd_deg": ("--heading-sd",),
    "deployment_lag_sd_s": ("--deployment-lag-sd", "--lag-sd"),
}


def time_hpr_cli(binary: Path, flights: int) -> dict | None:
    if not binary.exists() or not single.DESIGN.exists():
        return None
    help_text = subprocess.run([str(binary), "mc", "--help"], capture_output=True, text=True, check=False).stdout
    offered = set(re.findall(r"--[a-z0-9-]+", help_text))
    if "--runs" not in offered:
        return None
    with tempfile.TemporaryDirectory() as folder:
        design = single.design_with_parachutes(Path(folder))
        command = [str(binary), "mc", str(design), "--runs", str(flights), "--seed", str(SEED), "--json"]
        command += ["--wind", "5", "--wind-from", "270"]
        missing = []
        for name, flags in CLI_FLAGS.items():
            flag = next((f for f in flags if f in offered), None)
            if flag is None:
                missing.append(name)
                continue
            command += [flag, str(SHARED_DISPERSION[name])]
        power_off, power_on = single.drag_files()
        # The single flight's site, rail, gravity and drag flags, where `hpr mc` has them.
        for flags, value in single.FLAG_VALUES:
            flag = next((f for f in flags if f in offered), None)
            if flag is not None:
                command += [flag, {"POWER_OFF": str(power_off), "POWER_ON": str(power_on)}.get(value, value)]
        start, children_before = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
        done = subprocess.run(command, capture_output=True, text=True, check=False)
        total_s = time.perf_counter() - start
        children = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu_s = (children.ru_utime + children.ru_stime) - (children_before.ru_utime + children_before.ru_stime)
    if done.returncode != 0:
        print(f"`{' '.join(command)}` failed: {done.stderr.strip()[:300]}", file=sys.stderr)
        return None
    how = "whole `hpr mc --json` process, start-up included, over all cores"
    if missing:
        how += f"; not scattered (no flag): {missing}"
    return {
        "tool": "hpr (command line)",
        "flights": flights,
        "total_s": total_s,
        "cpu_s": cpu_s,
        "per_flight_s": total_s / flights,
        "how": how,
    }


def time_rocketpy(flights: int) -> dict:
    if not single.ROCKETPY_PYTHON.exists():
        raise SystemExit(f"no RocketPy environment at {single.ROCKETPY_PYTHON}: run validation/rocketpy/setup.sh")
    done = subprocess.run(
        [str(single.ROCKETPY_PYTHON), str(HERE / "time_rocketpy_mc.py"), "--flights", str(flights), "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise SystemExit(f"time_rocketpy_mc.py failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hpr-flights", type=int, default=10_000)
    parser.add_argument("--rocketpy-flights", type=int, default=20)
    parser.add_argument("--hpr-python", type=Path, help="a Python where `import hpr` works")
    parser.add_argument("--hpr-bin", type=Path, default=single.REPO_ROOT / "target" / "release" / "hpr")
    parser.add_argument("--hpr-package-only", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.hpr_package_only:
        print(json.dumps(time_hpr_package(args.hpr_flights)))
        return 0
    if importlib.util.find_spec("hpr") is not None:
        hpr_result = time_hpr_package(args.hpr_flights)
    else:
        python = single.find_hpr_python(args.hpr_python)
        hpr_result = hpr_package_in(python, args.hpr_flights) if python else None
    if hpr_result is None:
        hpr_result = time_hpr_cli(args.hpr_bin, args.hpr_flights)
    if hpr_result is None:
        print("no hpr Monte Carlo to time: neither hpr.MonteCarlo nor `hpr mc` is there", file=sys.stderr)
        return 1
    rocketpy_result = time_rocketpy(args.rocketpy_flights)
    hpr_ms = hpr_result["per_flight_s"] * 1e3
    rocketpy_ms = rocketpy_result["per_flight_s"] * 1e3
    hpr_cpu_ms = hpr_result["cpu_s"] / hpr_result["flights"] * 1e3
    rocketpy_cpu_ms = rocketpy_result["cpu_s"] / rocketpy_result["flights"] * 1e3
    cores = os.cpu_count() or 1
    print(
        f"hpr:      {hpr_ms:10.4f} ms per dispersed flight ({hpr_result['flights']} flights in {hpr_result['total_s']:.2f} s; {hpr_result['how']})"
    )
    print(
        f"          {hpr_cpu_ms:10.4f} ms of CPU per flight ({hpr_result['cpu_s']:.2f} s of CPU, "
        f"{hpr_result['cpu_s'] / hpr_result['total_s']:.2f} of {cores} cores busy; "
        f"{hpr_result['cpu_s'] / cores:.2f} s on {cores} idle cores)"
    )
    print(
        f"RocketPy: {rocketpy_ms:10.1f} ms per dispersed flight ({rocketpy_result['flights']} flights in "
        f"{rocketpy_result['total_s']:.1f} s; RocketPy {rocketpy_result['version']} MonteCarlo.simulate, serial)"
    )
    print(f"          {rocketpy_cpu_ms:10.1f} ms of CPU per flight ({rocketpy_result['cpu_s']:.1f} s of CPU)")
    print(f"ratio:    hpr is {rocketpy_ms / hpr_ms:.0f} times faster per dispersed flight")
    print(f"          {rocketpy_cpu_ms / hpr_cpu_ms:.0f} times less CPU per dispersed flight")
    # The machine is shared: a timing means little without the load it was taken under.
    print("load:     {:.2f} {:.2f} {:.2f} (1, 5, 15 min) after the run".format(*os.getloadavg()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
