"""hpr.Environment: the site, its wind and gravity, the air, and the argument checks."""

import pytest

import hpr


def test_the_site_is_kept():
    site = hpr.Environment(32.99, -106.97, 1400.0)
    assert (site.latitude_deg, site.longitude_deg, site.elevation_m) == (32.99, -106.97, 1400.0)
    assert site.gravity == "ellipsoidal"


def test_the_air_is_the_1976_standards():
    air = hpr.Environment(0.0, 0.0, 0.0).air(0.0)
    assert set(air) == {"temperature_k", "pressure_pa", "density_kg_m3", "speed_of_sound_m_s", "viscosity_pa_s"}
    # The standard's sea-level values, which define it (U.S. Standard Atmosphere 1976, table I).
    assert air["temperature_k"] == pytest.approx(288.15, rel=1e-9)
    assert air["pressure_pa"] == pytest.approx(101325.0, rel=1e-9)
    assert air["density_kg_m3"] == pytest.approx(1.225, rel=1e-4)
    # 15 km geometric is inside the isothermal layer from 11 to 20 km geopotential.
    high = hpr.Environment(0.0, 0.0, 0.0).air(15000.0)
    assert high["temperature_k"] == pytest.approx(216.65, rel=1e-9)


def test_the_air_is_asked_above_sea_level_not_above_the_site():
    low = hpr.Environment(0.0, 0.0, 0.0).air(1400.0)
    high = hpr.Environment(0.0, 0.0, 1400.0).air(1400.0)
    assert low == high


@pytest.mark.parametrize("name", ["vertical_taylor", "Vertical Taylor", "VERTICAL-TAYLOR"])
def test_gravity_is_named_in_any_case(name):
    assert hpr.Environment(0.0, 0.0, 0.0, gravity=name).gravity == "vertical_taylor"


def test_an_unknown_gravity_is_refused_with_the_choices():
    with pytest.raises(hpr.HprError, match="gravity must be one of constant, ellipsoidal, vertical, vertical_taylor, got `flat`"):
        hpr.Environment(0.0, 0.0, 0.0, gravity="flat")


@pytest.mark.parametrize(
    "arguments, message",
    [
        ((91.0, 0.0, 0.0), "the latitude must be from -90 to 90 degrees, got 91 deg"),
        ((0.0, float("nan"), 0.0), "the longitude must be from -180 to 360 degrees, got NaN deg"),
        ((0.0, 0.0, 1e6), "the elevation must be from -500 to 9000 m"),
    ],
)
def test_a_site_out_of_range_is_refused(arguments, message):
    with pytest.raises(hpr.HprError, match=message):
        hpr.Environment(*arguments)


def test_a_negative_wind_speed_is_refused():
    with pytest.raises(hpr.HprError, match="wind speed"):
        hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=-1.0, wind_from_deg=0.0)


def test_a_wind_function_beside_a_constant_wind_is_refused():
    for constant in [{"wind_speed_m_s": 5.0}, {"wind_from_deg": 270.0}]:
        with pytest.raises(hpr.HprError, match="not both"):
            hpr.Environment(0.0, 0.0, 0.0, wind=lambda height_m: (1.0, 0.0), **constant)


def test_a_wind_that_cant_be_called_is_refused():
    with pytest.raises(hpr.HprError, match="wind must be a function wind\\(height_m\\)"):
        hpr.Environment(0.0, 0.0, 0.0, wind=(5.0, 0.0))


def test_a_height_must_be_finite():
    with pytest.raises(hpr.HprError, match="height"):
        hpr.Environment(0.0, 0.0, 0.0).air(float("nan"))


def test_arguments_of_the_wrong_type_raise_type_error():
    with pytest.raises(TypeError):
        hpr.Environment("north", 0.0, 0.0)
    with pytest.raises(TypeError):
        hpr.Environment(0.0, 0.0, 0.0, gravity=9.81)


def power_law(exponent):
    return {"reference_speed_m_s": 5.0, "reference_height_m": 10.0, "exponent": exponent, "from_deg": 270.0}


def test_a_built_in_wind_by_name_flies(rocket):
    constant = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    flat = hpr.Environment(32.99, -106.97, 1400.0, wind_model="power_law", wind_parameters=power_law(0.0))
    seventh = hpr.Environment(32.99, -106.97, 1400.0, wind_model="Power Law", wind_parameters=power_law(1 / 7))
    by_constant = hpr.Flight(rocket, constant, 1.8)
    by_flat = hpr.Flight(rocket, flat, 1.8)
    by_seventh = hpr.Flight(rocket, seventh, 1.8)
    # A power law of exponent 0 is the constant wind everywhere above the ground; it is calm at
    # and below it (hpr-models' power_law), where the landing's search asks the wind a few
    # metres down, which moves the landing by about a millimetre.
    assert by_flat.landing["east_m"] == pytest.approx(by_constant.landing["east_m"], abs=0.01)
    assert by_flat.apogee_m == pytest.approx(by_constant.apogee_m, rel=1e-7)
    # With the 1/7 law the wind is stronger than 5 m/s everywhere above 10 m: the rocket drifts further.
    assert by_seventh.landing["east_m"] > by_constant.landing["east_m"]


def test_a_built_in_wind_is_checked_as_the_registry_checks_it():
    with pytest.raises(hpr.HprError, match="no wind model named `gusty`; the wind models are: constant"):
        hpr.Environment(0.0, 0.0, 0.0, wind_model="gusty")
    with pytest.raises(hpr.HprError, match="power_law"):
        hpr.Environment(0.0, 0.0, 0.0, wind_model="power_law", wind_parameters={"exponent": 0.1})
    with pytest.raises(hpr.HprError, match="give one wind"):
        hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=3.0, wind_model="power_law", wind_parameters=power_law(0.1))
    with pytest.raises(hpr.HprError, match="wind_parameters go with a wind_model"):
        hpr.Environment(0.0, 0.0, 0.0, wind_parameters=power_law(0.1))
    with pytest.raises(TypeError):
        hpr.Environment(0.0, 0.0, 0.0, wind_model="power_law", wind_parameters=[1.0])
