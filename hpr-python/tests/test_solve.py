"""hpr.solve: ballast or a dimension that puts the nominal flight on a target."""

import pytest

import hpr
from conftest import REPOSITORY, first_rocket

CALISTO = REPOSITORY / "validation" / "designs" / "rocketpy-calisto-tests-motor-at-minus-1.373.json"
SPACEPORT = hpr.Environment(32.99, -106.97, 1400.0)


def test_ballast_brings_the_first_rocket_to_its_target_and_the_rocket_returned_flies_it():
    rocket = first_rocket()
    nominal = hpr.Flight(rocket, SPACEPORT, 1.5).summary["apogee_m"]
    solution = hpr.solve(rocket, SPACEPORT, 1.5, value=nominal - 80.0, bracket=(0.0, 1.0), tolerance=0.5)
    assert solution["vary"] == "ballast_kg" and solution["target"] == "apogee_m"
    assert abs(solution["achieved"] - (nominal - 80.0)) <= 0.5
    assert 0.0 < solution["varied"] < 1.0
    assert [f["varied"] for f in solution["flights"][:2]] == [0.0, 1.0]
    assert solution["flights"][0]["outcome"] == nominal
    again = hpr.Flight(solution["rocket"], SPACEPORT, 1.5).summary["apogee_m"]
    assert again == solution["achieved"] == solution["summary"]["apogee_m"]


def test_calisto_from_its_file_solves_for_ten_thousand_feet():
    calisto = hpr.Rocket.from_file(CALISTO)
    solution = hpr.solve(calisto, SPACEPORT, 5.2, value=3048.0)
    assert abs(solution["achieved"] - 3048.0) <= 0.3048
    assert len(solution["flights"]) <= 10


def test_a_dimension_solves_for_a_margin():
    solution = hpr.solve(
        first_rocket(), SPACEPORT, 1.5, target="static_margin_off_rail_cal", value=2.0,
        vary="fins/planform/span_m",
    )
    assert solution["achieved"] == pytest.approx(2.0, abs=2e-4)
    assert 0.0225 < solution["varied"] < 0.09


def test_a_target_out_of_reach_says_what_the_ends_gave():
    with pytest.raises(hpr.HprError, match=r"^no ballast_kg in \[0, 0.5\] puts apogee_m at 9000: it is "):
        hpr.solve(first_rocket(), SPACEPORT, 1.5, value=9000.0, bracket=(0.0, 0.5))
    with pytest.raises(hpr.HprError, match="a solve's target is one of apogee_m"):
        hpr.solve(first_rocket(), SPACEPORT, 1.5, target="apogee_ft", value=1.0)
    with pytest.raises(hpr.HprError, match="ballast_position_m needs vary=\"ballast_kg\""):
        hpr.solve(first_rocket(), SPACEPORT, 1.5, value=1.0, vary="fins/count", ballast_position_m=0.1)
