"""hpr.Motor.hybrid: a hybrid or liquid motor from its thrust curve, tanks and grains."""

import pickle

import pytest

import hpr

# A made-up 29 mm nitrous hybrid of the project's own: 150 N for 1.8 s, 60 g of liquid drained
# steadily over 1.6 s from a tank ahead of a 25 g grain.
TANK = {
    "name": "oxidizer",
    "centre_m": 0.25,
    "radius_m": 0.012,
    "height_m": 0.2,
    "liquid_density_kg_m3": 800.0,
    "liquid_mass_kg": 0.06,
    "mass_flow_kg_s": 0.06 / 1.6,
    "flow_time_s": 1.6,
}
GRAIN = {"centre_m": 0.06, "outer_radius_m": 0.013, "inner_radius_m": 0.006, "height_m": 0.08, "density_kg_m3": 920.0}
GRAIN_KG = 920.0 * 3.141592653589793 * (0.013**2 - 0.006**2) * 0.08


def hybrid(**changes):
    arguments = {
        "diameter_m": 0.029,
        "length_m": 0.36,
        "dry_kg": 0.12,
        "dry_cg_m": 0.16,
        "dry_inertia_transverse_kg_m2": 0.0012,
        "tanks": [TANK],
        "grains": [GRAIN],
        "designation": "HX150",
        "delay_s": 10.0,
    }
    arguments.update(changes)
    return hpr.Motor.hybrid([0.0, 0.1, 1.7, 1.8], [0.0, 150.0, 150.0, 0.0], **arguments)


def test_a_hybrid_holds_its_tank_and_grain_and_its_centre_moves_aft_as_the_tank_drains():
    motor = hybrid()
    assert motor.model == "hybrid"
    assert motor.propellant_mass_kg == pytest.approx(0.06 + GRAIN_KG, rel=1e-12)
    assert motor.total_mass_kg == pytest.approx(0.18 + GRAIN_KG, rel=1e-12)
    assert motor.total_impulse_ns == pytest.approx(255.0, rel=1e-12)
    full, half, burnt = motor.state(0.0), motor.state(0.8), motor.state(2.0)
    assert half["mass_kg"] == pytest.approx(0.12 + 0.03 + GRAIN_KG * (1 - 112.5 / 255.0), rel=1e-12)
    # cg_m is aft of the motor's forward end: the tank ahead drains first, so it grows.
    assert full["cg_m"] < half["cg_m"]
    assert burnt["mass_kg"] == pytest.approx(0.12, rel=1e-12)
    assert burnt["cg_m"] == pytest.approx(0.36 - 0.16, rel=1e-12)
    assert burnt["inertia_transverse_kg_m2"] == pytest.approx(0.0012, rel=1e-12)
    assert half["mass_flow_kg_s"] == pytest.approx(0.06 / 1.6 + GRAIN_KG * 150.0 / 255.0, rel=1e-12)
    thrust_motor = hpr.Motor.from_catalog("H54")
    assert thrust_motor.model == "thrust_curve"


def test_a_hybrid_flies_as_a_thrust_curve_of_the_same_masses_would_within_its_centres_difference():
    from conftest import first_rocket

    site = hpr.Environment(32.99, -106.97, 1400.0)
    apogees = []
    for motor in [
        hybrid(),
        hpr.Motor.from_thrust_curve(
            [0.0, 0.1, 1.7, 1.8],
            [0.0, 150.0, 150.0, 0.0],
            propellant_kg=0.06 + GRAIN_KG,
            dry_kg=0.12,
            diameter_m=0.029,
            length_m=0.36,
            delay_s=10.0,
        ),
    ]:
        rocket = first_rocket()
        rocket.set_motor(motor)
        apogees.append(hpr.Flight(rocket, site, 1.8).apogee_m)
    # The same mass at every time but for the tank's steady drain; the centre and inertia differ.
    assert apogees[0] == pytest.approx(apogees[1], rel=0.01)
    assert apogees[0] != apogees[1]


def test_a_liquid_motor_needs_no_grain_and_no_dry_mass_and_pickles():
    tank = dict(TANK)
    del tank["mass_flow_kg_s"], tank["flow_time_s"]
    tank["mass_flow_points"] = [(0.0, 0.05), (1.6, 0.025)]
    motor = hybrid(grains=[], tanks=[tank], dry_kg=0.0, dry_inertia_transverse_kg_m2=0.0)
    assert motor.total_mass_kg == pytest.approx(0.06, rel=1e-12)
    assert motor.state(1.6)["mass_kg"] == pytest.approx(0.0, abs=1e-12)
    back = pickle.loads(pickle.dumps(motor))
    assert back.model == "hybrid"
    assert back.state(0.9) == motor.state(0.9)
    assert back.delay_s == 10.0


def test_a_hybrid_refuses_what_it_cannot_fly_and_says_why():
    with pytest.raises(hpr.HprError, match="tank 1 takes name, centre_m, .*, got `volume_m3`"):
        hybrid(tanks=[dict(TANK, volume_m3=0.1)])
    with pytest.raises(hpr.HprError, match="grain 1 needs `density_kg_m3`, got none"):
        hybrid(grains=[{k: v for k, v in GRAIN.items() if k != "density_kg_m3"}])
    with pytest.raises(hpr.HprError, match="`mass_flow_points` or as `mass_flow_kg_s` with `flow_time_s`"):
        hybrid(tanks=[dict(TANK, mass_flow_points=[(0.0, 0.01)])])
    with pytest.raises(hpr.HprError, match="the tank `oxidizer`'s flow takes 0.12[0-9]* kg, more than the 0.06 kg"):
        hybrid(tanks=[dict(TANK, mass_flow_kg_s=0.075)])
    with pytest.raises(hpr.HprError, match="must lie between the nozzle exit and the motor's forward end"):
        hybrid(length_m=0.3)
    with pytest.raises(hpr.HprError, match="needs some propellant in a tank or a grain"):
        hybrid(tanks=[], grains=[])
