"""hpr.Flight: its metrics, landing, events, recording and JSON, and the argument checks."""

import json
import math

import numpy
import pytest

import hpr
from conftest import REPOSITORY, first_rocket

CALISTO = REPOSITORY / "validation" / "designs" / "rocketpy-calisto-tests-motor-at-minus-1.373.json"

LANDING_KEYS = {
    "time_s", "latitude_deg", "longitude_deg", "east_m", "north_m", "distance_m",
    "ground_hit_speed_m_s", "descent_rate_m_s", "body",
}
EVENT_KINDS = {"liftoff", "rail_exit", "burnout", "apogee", "trigger", "deployment", "ground_hit"}


def test_the_metrics_are_the_summarys(first_flight):
    summary = first_flight.summary
    assert first_flight.apogee_m == summary["apogee_m"]
    assert first_flight.apogee_time_s == summary["apogee_time_s"]
    assert first_flight.max_speed_m_s == summary["max_speed_m_s"]
    assert first_flight.max_mach == summary["max_mach"]
    assert first_flight.rail_exit_speed_m_s == summary["rail_exit_speed_m_s"]
    assert summary["landing"] == first_flight.landing
    assert 0.0 < first_flight.rail_exit_speed_m_s < first_flight.max_speed_m_s


def test_the_landing_has_the_pages_keys(first_flight):
    landing = first_flight.landing
    assert set(landing) == LANDING_KEYS
    assert landing["body"] is None
    assert landing["distance_m"] == pytest.approx(numpy.hypot(landing["east_m"], landing["north_m"]), rel=1e-12)
    # The wind blows from the west, so the rocket lands east of the pad.
    assert landing["east_m"] > 0.0
    assert landing["ground_hit_speed_m_s"] >= landing["descent_rate_m_s"] > 0.0


def test_the_events_come_in_order_with_their_state(first_flight):
    events = first_flight.events
    kinds = [event["kind"] for event in events]
    assert set(kinds) <= EVENT_KINDS
    assert kinds[0] == "liftoff" and kinds[-1] == "ground_hit"
    assert {"rail_exit", "burnout", "apogee", "trigger", "deployment"} <= set(kinds)
    times = [event["time_s"] for event in events]
    assert times == sorted(times)
    trigger = next(event for event in events if event["kind"] == "trigger")
    assert trigger["index"] == 0
    assert set(trigger["sample"]) == set(first_flight.columns)
    apogee = next(event for event in events if event["kind"] == "apogee")
    assert apogee["time_s"] == first_flight.apogee_time_s
    assert apogee["sample"]["height_above_ground_m"] == pytest.approx(first_flight.apogee_m, abs=1e-9)


def test_the_recording_is_read_only_float64_arrays(first_flight):
    columns = first_flight.columns
    assert len(columns) == 30 and columns[:3] == ["time_s", "position_east_m", "position_north_m"]
    assert [name for name, _, _ in first_flight.column_units] == columns
    series = first_flight.series
    assert list(series) == columns
    for name in columns:
        array = first_flight[name]
        assert array.dtype == numpy.float64
        assert len(array) == len(first_flight)
        assert not array.flags.writeable
        numpy.testing.assert_array_equal(array, series[name])
    height = first_flight["height_above_ground_m"]
    with pytest.raises(ValueError):
        height[0] = 0.0
    assert height.max() == pytest.approx(first_flight.apogee_m, abs=1e-9)
    assert numpy.all(numpy.diff(first_flight["time_s"]) >= 0.0)


def test_an_unknown_column_is_refused_with_the_names(first_flight):
    with pytest.raises(hpr.HprError, match="no column named `height_m`; the columns are: time_s"):
        first_flight["height_m"]


def test_the_json_is_the_whole_record(first_flight):
    record = json.loads(first_flight.to_json())
    assert record["summary"]["apogee_m"] == first_flight.apogee_m
    assert len(record["events"]) == len(first_flight.events)
    assert record["hpr_version"] == hpr.__version__


def test_a_recording_interval_spaces_the_rows(rocket, site):
    flight = hpr.Flight(rocket, site, 1.8, inclination_deg=85.0, heading_deg=270.0, interval_s=0.5)
    time_s = flight["time_s"]
    event_times = {event["time_s"] for event in flight.events}
    regular = numpy.array([t for t in time_s if t not in event_times])
    # Every row that isn't an event's falls on the 0.5 s grid, and every point of the grid up to
    # the landing has its row (an event at a grid point, such as the burnout at 3.5 s, is one).
    assert numpy.allclose(regular / 0.5, numpy.round(regular / 0.5), rtol=0.0, atol=1e-9)
    grid = numpy.arange(0.5, flight.landing["time_s"], 0.5)
    assert all(numpy.min(numpy.abs(time_s - t)) < 1e-9 for t in grid)


def test_a_vertical_calm_flight_lands_near_the_pad(rocket):
    calm = hpr.Environment(32.99, -106.97, 1400.0)
    flight = hpr.Flight(rocket, calm, 1.8)
    assert flight.landing["distance_m"] < 0.05 * flight.apogee_m


def test_the_gravity_model_changes_the_flight_a_little(rocket):
    default = hpr.Flight(rocket, hpr.Environment(32.99, -106.97, 1400.0), 1.8, inclination_deg=85.0)
    taylor = hpr.Flight(rocket, hpr.Environment(32.99, -106.97, 1400.0, gravity="vertical_taylor"), 1.8,
                        inclination_deg=85.0)
    assert default.apogee_m != taylor.apogee_m
    assert taylor.apogee_m == pytest.approx(default.apogee_m, rel=1e-4)


def test_a_rocket_without_a_parachute_says_so(site):
    rocket = hpr.Rocket("bare", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003175)
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    flight = hpr.Flight(rocket, site, 1.8)
    assert flight.notes
    assert flight.landing["descent_rate_m_s"] > first_rocket_descent(site)


def first_rocket_descent(site):
    return hpr.Flight(first_rocket(), site, 1.8).landing["descent_rate_m_s"]


@pytest.mark.parametrize(
    "options, message",
    [
        ({"rail_length_m": 0.0}, "the rail length must be a finite number above zero, got 0 m"),
        ({"inclination_deg": 0.0}, "the rail's inclination must be above 0 and at most 90 degrees, got 0 deg"),
        ({"inclination_deg": 95.0}, "at most 90 degrees, got 95 deg"),
        ({"heading_deg": float("inf")}, "the rail's heading must be from -360 to 360 degrees, got inf deg"),
        ({"interval_s": 0.0001}, "the recording interval must be at least 0.001 s, got 0.0001 s"),
    ],
)
def test_flight_arguments_out_of_range_are_refused(rocket, site, options, message):
    arguments = {"rail_length_m": 1.8, **options}
    with pytest.raises(hpr.HprError, match=message):
        hpr.Flight(rocket, site, **arguments)


def test_flight_arguments_of_the_wrong_type_raise_type_error(rocket, site):
    with pytest.raises(TypeError):
        hpr.Flight("rocket", site, 1.8)
    with pytest.raises(TypeError):
        hpr.Flight(rocket, "site", 1.8)
    with pytest.raises(TypeError):
        hpr.Flight(rocket, site, 1.8, drag_table=[(0.0, 0.5)])


def test_a_rocket_without_a_motor_is_refused(site):
    rocket = hpr.Rocket("no motor", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs")
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    with pytest.raises(hpr.HprError):
        hpr.Flight(rocket, site, 1.8)


def test_the_rail_exit_and_the_equations_are_named_choices(rocket, site):
    # Calisto has rail buttons; RocketPy's rail exit, the forward one leaving the rail, comes
    # before the aft one clears the rail's end.
    calisto = hpr.Rocket.from_file(CALISTO)
    aft = hpr.Flight(calisto, site, 5.2, inclination_deg=85.0)
    forward = hpr.Flight(calisto, site, 5.2, inclination_deg=85.0, rail_exit="Forward Guide")
    assert forward.summary["rail_exit_time_s"] < aft.summary["rail_exit_time_s"]
    rocketpy = hpr.Flight(calisto, site, 5.2, inclination_deg=85.0, equations="rocketpy-1-13")
    assert rocketpy.apogee_m != aft.apogee_m
    with pytest.raises(hpr.HprError, match="needs a forward rail guide"):
        hpr.Flight(rocket, site, 1.8, rail_exit="forward_guide")
    with pytest.raises(hpr.HprError, match="rail_exit must be one of aft_guide, forward_guide, got `top`"):
        hpr.Flight(rocket, site, 1.8, rail_exit="top")
    with pytest.raises(hpr.HprError, match="equations must be one of hpr, rocketpy_1_13, got `newton`"):
        hpr.Flight(rocket, site, 1.8, equations="newton")
    with pytest.raises(TypeError):
        hpr.Flight(rocket, site, 1.8, 85.0, 270.0, None, None, None, "forward_guide")


def test_the_descent_is_flown_at_the_terminal_velocity_unless_told_to_integrate_it(rocket, site):
    default = hpr.Flight(rocket, site, 1.8)
    terminal = hpr.Flight(rocket, site, 1.8, descent="terminal")
    integrated = hpr.Flight(rocket, site, 1.8, descent="Integrated")
    assert default.to_json() == terminal.to_json()
    # The same flight to the first canopy; the landings within 0.5% of the drift.
    assert integrated.apogee_m == default.apogee_m
    miss_m = math.hypot(
        integrated.landing["east_m"] - default.landing["east_m"],
        integrated.landing["north_m"] - default.landing["north_m"],
    )
    assert miss_m < 0.005 * integrated.landing["distance_m"]
    assert len(integrated) > len(default)
    with pytest.raises(hpr.HprError, match="descent must be one of terminal, integrated, got `fast`"):
        hpr.Flight(rocket, site, 1.8, descent="fast")


def test_the_dry_centre_of_gravity_is_the_burnt_out_rockets(rocket):
    assert rocket.dry_cg_m == pytest.approx(rocket.mass_properties(time_s=100.0)["cg_m"], rel=1e-12)
