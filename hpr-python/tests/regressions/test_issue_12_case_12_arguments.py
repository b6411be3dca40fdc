"""Issue 12, case 12: the Python calls' arguments that are out of range or would not be used
raise HprError naming them, as the Python chapter says, instead of OverflowError or being
ignored; a released_by that can never name another parachute is refused when it is added."""

import pytest

import hpr


@pytest.mark.parametrize(
    "arguments, message",
    [
        ({"seed": -1}, r"seed must be a whole number from 0 to 18446744073709551615, got -1"),
        ({"seed": 2**64}, r"seed must be a whole number from 0 to 18446744073709551615, got 18446744073709551616"),
        ({"runs": -5}, r"runs must be a whole number from 0 to \d+, got -5"),
        ({"flights": (-1, 3)}, r"flights' start must be a whole number from 0 to \d+, got -1"),
    ],
)
def test_a_monte_carlo_count_or_seed_out_of_range_names_its_argument(rocket, site, arguments, message):
    with pytest.raises(hpr.HprError, match=message):
        hpr.MonteCarlo(rocket, site, 1.5, **({"runs": 2} | arguments))


@pytest.mark.parametrize(
    "wind, message",
    [
        ({"wind_from_deg": 270.0}, r"a constant wind needs wind_speed_m_s beside wind_from_deg=270, got none"),
        ({"wind_speed_m_s": 5.0}, r"a constant wind needs wind_from_deg, where it blows from, beside wind_speed_m_s=5, got none"),
    ],
)
def test_half_a_constant_wind_is_refused(wind, message):
    with pytest.raises(hpr.HprError, match=message):
        hpr.Environment(32.99, -106.97, 1400.0, **wind)


@pytest.mark.parametrize(
    "arguments, message",
    [
        ({"altitude_m": 300.0}, "parachute `main`'s altitude_m goes with trigger `altitude`, got altitude_m 300 with trigger `apogee`"),
        ({"trigger": "altitude", "altitude_m": 300.0, "time_s": 4.0}, "parachute `main`'s time_s goes with trigger `time`, got time_s 4 with trigger `altitude`"),
        ({"motor": 1}, "parachute `main`'s motor goes with trigger `motor_delay`, got motor 1 with trigger `apogee`"),
    ],
)
def test_a_parachute_argument_its_trigger_does_not_use_is_refused(rocket, arguments, message):
    before = rocket.design_json()
    with pytest.raises(hpr.HprError, match=message):
        rocket.add_parachute("main", cd_s_m2=1.0, **arguments)
    assert rocket.design_json() == before


def test_a_shape_parameter_on_a_cone_is_refused():
    rocket = hpr.Rocket("r", 0.05)
    with pytest.raises(hpr.HprError, match=r"a nose of conical shape takes no parameter \(the shape has none\), got parameter 0.5"):
        rocket.add_nose("conical", 0.2, "abs", parameter=0.5)
    rocket.add_nose("ogive", 0.2, "abs", parameter=0.5)


def test_a_released_by_past_the_next_parachute_is_refused_when_added(rocket):
    # The rocket has one parachute (0); a second (1) at released_by=7 can never name another.
    rocket.add_parachute("drogue", cd_s_m2=1.0, released_by=2)
    with pytest.raises(hpr.HprError, match=r"parachute `spare` \(number 2\) is released by parachute 7, but that must be one added already \(0 to 1 are added\) or the next one to be added \(3\)"):
        rocket.add_parachute("spare", cd_s_m2=1.0, released_by=7)


@pytest.mark.parametrize("call", ["Flight", "MonteCarlo"])
def test_a_heading_past_a_turn_is_refused_as_the_command_line_refuses_it(rocket, site, call):
    with pytest.raises(hpr.HprError, match=r"the rail's heading must be from -360 to 360 degrees, got 1e308 deg"):
        getattr(hpr, call)(rocket, site, 1.5, heading_deg=1e308)
