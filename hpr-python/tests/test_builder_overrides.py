"""The builder says what teams know: mass, centre and inertia overrides, free-form fins, fins
on a boattail."""

import json

import numpy
import pytest

import hpr
from conftest import first_rocket


def test_overrides_set_the_structures_mass_centre_and_inertia_and_reach_the_design():
    rocket = first_rocket()
    motor_kg = hpr.Motor.from_catalog("H54").total_mass_kg
    worked_out = rocket.mass_properties(0.0)
    assert rocket.overrides == {
        "mass_kg": None,
        "cg_m": None,
        "inertia_axial_kg_m2": None,
        "inertia_transverse_kg_m2": None,
    }
    rocket.set_overrides(mass_kg=1.5, cg_m=0.62, inertia_axial_kg_m2=0.0012, inertia_transverse_kg_m2=0.11)
    assert rocket.overrides["cg_m"] == 0.62
    loaded = rocket.mass_properties(0.0)
    assert loaded["mass_kg"] == pytest.approx(1.5 + motor_kg, rel=1e-12)
    assert loaded["mass_kg"] != pytest.approx(worked_out["mass_kg"], rel=1e-3)
    burnt = rocket.mass_properties(100.0)
    dry_motor_kg = motor_kg - hpr.Motor.from_catalog("H54").propellant_mass_kg
    # Burnt out: the structure at 0.62 m and the empty casing aft of it.
    assert 0.62 < burnt["cg_m"] < rocket.length_m
    assert burnt["mass_kg"] == pytest.approx(1.5 + dry_motor_kg, rel=1e-12)
    design = json.loads(rocket.design_json())
    assert design["overrides"] == {
        "mass_kg": 1.5,
        "cg_m": 0.62,
        "inertia_axial_kg_m2": 0.0012,
        "inertia_transverse_kg_m2": 0.11,
    }
    assert hpr.Rocket.from_json(rocket.design_json()).overrides == rocket.overrides
    rocket.set_overrides()
    assert rocket.mass_properties(0.0) == worked_out


def test_overrides_out_of_range_are_refused_and_leave_the_rocket_as_it_was():
    rocket = first_rocket()
    before = rocket.mass_properties(0.0)
    with pytest.raises(hpr.HprError, match="the rocket's mass override must be a finite number above zero, got -1 kg"):
        rocket.set_overrides(mass_kg=-1.0)
    with pytest.raises(hpr.HprError, match="transverse inertia override"):
        rocket.set_overrides(inertia_transverse_kg_m2=0.0)
    assert rocket.mass_properties(0.0) == before
    with pytest.raises(TypeError):
        rocket.set_overrides(1.5)  # type: ignore[misc]


def fins_of(add):
    rocket = hpr.Rocket("fins", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    add(rocket)
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    return rocket


def test_free_form_fins_from_a_trapezoids_corners_fly_as_the_trapezoid():
    trapezoid = fins_of(
        lambda r: r.add_fins(
            3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003
        )
    )
    corners = numpy.array([[0.0, 0.0], [0.05, 0.045], [0.09, 0.045], [0.1, 0.0]])
    free_form = fins_of(lambda r: r.add_free_form_fins(3, points_m=corners, thickness_m=0.003))
    assert free_form.static_margin_cal() == pytest.approx(trapezoid.static_margin_cal(), abs=1e-9)
    assert free_form.mass_properties()["mass_kg"] == pytest.approx(trapezoid.mass_properties()["mass_kg"], rel=1e-12)
    # A swept-back outline of five points: its own margin, and in the design as its points.
    swept = [(0.0, 0.0), (0.06, 0.03), (0.1, 0.05), (0.12, 0.05), (0.1, 0.0)]
    rocket = fins_of(lambda r: r.add_free_form_fins(3, points_m=swept, thickness_m=0.003, name="swept"))
    fins = [c for c in json.loads(rocket.design_json())["components"] if c["name"] == "swept"][0]
    assert fins["kind"]["planform"] == {"kind": "free_form", "points_m": [list(p) for p in swept]}
    assert rocket.static_margin_cal() > trapezoid.static_margin_cal()


def test_free_form_fins_that_are_no_fin_are_refused_with_why():
    with pytest.raises(hpr.HprError, match="a free-form fin needs at least 3 points, got 2"):
        fins_of(lambda r: r.add_free_form_fins(3, points_m=[(0.0, 0.0), (0.1, 0.0)], thickness_m=0.003))
    with pytest.raises(hpr.HprError, match="must start and end on the root"):
        fins_of(lambda r: r.add_free_form_fins(3, points_m=[(0.0, 0.0), (0.05, 0.04), (0.1, 0.02)], thickness_m=0.003))
    with pytest.raises(hpr.HprError, match="thickness must be less than its root chord of 0.1 m"):
        fins_of(lambda r: r.add_free_form_fins(3, points_m=[(0.0, 0.0), (0.05, 0.04), (0.1, 0.0)], thickness_m=0.1))


def boattailed(boattail):
    """The page's first rocket, with a 12 cm boattail to 40 mm behind its tube when `boattail`,
    its fins on the last body part."""
    rocket = hpr.Rocket("boattail", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_mass(0.2, position="top", offset_m=0.07)
    if boattail:
        rocket.add_transition(0.12, 0.04, 0.0015, "kraft_phenolic")
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003)
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    return rocket


def test_fins_go_on_a_boattail():
    rocket, plain = boattailed(True), boattailed(False)
    components = json.loads(rocket.design_json())["components"]
    assert components[-1]["parent"] == 4  # the transition
    on_boattail, on_tube = rocket.margin(), plain.margin()
    # 12 cm further aft, the fins move the centre of pressure aft; the boattail's own lift is
    # negative, so the whole lifts less.
    assert on_boattail["cp_m"] > on_tube["cp_m"] + 0.01
    assert on_boattail["cn_alpha_per_rad"] < on_tube["cn_alpha_per_rad"]
    assert rocket.static_margin_cal() > 1.0
    with pytest.raises(hpr.HprError, match="fins go on a body tube or a transition, got them after the nose"):
        bare = hpr.Rocket("bare", 0.0563)
        bare.add_nose("ogive", 0.22, "abs")
        bare.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003)
