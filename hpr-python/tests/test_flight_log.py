"""hpr.FlightLog, Flight.compare and hpr.fit_drag: a log read, a flight compared with it and the
drag scale that matches it (hpr_formats::flight_log, as `hpr compare DESIGN LOG --fit`)."""

import pytest

import hpr
from conftest import REPOSITORY, first_rocket, shared_data

FOOT_M = 0.3048


def calm_site():
    return hpr.Environment(32.99, -106.97, 1400.0)


def write_log(path, flight, scale_ft=True, every=3):
    """The flight's ascent as a log in feet, 1.5 s late (an altimeter started before ignition),
    with a glitch row and a row that is not numbers."""
    times, heights = flight["time_s"], flight["height_above_ground_m"]
    rows = ["# Time (s), Altitude (Ft-AGL), flags"]
    for i in range(0, len(times), every):
        if times[i] > flight.apogee_time_s:
            break
        rows.append(f"{times[i] + 1.5:.4f}, {(heights[i] - heights[0]) / FOOT_M:.3f}, b0")
        if i == 30:
            rows.append(f"{times[i] + 1.5 + 1e-4:.4f}, 99999, b1")
    rows.append("end, of, log")
    path.write_text("\n".join(rows) + "\n")
    return path


def test_a_log_reads_its_columns_and_units_and_drops_a_glitch(tmp_path):
    flight = hpr.Flight(first_rocket(), calm_site(), 1.8, interval_s=0.05)
    path = write_log(tmp_path / "raven.csv", flight)
    log = hpr.FlightLog.from_csv(path, "Time (s)", "Altitude (Ft-AGL)", "ft")
    assert log.glitches == 1
    assert len(log) == len(log.times_s) == len(log.altitudes_m)
    assert not log.altitudes_m.flags.writeable
    assert log.apogee_m == pytest.approx(flight.apogee_m, rel=1e-3)
    assert log.apogee_time_s == pytest.approx(flight.apogee_time_s + 1.5, abs=0.2)
    assert "samples" in repr(log)


def test_a_flight_compared_with_its_own_log_has_no_error(tmp_path):
    flight = hpr.Flight(first_rocket(), calm_site(), 1.8, interval_s=0.05)
    log = hpr.FlightLog.from_csv(write_log(tmp_path / "log.csv", flight), "Time (s)", "Altitude (Ft-AGL)", "ft")
    c = flight.compare(log)
    assert c["time_offset_s"] == pytest.approx(1.5, abs=0.01)
    assert abs(c["apogee_error_fraction"]) < 1e-3
    assert c["altitude_rms_m"] < 0.5
    assert c["samples"] > 10


def test_fit_drag_finds_the_drag_a_log_was_flown_with(tmp_path):
    # The log is a flight whose drag was 1.3 times hpr's own: the fit finds 1.3.
    rocket, site = first_rocket(), calm_site()
    own = hpr.Flight(rocket, site, 1.8, interval_s=0.05)
    heavier = hpr.Flight(rocket, site, 1.8, interval_s=0.05, drag=lambda mach, thrusting: 1.3 * rocket.cd0(mach, thrusting))
    assert heavier.apogee_m < own.apogee_m
    log = hpr.FlightLog.from_csv(write_log(tmp_path / "log.csv", heavier), "Time (s)", "Altitude (Ft-AGL)", "ft")
    fit = hpr.fit_drag(rocket, site, log, 1.8)
    # rocket.cd0 is at sea level's Reynolds number, the flight's own at the air's: within 2%.
    assert fit["scale"] == pytest.approx(1.3, rel=0.02)
    assert 0 < fit["scale_sd"] < 0.05
    assert fit["flights"] > 5
    assert fit["comparison"]["altitude_rms_m"] < own.compare(log)["altitude_rms_m"]


def test_a_log_without_its_column_says_which_it_found(tmp_path):
    path = tmp_path / "log.csv"
    path.write_text("t,alt\n0,0\n1,10\n")
    with pytest.raises(hpr.HprError, match="expected a column `time`"):
        hpr.FlightLog.from_csv(path)
    with pytest.raises(hpr.HprError, match="`m` or `ft`"):
        hpr.FlightLog.from_csv(path, "t", "alt", "yards")


def test_shared_data_bella_luis_log_is_compared_and_fitted():
    log_path = shared_data("rocketpy/data/rockets/EPFL_Bella_Lui/bella_lui_flight_data_filtered.csv")
    rocket = hpr.Rocket.from_file(REPOSITORY / "validation" / "real-flights" / "bella-lui.hpr")
    site = hpr.Environment(47.213476, 9.003336, 407.0)
    log = hpr.FlightLog.from_csv(log_path, "time aprox (s)", "z (m)", "m")
    flight = hpr.Flight(rocket, site, 4.2, inclination_deg=89.0, heading_deg=45.0, interval_s=0.05)
    c = flight.compare(log)
    assert log.apogee_m == pytest.approx(458.97, abs=0.01)
    assert abs(c["apogee_error_fraction"]) < 0.05
    fit = hpr.fit_drag(rocket, site, log, 4.2, inclination_deg=89.0, heading_deg=45.0)
    # In the standard atmosphere, as in the day's air (the real-flights report: 1.004), hpr's
    # own drag is what the log wants, to a few percent.
    assert fit["scale"] == pytest.approx(1.0, abs=0.05)
    assert fit["comparison"]["altitude_rms_m"] <= c["altitude_rms_m"] + 1e-9


def test_fit_drag_with_mach_finds_a_drag_that_grows_with_the_mach_number(tmp_path):
    # The log's drag was hpr's own times 0.9 + 0.5 M: the fit finds both numbers.
    rocket, site = first_rocket(), calm_site()
    truth = hpr.Flight(
        rocket, site, 1.8, interval_s=0.05, drag=lambda mach, thrusting: (0.9 + 0.5 * mach) * rocket.cd0(mach, thrusting)
    )
    log = hpr.FlightLog.from_csv(write_log(tmp_path / "log.csv", truth), "Time (s)", "Altitude (Ft-AGL)", "ft")
    fit = hpr.fit_drag(rocket, site, log, 1.8, mach=True)
    # rocket.cd0 is at sea level's Reynolds number, the flight's own at the air's: a little off.
    at_zero = fit["scale"] - fit["slope_per_mach"] * fit["reference_mach"]
    assert at_zero == pytest.approx(0.9, abs=0.03)
    assert fit["slope_per_mach"] == pytest.approx(0.5, abs=0.1)
    assert 0 < fit["scale_sd"] < 0.05 and 0 < fit["slope_sd"] < 0.2
    assert abs(fit["correlation"]) < 1e-6  # given where the scale is best known
    low, high = fit["mach_range"]
    assert low < 0.05 and high == pytest.approx(truth.max_mach, rel=0.05)
    plain = hpr.fit_drag(rocket, site, log, 1.8)
    assert fit["comparison"]["altitude_rms_m"] < plain["comparison"]["altitude_rms_m"]
