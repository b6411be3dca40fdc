"""hpr.Motor: motors from RASP and RockSim text and files, their properties, the checks."""

import numpy
import pytest

import hpr

# A made-up 24 mm motor of the project's own: 0.6 + 8 + 0.4 = 9 N·s of trapezoids.
ENG = """; a test motor
X10 24 70 3-5 0.01 0.03 hpr
0.1 12
0.9 8
1.0 0
"""

RSE = """<engine-database><engine-list>
  <engine mfg="hpr" code="X10" dia="24" len="70" initWt="30" propWt="10" delays="3,5">
    <data><eng-data t="0.1" f="12"/><eng-data t="0.9" f="8"/><eng-data t="1.0" f="0"/></data>
  </engine>
</engine-list></engine-database>"""

TWO_MOTORS = ENG + "Y20 29 100 P 0.02 0.05 hpr\n0.2 30\n1.0 0\n"


def check_x10(motor):
    assert motor.designation == "X10"
    assert motor.manufacturer == "hpr"
    assert motor.diameter_m == pytest.approx(0.024, rel=1e-12)
    assert motor.length_m == pytest.approx(0.070, rel=1e-12)
    assert motor.propellant_mass_kg == pytest.approx(0.010, rel=1e-12)
    assert motor.total_mass_kg == pytest.approx(0.030, rel=1e-12)
    assert motor.total_impulse_ns == pytest.approx(9.0, rel=1e-12)
    assert motor.burn_time_s == pytest.approx(1.0, rel=1e-12)
    assert motor.delays_s == [3.0, 5.0]
    assert motor.impulse_class == "C"  # 5 to 10 N·s


def test_from_eng_reads_the_motor():
    motor = hpr.Motor.from_eng(ENG, delay_s=3.0)
    check_x10(motor)
    assert motor.delay_s == 3.0


def test_from_rse_reads_the_same_motor():
    motor = hpr.Motor.from_rse(RSE)
    check_x10(motor)
    assert motor.delay_s is None


def test_from_file_picks_the_reader_by_extension(tmp_path):
    eng = tmp_path / "x10.eng"
    eng.write_text(ENG)
    rse = tmp_path / "x10.rse"
    rse.write_text(RSE)
    check_x10(hpr.Motor.from_file(eng))
    check_x10(hpr.Motor.from_file(str(rse), delay_s=5.0))


def test_the_thrust_curve_is_two_read_only_float_arrays():
    time_s, thrust_n = hpr.Motor.from_eng(ENG).thrust_curve()
    assert time_s.dtype == numpy.float64 and thrust_n.dtype == numpy.float64
    assert time_s.tolist()[-3:] == [0.1, 0.9, 1.0]
    assert thrust_n.tolist()[-3:] == [12.0, 8.0, 0.0]
    with pytest.raises(ValueError):
        thrust_n[0] = 1.0
    # The area under the curve is the motor's impulse.
    assert numpy.trapezoid(thrust_n, time_s) == pytest.approx(9.0, rel=1e-12)


def test_with_delay_gives_a_new_motor():
    motor = hpr.Motor.from_eng(ENG)
    delayed = motor.with_delay(5.0)
    assert delayed.delay_s == 5.0 and motor.delay_s is None
    assert delayed.with_delay(None).delay_s is None


@pytest.mark.parametrize("delay_s", [-1.0, float("nan"), float("inf")])
def test_a_delay_must_be_finite_and_not_negative(delay_s):
    with pytest.raises(hpr.HprError, match="delay_s must be a finite number, zero or more"):
        hpr.Motor.from_eng(ENG, delay_s=delay_s)


def test_a_text_of_several_motors_is_refused_with_their_names():
    with pytest.raises(hpr.HprError, match=r"<text> holds 2 motors \(X10, Y20\)"):
        hpr.Motor.from_eng(TWO_MOTORS)


def test_bad_text_raises_hpr_error_with_the_line():
    with pytest.raises(hpr.HprError, match="line"):
        hpr.Motor.from_eng("X10 24 70 3-5 0.01 0.03 hpr\n0.1 twelve\n")
    with pytest.raises(hpr.HprError):
        hpr.Motor.from_rse("<engine-database>")


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(hpr.HprError, match="nothing.eng"):
        hpr.Motor.from_file(tmp_path / "nothing.eng")


def test_a_motor_cant_be_made_directly():
    with pytest.raises(TypeError):
        hpr.Motor()


def test_the_arguments_have_the_pages_names():
    motor = hpr.Motor.from_eng(text=ENG, delay_s=4.0)
    assert motor.delay_s == 4.0
    with pytest.raises(TypeError):
        hpr.Motor.from_eng(ENG, delay=4.0)


def x10_from_arrays(**extra):
    return hpr.Motor.from_thrust_curve(
        numpy.array([0.1, 0.9, 1.0]),
        [12.0, 8.0, 0.0],
        propellant_kg=0.01,
        dry_kg=0.02,
        diameter_m=0.024,
        length_m=0.070,
        **extra,
    )


def test_from_thrust_curve_makes_the_motor_its_file_makes():
    motor = x10_from_arrays(designation="X10", manufacturer="hpr", delay_s=3.0)
    from_file = hpr.Motor.from_eng(ENG, delay_s=3.0)
    assert (motor.designation, motor.manufacturer) == (from_file.designation, from_file.manufacturer)
    for name in ["diameter_m", "length_m", "propellant_mass_kg", "total_mass_kg"]:
        assert getattr(motor, name) == pytest.approx(getattr(from_file, name), rel=1e-12), name
    assert motor.total_impulse_ns == pytest.approx(9.0, rel=1e-12)
    assert motor.burn_time_s == 1.0
    assert motor.delay_s == 3.0
    assert motor.nozzle_exit_diameter_m is None
    times, thrusts = motor.thrust_curve()
    assert list(times) == [0.0, 0.1, 0.9, 1.0]  # the (0 s, 0 N) point put in front
    assert list(thrusts) == [0.0, 12.0, 8.0, 0.0]


def test_a_motor_from_arrays_flies_as_its_file_and_gains_with_a_nozzle_exit():
    from conftest import first_rocket

    site = hpr.Environment(32.99, -106.97, 1400.0)
    h54 = hpr.Motor.from_catalog("H54", delay_s=10.0)
    times, thrusts = h54.thrust_curve()
    dry_kg = h54.total_mass_kg - h54.propellant_mass_kg
    size = {"propellant_kg": h54.propellant_mass_kg, "dry_kg": dry_kg, "diameter_m": h54.diameter_m}
    apogees = []
    for exit_m in [None, 0.02]:
        motor = hpr.Motor.from_thrust_curve(
            times, thrusts, length_m=h54.length_m, delay_s=10.0, nozzle_exit_diameter_m=exit_m, **size
        )
        rocket = first_rocket()
        rocket.set_motor(motor)
        apogees.append(hpr.Flight(rocket, site, 1.8).apogee_m)
    rocket = first_rocket()
    assert apogees[0] == hpr.Flight(rocket, site, 1.8).apogee_m
    # At 1.4 km and above the exit gains over 15 kPa × 3.1 cm²: the flight climbs higher.
    assert apogees[1] > apogees[0] + 5.0


def test_from_thrust_curve_refuses_bad_arrays_and_says_why():
    with pytest.raises(hpr.HprError, match="as many thrusts as times, got 3 times and 2 thrusts"):
        hpr.Motor.from_thrust_curve(
            [0.1, 0.9, 1.0], [12.0, 8.0], propellant_kg=0.01, dry_kg=0.02, diameter_m=0.024, length_m=0.07
        )
    with pytest.raises(hpr.HprError, match="at most its casing's diameter, 0.024 m, got 0.03 m"):
        x10_from_arrays(nozzle_exit_diameter_m=0.03)
    with pytest.raises(hpr.HprError, match="dry_kg"):
        hpr.Motor.from_thrust_curve(
            [0.1, 1.0], [10.0, 0.0], propellant_kg=0.01, dry_kg=-0.1, diameter_m=0.024, length_m=0.07
        )
    with pytest.raises(TypeError):
        hpr.Motor.from_thrust_curve([0.1, 1.0], [10.0, 0.0], 0.01, 0.02, 0.024, 0.07)


def test_from_thrust_file_reads_an_eng_with_no_header_and_a_two_column_csv(tmp_path):
    bare = tmp_path / "bare.eng"
    bare.write_text("\ufeff0 0\n0.1 12\n0.9 8\n1.0 0\n")
    csv = tmp_path / "static_fire.csv"
    csv.write_text("time,thrust\n0.1,12\n0.9,8\n1.0,0\n")
    size = {"propellant_kg": 0.01, "dry_kg": 0.02, "diameter_m": 0.024, "length_m": 0.07}
    for path in [bare, csv]:
        motor = hpr.Motor.from_thrust_file(path, delay_s=3.0, **size)
        assert motor.total_impulse_ns == pytest.approx(9.0, rel=1e-12)
        assert motor.total_mass_kg == pytest.approx(0.03, rel=1e-12)
        assert motor.designation == path.stem
    assert hpr.Motor.from_thrust_file(csv, designation="X10", **size).designation == "X10"
    csv.write_text("time,thrust\n0.1,12\n0.9;8\nnot a point\n")
    with pytest.raises(hpr.HprError, match="line 3: expected a time and a thrust, found `0.9`"):
        hpr.Motor.from_thrust_file(csv, **size)


def test_rocketpys_motor_files_read_as_they_are_shared_data():
    from conftest import shared_data

    m1101 = shared_data("rocketpy/data/motors/cesaroni/Cesaroni_M1101.eng")
    with pytest.raises(hpr.HprError):
        hpr.Motor.from_file(m1101)  # no header: no masses to read
    motor = hpr.Motor.from_thrust_file(m1101, propellant_kg=3.0, dry_kg=2.0, diameter_m=0.075, length_m=0.757)
    assert motor.designation == "Cesaroni_M1101"
    assert motor.impulse_class == "M"
    keron = shared_data("rocketpy/data/motors/projeto-jupiter/keron_thrust_curve.csv")
    motor = hpr.Motor.from_thrust_file(keron, propellant_kg=2.0, dry_kg=1.0, diameter_m=0.075, length_m=0.6)
    times, thrusts = motor.thrust_curve()
    assert (times[1], thrusts[1]) == (0.022, 4.24)
