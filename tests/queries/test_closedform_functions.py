"""The closed-form query functions from the DSL: bad input is reported with file, line,
column and what was expected (exit status 2), never a traceback; step and delta; the
Fourier coefficients; the variable-mass refusals."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.cli import main
from dynsym.closedform.direct import rate_from_position
from dynsym.closedform.fourier import coefficient
from dynsym.closedform.variable_mass import mass_centre_equation
from dynsym.errors import ModelError
from dynsym.model.symbols import coordinate, derivative, t

BASE = """constants m > 0, k > 0, x0
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
spring P, O: k
instant A: x = 0, y = 0
instant B: x = 1, y = 2
"""


@pytest.mark.parametrize("line, message, column", [
    ("find V = potential_of(-y*N.x + x*N.y, P, A)", "not conservative", 10),
    ("find W = work(cos(t)*N.x, P, A, B)", "depends on time", 10),
    ("find W = work(-vel(P, N), P, A, B)", "depends on the speed", 10),
    ("find I = integrate(sin(sin(x0)), x0, 0, 1)", "no closed form for the integral", 10),
    ("find T = amplitude_period(A)", "one coordinate", 10),
    ("find p = rayleigh(kinetic_energy(), potential_energy(), m)", "takes a coordinate", 10),
    ("find g = impulse_response(x)", "one coordinate", 10),
    ("find a = fourier_cos(t, 1, 3/2)", "harmonic number", 10),
    ("find r = rate_from_position(y, x, A)", "position alone", 10),
    ("impact hit at A: P, Q, restitution 1", "unknown point 'Q'", 21),
])
def test_bad_input_is_located(tmp_path, capsys, line, message, column):
    path = tmp_path / "bad.dyn"
    path.write_text(BASE + line + "\n")
    assert main(["derive", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"bad.dyn:10:{column}: error:" in err and message in err
    assert "Traceback" not in err


def test_unit_step_and_impulse_are_heaviside_and_dirac():
    model = dynsym.parse("constants a\nfind s = unit_step(t - a)\nfind d = unit_impulse(t - a)\n")
    found = dynsym.derive(model)
    assert isinstance(found["s"].value, sp.Heaviside)
    assert isinstance(found["d"].value, sp.DiracDelta)


def test_fourier_coefficients_of_a_sawtooth():
    """F = t on [0, 2p): a0 = p, a_n = 0, b_n = -2 p/(n pi)."""
    p, n = sp.symbols("p n", positive=True)
    assert coefficient(t, p, 0, sp.cos) == p
    assert sp.simplify(coefficient(t, p, n, sp.cos)) == 0
    assert sp.simplify(coefficient(t, p, n, sp.sin) + 2 * p / (n * sp.pi)) == 0
    assert coefficient(t, p, 0, sp.sin) == 0


def test_rate_from_position_of_a_spring():
    x = coordinate("x")
    w = sp.Symbol("w", positive=True)
    rate = rate_from_position(-w**2 * x, x, {x: 1, derivative(x, 1): 0})
    assert sp.simplify(rate**2 - w**2 * (1 - x**2)) == 0


def test_mass_leaving_the_system_is_refused():
    model = dynsym.parse("constants m\ncoordinates y\nframe N\npoint O\n"
                         "point P = O + y*N.y\nparticle P, mass m*(1 - y)\n")
    with pytest.raises(ModelError, match="total mass"):
        mass_centre_equation(model)


def test_angular_impulse_of_a_moment_history():
    model = dynsym.parse("constants M0, T > 0\ncoordinates q\nframe N\nfind H = "
                         "impulse(M0*(unit_step(t) - unit_step(t - T))*N.z, 0, 2*T) in N\n")
    assert dynsym.derive(model)["H"].components == (0, 0, model.constant("M0").symbol
                                                    * model.constant("T").symbol)


def test_at_evaluates_a_vector_in_a_state_and_hints_survive(tmp_path, capsys):
    model = dynsym.parse(BASE + "find v = at(vel(P, N), B) in N at x' = 3\n")
    assert dynsym.derive(model)["v"].components[0] == 3
    path = tmp_path / "bad.dyn"
    path.write_text(BASE + "find I = integrate(sin(sin(x0)), x0, 0, 1)\n")
    main(["derive", str(path)])
    assert "numerically" in capsys.readouterr().err


def test_a_closed_form_answer_keeps_its_steps():
    model = dynsym.parse("constants m > 0, k > 0\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\nparticle P, mass m\nspring P, O: k\n"
                         "find p = rayleigh(kinetic_energy(), potential_energy(), x)\n")
    found = dynsym.derive(model)["p"]
    assert found.steps[0].principle.startswith("energy method")
    assert found.steps[0].terms[0].value == (model.constant("m").symbol,)
    term = found.to_dict()["steps"][0]["terms"][0]
    assert (term["formula"], term["value"]) == ("m_eff", "m")
    assert term["label"].startswith("effective mass")
