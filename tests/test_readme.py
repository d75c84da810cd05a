"""The README's commands and its DSL tour stay true."""

import re
from pathlib import Path

import sympy as sp

import dynsym

README = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")


def _blocks():
    return re.findall(r"```(\w*)\n(.*?)```", README, flags=re.S)


def test_first_lines_are_the_two_commands():
    lang, body = _blocks()[0]
    commands = body.strip().splitlines()
    assert lang == "bash" and len(commands) == 2
    assert commands[0].startswith("pip install . && dynsym ")
    assert commands[1] == 'pip install ".[test]" && pytest'
    example = commands[0].split("dynsym derive ", 1)[1]
    assert (Path(__file__).resolve().parents[1] / example).is_file()


def test_the_dsl_tour_is_a_valid_model():
    tour = next(body for lang, body in _blocks() if "frame N" in body and not lang)
    results = dynsym.derive(dynsym.parse(tour))
    assert results["v"].frame == "B"
    assert [t.name for t in results[2].terms] == [
        "transport", "euler", "centripetal", "relative", "coriolis"]


def test_the_units_example_is_a_valid_model():
    example = next(body for lang, body in _blocks() if body.startswith("units US"))
    results = dynsym.derive(dynsym.parse(example))
    assert results["v"].unit == "ft/s"
    assert dict(results["v"].at)[dynsym.parse(example).generalized_coordinates[0]] == \
        sp.Rational(1, 2)
