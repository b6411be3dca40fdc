"""hpr.DragTable: rows, RocketPy's CSV files, and the argument checks."""

import os

import pytest

import hpr
from conftest import shared_data



def test_a_table_interpolates_between_rows_and_holds_beyond():
    table = hpr.DragTable([(0.0, 0.4), (1.0, 0.6)])
    assert table.cd0(0.5) == pytest.approx(0.5, abs=1e-15)
    assert table.cd0(2.0) == 0.6
    assert not table.has_power_on
    assert table.reference_diameter_m is None


def test_the_power_on_curve_is_flown_while_thrusting():
    # The page's invented table: less drag while the motor burns.
    table = hpr.DragTable([(0.0, 0.5), (3.0, 0.5)], [(0.0, 0.45), (3.0, 0.45)])
    assert table.has_power_on
    assert table.cd0(0.6) == 0.5
    assert table.cd0(0.6, thrusting=True) == 0.45
    assert table.power_on == [(0.0, 0.45), (3.0, 0.45)]


def test_a_table_takes_a_numpy_array_and_a_reference_diameter():
    import numpy

    table = hpr.DragTable(numpy.array([[0.0, 0.3], [2.0, 0.5]]), reference_diameter_m=0.1)
    assert table.reference_diameter_m == 0.1
    assert table.power_off == [(0.0, 0.3), (2.0, 0.5)]


@pytest.mark.parametrize(
    "rows, message",
    [
        ([], "power_off"),
        ([(0.0, 0.5), (0.0, 0.6)], "power_off"),
        ([(0.0, -0.1)], "power_off"),
        ([(0.0, float("nan"))], "power_off"),
    ],
)
def test_bad_rows_raise_hpr_error_naming_the_curve(rows, message):
    with pytest.raises(hpr.HprError, match=message):
        hpr.DragTable(rows)


def test_rows_of_the_wrong_type_raise_type_error():
    with pytest.raises(TypeError, match="power_off must be rows of"):
        hpr.DragTable("0.0, 0.5")
    with pytest.raises(TypeError, match="power_on must be rows of"):
        hpr.DragTable([(0.0, 0.5)], [0.5])
    with pytest.raises(TypeError):
        hpr.DragTable([(0.0, 0.5, 0.7)])


def test_a_reference_diameter_must_be_positive():
    with pytest.raises(hpr.HprError, match="reference_diameter_m"):
        hpr.DragTable([(0.0, 0.5)], reference_diameter_m=0.0)


def test_a_negative_mach_is_refused():
    with pytest.raises(hpr.HprError, match="mach"):
        hpr.DragTable([(0.0, 0.5)]).cd0(-1.0)


def test_from_csv_reads_a_file_and_names_a_missing_one(tmp_path):
    off = tmp_path / "off.csv"
    off.write_text("mach,cd\n0.0,0.4\n1.0,0.6\n")
    on = tmp_path / "on.csv"
    on.write_text("0.0,0.35\n1.0,0.55\n")
    table = hpr.DragTable.from_csv(off, on, reference_diameter_m=0.127)
    assert table.cd0(1.0) == 0.6
    assert table.cd0(1.0, thrusting=True) == 0.55
    assert table.reference_diameter_m == 0.127
    missing = tmp_path / "missing.csv"
    with pytest.raises(hpr.HprError, match="missing.csv"):
        hpr.DragTable.from_csv(missing)


def test_from_csv_names_the_bad_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("0.0,0.4\n0.5,abc\n")
    with pytest.raises(hpr.HprError, match="bad.csv line 2"):
        hpr.DragTable.from_csv(str(bad))


def test_rocketpys_calisto_curves_shared_data():
    calisto = shared_data("rocketpy/data/rockets/calisto")
    table = hpr.DragTable.from_csv(calisto / "powerOffDragCurve.csv", calisto / "powerOnDragCurve.csv")
    assert table.has_power_on
    first_off = [float(x) for x in (calisto / "powerOffDragCurve.csv").read_text().split()[0].split(",")]
    assert table.cd0(first_off[0]) == first_off[1]
    assert os.path.exists(calisto / "powerOnDragCurve.csv")


def test_a_file_whose_mach_rows_repeat_or_go_back_is_refused_with_how_to_mend_it_or_read_in_any_order(tmp_path):
    path = tmp_path / "drag.csv"
    path.write_text("mach,cd\n0.0,0.50\n0.5,0.40\n0.5,0.44\n0.3,0.45\n0.9,0.60\n")
    with pytest.raises(hpr.HprError, match=r"line 4: mach must increase from row to row, got 0.5 after 0.5 on line 3; sort the rows"):
        hpr.DragTable.from_csv(path)
    table = hpr.DragTable.from_csv(path, any_order=True)
    # Sorted, the two rows at Mach 0.5 averaged into one.
    assert table.power_off == [(0.0, 0.5), (0.3, 0.45), (0.5, pytest.approx(0.42, rel=1e-12)), (0.9, 0.6)]
