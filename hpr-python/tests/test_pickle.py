"""The package's objects pickle and copy.deepcopy through their JSON forms, so
multiprocessing, joblib and Dask can ship them, and what comes back flies the same flight to
the bit."""

import copy
import math
import pickle

import pytest

import hpr
from conftest import REPOSITORY, first_rocket


def fly(rocket, site, **options):
    return hpr.Flight(rocket, site, 1.8, inclination_deg=85.0, heading_deg=270.0, **options)


def west_wind(height_m):
    """A wind function defined at a module's top level, as pickle needs one to be."""
    return (3.0 + 0.001 * height_m, 0.5)


@pytest.mark.parametrize("ship", [lambda x: pickle.loads(pickle.dumps(x)), copy.deepcopy, copy.copy])
def test_a_pickled_rocket_flies_the_same_flight_bit_for_bit(ship, site):
    rocket = first_rocket()
    shipped = ship(rocket)
    assert type(shipped) is hpr.Rocket
    assert shipped.design_json() == rocket.design_json()
    assert fly(shipped, ship(site)).to_json() == fly(rocket, site).to_json()


def test_every_protocol_pickles_a_rocket(site):
    rocket = first_rocket()
    expected = fly(rocket, site).to_json()
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        assert fly(pickle.loads(pickle.dumps(rocket, protocol)), site).to_json() == expected, protocol


def test_a_design_files_rocket_keeps_its_drag_and_configuration():
    path = REPOSITORY / "validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json"
    rocket = hpr.Rocket.from_file(str(path))
    rocket.add_parachute("drogue", cd_s_m2=1.0, lag_s=1.5)
    site = hpr.Environment(32.990254, -106.974998, 1400.0, wind_speed_m_s=2.0, wind_from_deg=0.0)
    shipped = pickle.loads(pickle.dumps(rocket))
    assert shipped.configuration == rocket.configuration
    assert shipped.notes == rocket.notes
    flight = hpr.Flight(rocket, site, 5.2, inclination_deg=85.0)
    assert hpr.Flight(shipped, site, 5.2, inclination_deg=85.0).to_json() == flight.to_json()


def test_a_motor_a_drag_table_and_an_environment_pickle(rocket):
    motor = hpr.Motor.from_catalog("H54", delay_s=10.0)
    shipped = pickle.loads(pickle.dumps(motor))
    assert repr(shipped) == repr(motor)
    assert shipped.delay_s == 10.0
    assert [a.tolist() for a in shipped.thrust_curve()] == [a.tolist() for a in motor.thrust_curve()]

    table = hpr.DragTable([(0.0, 0.5), (0.9, 0.55), (1.2, 0.7)], power_on=[(0.0, 0.45), (1.2, 0.6)])
    table_back = copy.deepcopy(table)
    assert table_back.power_off == table.power_off and table_back.power_on == table.power_on

    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0, gravity="vertical")
    site_back = pickle.loads(pickle.dumps(site))
    assert repr(site_back) == repr(site)
    assert site_back.air(2000.0) == site.air(2000.0)
    flown = fly(rocket, site, drag_table=table).to_json()
    assert fly(pickle.loads(pickle.dumps(rocket)), site_back, drag_table=table_back).to_json() == flown


def test_a_built_in_wind_and_a_wind_function_pickle(rocket):
    layered = hpr.Environment(
        32.99, -106.97, 1400.0, wind_model="power_law", wind_parameters={"reference_speed_m_s": 4.0, "from_deg": 250.0}
    )
    assert fly(rocket, pickle.loads(pickle.dumps(layered))).to_json() == fly(rocket, layered).to_json()
    by_function = hpr.Environment(32.99, -106.97, 1400.0, wind=west_wind)
    assert fly(rocket, pickle.loads(pickle.dumps(by_function))).to_json() == fly(rocket, by_function).to_json()


def test_a_lambda_wind_is_refused_by_pickle_itself():
    site = hpr.Environment(0.0, 0.0, 0.0, wind=lambda height_m: (1.0, 0.0))
    with pytest.raises((pickle.PicklingError, AttributeError)):
        pickle.dumps(site)


def test_a_flights_results_pickle_with_every_number(first_flight):
    shipped = pickle.loads(pickle.dumps(first_flight))
    assert shipped.to_json() == first_flight.to_json()
    assert shipped.summary == first_flight.summary
    assert shipped.events == first_flight.events
    for name in first_flight.columns:
        a, b = first_flight[name], shipped[name]
        assert [x.hex() if not math.isnan(x) else "nan" for x in a.tolist()] == [
            x.hex() if not math.isnan(x) else "nan" for x in b.tolist()
        ], name
    assert copy.deepcopy(first_flight).to_json() == first_flight.to_json()


def test_a_flight_json_that_is_not_one_is_refused():
    with pytest.raises(hpr.HprError, match="missing field"):
        hpr.Flight.from_json('{"hpr_version": "0.1.0"}')


def test_reprs_say_what_a_thing_is_in_one_line(rocket, site, first_flight):
    texts = [
        repr(rocket),
        repr(site),
        repr(hpr.Motor.from_catalog("H54", delay_s=10.0)),
        repr(hpr.DragTable([(0.0, 0.5), (1.0, 0.6)])),
        repr(first_flight),
    ]
    assert all("\n" not in text for text in texts)
    assert texts[0] == 'Rocket("My 54 mm rocket", 5 parts, 1.120 m long, 0.0563 m across, motor 168-H54-WH_LB-10A)'
    assert texts[1].startswith("Environment(32.99, -106.97, 1400")
