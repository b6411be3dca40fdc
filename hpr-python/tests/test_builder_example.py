"""The builder's example rocket (hpr-engine/examples/builder.rs) made in Python: it prints what
the Rust example prints, digit for digit, and the margin moves as the book's Python chapter says between
it and the page's first rocket."""

import pytest

import hpr
from conftest import REPOSITORY, first_rocket

RUST_OUTPUT = REPOSITORY / "hpr-engine" / "examples" / "builder.out"


def builders_example():
    """The example's rocket, call for call as builder.rs builds it."""
    rocket = hpr.Rocket("The builder's example", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015, shoulder_length_m=0.05, capped_shoulder=True)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_fins(3, root_chord_m=0.1, tip_chord_m=0.04, span_m=0.045, sweep_m=0.05, thickness_m=0.003175,
                    material="birch_plywood", cross_section="rounded")
    rocket.add_mass(0.2, position="top", offset_m=0.07, packed_length_m=0.15, name="recovery bay")
    rocket.set_motor(hpr.Motor.from_catalog("H54", delay_s=10.0))
    rocket.add_parachute("parachute", diameter_m=0.9, trigger="motor_delay")
    return rocket


def report(rocket):
    """What builder.rs prints, in its format."""
    mass = rocket.mass_properties(0.0)
    margin = rocket.margin(0.0, 0.3)
    return (
        f"{rocket.name}\n"
        f"mass at ignition:   {mass['mass_kg']:.3f} kg\n"
        f"centre of gravity:  {margin['cg_m']:.3f} m aft of the nose tip\n"
        f"centre of pressure: {margin['cp_m']:.3f} m aft of the nose tip (Mach 0.3)\n"
        f"stability margin:   {margin['margin_cal']:.2f} calibres\n"
        f"zero-lift drag:     C_D0 {rocket.cd0(0.3, False):.3f} at Mach 0.3, coasting\n"
    )


def test_prints_what_the_rust_example_prints():
    # builder.out is what the Rust example prints; hpr-engine's tests/rocket_example.rs holds the
    # example to it.
    assert report(builders_example()) == RUST_OUTPUT.read_text()


def test_the_margin_moves_as_the_python_page_says():
    # The page: packing the 200 g bay into a 15 cm cylinder moves the centre of gravity aft,
    # about 0.4 calibres less margin; the capped shoulder adds mass at the front, about 0.2 more.
    first = first_rocket().static_margin_cal(0.0, 0.3)
    packed = first_rocket(packed_length_m=0.15).static_margin_cal(0.0, 0.3)
    example = builders_example().static_margin_cal(0.0, 0.3)
    assert packed - first == pytest.approx(-0.4, abs=0.1)
    assert example - packed == pytest.approx(0.2, abs=0.1)
