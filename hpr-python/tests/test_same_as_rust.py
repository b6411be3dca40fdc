"""A flight made in Python and the same flight made in Rust are bit for bit the same: the
package's JSON record equals what the `hpr` command (the Rust builder and flight, built in
release as the wheel is) prints for it with `--json`.

scripts/python-tests.sh builds the command and names it in HPR_CLI; run by hand, the test
looks for target/release/hpr."""

import os
import pathlib
import subprocess

import pytest

import hpr
from conftest import REPOSITORY, first_rocket, shared_data

CALISTO = REPOSITORY / "validation" / "designs" / "rocketpy-calisto-tests-motor-at-minus-1.373.json"


def hpr_command():
    path = pathlib.Path(os.environ.get("HPR_CLI", REPOSITORY / "target" / "release" / "hpr"))
    if not path.is_file():
        pytest.skip(f"{path} is absent: build it with `cargo build --release -p hpr-cli` (python-tests.sh does)")
    return path


def rust_json(*arguments):
    result = subprocess.run([str(hpr_command()), "sim", *map(str, arguments), "--json"],
                            capture_output=True, text=True, check=True)
    return result.stdout.strip()


def test_the_first_flight_is_the_bundled_examples_bit_for_bit():
    # `hpr sim` with no file flies the bundled example, the page's first flight.
    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    flight = hpr.Flight(first_rocket(), site, 1.8, inclination_deg=85.0, heading_deg=270.0)
    assert flight.to_json() == rust_json()


def test_a_design_flown_from_its_json_is_the_same_bit_for_bit(tmp_path):
    rocket = first_rocket()
    design = tmp_path / "first.json"
    design.write_text(rocket.design_json())
    site = hpr.Environment(0.5, 10.0, 300.0, wind_speed_m_s=7.0, wind_from_deg=30.0, gravity="vertical_taylor")
    flight = hpr.Flight(rocket, site, 2.5, inclination_deg=80.0, heading_deg=45.0, interval_s=0.05)
    assert flight.to_json() == rust_json(
        design, "--latitude", 0.5, "--longitude", 10.0, "--elevation", 300.0, "--rail", 2.5,
        "--inclination", 80.0, "--heading", 45.0, "--wind", 7.0, "--wind-from", 30.0,
        "--gravity", "vertical_taylor", "--interval", 0.05,
    )


def test_calisto_with_rocketpys_drag_is_the_same_bit_for_bit_shared_data():
    curves = shared_data("rocketpy/data/rockets/calisto")
    off, on = curves / "powerOffDragCurve.csv", curves / "powerOnDragCurve.csv"
    calisto = hpr.Rocket.from_file(CALISTO, recovery=True)
    site = hpr.Environment(32.990254, -106.974998, 1400.0)
    table = hpr.DragTable.from_csv(off, on)
    flight = hpr.Flight(calisto, site, 5.2, inclination_deg=85.0, drag_table=table)
    assert flight.to_json() == rust_json(
        CALISTO, "--latitude", 32.990254, "--longitude", -106.974998, "--elevation", 1400.0, "--rail", 5.2,
        "--inclination", 85.0, "--drag-csv", off, "--drag-csv-on", on,
    )
