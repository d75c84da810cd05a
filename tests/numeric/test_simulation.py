"""simulate(): energy conservation, constraints that do not drift, prescribed functions,
clear errors for missing values."""

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.errors import ModelError
from dynsym.model.symbols import t
from dynsym.numeric import simulate

DOUBLE_VALUES = {"m1": 1.0, "m2": 2.0, "l1": 1.0, "l2": 0.5}


@pytest.mark.parametrize("backend", ["c", "lambdify"])
def test_energy_is_conserved_on_a_conservative_model(models, backend):
    tr = simulate(models["double"], 10.0, DOUBLE_VALUES, backend=backend, rtol=1e-10,
                  atol=1e-10, samples=201)
    assert tr.success and tr.conservative
    assert tr.energy_drift < 1e-7
    assert abs(tr["kinetic_energy"][0] - 0.5 * 2.0 * 0.5 ** 2 * 0.25) < 1e-12   # m2 (l2 q2')^2/2


def test_free_body_keeps_its_angular_momentum(models):
    from dynsym.numeric.system import OUTPUTS

    tr = simulate(models["top"], 5.0, initial={"a": 0.1, "b": 0.2, "c": 0.3, "w1": 1.0,
                                                "w2": 0.1, "w3": 0.5}, outputs=tuple(OUTPUTS))
    for axis in "xyz":
        h = tr[f"H_{axis}"]
        assert np.ptp(h) < 1e-6 * max(1.0, np.max(np.abs(h)))
    assert tr.energy_drift < 1e-7


@pytest.mark.parametrize("method", ["kane", "lagrange"])
def test_holonomic_constraint_does_not_drift(models, method):
    from dynsym.eom import derive_eom

    model = models["circle"]
    # (Kane's equations solve the constraint for y', singular where y = 0: start below)
    start = {"x": 0.8, "y": -0.6}
    tr = simulate(model, 20.0, initial=start, eom=derive_eom(model, method), samples=401)
    assert tr.success and tr.constraint_error < 1e-7
    # the same motion as the one-coordinate pendulum
    pendulum = simulate(models["pendulum"], 20.0, initial={"theta": np.arctan2(-0.6, 0.8)},
                        samples=401)
    assert np.allclose(np.arctan2(tr["y"], tr["x"]), pendulum["theta"], atol=1e-6)


def test_constraint_error_decays_from_an_inconsistent_start(models):
    """Baumgarte's stabilisation, below the initial-state check (which refuses this
    start): integrated directly from a state off the circle."""
    from dynsym.eom import derive_eom
    from dynsym.numeric.integration import integrate
    from dynsym.numeric.rhs import make_rhs

    model = models["circle"]
    rhs = make_rhs(model, eom=derive_eom(model, "lagrange"), outputs=("constraints",))
    p = rhs.parameter_vector()
    times = np.linspace(0.0, 3.0, 301)
    motion = integrate(rhs, [0.808, -0.606, 0.0, 0.0], p, times, "RK45")
    residual = np.abs(rhs.functions.outputs(motion.t, motion.y, p)[:, 0])
    assert rhs.output_names[0] == "C1" and residual[0] > 0.02 and residual[-1] < 1e-6
    with pytest.raises(ModelError, match="breaks constraint 1 "):
        simulate(model, 3.0, initial={"x": 0.808, "y": -0.606})


def test_prescribed_function_drives_the_motion(models):
    # omega = 0, a = 0, no damping: y = 0.1 cos(sqrt(k/m) t)
    values = {"m": 2.0, "k": 8.0, "c": 0.0, "a": 0.0}
    tr = simulate(models["forced"], 3.0, values, functions={"omega": sp.Integer(0)})
    assert np.allclose(tr["y"], 0.1 * np.cos(2 * tr.t), atol=1e-7)
    # a constant push: m omega = F gives the static offset omega / (k/m) around which it swings
    tr = simulate(models["forced"], 3.0, values, functions={"omega": 1 + 0 * t})
    assert np.allclose(tr["y"], 0.25 + (0.1 - 0.25) * np.cos(2 * tr.t), atol=1e-7)
    assert not tr.conservative


def test_a_number_is_a_constant_prescribed_function(models):
    """Before: ``{"omega": 1.0}`` gave a RecursionError (sympy's cmath printer on a Float)."""
    values = {"m": 2.0, "k": 8.0, "c": 0.0, "a": 0.0}
    for number in (1.0, 1, np.float64(1.0)):
        tr = simulate(models["forced"], 3.0, values, functions={"omega": number})
        assert np.allclose(tr["y"], 0.25 + (0.1 - 0.25) * np.cos(2 * tr.t), atol=1e-7)


@pytest.mark.parametrize("value", ["sin(t)", lambda t: 1.0, None])
def test_a_prescribed_function_that_is_no_expression_is_refused(models, value):
    with pytest.raises(ModelError, match="prescribed function omega: a .* is not a value "
                                         "of it; expected a sympy expression in t"):
        simulate(models["forced"], 1.0, {"m": 2.0, "k": 8.0, "c": 0.0, "a": 0.0},
                 functions={"omega": value})


MISSING = """\
constants m, k
constants c = 1, L
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
spring P, O: k, L
damper P, O: c
initial x = 1
"""


def test_missing_values_are_reported_all_at_once_at_their_lines():
    """Before: one message without a line for the constants; the initial state's came on
    the next run."""
    model = dynsym.parse(MISSING, "miss.dyn")
    with pytest.raises(ModelError) as info:
        simulate(model, 1.0, backend="lambdify")
    found = [(d.span.line, d.message) for d in info.value.diagnostics]
    assert found == [(1, "the parameters m, k have no values"),
                     (2, "the parameter L has no value"),
                     (10, "the initial state lacks y, x', y'")]
    assert "miss.dyn:10:1: error: the initial state lacks" in str(info.value)


@pytest.mark.parametrize("backend", ["c", "lambdify"])
def test_missing_values_are_told_before_the_back_end_makes_its_functions(backend, monkeypatch,
                                                                          capsys, tmp_path):
    """The check ran after the compiler: the 48-link pendulum without its constants'
    values said so after 8.1 CPU s, 4.8 now; in Python and from the command line."""
    from dataclasses import replace

    from dynsym.cli import main
    from dynsym.numeric import backends

    def refused(*args):
        pytest.fail("the back end made the functions of a run that cannot start")
    monkeypatch.setitem(backends.BACKENDS, backend,
                        replace(backends.BACKENDS[backend], make=refused))
    model = dynsym.parse(MISSING, "miss.dyn")
    with pytest.raises(ModelError) as info:
        simulate(model, 1.0, backend=backend)
    assert len(info.value.diagnostics) == 3
    path = tmp_path / "miss.dyn"
    path.write_text(MISSING, encoding="utf-8")
    assert main(["simulate", str(path), "--backend", backend, "--set", "m=1", "--set", "k=1",
                 "--set", "L=1", "--init", "y=0", "--init", "x'=0"]) == 2
    assert "the initial state lacks y'" in capsys.readouterr().err


def test_missing_parameters_and_initial_values_are_listed(models):
    with pytest.raises(ModelError, match="the parameters m1, m2, l1, l2 have no values"):
        simulate(models["double"], 1.0)
    with pytest.raises(ModelError) as info:            # no initial line: at the declarations
        simulate(models["top"], 1.0)
    assert [d.message for d in info.value.diagnostics] == [
        "the initial state lacks a, b, c", "the initial state lacks w1, w2, w3"]
    with pytest.raises(ModelError, match="unknown state variables zz"):
        simulate(models["pendulum"], 1.0, initial={"zz": 1})
    with pytest.raises(ModelError, match="end time must be positive"):
        simulate(models["pendulum"], 0.0)


def test_stop_at_an_event(models):
    from dynsym.numeric import Event

    theta = models["pendulum"].generalized_coordinates[0]
    event = Event(theta + sp.pi / 2, "bottom", terminal=True)
    tr = simulate(models["pendulum"], 5.0, events=[event], rtol=1e-10, atol=1e-10)
    assert tr.events[0][0] == "bottom"
    assert tr["theta"][-1] == pytest.approx(-np.pi / 2, abs=1e-8)
    # the quarter period of the pendulum released horizontally: 1.8541 sqrt(l/g)
    assert tr.t[-1] == pytest.approx(1.854075 / np.sqrt(9.81), rel=1e-5)


@pytest.mark.parametrize("method", ["dopri5", "RK45"])
def test_progress_observes_without_changing_the_motion(models, method):
    seen = []
    quiet = simulate(models["double"], 10.0, DOUBLE_VALUES, method=method)
    watched = simulate(models["double"], 10.0, DOUBLE_VALUES, method=method,
                       progress=seen.append)
    assert seen[-1] == 1.0 and len(seen) > 10 and seen == sorted(seen)
    assert np.array_equal(quiet.y, watched.y) and np.array_equal(quiet.t, watched.t)
    assert (quiet.steps, quiet.nfev) == (watched.steps, watched.nfev)


def test_model_simulate_is_simulate(models):
    tr = models["pendulum"].simulate(1.0, {"l": 2.0}, {"theta": -0.2}, samples=11)
    direct = simulate(models["pendulum"], 1.0, {"l": 2.0}, {"theta": -0.2}, samples=11)
    assert tr.parameters["l"] == 2.0 and np.array_equal(tr.y, direct.y)


def test_parameters_may_use_other_constants(models):
    l1 = sp.Symbol("l1")
    tr = simulate(models["double"], 0.5, {"m1": 1, "m2": 1, "l1": 0.5, "l2": 2 * l1}, samples=3)
    assert tr.parameters["l2"] == 1.0
    with pytest.raises(ModelError, match="no number for l2 = 2\\*zz"):
        simulate(models["double"], 0.5, {"m1": 1, "m2": 1, "l1": 1, "l2": 2 * sp.Symbol("zz")})


KNIFE_EDGE = """\
constants m = 2, I = 0.5
coordinates x, y, theta
frame N
frame B = rotate(N, z, theta)
point O
point G = O + x*N.x + y*N.y
body sled: frame B, center G, mass m, inertia I, I, I
constraint dot(vel(G, N), B.y) = 0
initial x = 0, y = 0, theta = 0, x' = 1.5, y' = 0, theta' = 0.5
"""


@pytest.mark.parametrize("method", ["kane", "lagrange"])
def test_motion_constraint_keeps_the_knife_edge_on_its_circle(method):
    import dynsym
    from dynsym.eom import derive_eom

    model = dynsym.parse(KNIFE_EDGE)
    tr = simulate(model, 10.0, eom=derive_eom(model, method), samples=201)
    assert tr.success and tr.constraint_error < 1e-7 and tr.energy_drift < 1e-7
    # no side slip, no torque: speed 1.5 along B.x, turning at 0.5: a circle of radius 3
    assert np.allclose(tr["x"], 3 * np.sin(0.5 * tr.t), atol=1e-6)
    assert np.allclose(tr["y"], 3 * (1 - np.cos(0.5 * tr.t)), atol=1e-6)


def test_constants_the_equations_do_not_use_need_no_value(tmp_path, capsys, monkeypatch):
    from dynsym import parse
    from dynsym.cli import EXIT_OK, main

    from ..models import pendulum

    text = pendulum("m = 1, g = 9.81, l = 1, w0, h", "instant S: theta = 0, theta' = w0\n"
                    "find v = vel(P, N) in N at S\ninitial theta = 0.2, theta' = 0\n")
    tr = simulate(parse(text), 1.0, samples=3)
    assert "w0" not in tr.parameters and tr.parameters["l"] == 1.0
    with pytest.raises(ModelError, match="unknown parameters zz"):
        simulate(parse(text), 1.0, {"zz": 1})
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "p.dyn"
    path.write_text(text, encoding="utf-8")
    outputs = []
    for _ in range(2):                          # derived, then from the cache
        assert main(["simulate", str(path), "--t-end", "1", "--out", str(tmp_path / "a.csv")]
                    ) == EXIT_OK
        outputs.append((tmp_path / "a.csv").read_text())
    entries = [p for p in (tmp_path / "cache" / "prepared").iterdir() if p.suffix == ".json"]
    assert outputs[0] == outputs[1] and len(entries) == 1      # one entry (and its digest)
