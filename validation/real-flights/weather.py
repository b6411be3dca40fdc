"""The day's air for each rocket of ``flights.json``, as levels both hpr and RocketPy fly.

* ``era5``: the ERA5 pressure-level file RocketPy's notebook reads (geopotential, temperature,
  wind at each pressure level), at the file's hour nearest the launch, bilinearly interpolated to
  the site's latitude and longitude; heights are geometric, from geopotential over g0 with the
  1976 standard's Earth radius.
* ``column_from_log``: for the sites whose reanalysis file is not in the data, the day's air as
  the flight itself sounded it: the pad's pressure from the log's first row, and the air column's
  temperature from the log's pressure against its satellite heights by the hypsometric equation
  (Wallace & Hobbs, *Atmospheric Science*, 2nd ed., 2006, eq. 3.29): between the pad and the
  highest point the satellite height gained is ``R T / g ln(p_pad / p_top)`` for a column of mean
  (virtual) temperature T, so T is read off the two instruments, and carried with the standard
  atmosphere's lapse rate (-6.5 K/km); no wind. The log's own temperature column is its board's,
  warmed in the sun on the pad (32-34 C on both Spaceport logs), not the air's.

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


def columns(file, wanted):
    """The numeric rows of the columns ``wanted`` (header, occurrence) of a CSV log."""
    with open(data_dir() / file, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().lstrip("#") for h in rows[0]]
    index = [[k for k, h in enumerate(header) if h == name][occurrence - 1] for name, occurrence in wanted]
    out = []
    for row in rows[1:]:
        try:
            out.append([float(row[k]) for k in index])
        except (ValueError, IndexError):
            continue
    return out


def normal_gravity(latitude_deg, height_m):
    """Somigliana's normal gravity on the WGS 84 ellipsoid with the free-air height term."""
    s2 = math.sin(math.radians(latitude_deg)) ** 2
    return 9.7803253359 * (1 + 0.00193185265241 * s2) / math.sqrt(1 - 0.00669437999013 * s2) - 3.086e-6 * height_m


def column_levels(spec, column):
    log = spec["log"]
    unit = {"hPa": 100.0, "Pa": 1.0}[column["pressure_unit"]]
    pressures = [row[0] * unit for row in columns(log["file"], [(column["pressure_column"], 1)])]
    # The lowest pressure of a running median of five: a single glitched row (Juno III's RRC3
    # ends on one) is not the top.
    smooth = [sorted(pressures[k - 2 : k + 3])[2] for k in range(2, len(pressures) - 2)]
    p_pad, p_top = pressures[0], min(smooth)
    sat = log["satellite"]
    scale = {"m": 1.0, "ft": 0.3048}[sat["altitude_unit"]]
    heights = [row[0] * scale for row in columns(sat["file"], [(sat["altitude_column"], sat["occurrence"])])]
    gained = max(heights) - heights[0]
    elevation = spec["launch"]["elevation_m"]
    g = normal_gravity(spec["launch"]["latitude_deg"], elevation + gained / 2)
    mean_temperature = g * gained / (R_DRY * math.log(p_pad / p_top))
    # The pad's temperature whose column, falling at the standard lapse rate, holds the same
    # pressure ratio over the same height: p_top/p_pad = (1 + L dz / T_pad)^(-g/(R L)).
    temperature = -LAPSE_K_M * gained / (1.0 - (p_top / p_pad) ** (-R_DRY * LAPSE_K_M / g))
    levels = []
    for dz in range(0, 10001, 500):
        t = temperature + LAPSE_K_M * dz
        p = p_pad * (t / temperature) ** (-g / (R_DRY * LAPSE_K_M))
        levels.append({"height_m": elevation + dz, "pressure_pa": p, "temperature_k": t, "wind_east_m_s": 0.0, "wind_north_m_s": 0.0})
    source = (
        f"the flight's own sounding: the pad's {p_pad:.0f} Pa from the first row of RocketPy data/{log['file']}, "
        f"the column's mean temperature {mean_temperature:.1f} K from its lowest pressure {p_top:.0f} Pa against "
        f"the {gained:.0f} m its satellite height gained (hypsometric equation), {temperature:.2f} K at the pad "
        "with the standard lapse rate, no wind"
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
            source, levels = column_levels(spec, weather["column_from_log"])
        out = HERE / "weather" / f"{spec['file']}.json"
        out.write_text(json.dumps({"source": source, "levels": levels}, indent=1) + "\n")
        print(f"{spec['name']}: {source}; {len(levels)} levels")
    return 0


if __name__ == "__main__":
    sys.exit(main())
