"""The `hpr` command's Parquet exports read back with pyarrow (an independent reader, pinned for
the tests): a flight's every column equals, bit for bit, the same flight's JSON record read by
`Flight.from_json`, and a Monte Carlo run's every column equals its CSV export's."""

import csv
import math
import os
import pathlib
import subprocess

import pytest

import hpr
from conftest import REPOSITORY


def hpr_command():
    path = pathlib.Path(os.environ.get("HPR_CLI", REPOSITORY / "target" / "release" / "hpr"))
    if not path.is_file():
        pytest.skip(f"{path} is absent: build it with `cargo build --release -p hpr-cli` (python-tests.sh does)")
    return path


def run(*arguments):
    return subprocess.run([str(hpr_command()), *map(str, arguments)], capture_output=True, text=True, check=True)


def same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


def test_a_flights_parquet_export_holds_its_every_column(tmp_path):
    import pyarrow.parquet

    exported = tmp_path / "flight.parquet"
    run("sim", "--export", exported)
    flight = hpr.Flight.from_json(run("sim", "--json").stdout)
    table = pyarrow.parquet.read_table(exported)
    assert table.column_names == flight.columns
    assert table.num_rows == len(flight["time_s"])
    for name in flight.columns:
        read = table.column(name).to_pylist()
        assert all(same(a, b) for a, b in zip(read, flight[name].tolist(), strict=True)), name


def test_a_runs_parquet_export_holds_its_csvs_columns(tmp_path):
    import pyarrow.parquet

    flags = ["mc", "--runs", "6", "--seed", "7", "--mass-sd", "0.05", "--wind", "3", "--wind-from", "90"]
    run(*flags, "--export", tmp_path / "run.parquet")
    run(*flags, "--export", tmp_path / "run.csv")
    table = pyarrow.parquet.read_table(tmp_path / "run.parquet")
    with open(tmp_path / "run.csv", newline="") as file:
        rows = list(csv.DictReader(line for line in file if not line.startswith("#")))
    assert table.column_names == list(rows[0].keys())
    assert table.num_rows == len(rows) == 6
    for name in table.column_names:
        for read, written in zip(table.column(name).to_pylist(), (row[name] for row in rows), strict=True):
            if isinstance(read, str) or read is None:
                assert (read or "") == written, name
            else:
                assert same(read, float(written)), name
