"""A Monte Carlo run flown on a Dask cluster: one task a slice, joined into the run one machine flies.

Needs ``dask.distributed`` (``pip install hpr-sim[dask]``). Flight ``i`` of a run draws from
its own random stream, so a slice flown on any worker holds the same flights, bit for bit, as
the same flights of the whole run on one machine; the slices come back as their
``MonteCarlo.flights_json()`` text (every number as its bits) and join into a run whose
``to_csv()`` is one machine's byte for byte.

The rocket and the environment travel to the workers pickled (by their JSON forms). A drag or
wind function of your own travels as Python pickles it, and must give the same answer for the
same arguments on every worker.
"""

from __future__ import annotations

from typing import Any

import hpr


def _fly_slice(
    rocket: hpr.Rocket,
    environment: hpr.Environment,
    rail_length_m: float,
    start: int,
    stop: int,
    options: dict[str, Any],
) -> str:
    """One task: flights ``start`` to ``stop - 1`` of the run, as ``flights_json()`` text."""
    run = hpr.MonteCarlo(rocket, environment, rail_length_m, flights=(start, stop), **options)
    return run.flights_json()


def monte_carlo(
    client: Any,
    rocket: hpr.Rocket,
    environment: hpr.Environment,
    rail_length_m: float,
    runs: int = 100,
    seed: int = 0,
    chunk: int = 1000,
    **options: Any,
) -> hpr.MonteCarlo:
    """Flies ``hpr.MonteCarlo(rocket, environment, rail_length_m, runs=runs, seed=seed,
    **options)`` on the workers of ``client`` (a ``dask.distributed.Client``): one task for
    each ``chunk`` flights, each flying its slice on its worker's cores. Returns the joined
    run, the same bit for bit as one machine's (its ``to_csv()`` identical).

    ``options`` are ``MonteCarlo``'s other arguments by name: the standard deviations
    (``impulse_sd_fraction=0.03``, ...), ``inclination_deg``, ``heading_deg``, ``drag_table``
    and ``drag``.

    Raises:
        HprError: what ``MonteCarlo`` raises for these arguments (checked here first, by
            flying the nominal flight, before any task is sent), or a slice that doesn't join.
        ValueError: a ``chunk`` below 1.
    """
    if chunk < 1:
        raise ValueError(f"chunk is how many flights a task flies, 1 or more, got {chunk}")
    if "flights" in options:
        raise ValueError("hpr.dask.monte_carlo flies the whole run; give no flights=")
    # The nominal flight only, here: it checks every argument and is what the slices join onto.
    base = hpr.MonteCarlo(rocket, environment, rail_length_m, runs=runs, seed=seed, flights=(0, 0), **options)
    task_options = dict(options, runs=runs, seed=seed)
    [rocket_data, environment_data] = client.scatter([rocket, environment], broadcast=True)
    futures = [
        client.submit(
            _fly_slice, rocket_data, environment_data, rail_length_m, start, min(start + chunk, runs),
            task_options, pure=False,
        )
        for start in range(0, runs, chunk)
    ]
    slices = client.gather(futures)
    return base.join(slices)
