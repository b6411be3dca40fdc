"""What the package's tests share: the page's first rocket and its site, built as the page builds
them (A first flight); where the team's shared data is, and when recorded outputs are rewritten."""

import os
import pathlib

import pytest

import hpr

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
# The third-party files some tests read: $HPR_SHARED_DATA, else shared/data beside the repository.
SHARED_DATA = pathlib.Path(os.environ.get("HPR_SHARED_DATA") or REPOSITORY.parent / "shared" / "data")
SKIPPED_FOR_SHARED_DATA = "(the shared data)"


def shared_data(relative):
    """`relative` inside the shared data, or the test skipped saying that it is not there."""
    path = SHARED_DATA / relative
    if not path.exists():
        pytest.skip(f"{path} is not there {SKIPPED_FOR_SHARED_DATA}")
    return path


def bless():
    """Whether the tests rewrite their recorded outputs (HPR_BLESS set) rather than compare."""
    return "HPR_BLESS" in os.environ


def pytest_runtest_logreport(report):
    """A test skipped for want of the shared data is logged where HPR_SKIP_LOG says, as the Rust
    tests log theirs, so scripts/test.sh can count them."""
    log = os.environ.get("HPR_SKIP_LOG")
    if log and report.skipped and SKIPPED_FOR_SHARED_DATA in str(report.longrepr):
        with open(log, "a", encoding="utf-8") as file:
            file.write(f"{report.nodeid}: {report.longrepr[2] if isinstance(report.longrepr, tuple) else report.longrepr}\n")


def first_rocket(**mass_options):
    """The page's 54 mm rocket; `mass_options` change its recovery bay's add_mass arguments."""
    rocket = hpr.Rocket("My 54 mm rocket", 0.0563)
    rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
    rocket.add_fins(
        3,
        root_chord_m=0.1,
        tip_chord_m=0.04,
        span_m=0.045,
        sweep_m=0.05,
        thickness_m=0.003175,
        material="birch_plywood",
        cross_section="rounded",
    )
    bay = {"position": "top", "offset_m": 0.07, "name": "recovery bay"}
    bay.update(mass_options)
    rocket.add_mass(0.2, **bay)
    rocket.set_motor(hpr.Motor.from_catalog("H54", delay_s=10.0))
    rocket.add_parachute("parachute", diameter_m=0.9, trigger="motor_delay")
    return rocket


@pytest.fixture
def rocket():
    return first_rocket()


@pytest.fixture
def site():
    return hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)


@pytest.fixture(scope="module")
def first_flight():
    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    return hpr.Flight(first_rocket(), site, 1.8, inclination_deg=85.0, heading_deg=270.0)
