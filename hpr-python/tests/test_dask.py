"""hpr.dask: a Monte Carlo run flown as Dask tasks on two worker processes, the same bytes as one
machine's; and the slices it is made of, flown and joined without Dask."""

import pytest
from dask.distributed import Client, LocalCluster

import hpr
import hpr.dask
from conftest import first_rocket

WINDY = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
SCATTER = dict(
    mass_sd_fraction=0.8,  # wide enough to draw masses below zero: failed flights travel too
    drag_sd_fraction=0.05,
    impulse_sd_fraction=0.03,
    wind_sd_fraction=0.25,
    wind_from_sd_deg=15.0,
    inclination_sd_deg=1.0,
    deployment_lag_sd_s=0.2,
)


def test_slices_flown_apart_join_into_the_run_bit_for_bit():
    rocket = first_rocket()
    whole = hpr.MonteCarlo(rocket, WINDY, 1.5, runs=12, seed=7, **SCATTER)
    assert whole.failed > 0 and whole.flown > 0
    slices = [
        hpr.MonteCarlo(rocket, WINDY, 1.5, runs=12, seed=7, flights=bounds, **SCATTER).flights_json()
        for bounds in [(8, 12), (0, 5), (5, 8)]
    ]
    nominal = hpr.MonteCarlo(rocket, WINDY, 1.5, runs=12, seed=7, flights=(0, 0), **SCATTER)
    assert nominal.columns == whole.columns
    assert nominal.join(slices).to_csv() == whole.to_csv()
    with pytest.raises(hpr.HprError, match="each of the run's 12 flights once"):
        nominal.join(slices[:2])
    other = hpr.MonteCarlo(rocket, WINDY, 1.5, runs=12, seed=8, flights=(5, 8), **SCATTER).flights_json()
    with pytest.raises(hpr.HprError, match="slices of one run must share seed, runs and deviations"):
        nominal.join(slices[:2] + [other])


def test_a_run_on_two_dask_worker_processes_is_one_machines_byte_for_byte():
    rocket = first_rocket()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            run = hpr.dask.monte_carlo(client, rocket, WINDY, 1.5, runs=40, seed=2026, chunk=7, **SCATTER)
            # Each slice ran on a worker, which are other processes than this one.
            pids = set(client.run(lambda: __import__("os").getpid()).values())
    one_machine = hpr.MonteCarlo(rocket, WINDY, 1.5, runs=40, seed=2026, **SCATTER)
    assert run.to_csv() == one_machine.to_csv()
    assert (run.runs, run.flown + run.failed) == (40, 40)
    assert len(pids) == 2 and __import__("os").getpid() not in pids


def test_bad_arguments_are_refused_before_any_task_is_sent():
    class NoClient:
        def scatter(self, *args, **kwargs):
            raise AssertionError("nothing should be sent")

    with pytest.raises(ValueError, match="chunk is how many flights a task flies, 1 or more, got 0"):
        hpr.dask.monte_carlo(NoClient(), first_rocket(), WINDY, 1.5, runs=10, chunk=0)
    with pytest.raises(hpr.HprError, match="wind_sd_fraction must be a finite standard deviation"):
        hpr.dask.monte_carlo(NoClient(), first_rocket(), WINDY, 1.5, runs=10, wind_sd_fraction=-1.0)
