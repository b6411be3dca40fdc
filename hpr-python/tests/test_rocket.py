"""hpr.Rocket: the builder's parts, the margins and masses, the design's JSON, the checks."""

import json

import pytest

import hpr
from conftest import REPOSITORY, first_rocket

CALISTO_JSON = REPOSITORY / "validation" / "designs" / "rocketpy-calisto-tests-motor-at-minus-1.373.json"


def nose_and_tube():
    rocket = hpr.Rocket("test", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    return rocket


def test_the_rocket_keeps_its_name_and_diameter(rocket):
    assert rocket.name == "My 54 mm rocket"
    assert rocket.diameter_m == 0.0563
    assert rocket.reference_diameter_m == 0.0563
    assert rocket.length_m == pytest.approx(0.22 + 0.9, rel=1e-12)
    assert rocket.configuration is None
    assert rocket.notes == []


def test_the_margin_is_the_distance_from_cg_to_cp_in_calibres(rocket):
    margin = rocket.margin(0.0, 0.3)
    assert set(margin) == {"time_s", "mach", "cp_m", "cg_m", "cn_alpha_per_rad", "margin_cal"}
    assert margin["margin_cal"] == pytest.approx((margin["cp_m"] - margin["cg_m"]) / 0.0563, rel=1e-12)
    assert rocket.static_margin_cal(0.0, 0.3) == margin["margin_cal"]
    assert rocket.static_margin_cal() == margin["margin_cal"]
    assert rocket.static_margin_cal(time_s=0.0, mach=0.3) == margin["margin_cal"]
    # Burning propellant at the back moves the centre of gravity forward: the margin grows.
    assert rocket.static_margin_cal(3.5, 0.3) > margin["margin_cal"]


def test_the_mass_falls_as_the_motor_burns(rocket):
    full = rocket.mass_properties()
    burnt = rocket.mass_properties(time_s=10.0)
    assert set(full) == {"mass_kg", "mass_flow_kg_s", "cg_m", "inertia_axial_kg_m2", "inertia_transverse_kg_m2"}
    h54 = hpr.Motor.from_catalog("H54")
    assert full["mass_kg"] - burnt["mass_kg"] == pytest.approx(h54.propellant_mass_kg, rel=1e-9)
    assert burnt["mass_flow_kg_s"] == 0.0
    assert rocket.mass_properties(1.0)["mass_flow_kg_s"] > 0.0


def test_choices_are_read_in_any_case_with_spaces_or_hyphens():
    rocket = hpr.Rocket("test", 0.0563)
    rocket.add_nose("Power Series", 0.22, "ABS", parameter=0.5)
    rocket.add_tube(0.9, 0.00115, "Kraft-Phenolic")
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003,
                    cross_section="AIRFOIL", position="Bottom")
    rocket.add_mass(0.1, position="MIDDLE")
    rocket.add_transition(0.05, 0.04, 0.001, "abs", shape="Haack")
    assert rocket.margin()["cn_alpha_per_rad"] > 0.0


def test_the_design_json_reads_back_to_the_same_rocket(rocket, site):
    text = rocket.design_json()
    assert json.loads(text)["name"] == "My 54 mm rocket"
    again = hpr.Rocket.from_json(text)
    assert again.design_json() == text
    one = hpr.Flight(rocket, site, 1.8, inclination_deg=85.0)
    two = hpr.Flight(again, site, 1.8, inclination_deg=85.0)
    assert one.to_json() == two.to_json()


def test_from_file_reads_a_rockets_json_without_its_parachutes_unless_asked(rocket, tmp_path):
    path = tmp_path / "rocket.json"
    path.write_text(rocket.design_json())
    without = hpr.Rocket.from_file(path)
    assert json.loads(without.design_json())["parachutes"] == []
    assert any("not flown" in note for note in without.notes)
    with_recovery = hpr.Rocket.from_file(str(path), recovery=True)
    assert len(json.loads(with_recovery.design_json())["parachutes"]) == 1
    assert with_recovery.add_parachute("another", cd_s_m2=1.0) == 1


def test_from_file_names_the_problem(tmp_path):
    with pytest.raises(hpr.HprError, match="missing.json"):
        hpr.Rocket.from_file(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(hpr.HprError):
        hpr.Rocket.from_file(bad)
    with pytest.raises(hpr.HprError, match="rocket.txt"):
        hpr.Rocket.from_file(tmp_path / "rocket.txt")
    with pytest.raises(hpr.HprError, match="expected the configuration `other`"):
        hpr.Rocket.from_file(CALISTO_JSON, configuration="other")


def test_an_ork_design_flies_its_stored_parachute_with_recovery(site):
    level_1 = REPOSITORY / "validation" / "fixtures" / "ork" / "guides" / "level-1.ork"
    rocket = hpr.Rocket.from_file(level_1, recovery=True)
    assert rocket.configuration == "[H128W-6]"
    flight = hpr.Flight(rocket, site, 1.5)
    assert "deployment" in [event["kind"] for event in flight.events]
    falling = hpr.Flight(hpr.Rocket.from_file(level_1), site, 1.5)
    assert "deployment" not in [event["kind"] for event in falling.events]
    assert falling.landing["descent_rate_m_s"] > flight.landing["descent_rate_m_s"]


def test_a_design_read_from_a_file_flies_the_motor_given_in_place_of_its_own(site):
    level_1 = REPOSITORY / "validation" / "fixtures" / "ork" / "guides" / "level-1.ork"
    own = hpr.Rocket.from_file(level_1)
    swapped = hpr.Rocket.from_file(level_1, motor=hpr.Motor.from_catalog("H54", delay_s=6.0))
    assert any("in place of the file's" in note for note in swapped.notes)
    assert not any("in place of the file's" in note for note in own.notes)
    assert hpr.Flight(swapped, site, 1.5).apogee_m != hpr.Flight(own, site, 1.5).apogee_m
    with pytest.raises(TypeError):
        hpr.Rocket.from_file(level_1, motor="H54")


def test_the_calisto_design_reads():
    calisto = hpr.Rocket.from_file(CALISTO_JSON)
    assert calisto.configuration == "example"
    assert calisto.static_margin_cal(0.0, 0.3) > 1.0


# Misuse: every mistake raises HprError (or TypeError where Python would), saying what was
# expected and what was given.

def test_the_nose_comes_first():
    rocket = hpr.Rocket("test", 0.0563)
    with pytest.raises(hpr.HprError, match="add the nose first, got a tube before it"):
        rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_nose("conical", 0.2, "abs")
    with pytest.raises(hpr.HprError, match="a rocket has one nose"):
        rocket.add_nose("conical", 0.2, "abs")


def test_fins_go_on_a_tube():
    rocket = hpr.Rocket("test", 0.0563)
    rocket.add_nose("conical", 0.2, "abs")
    with pytest.raises(hpr.HprError, match="fins go on a body tube"):
        rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003)


def test_a_refused_part_leaves_the_rocket_as_it_was():
    rocket = nose_and_tube()
    before = rocket.design_json()
    with pytest.raises(hpr.HprError):
        rocket.add_tube(-1.0, 0.001, "kraft_phenolic")
    assert rocket.design_json() == before


def test_an_unknown_material_is_refused_with_close_ids():
    with pytest.raises(hpr.HprError, match="no material with id `kraft_phenolik`"):
        hpr.Rocket("test", 0.05).add_nose("ogive", 0.2, "kraft_phenolik")


def test_an_unknown_shape_is_refused_with_the_choices():
    with pytest.raises(hpr.HprError, match="a shape must be one of conical, ogive"):
        hpr.Rocket("test", 0.05).add_nose("pointy", 0.2, "abs")


def test_an_unknown_position_or_cross_section_is_refused():
    rocket = nose_and_tube()
    with pytest.raises(hpr.HprError, match="a position must be one of"):
        rocket.add_mass(0.1, position="inside")
    with pytest.raises(hpr.HprError, match="a cross-section must be one of square, rounded, airfoil, got `wedge`"):
        rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003,
                        cross_section="wedge")


@pytest.mark.parametrize("count", [0, -1])
def test_a_fin_set_needs_a_fin(count):
    with pytest.raises(hpr.HprError, match=f"a fin set needs at least one fin, got {count}"):
        nose_and_tube().add_fins(count, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05,
                                 thickness_m=0.003)


def test_the_fins_lengths_are_given_by_name():
    with pytest.raises(TypeError):
        nose_and_tube().add_fins(3, 0.1, 0.04, 0.045, 0.05, 0.003)
    with pytest.raises(TypeError):
        nose_and_tube().add_fins(3, root_chord_m=0.1)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda r: r.add_tube(0.9, 0.0, "kraft_phenolic"), "a tube's wall must be a finite number above zero, got 0 m"),
        (lambda r: r.add_tube(float("nan"), 0.001, "kraft_phenolic"), "a tube's length"),
        (lambda r: r.add_mass(-0.1), "a mass must be a finite number, zero or more, got -0.1 kg"),
        (lambda r: r.add_mass(0.1, packed_diameter_m=0.04), "packed diameter needs a packed_length_m"),
        (lambda r: r.add_motor_tube(0.2, 0.0, 0.001, "kraft_phenolic"), "a motor tube's bore"),
        (lambda r: r.add_transition(0.1, -0.05, 0.001, "abs"), "a transition's aft diameter"),
    ],
)
def test_values_out_of_range_are_refused_with_their_value(call, message):
    with pytest.raises(hpr.HprError, match=message):
        call(nose_and_tube())


def test_a_rocket_needs_a_positive_diameter():
    with pytest.raises(hpr.HprError, match="a rocket's diameter must be a finite number above zero, got -1 m"):
        hpr.Rocket("test", -1.0)


def test_a_motor_needs_a_motor_tube():
    with pytest.raises(hpr.HprError, match="add one with add_motor_tube first"):
        nose_and_tube().set_motor(hpr.Motor.from_catalog("H54"))
    with pytest.raises(TypeError):
        nose_and_tube().set_motor("H54")


def test_a_parachute_is_a_canopy_or_a_drag_area():
    rocket = nose_and_tube()
    with pytest.raises(hpr.HprError, match="takes a canopy diameter_m or a cd_s_m2, got both"):
        rocket.add_parachute("main", diameter_m=0.9, cd_s_m2=1.0)
    with pytest.raises(hpr.HprError, match="needs a canopy diameter_m or a cd_s_m2, got neither"):
        rocket.add_parachute("main")
    with pytest.raises(hpr.HprError, match="takes no canopy or drag_coefficient"):
        rocket.add_parachute("main", cd_s_m2=1.0, canopy="conical")
    with pytest.raises(hpr.HprError, match="altitude trigger needs an altitude_m"):
        rocket.add_parachute("main", cd_s_m2=1.0, trigger="altitude")
    with pytest.raises(hpr.HprError, match="trigger must be one of apogee, altitude, time, motor_delay, lower_stage_separation, got `never`"):
        rocket.add_parachute("main", cd_s_m2=1.0, trigger="never")
    with pytest.raises(hpr.HprError, match="released_by must be 0 or more, got -1"):
        rocket.add_parachute("main", cd_s_m2=1.0, released_by=-1)
    with pytest.raises(TypeError):
        rocket.add_parachute("main", 1.0)


def test_parachutes_are_numbered_in_order_and_canopies_named_in_any_case():
    rocket = nose_and_tube()
    assert rocket.add_parachute("drogue", cd_s_m2=1.0, lag_s=1.5) == 0
    assert rocket.add_parachute("main", diameter_m=1.2, canopy="Extended Skirt10 Flat", trigger="altitude",
                                altitude_m=300.0, released_by=None) == 1
    assert rocket.add_parachute("spare", diameter_m=0.5, drag_coefficient=0.8, trigger="time", time_s=20.0,
                                released_by=1) == 2


def test_rail_guides_end_the_rail_phase_where_they_leave_the_rail(site):
    with_buttons = first_rocket()
    with_buttons.add_rail_button(0.01, 0.008, 0.005, position="middle")
    with_buttons.add_rail_button(0.01, 0.008, 0.005, position="bottom", offset_m=-0.05)
    forward = hpr.Flight(with_buttons, site, 1.8, rail_exit="forward_guide")
    aft = hpr.Flight(with_buttons, site, 1.8)
    # The forward button leaves the rail before the aft one clears its end.
    assert forward.summary["rail_exit_time_s"] < aft.summary["rail_exit_time_s"]
    assert with_buttons.mass_properties()["mass_kg"] == pytest.approx(
        first_rocket().mass_properties()["mass_kg"] + 0.01, rel=1e-12)
    with_lug = first_rocket()
    with_lug.add_launch_lug(0.05, 0.008, 0.006, "kraft_phenolic", position="middle")
    assert with_lug.mass_properties()["mass_kg"] > first_rocket().mass_properties()["mass_kg"]
    assert with_lug.cd0(0.3) > first_rocket().cd0(0.3)


def test_rail_guides_go_on_a_tube():
    rocket = hpr.Rocket("test", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs")
    with pytest.raises(hpr.HprError, match="rail buttons go on a body tube"):
        rocket.add_rail_button(0.01, 0.008, 0.005)
    with pytest.raises(hpr.HprError, match="launch lugs go on a body tube"):
        rocket.add_launch_lug(0.05, 0.008, 0.006, "kraft_phenolic")
    with pytest.raises(hpr.HprError, match="a position must be one of"):
        nose_and_tube().add_rail_button(0.01, 0.008, 0.005, position="side")


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda r: r.add_rail_button(-0.01, 0.008, 0.005), "diameter must be a finite number above zero, got -0.01 m"),
        (lambda r: r.add_rail_button(0.01, 0.008, -1.0), "mass must be a finite number, zero or more, got -1 kg"),
        (lambda r: r.add_launch_lug(-0.05, 0.008, 0.006, "abs"), "length must be a finite number above zero"),
        (lambda r: r.add_launch_lug(0.05, 0.006, 0.008, "abs"), "inner radius must be zero or more and less than"),
    ],
)
def test_rail_guides_out_of_range_are_refused(call, message):
    with pytest.raises(hpr.HprError, match=message):
        call(nose_and_tube())
