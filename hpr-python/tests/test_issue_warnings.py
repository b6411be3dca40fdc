"""flight.issue_warnings: the known errors in hpr's drag and stability a flight meets (the book's
Known issues chapter), for the page's flights: the first rocket, and Calisto from its design file
and as the RocketPy comparison flies it."""

import json
import runpy

import numpy as np
import pytest

import hpr
from conftest import REPOSITORY, first_rocket

CALISTO = "validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json"
URL = "docs/src/known-issues.md#issue-"


def numbers(flight):
    return [warning["issue"] for warning in flight.issue_warnings]


def calm():
    return hpr.Environment(32.99, -106.97, 1400.0)


def calisto_from_file():
    """Calisto as the page's "A design from a file" flies it, in calm air."""
    calisto = hpr.Rocket.from_file(str(REPOSITORY / CALISTO))
    calisto.add_parachute("drogue", cd_s_m2=1.0, lag_s=1.5)
    return calisto


def test_the_first_flight_meets_the_base_drag_under_power_and_the_margin_off_the_rail(first_flight):
    assert numbers(first_flight) == [4, 8]
    drag, stability = first_flight.issue_warnings
    assert set(drag) == {"issue", "kind", "url", "max_mach", "time_s", "parts", "message"}
    assert (drag["kind"], stability["kind"]) == ("drag", "stability")
    assert (drag["url"], stability["url"]) == (URL + "4", URL + "8")
    assert drag["parts"] == ["motor tube"]
    assert stability["parts"] == ["nose", "tube"]
    assert "leans low" in drag["message"] and "leans high" in stability["message"]
    # Each carries the flight's highest Mach number and when it was reached: the summary's,
    # found between the steps where it peaks, so at or above every row's, and between the rows
    # around the rows' highest.
    mach = first_flight["mach"]
    time_s = first_flight["time_s"]
    peak = int(np.argmax(mach))
    for warning in first_flight.issue_warnings:
        assert warning["max_mach"] == first_flight.max_mach >= mach.max()
        assert time_s[peak - 1] < warning["time_s"] < time_s[peak + 1]


def test_the_margin_warning_gives_the_margin_at_the_rail_exits_angle(first_flight):
    message = first_flight.issue_warnings[1]["message"]
    exit_event = next(e for e in first_flight.events if e["kind"] == "rail_exit")
    alpha_deg = np.degrees(exit_event["sample"]["angle_of_attack_rad"])
    printed = first_flight.summary["static_margin_off_rail_cal"]
    assert message.startswith(f"the rocket leaves the rail at {alpha_deg:.1f}° angle of attack, where its margin is ")
    assert f"below the {printed:.2f} hpr prints" in message


def test_a_drag_table_takes_the_drag_issues_away(site):
    table = hpr.DragTable([(0.0, 0.5), (2.0, 0.5)])
    flight = hpr.Flight(first_rocket(), site, 1.8, inclination_deg=85.0, heading_deg=270.0, drag_table=table)
    assert numbers(flight) == [8]
    by_function = hpr.Flight(first_rocket(), site, 1.8, inclination_deg=85.0, heading_deg=270.0,
                             drag=lambda mach, thrusting: 0.5)
    assert numbers(by_function) == [8]


def test_a_flight_that_meets_none_has_an_empty_list():
    # Calm air off a vertical rail (no angle of attack off it) on a drag table: nothing to meet.
    table = hpr.DragTable([(0.0, 0.5), (2.0, 0.5)])
    flight = hpr.Flight(first_rocket(), calm(), 1.8, drag_table=table)
    assert flight.issue_warnings == []
    assert json.loads(flight.to_json())["issue_warnings"] == []


def test_calisto_from_its_file_meets_the_boattail_base_and_button_issues():
    flight = hpr.Flight(calisto_from_file(), calm(), 5.2, inclination_deg=85.0)
    assert flight.max_mach > 0.8
    # Issue 1 (its von Kármán nose's wave drag) while hpr's nose model has none for the shape:
    # the list asks the model, so the issue goes away with the model's fix.
    assert numbers(flight) in ([1, 2, 4, 5], [2, 4, 5])
    parts = {warning["issue"]: warning["parts"] for warning in flight.issue_warnings}
    assert parts.get(1, ["nose"]) == ["nose"] and parts[2] == ["tail"]
    assert parts[5] == ["upper rail button", "lower rail button"]
    mach_bound = [w for w in flight.issue_warnings if w["issue"] in (1, 2)]
    assert all(warning["message"].startswith("the flight reaches Mach ") for warning in mach_bound)


def test_calisto_as_the_rocketpy_comparison_flies_it_meets_none():
    example = runpy.run_path(str(REPOSITORY / "hpr-python" / "examples" / "calisto.py"))
    calm_flight, _, _ = example["fly"]("calm")
    windy_flight, _, _ = example["fly"]("wind-5-from-west")
    # RocketPy's drag curve replaces hpr's drag, so no drag issue is met; and its design leaves
    # body lift out, as RocketPy does, so the margin does not fall at the angle off the rail.
    assert numbers(calm_flight) == []
    assert numbers(windy_flight) == []
    exit_event = next(e for e in windy_flight.events if e["kind"] == "rail_exit")
    assert exit_event["sample"]["angle_of_attack_rad"] > np.radians(5.0)


def test_a_design_without_body_lift_meets_no_margin_issue_in_a_wind(site):
    # Calisto's design leaves body lift out; in the first flight's 5 m/s wind it leaves the rail
    # at an angle, and its own drag meets the drag issues, but its margin does not fall.
    flight = hpr.Flight(calisto_from_file(), site, 5.2, inclination_deg=85.0, heading_deg=270.0)
    exit_event = next(e for e in flight.events if e["kind"] == "rail_exit")
    assert exit_event["sample"]["angle_of_attack_rad"] > np.radians(5.0)
    assert 4 in numbers(flight) and 8 not in numbers(flight)


def test_the_warnings_are_in_the_json_record(first_flight):
    record = json.loads(first_flight.to_json())
    assert record["issue_warnings"] == first_flight.issue_warnings
    # After the envelope flags: the record's keys keep their order, the new one added.
    keys = list(record)
    assert keys.index("issue_warnings") == keys.index("envelope_flags") + 1


def test_the_list_is_read_only(first_flight):
    first_flight.issue_warnings.clear()
    assert numbers(first_flight) == [4, 8]
    with pytest.raises(AttributeError):
        first_flight.issue_warnings = []
