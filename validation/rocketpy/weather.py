"""RocketPy's Environment read from the same ERA5 files hpr reads, and Calisto flown in it.

For each launch day below, RocketPy 1.13 reads the file with ``set_atmospheric_model(
type="Reanalysis", dictionary="ECMWF")`` at the day's site and a time the file holds (RocketPy
takes the nearest file time, hpr interpolates between the two nearest: at a file time both
read the same hour). The script records RocketPy's pressure, temperature, density, speed of
sound and wind (east, north) at ten heights between the pad and the file's top level, and the
apogee of Calisto (built as ``calisto.py`` builds it, with its drag curves) flown from the
day's pad. ``reference/weather-<day>.json`` holds them; hpr's test
(``validation/tests/rocketpy.rs``) compares against that JSON alone.

Run inside the virtual environment ``setup.sh`` makes: ``python weather.py`` (or name days).
"""

from __future__ import annotations

import datetime
import json
import sys
import warnings
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import calisto as c  # noqa: E402
from calisto_inputs import describe_inputs  # noqa: E402
from calisto_metrics import flight_metrics  # noqa: E402

# The launch days of RocketPy's example notebooks whose ERA5 files are in the shared data:
# site (latitude, longitude, elevation) as each notebook gives it, and a time (UTC) the file holds.
DAYS = [
    {
        "day": "bella-lui-2020",
        "file": "bella_lui_weather_data_ERA5.nc",
        "latitude_deg": 47.213476,
        "longitude_deg": 9.003336,
        "elevation_m": 407.0,
        "time_utc": "2020-02-22T13:00Z",
    },
    {
        "day": "ndrt-2020",
        "file": "ndrt_2020_weather_data_ERA5.nc",
        "latitude_deg": 41.775447,
        "longitude_deg": -86.572467,
        "elevation_m": 206.0,
        "time_utc": "2020-02-23T16:00Z",
    },
    {
        "day": "euroc-2022-window",
        "file": "euroc_2022_all_windows.nc",
        "latitude_deg": 39.388692,
        "longitude_deg": -8.287814,
        "elevation_m": 160.0,
        "time_utc": "2022-10-13T15:00Z",
    },
]
HEIGHTS_ABOVE_PAD = 10
MAX_SPAN_M = 5000.0


def environment(day: dict):
    from rocketpy import Environment

    when = datetime.datetime.strptime(day["time_utc"], "%Y-%m-%dT%H:%MZ")
    env = Environment(
        date=(when.year, when.month, when.day, when.hour),
        latitude=day["latitude_deg"],
        longitude=day["longitude_deg"],
        elevation=day["elevation_m"],
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env.set_atmospheric_model(type="Reanalysis", file=str(c.DATA / "weather" / day["file"]), dictionary="ECMWF")
    return env


def record(day: dict) -> dict:
    from rocketpy import Flight

    env = environment(day)
    top_m = float(env.max_expected_height)
    pad_m = day["elevation_m"]
    # Ten heights from 10 m above the pad to 95% of the way to the file's top level, or 5 km
    # further where the file goes higher: the heights a rocket like Calisto flies through.
    # (Far above, RocketPy interpolates pressure linearly between levels kilometres apart where
    # hpr interpolates its logarithm, the hydrostatic rule, and the two part by percents.)
    # Below the file's lowest level RocketPy holds the lowest level's pressure and temperature
    # where hpr carries the air on down hydrostatically, so the heights start above both the pad
    # and that level.
    lowest_m = float(min(env.pressure.x_array))
    start_m = max(pad_m, lowest_m) + 10.0
    span_m = min(0.95 * (top_m - start_m), MAX_SPAN_M)
    heights = [start_m + span_m * i / (HEIGHTS_ABOVE_PAD - 1) for i in range(HEIGHTS_ABOVE_PAD)]
    air = [
        {
            "height_m": h,
            "pressure_pa": float(env.pressure(h)),
            "temperature_k": float(env.temperature(h)),
            "density_kg_m3": float(env.density(h)),
            "speed_of_sound_m_s": float(env.speed_of_sound(h)),
            "wind_east_m_s": float(env.wind_velocity_x(h)),
            "wind_north_m_s": float(env.wind_velocity_y(h)),
        }
        for h in heights
    ]
    calm = c.VARIANTS[0]
    warnings.filterwarnings("ignore", message="The following arguments have no effect")
    flight = Flight(
        rocket=c.build_rocket(calm),
        environment=env,
        rail_length=c.RAIL_LENGTH_M,
        inclination=calm.inclination_deg,
        heading=calm.heading_deg,
        terminate_on_apogee=False,
    )
    inputs = describe_inputs(calm, flight)
    inputs["site"] = {k: day[k] for k in ("latitude_deg", "longitude_deg", "elevation_m")}
    inputs["wind"] = {"east_m_s": 0.0, "north_m_s": 0.0, "profile": f"the file's, at {day['time_utc']}"}
    inputs["atmosphere"] = f"RocketPy Reanalysis (ECMWF dictionary) of {day['file']} at {day['time_utc']}"
    return {
        "what": f"RocketPy {c.rocketpy_version()} Environment from {day['file']} and Calisto flown in it",
        "day": day,
        "rocketpy_version": c.rocketpy_version(),
        "recorded_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "script": "validation/rocketpy/weather.py",
        "file_top_m": top_m,
        "file_lowest_m": lowest_m,
        "air": air,
        "metrics": flight_metrics(flight),
        "inputs": inputs,
    }


def main(argv: list[str]) -> int:
    wanted = set(argv) or {d["day"] for d in DAYS}
    for day in DAYS:
        if day["day"] not in wanted:
            continue
        result = record(day)
        path = c.REFERENCE_DIR / f"weather-{day['day']}.json"
        path.write_text(json.dumps(result, indent=2) + "\n")
        print(f"wrote {path.relative_to(c.REPO_ROOT)}: apogee {result['metrics']['apogee_agl_m']:.2f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
