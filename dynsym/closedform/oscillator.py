"""The linear oscillator of one coordinate, ``m x'' + c x' + k x = F(t)``: its free motion
in the three damping regimes (seed 2.3-2.5), impulse and step responses and the response to
a forcing history by superposition (4.13-4.23).

The impulse response ``g`` solves the free equation with ``x(0) = 0, x'(0) = 1/m``, the
step response is ``h = Integral_0^t g``; the motion from the initial state is the free
motion plus the convolution of the forcing with ``g``. The free motion depends on the sign
of ``c^2 - 4 m k`` (the characteristic roots ``p = -gamma +- sqrt(gamma^2 - k/m)``,
``gamma = c/(2 m)``): oscillatory (underdamped), critically damped, or overdamped (which
also covers a negative stiffness, with a growing exponential).

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative, t
>>> x = coordinate("x")
>>> m, k = sp.symbols("m k", positive=True)
>>> osc = LinearOscillator.of(m*derivative(x, 2) + k*x - sp.cos(t), x)
>>> osc.impulse_response()
sin(sqrt(k)*t/sqrt(m))/(sqrt(k)*sqrt(m))
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.symbols import derivative, freeze, t
from ..output.printing import latex, text
from ..expr.values import Answer
from .answer import step, term
from .impulse import convolution, integral


def _fail(message: str, hint: str | None = None):
    raise ModelError(Diagnostic(message, hint=hint))


@dataclass(frozen=True)
class LinearOscillator:
    """``m x'' + c x' + k x = F(t)``, one coordinate."""

    coordinate: sp.Expr
    mass: sp.Expr
    damping: sp.Expr
    stiffness: sp.Expr
    forcing: sp.Expr

    @staticmethod
    def of(row, coordinate) -> "LinearOscillator":
        """From an equation ``row = 0`` in ``x, x', x''`` and t.

        Raises
        ------
        ModelError
            If the equation is not linear with constant coefficients.
        """
        frozen, back = freeze(row)
        forward = {v: k for k, v in back.items()}
        x, v, a = (forward.get(derivative(coordinate, n)) for n in range(3))
        symbols = [s for s in (x, v, a) if s is not None]
        coefficients = [sp.diff(frozen, s) if s is not None else sp.Integer(0)
                        for s in (a, v, x)]
        if any(sp.diff(c, s) != 0 for c in coefficients for s in symbols) \
                or any(c.has(t) for c in coefficients):
            _fail("the equation of motion is not linear with constant coefficients",
                  hint="the convolution integral needs m x'' + c x' + k x = F(t)")
        rest = frozen.xreplace({s: 0 for s in symbols})
        if rest.free_symbols & set(back):
            _fail("the forcing depends on other coordinates",
                  hint="the convolution integral is for one coordinate")
        m, c, k = coefficients
        if sp.simplify(m) == 0:
            _fail("the coordinate carries no mass")
        return LinearOscillator(coordinate, m, c, k, -rest)

    def equation_step(self):
        """The step naming the oscillator's coefficients in the model's terms: ``m x'' +
        c x' + k x = F(t)`` with each of ``m, c, k`` and the forcing ``F``."""
        x = latex(self.coordinate)
        return step("the equation of motion as a linear oscillator m x'' + c x' + k x = F(t)",
                    "F(t)", self.forcing,
                    (term("mass", "m", self.mass), term("damping", "c", self.damping),
                     term("stiffness", "k", self.stiffness)),
                    rf"m\ddot{{{x}}} + c\dot{{{x}}} + k\,{x}")

    def regimes(self, x0, v0) -> Answer:
        """The free motion from ``x0, v0`` as a piecewise answer over the damping regimes,
        each with its condition on ``c^2 - 4 m k``.

        Examples
        --------
        >>> from dynsym.model.symbols import coordinate, derivative
        >>> x = coordinate("x")
        >>> c = sp.Symbol("c", positive=True)
        >>> osc = LinearOscillator.of(derivative(x, 2) + c*derivative(x, 1) + x, x)
        >>> [str(condition) for _, condition in osc.regimes(1, 0).value.args]
        ['c**2 < 4', 'Eq(c**2, 4)', 'True']
        """
        m, c, k = self.mass, self.damping, self.stiffness
        gamma = c / (2 * m)
        discriminant = sp.simplify(gamma**2 - k / m)
        lead = v0 + gamma * x0
        decay = sp.exp(-gamma * t)
        wd = sp.sqrt(-discriminant)
        s = sp.sqrt(discriminant)
        under = decay * (x0 * sp.cos(wd * t) + lead / wd * sp.sin(wd * t))
        critical = decay * (x0 + lead * t)
        over = decay * (x0 * sp.cosh(s * t) + lead / s * sp.sinh(s * t))
        sign = sp.expand(c**2 - 4 * m * k)
        answer = sp.Piecewise((under, sign < 0), (critical, sp.Eq(sign, 0)), (over, True))
        regimes = (("underdamped", under, sign < 0), ("critical", critical, sp.Eq(sign, 0)),
                   ("overdamped", over, True))
        symbols = {name: sp.Symbol(rf"x_{{\mathrm{{{name}}}}}") for name, _, _ in regimes}
        relation = sp.Piecewise(*((symbols[name], when) for name, _, when in regimes))
        return Answer(answer, (
            self.equation_step(),
            step("characteristic equation m p^2 + c p + k = 0", "p_{1,2}",
                 sp.Tuple(-gamma + s, -gamma - s),
                 (term("damping factor c/(2 m)", r"\gamma", gamma, "gamma"),
                  term("discriminant", r"\gamma^2 - k/m", discriminant, "gamma^2 - k/m")),
                 r"-\gamma \pm \sqrt{\gamma^2 - k/m}"),
            step("regimes by the sign of c^2 - 4 m k", latex(self.coordinate), answer,
                 tuple(term(f"{name} motion", latex(symbols[name]), x, f"x_{name}")
                       for name, x, _ in regimes), latex(relation))))

    def free_motion(self, x0, v0) -> sp.Expr:
        """The solution of the free equation with ``x(0) = x0``, ``x'(0) = v0``."""
        x = sp.Function("x", real=True)(t)
        equation = self.mass * x.diff(t, 2) + self.damping * x.diff(t) + self.stiffness * x
        solved = sp.dsolve(equation, x, ics={x.subs(t, 0): x0, x.diff(t).subs(t, 0): v0})
        return sp.simplify(solved.rhs)

    def impulse_response(self) -> sp.Expr:
        """``g``: the free motion from ``x(0) = 0``, ``x'(0) = 1/m`` (a unit impulse)."""
        return self.free_motion(0, 1 / self.mass)

    def step_response(self) -> sp.Expr:
        """``h = Integral_0^t g``: the response to a unit step."""
        tau = sp.Dummy("tau")
        return sp.simplify(integral(self.impulse_response().subs(t, tau), tau, 0, t))

    def steady_response(self, half_period, harmonics: int) -> Answer:
        """The steady response to the forcing repeated with the period ``2 p``: its Fourier
        series to ``harmonics`` terms (4.24-4.27), each harmonic through the frequency
        response ``1/(k - m w^2 + i c w)``."""
        from .fourier import coefficient
        m, c, k = self.mass, self.damping, self.stiffness
        if sp.simplify(k) == 0:
            _fail("a free mass has no steady response to a forcing with a mean value",
                  hint="give the coordinate a spring")
        mean = coefficient(self.forcing, half_period, 0, sp.cos)
        series = [term("mean", "a_0", mean)]
        responses = [term("response to the mean", "a_0/k", mean / k)]
        for n in range(1, harmonics + 1):
            a = coefficient(self.forcing, half_period, n, sp.cos)
            b = coefficient(self.forcing, half_period, n, sp.sin)
            w = n * sp.pi / half_period
            real, imag = k - m * w**2, c * w
            size = real**2 + imag**2
            if sp.simplify(size) == 0:
                _fail(f"the harmonic {n} is at resonance: no steady response")
            harmonic = rf"\cos\omega_{{{n}}} t + b_{{{n}}}\sin\omega_{{{n}}} t"
            series.append(term(f"harmonic {n}, w{n} = {n} pi/p", f"a_{{{n}}}" + harmonic,
                               a * sp.cos(w * t) + b * sp.sin(w * t),
                               f"a{n} cos(w{n} t) + b{n} sin(w{n} t)"))
            responses.append(term(f"response to harmonic {n}", f"x_{{{n}}}",
                                  ((a * real - b * imag) * sp.cos(w * t)
                                   + (b * real + a * imag) * sp.sin(w * t)) / size,
                                  f"x{n}"))
        total = sum((r.value[0] for r in responses), sp.Integer(0))
        return Answer(total, (
            self.equation_step(),
            step(f"Fourier series of the forcing over the period 2p = {text(2 * half_period)}",
                 "F(t)", sum((r.value[0] for r in series), sp.Integer(0)), series),
            step("steady response of each harmonic through 1/(k - m w^2 + i c w)", "x",
                 total, responses)))

    def response(self, x0, v0) -> Answer:
        """The motion from ``x0, v0`` under the forcing: free motion plus convolution."""
        g = self.impulse_response()
        free = self.free_motion(x0, v0)
        forced = sp.simplify(convolution(self.forcing, g))
        return Answer(free + forced, (
            self.equation_step(),
            step("impulse response: the free motion from x(0) = 0, x'(0) = 1/m", "g(t)", g),
            step("superposition: x = x_free + Integral F(tau) g(t - tau) dtau",
                 latex(self.coordinate), free + forced,
                 (term(f"free motion from x(0) = {text(x0)}, x'(0) = {text(v0)}",
                       r"x_{\mathrm{free}}", free, "x_free"),
                  term("convolution of the forcing with g", r"\int_0^t F(\tau)\,g(t - \tau)"
                       r"\,d\tau", forced, "Integral F(tau) g(t - tau) dtau")))))
