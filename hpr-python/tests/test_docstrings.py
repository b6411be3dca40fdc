"""Every class, method and attribute has a docstring, and each argument is explained in it
(help(hpr.Rocket.add_fins) shows what each length means and its unit)."""

import inspect

import pytest

import hpr

CLASSES = [hpr.Environment, hpr.DragTable, hpr.Motor, hpr.Rocket, hpr.Flight, hpr.FlightLog]


def public_members(cls):
    for name, member in vars(cls).items():
        if not name.startswith("_"):
            yield name, member


@pytest.mark.parametrize("cls", CLASSES, ids=lambda cls: cls.__name__)
def test_every_class_and_member_has_a_docstring(cls):
    assert cls.__doc__ and len(cls.__doc__) > 40
    for name, member in public_members(cls):
        assert inspect.getdoc(getattr(cls, name)), f"{cls.__name__}.{name} has no docstring"


def arguments(function):
    return [name for name in inspect.signature(function).parameters if name not in {"self", "cls"}]


@pytest.mark.parametrize("cls", CLASSES, ids=lambda cls: cls.__name__)
def test_each_argument_is_explained(cls):
    # A class made by calling it (not Motor, which is made by its from_* functions) explains the
    # constructor's arguments in its own docstring.
    callables = [(cls.__name__, cls, cls.__doc__)] if cls.__text_signature__ else []
    for name, member in public_members(cls):
        function = getattr(cls, name)
        if callable(function):
            callables.append((f"{cls.__name__}.{name}", function, inspect.getdoc(function)))
    for label, function, doc in callables:
        for argument in arguments(function):
            assert f"{argument}:" in doc, f"{label}'s docstring doesn't explain {argument}"


def test_the_functions_have_docstrings():
    for function in [hpr.models, hpr.materials, hpr.fit_drag]:
        assert inspect.getdoc(function)
    assert inspect.getdoc(hpr.HprError)
