"""hpr.MonteCarlo: the spec's Monte Carlo section, its arguments and its failures."""

import math

import numpy
import pytest

import hpr
from conftest import first_rocket

EVERY_INPUT = dict(
    mass_sd_fraction=0.02,
    cg_sd_m=0.01,
    drag_sd_fraction=0.05,
    impulse_sd_fraction=0.03,
    burn_time_sd_fraction=0.03,
    delay_sd_s=0.5,
    wind_sd_fraction=0.25,
    wind_from_sd_deg=15.0,
    inclination_sd_deg=1.0,
    heading_sd_deg=5.0,
    deployment_lag_sd_s=0.2,
    ignition_delay_sd_s=0.3,
)


@pytest.fixture(scope="module")
def run():
    windy = hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=4.0, wind_from_deg=270.0)
    return hpr.MonteCarlo(first_rocket(), windy, 1.5, runs=24, seed=2026, **EVERY_INPUT)


def test_a_run_reads_as_a_dictionary_of_arrays(run):
    assert (run.runs, run.seed, run.flown + run.failed) == (24, 2026, 24)
    assert run.columns[0] == "flight"
    assert run.columns[-3:] == ["outcome", "failed_at", "reason"]
    for name in ("motor_1_impulse_scale", "drag_scale", "apogee_m", "landing_distance_m", "max_mach"):
        assert name in run.columns
        column = run[name]
        assert column.dtype == numpy.float64 and column.shape == (24,)
        assert not column.flags.writeable
    assert (run["outcome"] == "flown").sum() == run.flown
    assert numpy.nanstd(run["apogee_m"]) > 0.0
    assert run.dispersion == EVERY_INPUT
    assert run.nominal["apogee_m"] > 0.0
    with pytest.raises(KeyError, match="no column `apogee`"):
        run["apogee"]


def test_the_run_is_repeatable_and_its_csv_records_the_seed(run):
    again = hpr.MonteCarlo(
        first_rocket(), hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=4.0, wind_from_deg=270.0), 1.5,
        runs=24, seed=2026, **EVERY_INPUT,
    )
    assert again.to_csv() == run.to_csv()
    header = run.to_csv().splitlines()
    assert header[0].startswith(f"# hpr {hpr.__version__} monte carlo: seed 2026, runs 24")
    assert header[2].split(",") == run.columns


def test_the_spread_and_ellipses_agree_with_numpy(run):
    apogee = run["apogee_m"]
    spread = run.apogee_spread
    assert math.isclose(spread["mean"], numpy.nanmean(apogee), rel_tol=1e-12)
    assert math.isclose(spread["p95"], numpy.nanpercentile(apogee, 95), rel_tol=1e-12)
    ellipses = run.landing_ellipses
    assert math.isclose(ellipses["confidence_95"]["center_east_m"], numpy.nanmean(run["landing_east_m"]), rel_tol=1e-9)
    assert ellipses["prediction_95"]["semi_major_m"] > ellipses["confidence_95"]["semi_major_m"]


def test_failed_flights_are_kept_and_grouped():
    windy = hpr.Environment(0.0, 0.0, 0.0)
    run = hpr.MonteCarlo(first_rocket(), windy, 1.5, runs=12, seed=5, mass_sd_fraction=1.5)
    assert run.failed > 0 and run.flown + run.failed == 12
    group = run.failures[0]
    assert group["at"] == "inputs"
    assert group["reason"].startswith("the drawn mass without motors is zero or below")
    assert len(run.failures) == 1 and group["count"] == run.failed
    failed = run["outcome"] == "failed"
    assert numpy.isnan(run["apogee_m"][failed]).all()
    assert run["failed_at"][group["first_index"]] == "inputs"


def test_bad_arguments_are_named():
    site = hpr.Environment(0.0, 0.0, 0.0)
    with pytest.raises(hpr.HprError, match="^wind_sd_fraction must be a finite standard deviation"):
        hpr.MonteCarlo(first_rocket(), site, 1.5, runs=2, wind_sd_fraction=-1.0)
    with pytest.raises(hpr.HprError, match="^a run takes 1 to 100000 flights, got 0"):
        hpr.MonteCarlo(first_rocket(), site, 1.5, runs=0)
    table = hpr.DragTable([(0.0, 0.5), (3.0, 0.5)])
    with pytest.raises(hpr.HprError, match="not both"):
        hpr.MonteCarlo(first_rocket(), site, 1.5, runs=2, drag_table=table, drag=lambda m, t: 0.5)


def test_a_drag_functions_exception_stops_the_run_unchanged():
    def refuses(mach, thrusting):
        if mach > 0.3:
            raise LookupError("no drag measured past Mach 0.3")
        return 0.5

    site = hpr.Environment(0.0, 0.0, 0.0)
    with pytest.raises(LookupError, match="no drag measured past Mach 0.3"):
        hpr.MonteCarlo(first_rocket(), site, 1.5, runs=4, drag=refuses, drag_sd_fraction=0.05)


def test_a_drag_function_flies_every_flight_as_its_table_does():
    site = hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=3.0, wind_from_deg=200.0)
    common = dict(runs=6, seed=1, drag_sd_fraction=0.05, impulse_sd_fraction=0.03)
    function = hpr.MonteCarlo(first_rocket(), site, 1.5, drag=lambda mach, thrusting: 0.5, **common)
    table = hpr.MonteCarlo(first_rocket(), site, 1.5, drag_table=hpr.DragTable([(0.0, 0.5), (3.0, 0.5)]), **common)
    assert numpy.array_equal(function["apogee_m"], table["apogee_m"])


def test_a_run_is_hpr_mcs_bit_for_bit(tmp_path):
    """The spec's run of the level-1 design, every input scattered, from Python and from
    `hpr mc --export`: the same CSV, byte for byte (both built in release)."""
    import os
    import pathlib
    import subprocess

    from conftest import REPOSITORY

    command = pathlib.Path(os.environ.get("HPR_CLI", REPOSITORY / "target" / "release" / "hpr"))
    if not command.is_file():
        pytest.skip(f"{command} is absent: build it with `cargo build --release -p hpr-cli` (python-tests.sh does)")
    design = REPOSITORY / "validation" / "fixtures" / "ork" / "guides" / "level-1.ork"
    level_1 = hpr.Rocket.from_file(str(design), recovery=True)
    windy = hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=4.0, wind_from_deg=270.0)
    run = hpr.MonteCarlo(level_1, windy, 1.5, runs=40, seed=2026, **EVERY_INPUT)
    exported = tmp_path / "run.csv"
    flags = {
        "--mass-sd": "mass_sd_fraction", "--cg-sd": "cg_sd_m", "--drag-sd": "drag_sd_fraction",
        "--impulse-sd": "impulse_sd_fraction", "--burn-time-sd": "burn_time_sd_fraction",
        "--delay-sd": "delay_sd_s", "--wind-sd": "wind_sd_fraction", "--wind-from-sd": "wind_from_sd_deg",
        "--inclination-sd": "inclination_sd_deg", "--heading-sd": "heading_sd_deg",
        "--deployment-lag-sd": "deployment_lag_sd_s", "--ignition-delay-sd": "ignition_delay_sd_s",
    }
    arguments = [str(command), "mc", str(design), "--runs", "40", "--seed", "2026", "--wind", "4",
                 "--wind-from", "270", "--export", str(exported)]
    for flag, name in flags.items():
        arguments += [flag, str(EVERY_INPUT[name])]
    subprocess.run(arguments, check=True, capture_output=True)
    assert run.flown == 40
    assert exported.read_text() == run.to_csv()


def test_sensitivity_names_each_scattered_input_and_its_share():
    windy = hpr.Environment(0.0, 0.0, 0.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    run = hpr.MonteCarlo(
        first_rocket(), windy, 1.5, runs=60, seed=3,
        impulse_sd_fraction=0.03, drag_sd_fraction=0.05, wind_sd_fraction=0.2,
    )
    table = run.sensitivity()
    assert table["flights"] == 60
    assert table["inputs"] == ["drag_scale", "motor_1_impulse_scale", "wind_speed_scale"]
    outcomes = {o["outcome"]: o for o in table["outcomes"]}
    assert list(outcomes) == [
        "apogee_m", "max_speed_m_s", "rail_exit_speed_m_s",
        "landing_east_m", "landing_north_m", "landing_distance_m",
    ]
    apogee = outcomes["apogee_m"]
    slopes = {e["input"]: e for e in apogee["inputs"]}
    # More impulse, higher; more drag, lower; the slope is the least-squares one of the arrays.
    assert slopes["motor_1_impulse_scale"]["coefficient"] > 0 > slopes["drag_scale"]["coefficient"]
    x = numpy.column_stack([numpy.ones(60)] + [run[name] for name in table["inputs"]])
    fitted, *_ = numpy.linalg.lstsq(x, run["apogee_m"], rcond=None)
    for k, name in enumerate(table["inputs"]):
        assert slopes[name]["coefficient"] == pytest.approx(fitted[k + 1], rel=1e-9)
    shares = sum(e["variance_share"] for e in apogee["inputs"]) + apogee["unexplained_share"]
    assert shares == pytest.approx(1.0, abs=0.2)
    assert outcomes["landing_distance_m"]["inputs"][0]["input"] == "wind_speed_scale"
