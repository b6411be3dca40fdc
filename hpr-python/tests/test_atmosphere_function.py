"""An atmosphere written in Python: `hpr.Environment(..., atmosphere=f)`, f(height_m) answering a
dict of the air, flown as the native atmospheres are, its exceptions raised unchanged."""

import pickle

import pytest

import hpr

STANDARD = hpr.Environment(32.99, -106.97, 1400.0)
KEYS = ["temperature_k", "pressure_pa", "density_kg_m3", "speed_of_sound_m_s", "viscosity_pa_s"]


class Refusal(Exception):
    """An exception of the test's own, to check it comes back as itself."""


def standard_air(height_m):
    """The 1976 standard's air, all five values, as the environment gives them."""
    return STANDARD.air(height_m)


def standard_temperature_and_pressure(height_m):
    """The standard's temperature and pressure alone: the rest is worked out as dry air's."""
    air = STANDARD.air(height_m)
    return {"temperature_k": air["temperature_k"], "pressure_pa": air["pressure_pa"]}


def windy(atmosphere):
    return hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0, atmosphere=atmosphere)


def test_the_standards_air_given_as_a_function_flies_as_the_standard(rocket, site):
    # The native standard may be interpolated between heights 40 m apart (within 3e-9 of
    # itself); the function is asked at every height, so the two agree to about that.
    native = hpr.Flight(rocket, site, 1.8)
    given = hpr.Flight(rocket, windy(standard_air), 1.8)
    assert given.apogee_m == pytest.approx(native.apogee_m, rel=1e-7)
    assert given.landing["east_m"] == pytest.approx(native.landing["east_m"], rel=1e-6)
    assert given.max_mach == pytest.approx(native.max_mach, rel=1e-7)


def test_what_the_function_leaves_out_is_dry_airs_at_its_temperature_and_pressure():
    environment = windy(standard_temperature_and_pressure)
    for height_m in [0.0, 1400.0, 5000.0, 11000.0, 20000.0]:
        # The standard works its density, sound speed and viscosity out of T and p by the same
        # laws with the same constants, so they agree to rounding.
        expected = STANDARD.air(height_m)
        air = environment.air(height_m)
        assert sorted(air) == sorted(KEYS)
        for key in KEYS:
            assert air[key] == pytest.approx(expected[key], rel=1e-12), (height_m, key)


def test_the_function_is_asked_above_sea_level_and_denser_air_flies_lower(rocket, site):
    asked = []

    def denser(height_m):
        asked.append(height_m)
        air = STANDARD.air(height_m)
        air["density_kg_m3"] *= 1.1
        return air

    thick = hpr.Flight(rocket, windy(denser), 1.8)
    # The landing's search asks a few metres below the pad.
    assert min(asked) == pytest.approx(1400.0, abs=5.0)
    assert max(asked) == pytest.approx(1400.0 + thick.apogee_m, abs=5.0)
    assert thick.apogee_m < hpr.Flight(rocket, site, 1.8).apogee_m - 10.0


def test_its_exception_comes_back_as_itself(rocket):
    raised = Refusal("no air measured above 1500 m")

    def refuses(height_m):
        if height_m > 1500.0:
            raise raised
        return standard_air(height_m)

    with pytest.raises(Refusal) as caught:
        hpr.Flight(rocket, windy(refuses), 1.8)
    assert caught.value is raised
    with pytest.raises(Refusal) as caught:
        windy(refuses).air(2000.0)
    assert caught.value is raised


@pytest.mark.parametrize(
    ("answer", "message"),
    [
        ({"temperature_k": 288.0}, "must return temperature_k and pressure_pa, got temperature_k at height"),
        ({}, "must return temperature_k and pressure_pa, got none at height"),
        ({"temperature_k": 288.0, "pressure_pa": 1e5, "pressure_hpa": 1e3}, "returned `pressure_hpa`, not one of"),
        ({"temperature_k": 288.0, "pressure_pa": -1.0}, "finite numbers above zero, got pressure_pa -1"),
        ({"temperature_k": float("nan"), "pressure_pa": 1e5}, "finite numbers above zero, got temperature_k NaN"),
    ],
)
def test_an_answer_missing_a_value_or_out_of_range_is_refused(rocket, answer, message):
    with pytest.raises(hpr.HprError, match=message):
        hpr.Flight(rocket, windy(lambda height_m: answer), 1.8)


@pytest.mark.parametrize("answer", [(288.0, 1e5), 288.0, "air", {"temperature_k": "warm", "pressure_pa": 1e5}])
def test_an_answer_of_the_wrong_type_raises_type_error(rocket, answer):
    with pytest.raises(TypeError):
        hpr.Flight(rocket, windy(lambda height_m: answer), 1.8)


def test_an_atmosphere_that_cant_be_called_is_refused_where_it_is_given():
    with pytest.raises(hpr.HprError, match="an hpr.Atmosphere or a function atmosphere.height_m. -> dict, got a float"):
        windy(1.225)


def test_the_wind_stays_the_environments_own_and_a_wind_function_flies_beside_it(rocket, site):
    both = hpr.Environment(32.99, -106.97, 1400.0, wind=lambda height_m: (5.0, 0.0), atmosphere=standard_air)
    assert both.wind_description == "a wind model"
    flight = hpr.Flight(rocket, both, 1.8)
    assert flight.landing["east_m"] == pytest.approx(hpr.Flight(rocket, site, 1.8).landing["east_m"], rel=1e-6)


def test_an_environment_with_an_atmosphere_function_pickles_with_it(rocket):
    environment = windy(standard_temperature_and_pressure)
    copy = pickle.loads(pickle.dumps(environment))
    assert copy.air(3000.0) == environment.air(3000.0)
    assert copy.wind_description == environment.wind_description
    assert hpr.Flight(rocket, copy, 1.8).to_json() == hpr.Flight(rocket, environment, 1.8).to_json()
