"""The compiled Dormand-Prince stepper against solve_ivp and closed forms."""

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.errors import ModelError
from dynsym.numeric.integration import Event, Settings, integrate
from dynsym.numeric.rhs import make_rhs

OSCILLATOR = dynsym.parse("constants k\ncoordinates x\nframe N\npoint O\n"
                          "point P = O + x*N.x\nparticle P, mass 1\npotential k*x^2/2")


def test_compiled_stepper_agrees_with_solve_ivp(models):
    f = make_rhs(models["double"], backend="c")
    p = f.parameter_vector({"m1": 1, "m2": 2, "l1": 1, "l2": 0.5})
    y0, times = [0.5, 1.0, 0.0, -0.5], np.linspace(0, 5, 51)
    settings = Settings(rtol=1e-9, atol=1e-9)
    ours = integrate(f, y0, p, times, "dopri5", settings)
    scipy = integrate(f, y0, p, times, "RK45", settings)
    assert ours.success and scipy.success
    assert ours.nfev == scipy.nfev                       # the same steps
    assert np.allclose(ours.y, scipy.y, rtol=0, atol=1e-7)


def test_compiled_stepper_meets_the_closed_form():
    f = make_rhs(OSCILLATOR, backend="c")
    times = np.linspace(0, 10, 101)
    s = integrate(f, [1.0, 0.0], f.parameter_vector({"k": 4.0}), times, "dopri5",
                  Settings(rtol=1e-10, atol=1e-10))
    assert np.allclose(s.y[:, 0], np.cos(2 * times), atol=1e-8)
    assert np.allclose(s.y[:, 1], -2 * np.sin(2 * times), atol=1e-8)


@pytest.mark.parametrize("method", ["dopri5", "RK45"])
def test_terminal_and_recorded_events(method):
    x = OSCILLATOR.generalized_coordinates[0]
    f = make_rhs(OSCILLATOR, backend="c", events=[x, x])
    events = (Event(x, "x", terminal=False), Event(x, "x down", terminal=True, direction=-1))
    s = integrate(f, [0.5, 1.0], f.parameter_vector({"k": 1.0}), np.linspace(0, 10, 11),
                  method, Settings(rtol=1e-10, atol=1e-10), events)
    # x = 0.5 cos t + sin t crosses zero downwards at t = pi - atan(0.5)
    stop = np.pi - np.arctan(0.5)
    assert s.t[-1] == pytest.approx(stop, abs=1e-8)
    assert all(t <= s.t[-1] + 1e-12 for t in s.t)
    assert [i for i, _, _ in s.events] == [0, 1]
    assert s.events[0][1] == pytest.approx(stop, abs=1e-8)
    assert abs(s.y[-1, 0]) < 1e-8
    assert s.message == "stopped by an event"


@pytest.mark.parametrize("backend", ["c", "lambdify"])
def test_an_event_on_an_acceleration(backend):
    """x'' = -k x crosses -0.5 where x = 0.5 (k = 1, x = cos t): at t = pi/3. The
    acceleration was left a derivative of the state's symbol: the compiled event never
    fired, the lambdify one raised sympy's printing error."""
    from dynsym.model.symbols import derivative
    x = OSCILLATOR.generalized_coordinates[0]
    acceleration = derivative(x, 2) + sp.Rational(1, 2)
    f = make_rhs(OSCILLATOR, backend=backend, events=[acceleration])
    method = "dopri5" if backend == "c" else "RK45"
    s = integrate(f, [1.0, 0.0], f.parameter_vector({"k": 1.0}), np.linspace(0, 3, 4),
                  method, Settings(rtol=1e-10, atol=1e-10),
                  (Event(acceleration, "x'' + 1/2", terminal=True),))
    assert s.t[-1] == pytest.approx(np.pi / 3, abs=1e-7)


#: A particle held on a smooth sphere (radius 1) by a constraint, in Cartesian coordinates:
#: Lagrange's multiplier is the normal force over 2 R.
ON_SPHERE = dynsym.parse("constants g = 9.81\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x + y*N.y\nparticle P, mass 1\ngravity -g*N.y\n"
                         "constraint x^2 + y^2 = 1\neom lagrange")


@pytest.mark.parametrize("backend", ["c", "lambdify"])
def test_an_event_on_a_multiplier_stops_where_the_particle_leaves_the_sphere(backend):
    """Released at rest at height y0 on top of a smooth sphere, the particle leaves it
    where the normal force, g y - v^2 with v^2 = 2 g (y0 - y), vanishes: y = 2 y0/3;
    ``--stop-when lambda_1`` stops it there, and at any earlier state the multiplier is
    the normal force over 2 (positive: it pushes outward). Multipliers could not be named
    in events."""
    from dynsym.numeric.simulation import simulate
    y0 = np.sqrt(1 - 1e-4)
    lam = sp.Symbol("lambda_1")
    f = make_rhs(ON_SPHERE, backend=backend, events=[lam])
    method = "dopri5" if backend == "c" else "RK45"
    settings = Settings(rtol=1e-10, atol=1e-12)
    s = integrate(f, [0.01, y0, 0.0, 0.0], f.parameter_vector({}), np.linspace(0, 5, 51),
                  method, settings, (Event(lam, "lambda_1", terminal=True),))
    assert s.message == "stopped by an event"
    assert s.y[-1, 1] == pytest.approx(2 * y0 / 3, rel=1e-8)
    early = s.y[len(s.y) // 2]
    x, y, vx, vy = early
    normal = 9.81 * y - (vx**2 + vy**2)
    assert f.functions.events(0.0, early, f.parameter_vector({}))[0] == pytest.approx(
        normal / 2, rel=1e-7)
    assert normal > 0
    run = simulate(ON_SPHERE, 5.0, {}, {"x": 0.01, "y": y0, "x'": 0, "y'": 0},
                   backend=backend, rtol=1e-10, atol=1e-12,
                   events=(Event(lam, "lambda_1", terminal=True),))
    assert run.y[-1][1] == pytest.approx(2 * y0 / 3, rel=1e-8)


@pytest.mark.parametrize("method", ["dopri5", "RK45", "Radau", "LSODA"])
def test_every_method_says_its_end_in_the_same_words(method):
    """solve_ivp's 'The solver successfully reached the end of the integration interval.'
    was printed in the summary after the time span (trial6: 't = 0 .. 10: The solver ...;')."""
    f = make_rhs(OSCILLATOR, backend="c")
    s = integrate(f, [1.0, 0.0], f.parameter_vector({"k": 1.0}), np.linspace(0, 1, 3),
                  method)
    assert s.success and s.message == "reached the end time"


def test_dopri5_needs_compiled_code():
    f = make_rhs(OSCILLATOR, backend="lambdify")
    with pytest.raises(ModelError, match="dopri5 method runs compiled code"):
        integrate(f, [1.0, 0.0], f.parameter_vector({"k": 1.0}), [0, 1], "dopri5")


def test_unknown_method():
    f = make_rhs(OSCILLATOR, backend="lambdify")
    with pytest.raises(ModelError, match="unknown method 'euler'"):
        integrate(f, [1.0, 0.0], f.parameter_vector({"k": 1.0}), [0, 1], "euler")


@pytest.mark.parametrize("method", ["RK45", "LSODA"])
def test_a_state_that_is_no_longer_finite_ends_a_solve_ivp_run(method):
    """A right-hand side that is NaN at the start: solve_ivp's error estimate is NaN and it
    shrank its step without end (a crank-slider whose equations held 1/sin(phi), started
    at phi = 0, ran for minutes); it ends at once, as the compiled stepper does."""
    model = dynsym.parse("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                         "particle P, mass 1\nforce P: sin(x)/x*N.x")
    rhs = make_rhs(model, backend="lambdify")
    solution = integrate(rhs, [0.0, 0.0], rhs.parameter_vector({}), [0.0, 1.0],
                         method=method)
    assert not solution.success
    assert solution.message.startswith("the state is no longer finite")
    assert list(solution.t) == [0.0]


def test_the_outputs_before_the_state_stops_being_finite_are_kept():
    """x'' = 1 + sqrt(1 - x) from rest: past x = 1 (t near 1.1) the root is not real;
    math.sqrt raised its ValueError through the command (a traceback). The outputs before
    it are returned."""
    model = dynsym.parse("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                         "particle P, mass 1\nforce P: (1 + sqrt(1 - x))*N.x")
    rhs = make_rhs(model, backend="lambdify")
    times = np.linspace(0.0, 2.0, 201)
    solution = integrate(rhs, [0.0, 0.0], rhs.parameter_vector({}), times, method="RK45")
    assert not solution.success and "no longer finite" in solution.message
    assert 50 < len(solution.t) < len(times)
    assert np.all(np.isfinite(solution.y)) and solution.y[-1, 0] <= 1
