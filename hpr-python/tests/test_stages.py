"""Staged rockets from Python: add_stage, separate, set_motor's ignition and flight.bodies."""

import pytest

import hpr


def booster_rocket():
    rocket = hpr.Rocket("two stage", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05,
                    thickness_m=0.003175, material="birch_plywood")
    # Without the bay's mass ahead the sustainer alone is unstable under its own motor (its
    # apogee came at 4.9 s, under power): a test of staging flies a stable one.
    rocket.add_mass(0.2, position="top", offset_m=0.07, name="recovery bay")
    rocket.set_motor(hpr.Motor.from_catalog("H54", delay_s=10.0), ignition="burnout_below")
    rocket.add_parachute("main", diameter_m=0.9, trigger="motor_delay")
    rocket.add_stage("booster")
    rocket.add_tube(0.5, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_fins(3, root_chord_m=0.12, tip_chord_m=0.05, span_m=0.055, sweep_m=0.06,
                    thickness_m=0.003175, material="birch_plywood")
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    rocket.add_parachute("booster chute", diameter_m=0.6, trigger="apogee")
    return rocket


def fly(rocket):
    environment = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    return hpr.Flight(rocket, environment, 1.8, inclination_deg=85.0, heading_deg=270.0)


def test_each_body_flies_to_its_own_landing():
    rocket = booster_rocket()
    assert [stage["name"] for stage in rocket.stages] == ["sustainer", "booster"]
    flight = fly(rocket)
    top, booster = flight.bodies
    assert (top["name"], booster["name"]) == ("sustainer", "booster")
    assert top["separation_time_s"] is None
    assert booster["separation_time_s"] == pytest.approx(3.5, abs=0.05)
    assert flight.landing["body"] == "sustainer"
    assert booster["landing"]["body"] == "booster"
    assert booster["summary"]["apogee_m"] < top["summary"]["apogee_m"]
    assert "separation" in [event["kind"] for event in top["events"]]
    # Each body's series runs from the pad to its own ground hit.
    assert booster["series"]["time_s"][-1] == pytest.approx(booster["landing"]["time_s"])
    assert len(top["series"]["time_s"]) == len(flight)


def test_a_single_stage_flight_has_no_bodies():
    rocket = hpr.Rocket("one", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic")
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05,
                    thickness_m=0.003175, material="birch_plywood")
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    flight = fly(rocket)
    assert flight.bodies == []
    assert flight.landing["body"] is None


def test_unflyable_plans_name_the_stage():
    rocket = booster_rocket()
    with pytest.raises(hpr.HprError, match="stage `sustainer` is the top stage"):
        rocket.separate("sustainer", at="burnout")
    with pytest.raises(hpr.HprError, match="no stage named `second`"):
        rocket.separate("second", at="burnout")
    # A booster let go while its motor burns flies on pushed by it.
    rocket.separate("booster", at="launch", delay_s=1.0)
    assert fly(rocket).bodies[1]["separation_time_s"] == pytest.approx(1.0)
    with pytest.raises(hpr.HprError, match="a motor's ignition must be one of launch, burnout_below, ejection_below"):
        rocket.set_motor(hpr.Motor.from_catalog("H54"), ignition="apogee")


def test_boosters_beside_the_stack_burn_with_it_and_drop_as_one_body():
    rocket = booster_rocket()
    rocket.separate("booster", at="never")
    rocket.add_beside_stage("strap-ons", count=2, radial_m=0.05, forward_end_m=1.2)
    rocket.add_tube(0.4, 0.001, "kraft_phenolic", diameter_m=0.038)
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.set_motor(hpr.Motor.from_catalog("H54"))
    beside = rocket.stages[2]["beside"]
    assert (beside["count"], beside["radial_m"], beside["forward_end_m"]) == (2, 0.05, 1.2)
    flight = fly(rocket)
    names = [body["name"] for body in flight.bodies]
    assert names == ["sustainer", "strap-ons"]
    strap_ons = flight.bodies[1]
    assert strap_ons["separation_time_s"] == pytest.approx(3.5, abs=0.05)
    assert strap_ons["landing"]["body"] == "strap-ons"
    with pytest.raises(hpr.HprError, match="expected at least one copy"):
        rocket.add_beside_stage("none", count=0, radial_m=0.05, forward_end_m=0.8)


def test_a_monte_carlo_gives_each_bodys_landings_as_arrays_and_scatters_the_ignition_delay():
    environment = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    run = hpr.MonteCarlo(booster_rocket(), environment, 1.8, runs=8, seed=14, inclination_deg=85.0,
                         heading_deg=270.0, wind_sd_fraction=0.2, ignition_delay_sd_s=0.3)
    assert run.flown == 8
    # The sustainer's H54 lights at the booster's burnout: its ignition delay is drawn.
    delays = run["motor_1_ignition_delay_s"]
    assert len(set(delays)) == 8 and all(abs(d) < 1.5 for d in delays)
    assert "motor_2_ignition_delay_s" not in run.columns
    # Each body's landing, one array a body; the top's are the run's own.
    for body in ("sustainer", "booster"):
        east = run[f"{body}.landing_east_m"]
        assert len(east) == 8 and all(e == e for e in east)
    assert list(run["sustainer.landing_east_m"]) == list(run["landing_east_m"])
    assert run["booster.landing_distance_m"].max() < run["landing_distance_m"].min()
    ellipses = run.body_landing_ellipses
    assert [b["body"] for b in ellipses] == ["sustainer", "booster"]
    assert ellipses[0]["ellipses"] == run.landing_ellipses
