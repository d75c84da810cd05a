"""Unit text, conversion factors and the names of dimensions, checked against pint."""

from __future__ import annotations

import pytest
import sympy as sp

from dynsym.units.registry import (FORCE, LENGTH, MASS, NUMBER, SYSTEMS, TIME, dimension_of_unit,
                                   dimension_text, factor, is_unit, registry, unit_text)
from tests.imports import derive_imports

UNITS = ["m", "ft", "inch", "mm", "kg", "slug", "lb", "N", "lbf", "N*m", "lbf*ft", "ft/s^2",
         "rpm", "deg", "rad/s", "kg*m^2", "lbf*s/ft", "N*s^2/m^2", "1/s", "km/h", "psi"]


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("text", UNITS)
def test_factors_agree_with_pint(text, system):
    length, mass, time = SYSTEMS[system]
    dimension = dimension_of_unit(text)
    target = "*".join(f"{n}**{dimension[b]}" for n, b in
                      zip((length, mass, time), ("[length]", "[mass]", "[time]"))
                      if dimension[b]) or "radian"
    expected = registry().Quantity(1, text.replace("^", "**")).to(target).magnitude
    assert float(factor(text, system)) == pytest.approx(expected, rel=1e-13)


def test_common_factors_are_exact():
    assert factor("ft") == sp.Rational(381, 1250)
    assert factor("inch", "US") == sp.Rational(1, 12)
    assert factor("deg") == sp.pi / 180 and factor("rpm") == sp.pi / 30
    assert factor("m", "US") == sp.Rational(1250, 381)
    assert factor("lbf", "US") == 1 and factor("lbf", "IPS") == 1


def test_the_systems_are_coherent():
    """A force unit is the mass unit times the length unit per second squared."""
    for system, (length, mass, time) in SYSTEMS.items():
        force = "N" if system == "SI" else "lbf"
        assert factor(f"{force}/({mass}*{length}/{time}^2)", system) == 1


@pytest.mark.parametrize("dimension, si, us", [
    (NUMBER, "a number (1)", "a number (1)"),
    (FORCE / LENGTH, "a stiffness (N/m)", "a stiffness (lbf/ft)"),
    (FORCE * LENGTH, "a moment or an energy (N*m)", "a moment or an energy (lbf*ft)"),
    (MASS * LENGTH ** 2, "a moment of inertia (kg*m^2)", "a moment of inertia (slug*ft^2)"),
    (LENGTH ** 3 / TIME, "m^3/s", "ft^3/s"),
    (MASS ** 0.5, "kg^(1/2)", "slug^(1/2)"),
])
def test_dimensions_are_named(dimension, si, us):
    assert (dimension_text(dimension), dimension_text(dimension, "US")) == (si, us)


def test_unit_text_reads_back_as_the_same_dimension():
    for text in UNITS:
        dimension = dimension_of_unit(text)
        for system in SYSTEMS:
            assert dimension_of_unit(unit_text(dimension, system)) == dimension


def test_names_are_checked():
    assert is_unit("slug") and is_unit("in") and is_unit("rad")
    assert not is_unit("mm2") and not is_unit("furlongs_per_fortnight")


def test_a_file_without_units_never_imports_pint(tmp_path):
    """pint's import (about 0.2 s) is paid only where a unit is read: every command on a
    file without units starts without it."""
    path = tmp_path / "slider.dyn"
    path.write_text("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                    "particle P, mass 2\neom kane\n", encoding="utf-8")
    assert not derive_imports(path, "pint")
    with_units = tmp_path / "units.dyn"
    with_units.write_text("constants m = 2 [kg]\n" + path.read_text().replace("mass 2",
                                                                               "mass m"))
    assert derive_imports(with_units, "pint")


def test_dimensions_are_plain_values_equal_to_pints():
    for text in UNITS:
        assert dict(dimension_of_unit(text)) == {
            name: power for name, power in dict(registry().parse_units(
                text.replace("^", "**")).dimensionality).items() if power}


def test_exponents_of_any_number_type_are_one_dimension():
    """A derivative's order is a sympy Integer and a square root's power a float: the
    dimensions they make are equal, and equal keys of a Counter."""
    from collections import Counter

    velocity = LENGTH / TIME ** sp.Integer(1)
    drag = MASS / LENGTH * (velocity ** 2) ** 0.5 * velocity
    assert drag == FORCE and hash(drag) == hash(FORCE)
    assert Counter([drag, FORCE]) == Counter({FORCE: 2})


def _fresh_registry(monkeypatch, folder):
    monkeypatch.setenv("DYNSYM_CACHE", str(folder))
    registry.cache_clear()
    try:
        return registry()
    finally:
        registry.cache_clear()


def test_the_parsed_definitions_are_kept_in_the_cache_folder(tmp_path, monkeypatch):
    """Built once from pint's files, the registry's definitions are kept in the cache's
    units/ folder and read from there next time (0.01 CPU s instead of 0.25)."""
    first = _fresh_registry(monkeypatch, tmp_path / "cache")
    kept = sorted(p.suffix for p in (tmp_path / "cache" / "units").iterdir())
    assert ".pickle" in kept
    again = _fresh_registry(monkeypatch, tmp_path / "cache")
    assert str(again.parse_units("lbf")) == str(first.parse_units("lbf")) == "force_pound"


def test_damaged_kept_definitions_are_rebuilt_and_an_unusable_folder_is_done_without(
        tmp_path, monkeypatch, capsys):
    _fresh_registry(monkeypatch, tmp_path / "cache")
    for kept in (tmp_path / "cache" / "units").glob("*.pickle"):
        kept.write_bytes(b"damaged")
    assert str(_fresh_registry(monkeypatch, tmp_path / "cache").parse_units("slug")) == "slug"
    assert not any(p.read_bytes() == b"damaged" for p in (tmp_path / "cache").rglob("*.pickle"))
    blocked = tmp_path / "a file"
    blocked.write_text("not a folder")
    assert str(_fresh_registry(monkeypatch, blocked).parse_units("N")) == "newton"
    assert capsys.readouterr().err == ""         # no warning: the definitions are only faster kept
