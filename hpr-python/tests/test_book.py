"""The book's Python examples (docs/src/python.md includes them from tests/book/), run as the
page runs them and held to what our code printed when they were recorded (tests/book/*.out).

Each chain is one session: the scripts run one after the other in one namespace, as the page's
"continuing from above" reads. To record the outputs again after a deliberate change, run
pytest with HPR_BLESS=1 and review the diff of the .out files.
"""

import contextlib
import io
import pathlib

import pytest

from conftest import bless

BOOK = pathlib.Path(__file__).resolve().parent / "book"
REPOSITORY = pathlib.Path(__file__).resolve().parents[2]

CHAINS = {
    # A first flight, then The recording and Drag, wind and air of your own, which continue from it.
    "first_flight": ["first_flight", "recording", "drag_and_wind", "atmosphere_function"],
    # A design from a file, then RocketPy's example flown with a drag table.
    "calisto": ["calisto_from_file", "calisto_drag_table"],
    # When something is wrong.
    "something_wrong": ["something_wrong"],
    # Stages: a sustainer on a booster, each body to its own landing.
    "stages": ["stages"],
}


def run_chain(scripts):
    """Runs each script in one shared namespace; returns what each printed."""
    namespace = {"__name__": "__book__"}
    printed = []
    for script in scripts:
        source = (BOOK / f"{script}.py").read_text()
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(source, str(BOOK / f"{script}.py"), "exec"), namespace)
        printed.append(out.getvalue())
    return printed


@pytest.mark.parametrize("chain", sorted(CHAINS))
def test_the_books_examples_print_what_they_printed(chain, monkeypatch):
    # The examples read the repository's files by paths from its root, as the page says to run them.
    monkeypatch.chdir(REPOSITORY)
    scripts = CHAINS[chain]
    printed = run_chain(scripts)
    for script, text in zip(scripts, printed):
        expected_path = BOOK / f"{script}.out"
        if bless():
            expected_path.write_text(text)
        assert text == expected_path.read_text(), f"{script}.py printed something else"
