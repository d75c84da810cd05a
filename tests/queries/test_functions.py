"""The DSL's function table (dynsym.queries.functions): results users find unexpected."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

import dynsym
from dynsym.errors import DynsymError

from ..models import pendulum

PENDULUM = pendulum("m > 0, g = 9.81, l > 0", "instant up: theta = pi/2, theta' = 0\n"
                   "instant down: theta = -pi/2, theta' = 0\n")


def test_frequency_about_an_unstable_equilibrium_says_so_with_its_growth_rate():
    with pytest.raises(DynsymError) as caught:
        dynsym.derive(dynsym.parse(PENDULUM + "find p = frequency(up)\n"))
    message = caught.value.diagnostics[0].render()
    assert ":12:10: error: the operating point is an unstable equilibrium" in message
    assert "w^2 = -9.81/l is negative" in message
    rate = sp.sympify(message.split("rate s = ")[1].split(" (")[0])
    assert float(rate.subs("l", 0.7)) == pytest.approx((9.81 / 0.7) ** 0.5)   # s^2 = g/l


def test_natural_frequencies_about_an_unstable_equilibrium_name_the_unstable_modes():
    """natural_frequencies(S) listed an imaginary frequency without a word: each unstable
    mode (w^2 < 0) is named with its w^2 and its growth rate s (exp(s t)), in the text and
    the JSON, the rate read back equal to sqrt(g/l); a stable mode gets no such step."""
    import json

    from dynsym.output.formats import FORMATS
    source = PENDULUM + "find w = natural_frequencies(up)\nfind v = natural_frequencies(down)\n"
    results = dynsym.derive(dynsym.parse(source))
    out = FORMATS["text"](results)
    block = out.split("[1] w = natural_frequencies(up)\n")[1].split("\n\n")[0].splitlines()
    assert block[1].startswith("    mode 1 is unstable: its squared frequency is negative")
    assert block[2].split() == ["squared", "frequency", "(w_1^2)", "-9.81/l"]
    rate = sp.sympify(block[3].removeprefix("      = "))
    assert float(rate.subs("l", 0.7)) == pytest.approx((9.81 / 0.7) ** 0.5)
    (step,) = json.loads(FORMATS["json"](results))["finds"][0]["steps"]
    assert float(sp.sympify(step["result"]).subs("l", 0.7)) == pytest.approx((9.81 / 0.7) ** 0.5)
    assert results["w"].steps and not results["v"].steps
    assert "unstable" not in out.split("[2]")[1]


def test_frequency_about_a_stable_equilibrium_is_its_root():
    found = dynsym.derive(dynsym.parse(PENDULUM + "find p = frequency(down)\n"))
    l = sp.Symbol("l", positive=True)
    value = found["p"].value.subs(sp.Symbol("l", positive=True), l)
    assert sp.N((value**2 - sp.Rational(981, 100) / l).subs(l, 0.7)) == pytest.approx(0)


def test_frequency_of_a_sign_the_constants_leave_open_is_returned():
    """``g`` has no sign: ``w^2 = -g/l`` may be positive, and is not refused."""
    found = dynsym.derive(dynsym.parse(PENDULUM.replace("g = 9.81", "g")
                                       + "find p = frequency(up)\n"))
    value = found["p"].value
    point = {s: {"g": 2.5, "l": 0.5}[s.name] for s in value.free_symbols}
    assert complex((value**2).subs(point)) == pytest.approx(-5)


#: Ziegler's column (trial9b) past its flutter load, P = 3 k/l: w^2 = (1 -+ sqrt(7) i)/4.
ZIEGLER = (Path(__file__).parents[1] / "acceptance" / "trial9b" / "ziegler_column.dyn"
           ).read_text().replace("m > 0, l > 0, k > 0, P", "m = 1, l = 1, k = 1, P = 3")


def test_a_mode_that_flutters_is_named_unstable_with_its_growth():
    """trial9b: past Ziegler's flutter load natural_frequencies listed the complex
    sqrt(1 -+ sqrt(7)*1j)/2 without a word and frequency(S) returned one: each mode is
    named unstable (w^2 not real), its s the root of s^2 = -w^2 with a positive real part,
    0.478072579 as the state matrix's eigenvalues."""
    results = dynsym.derive(dynsym.parse(ZIEGLER))
    rates = [complex(s.result[0]) for s in results["w"].steps]
    assert [s.principle.split(":")[1].split(",")[0] for s in results["w"].steps] == [
        " its squared frequency is not real (flutter)"] * 2
    for rate, w in zip(rates, results["w"].matrix):
        assert rate**2 == pytest.approx(-complex(w[0])**2) and rate.real > 0
        assert rate.real == pytest.approx(0.478072579, abs=1e-9)
    with pytest.raises(DynsymError) as caught:
        dynsym.derive(dynsym.parse(ZIEGLER.replace("natural_frequencies", "frequency")))
    assert "is not real (flutter), so this mode oscillates and grows as exp(s*t) with s = " \
        in caught.value.diagnostics[0].message
