"""The package itself: its import, version, error type and registry."""

import hpr


def test_the_version_is_cargos():
    # The wheel's version comes from Cargo (pyproject's dynamic version); both read 0.1.x today.
    assert hpr.__version__.count(".") == 2
    assert all(part.isdigit() for part in hpr.__version__.split("."))


def test_hpr_error_is_a_value_error():
    assert issubclass(hpr.HprError, ValueError)
    assert hpr.HprError.__module__ == "hpr"


def test_models_lists_the_registry():
    models = hpr.models()
    assert isinstance(models, list)
    for model in models:
        assert set(model) == {"kind", "name", "summary", "source", "parameters"}
        assert model["kind"] in {"atmosphere", "wind", "gravity", "drag", "recovery", "motor"}
        for parameter in model["parameters"]:
            assert set(parameter) == {"name", "unit", "default", "summary"}
    # Sorted by kind, in the order hpr-api declares the kinds, then by name.
    kinds = ["atmosphere", "wind", "gravity", "drag", "recovery", "motor"]
    keys = [(kinds.index(model["kind"]), model["name"]) for model in models]
    assert keys == sorted(keys)


def test_the_registry_holds_the_built_in_models():
    names = {(model["kind"], model["name"]) for model in hpr.models()}
    # The built-ins every binary links (hpr_models::link at the module's start-up).
    for expected in [
        ("atmosphere", "ussa1976"),
        ("wind", "constant"),
        ("wind", "power_law"),
        ("wind", "log_law"),
        ("wind", "layers"),
        ("gravity", "ellipsoidal"),
        ("gravity", "vertical"),
        ("gravity", "vertical_taylor"),
        ("drag", "table"),
        ("drag", "constant"),
        ("drag", "build_up"),
        ("recovery", "canopy"),
        ("recovery", "drag_area"),
        ("motor", "thrust_curve"),
    ]:
        assert expected in names
    # A Python function is no registered model: it can't be built from a file.
    assert not any(name.startswith("python") for _, name in names)


def test_materials_lists_the_built_in_materials():
    materials = hpr.materials()
    ids = {material["id"] for material in materials}
    # The page's rocket names these three.
    assert {"abs", "kraft_phenolic", "birch_plywood"} <= ids
    for material in materials:
        assert set(material) == {"id", "name", "kind", "density", "density_unit", "group", "source", "aliases"}
        assert material["kind"] in {"bulk", "surface", "line"}
        assert material["density"] > 0.0
    assert len(ids) == len(materials)
