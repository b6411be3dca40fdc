"""Argument checks of the methods the other test files don't already cover: a value out of
range raises HprError with what was expected and what was given; a value of the wrong type
raises TypeError, as Python would."""

import pytest

import hpr


@pytest.mark.parametrize(
    "call",
    [
        lambda rocket: rocket.mass_properties("now"),
        lambda rocket: rocket.static_margin_cal(mach="fast"),
        lambda rocket: rocket.margin(time_s=None),
        lambda rocket: rocket.cd0("0.3"),
        lambda rocket: rocket.add_nose(3, 0.2, "abs"),
        lambda rocket: rocket.add_tube("long", 0.001, "kraft_phenolic"),
        lambda rocket: rocket.add_mass(0.1, name=7),
        lambda rocket: rocket.add_nose("ogive", 0.2, "abs", capped_shoulder="yes"),
        lambda rocket: rocket.add_parachute("main", cd_s_m2=1.0, released_by=0.5),
        lambda rocket: hpr.Rocket.from_file(3),
        lambda rocket: hpr.Rocket.from_json(None),
    ],
)
def test_a_value_of_the_wrong_type_raises_type_error(rocket, call):
    with pytest.raises(TypeError):
        call(rocket)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda rocket: rocket.mass_properties(float("nan")), "a time must be a finite number, got NaN s"),
        (lambda rocket: rocket.static_margin_cal(0.0, -0.5), "a Mach number"),
        (lambda rocket: rocket.margin(0.0, float("inf")), "a Mach number"),
        (lambda rocket: rocket.cd0(-0.1), "a Mach number"),
        (lambda rocket: rocket.add_parachute("main", cd_s_m2=-1.0), "cd_s"),
        (lambda rocket: rocket.add_parachute("main", diameter_m=0.9, canopy="umbrella"), "umbrella"),
        (lambda rocket: rocket.add_parachute("main", cd_s_m2=1.0, motor=-1), "motor must be 0 or more, got -1"),
        (lambda rocket: rocket.add_parachute("main", cd_s_m2=1.0, released_by=1), "can't be released by itself"),
    ],
)
def test_a_value_out_of_range_raises_hpr_error(rocket, call, message):
    with pytest.raises(hpr.HprError, match=message):
        call(rocket)


@pytest.mark.parametrize(
    "call",
    [
        lambda: hpr.Motor.from_catalog(54),
        lambda: hpr.Motor.from_catalog("H54", delay_s="ten"),
        lambda: hpr.Motor.from_file(None),
        lambda: hpr.Motor.from_eng(b"X10 24 70 3 0.01 0.03 hpr\n0.1 12\n1.0 0\n"),
        lambda: hpr.DragTable([(0.0, 0.5)]).cd0("0.3"),
        lambda: hpr.DragTable([(0.0, 0.5)], reference_diameter_m="0.1"),
        lambda: hpr.DragTable.from_csv(1.5),
        lambda: hpr.Environment(0.0, 0.0, 0.0).air("high"),
        lambda: hpr.Rocket(None, 0.05),
    ],
)
def test_other_arguments_of_the_wrong_type_raise_type_error(call):
    with pytest.raises(TypeError):
        call()


def test_an_ambiguous_or_unknown_motor_names_the_candidates():
    with pytest.raises(hpr.HprError, match="no motor with a bundled thrust curve matches `Z9000`; nearest: "):
        hpr.Motor.from_catalog("Z9000")


def test_a_parachute_released_by_one_that_isnt_there_is_refused_when_it_flies(rocket, site):
    # A parachute may be released by the next one to be added (the drogue by the main), so a
    # next one never added is refused once the rocket flies (one further on when it is added:
    # regressions/test_issue_12_case_12_arguments.py).
    released = rocket.add_parachute("drogue", cd_s_m2=1.0, released_by=2)
    assert released == 1
    with pytest.raises(hpr.HprError, match="parachute `drogue` is released by parachute 2, but that must be another"):
        hpr.Flight(rocket, site, 1.8)
