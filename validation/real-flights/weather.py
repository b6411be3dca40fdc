"""The day's air for each rocket of ``flights.json``, as levels both hpr and RocketPy fly.

* ``era5``: the ERA5 pressure-level file RocketPy's notebook reads (geopotential, temperature,
  wind at each pressure level), at the file's hour nearest the launch, bilinearly interpolated to
  the site's latitude and longitude; heights are geometric, from geopotential over g0 with the
  1976 standard's Earth radius.
* ``pad_from_log``: the flight log's first row's pressure and temperature at the pad, carried up
  with the standard atmosphere's lapse rate (-6.5 K/km) hydrostatically, no wind: for the sites
  whose reanalysis file is not in the data.

Writes ``weather/<rocket>.json``. Run with a Python that has netCDF4 (RocketPy's venv has it):
``python weather.py``. Reads RocketPy's data from ``../shared/data/rocketpy/data`` (or
``$HPR_SHARED_DATA/rocketpy/data``).
"""

from __future__ import annotations

import csv
import datetime
import json
import math
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO_ROOT = HERE.parent.parent
G0 = 9.80665
EARTH_RADIUS_M = 6_356_766.0
R_DRY = 287.05287
LAPSE_K_M = -0.0065


def data_dir() -> Path:
    base = os.environ.get("HPR_SHARED_DATA")
    root = Path(base) if base else REPO_ROOT.parent / "shared" / "data"
    return root / "rocketpy" / "data"


def bilinear(grid, lats, lons, lat, lon):
    """grid[i_lat][j_lon] at (lat, lon), the axes in any order."""
    def bracket(axis, x):
        pairs = sorted(range(len(axis)), key=lambda k: axis[k])
        values = [axis[k] for k in pairs]
        for a in range(len(values) - 1):
            if values[a] <= x <= values[a + 1]:
                w = (x - values[a]) / (values[a + 1] - values[a])
                return pairs[a], pairs[a + 1], w
        raise ValueError(f"{x} outside the grid {values[0]}..{values[-1]}")
    i0, i1, wi = bracket(list(lats), lat)
    j0, j1, wj = bracket(list(lons), lon)
    return (
        grid[i0][j0] * (1 - wi) * (1 - wj)
        + grid[i0][j1] * (1 - wi) * wj
        + grid[i1][j0] * wi * (1 - wj)
        + grid[i1][j1] * wi * wj
    )


def era5_levels(spec, file):
    import netCDF4

    d = netCDF4.Dataset(str(data_dir() / file))
    time_name = "valid_time" if "valid_time" in d.variables else "time"
    level_name = "pressure_level" if "pressure_level" in d.variables else "level"
    times = netCDF4.num2date(d.variables[time_name][:], d.variables[time_name].units)
    when = datetime.datetime.fromisoformat(spec["launch"]["date_utc"])
    stamps = [datetime.datetime(t.year, t.month, t.day, t.hour, t.minute) for t in times]
    k = min(range(len(stamps)), key=lambda i: abs((stamps[i] - when).total_seconds()))
    lats = [float(x) for x in d.variables["latitude"][:]]
    lons = [float(x) for x in d.variables["longitude"][:]]
    lat, lon = spec["launch"]["latitude_deg"], spec["launch"]["longitude_deg"]
    levels = []
    for n, hpa in enumerate(d.variables[level_name][:]):
        def at(name):
            var = d.variables[name]
            grid = var[k, n, :, :] if var.ndim == 4 else var[0, k, n, :, :]
            return float(bilinear(grid.tolist(), lats, lons, lat, lon))
        geopotential_height = at("z") / G0
        levels.append(
            {
                "height_m": EARTH_RADIUS_M * geopotential_height / (EARTH_RADIUS_M - geopotential_height),
                "pressure_pa": float(hpa) * 100.0,
                "temperature_k": at("t"),
                "wind_east_m_s": at("u"),
                "wind_north_m_s": at("v"),
            }
        )
    levels.sort(key=lambda level: level["height_m"])
    source = f"ERA5 pressure levels, RocketPy data/{file}, {stamps[k].isoformat()} UTC, bilinear to {lat}, {lon}"
    return source, levels


def pad_levels(spec, pad):
    log = spec["log"]
    with open(data_dir() / log["file"], newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().lstrip("#") for h in rows[0]]
    first = [c.strip() for c in rows[1]]
    pressure = float(first[header.index(pad["pressure_column"])]) * {"hPa": 100.0, "Pa": 1.0}[pad["pressure_unit"]]
    temperature = float(first[header.index(pad["temperature_column"])]) + 273.15
    elevation = spec["launch"]["elevation_m"]
    levels = []
    for dz in range(0, 10001, 500):
        t = temperature + LAPSE_K_M * dz
        p = pressure * (t / temperature) ** (-G0 / (R_DRY * LAPSE_K_M))
        levels.append({"height_m": elevation + dz, "pressure_pa": p, "temperature_k": t, "wind_east_m_s": 0.0, "wind_north_m_s": 0.0})
    source = (
        f"the pad's {pressure:.0f} Pa and {temperature:.2f} K from the first row of RocketPy data/{log['file']}, "
        "the standard lapse rate above, no wind"
    )
    return source, levels


def main() -> int:
    flights = json.loads((HERE / "flights.json").read_text())
    (HERE / "weather").mkdir(exist_ok=True)
    for spec in flights["rockets"]:
        weather = spec.get("weather")
        if not weather:
            continue
        if "era5" in weather:
            source, levels = era5_levels(spec, weather["era5"])
        else:
            source, levels = pad_levels(spec, weather["pad_from_log"])
        out = HERE / "weather" / f"{spec['file']}.json"
        out.write_text(json.dumps({"source": source, "levels": levels}, indent=1) + "\n")
        print(f"{spec['name']}: {source}; {len(levels)} levels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
