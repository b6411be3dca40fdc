"""The day's air from a weather file: hpr.Environment(..., weather=, time=, ensemble_member=),
and hpr.Atmosphere from a file or from arrays."""

import math
import pathlib
import pickle

import numpy
import pytest

import hpr
from conftest import REPOSITORY, bless, first_rocket, shared_data

BELLA_LUI = "rocketpy/data/weather/bella_lui_weather_data_ERA5.nc"


def bella_lui(**extra):
    return hpr.Environment(47.213476, 9.003336, 407.0, weather=shared_data(BELLA_LUI), time="2020-02-22T13:00Z", **extra)


def test_an_era5_day_flies_and_says_its_air_shared_data():
    site = bella_lui()
    assert site.atmosphere.startswith("profile (bella_lui_weather_data_ERA5.nc at 2020-02-22T13:00Z")
    assert "14 levels" in site.atmosphere
    # Between its levels the air is the file's, not the standard's.
    standard = hpr.Environment(47.213476, 9.003336, 407.0)
    day = site.air(1000.0)
    assert day["temperature_k"] != pytest.approx(standard.air(1000.0)["temperature_k"], abs=0.5)
    assert 85_000.0 < day["pressure_pa"] < 95_000.0
    flight = hpr.Flight(first_rocket(), site, 1.8)
    assert flight.apogee_m > 500.0
    # The same flight as the command flies from the same file.
    assert flight.apogee_m != hpr.Flight(first_rocket(), standard, 1.8).apogee_m


def test_weather_errors_name_the_file_and_what_was_expected_shared_data():
    era5 = shared_data(BELLA_LUI)
    with pytest.raises(hpr.HprError, match=r"the time 2021-01-01T00:00Z is outside the file's, from 2020-02-22T00:00Z to 2020-02-22T18:00Z"):
        hpr.Environment(47.2, 9.0, 407.0, weather=era5, time="2021-01-01T00:00Z")
    with pytest.raises(hpr.HprError, match=r"latitude 40° is outside the file's grid, from 48° to 46°"):
        hpr.Environment(40.0, 9.0, 407.0, weather=era5, time="2020-02-22T13:00Z")
    with pytest.raises(hpr.HprError, match="give the launch time"):
        hpr.Environment(47.2, 9.0, 407.0, weather=era5)
    with pytest.raises(hpr.HprError, match="ensemble member 3 asked for, but the file holds 1"):
        bella_lui(ensemble_member=3)


def test_time_without_weather_is_refused():
    with pytest.raises(hpr.HprError, match="time and ensemble_member pick from a weather file"):
        hpr.Environment(0.0, 0.0, 0.0, time="2020-02-22T13:00Z")


def test_a_file_that_is_not_weather_is_refused(tmp_path: pathlib.Path):
    path = tmp_path / "notes.nc"
    path.write_text("not netCDF")
    with pytest.raises(hpr.HprError, match="notes.nc: expected a netCDF weather file"):
        hpr.Environment(0.0, 0.0, 0.0, weather=path, time="2020-02-22T13:00Z")


def test_the_weather_chapters_example_prints_what_it_printed_shared_data(monkeypatch):
    """docs/src/weather.md includes tests/book/weather_day.py and what it printed (weather_day.out);
    HPR_BLESS=1 records it again."""
    import contextlib
    import io

    shared_data(BELLA_LUI)
    monkeypatch.chdir(REPOSITORY)
    book = REPOSITORY / "hpr-python" / "tests" / "book"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile((book / "weather_day.py").read_text(), str(book / "weather_day.py"), "exec"), {"__name__": "__book__"})
    expected = book / "weather_day.out"
    if bless():
        expected.write_text(out.getvalue())
    assert out.getvalue() == expected.read_text()


ENSEMBLE = REPOSITORY / "hpr-formats" / "tests" / "fixtures" / "weather" / "ensemble_netcdf4.nc"


def ensemble_site(**extra):
    return hpr.Environment(47.5, 9.0, 400.0, weather=ENSEMBLE, time="2020-02-22T06:00Z", **extra)


def test_an_ensemble_files_members_are_drawn_per_flight_of_a_monte_carlo_run():
    site = ensemble_site()
    assert site.atmosphere.startswith("an ensemble of 2 members, one drawn per flight (ensemble_netcdf4.nc")
    run = hpr.MonteCarlo(first_rocket(), site, 1.8, runs=8, seed=5, impulse_sd_fraction=0.03)
    assert run.columns[run.columns.index("parachute_1_lag_s") + 1] == "ensemble_member"
    members = run["ensemble_member"]
    assert set(members.tolist()) == {0.0, 1.0}
    # Slices flown apart join into the same run, member for member.
    parts = [
        hpr.MonteCarlo(first_rocket(), site, 1.8, runs=8, seed=5, impulse_sd_fraction=0.03, flights=bounds)
        for bounds in [(0, 3), (3, 8)]
    ]
    joined = parts[0].join([parts[1].flights_json()])
    assert joined.to_csv() == run.to_csv()
    # Member 1 of the fixture is 10 K warmer with 10 m/s more wind toward the east and north.
    east = run["landing_east_m"]
    assert east[members == 1.0].mean() > east[members == 0.0].mean() + 500.0


def test_a_flight_needs_its_member_of_an_ensemble():
    with pytest.raises(hpr.HprError, match=r"holds 2 ensemble members of a weather file: a flight flies one"):
        hpr.Flight(first_rocket(), ensemble_site(), 1.8)
    chosen = ensemble_site(ensemble_member=1)
    assert "ensemble member 1" in chosen.atmosphere
    assert hpr.Flight(first_rocket(), chosen, 1.8).apogee_m > 500.0


FIXTURES = REPOSITORY / "hpr-formats" / "tests" / "fixtures" / "weather"


def test_an_atmosphere_from_a_sounding_or_a_profile_file_flies_in_an_environment():
    noon = hpr.Atmosphere.from_file(FIXTURES / "wyoming_two_soundings.html", time="2020-02-22T12:00Z")
    assert noon.description.startswith("wyoming_two_soundings.html: 99999 HPR Testfield Observations at 12Z")
    assert len(noon.levels) == 7
    # The fixture's 880 hPa level at noon: 14.4 °C, 6 knots from 200°.
    first = noon.levels[0]
    assert first["pressure_pa"] == 88_000.0
    assert first["temperature_k"] == pytest.approx(14.4 + 273.15, abs=1e-9)
    east, north = noon.wind(first["height_m"])
    assert (east, north) == pytest.approx((first["wind_east_m_s"], first["wind_north_m_s"]), abs=1e-12)
    assert math.hypot(east, north) == pytest.approx(6 * 1852 / 3600, rel=1e-12)
    assert noon.air(first["height_m"])["pressure_pa"] == pytest.approx(88_000.0, rel=1e-12)
    site = hpr.Environment(47.5, 9.0, 400.0, atmosphere=noon)
    assert site.atmosphere.startswith("profile (wyoming_two_soundings.html")
    assert hpr.Flight(first_rocket(), site, 1.8).apogee_m > 500.0
    csv = hpr.Atmosphere.from_file(FIXTURES / "profile.csv")
    assert csv.levels == hpr.Atmosphere.from_file(FIXTURES / "profile.json").levels
    with pytest.raises(hpr.HprError, match="give the site, latitude_deg and longitude_deg"):
        hpr.Atmosphere.from_file(ENSEMBLE, time="2020-02-22T06:00Z")
    with pytest.raises(hpr.HprError, match="give the air once"):
        hpr.Environment(47.5, 9.0, 400.0, atmosphere=csv, weather=FIXTURES / "profile.csv")
    assert pickle.loads(pickle.dumps(csv)).levels == csv.levels


def test_an_atmosphere_from_arrays_takes_the_csv_columns_names_and_units():
    arrays = hpr.Atmosphere.from_arrays(
        source="my balloon",
        height_m=[500.0, 1500.0, 3000.0],
        pressure_hpa=[955.0, 845.0, 700.0],
        temperature_c=[15.0, 8.0, -2.0],
        wind_speed_m_s=numpy.array([2.0, 5.0, 9.0]),
        wind_from_deg=[270.0, 270.0, 250.0],
    )
    assert arrays.description == "my balloon: 3 levels from 500 m to 3000 m, ussa1976 beyond"
    # A wind from the west blows toward the east.
    assert arrays.wind(500.0) == pytest.approx((2.0, 0.0), abs=1e-12)
    assert arrays.air(1500.0)["temperature_k"] == pytest.approx(281.15, abs=1e-12)
    heights_only = hpr.Atmosphere.from_arrays(
        height_m=[500.0, 1500.0], temperature_k=[288.0, 281.0], wind_east_m_s=[0.0, 1.0], wind_north_m_s=[0.0, 0.0]
    )
    # Without pressures the lowest is the 1976 standard's at its height (95.46 kPa at 500 m).
    assert heights_only.levels[0]["pressure_pa"] == pytest.approx(hpr.Environment(0.0, 0.0, 0.0).air(500.0)["pressure_pa"], rel=1e-12)
    with pytest.raises(hpr.HprError, match=r"every column needs a value a level: `height_m` has 2, `temperature_k` 3"):
        hpr.Atmosphere.from_arrays(height_m=[1.0, 2.0], temperature_k=[280.0, 279.0, 278.0])
    with pytest.raises(hpr.HprError, match=r"unknown column `temp_c`"):
        hpr.Atmosphere.from_arrays(height_m=[1.0, 2.0], temp_c=[1.0, 2.0])
    with pytest.raises(hpr.HprError, match=r"level 1: levels go from the ground up"):
        hpr.Atmosphere.from_arrays(height_m=[100.0, 50.0], temperature_k=[280.0, 279.0], wind_east_m_s=[0, 0], wind_north_m_s=[0, 0])
