"""The right-hand side ``f(t, y, p)`` of a model's equations of motion, for
``scipy.integrate.solve_ivp`` (``args=(p,)``) or dynsym's compiled stepper.

Examples
--------
>>> import numpy as np, dynsym
>>> m = dynsym.parse('''
... constants m, k = 4
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... spring P, O: k
... ''')
>>> f = make_rhs(m, backend="lambdify")
>>> f.state_names, f.parameter_names
(('x', "x'"), ('m', 'k'))
>>> p = f.parameter_vector({"m": 2.0})
>>> f(0.0, np.array([0.5, 0.25]), p)          # x'' = -k x/m
array([ 0.25, -1.  ])
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import sympy as sp

from ..eom import derive_eom
from ..errors import Diagnostic, ModelError, incomplete
from ..model.model import Model
from .backends import BACKENDS, Functions, default_backend
from .compiled import CompilerError
from .system import BAUMGARTE, OdeSystem


def parameter_problems(model: Model, names, values: dict) -> list[Diagnostic]:
    """The constants among ``names`` without a value in ``values``, each at the line that
    declares it."""
    return incomplete(values, names, "parameters",
                      ("the parameter {} has no value", "the parameters {} have no values"),
                      ("give it, e.g. --set {}=1", "give them, e.g. --set {}=1"),
                      {c.name: c.span for c in model.constants})


@dataclass(frozen=True, eq=False)
class Rhs:
    """``y' = f(t, y, p)``: call it as ``f(t, y, p)``.

    Attributes
    ----------
    system : OdeSystem
        The symbolic system: ``system.state_names`` is the order of ``y`` (coordinates,
        then their rates or the declared speeds), ``system.parameter_names`` the order of
        ``p`` (the model's constants), ``system.defaults`` the given values.
    backend : str
        The back end's name in :data:`~dynsym.numeric.backends.BACKENDS`.
    functions : Functions
        The numeric functions (and the compiled module, for ``c``).
    event_names : tuple of str
        The event expressions, in the order of ``functions.events``'s vector.
    output_names : tuple of str
        The columns of ``functions.outputs`` (see ``OdeSystem.outputs``; those that use a
        function the generated code cannot evaluate are left out).
    needed : tuple of str or None
        The parameters the generated code reads (``None``: all); a constant used only
        elsewhere (in an instant, a find) needs no value.
    """

    system: OdeSystem = field(repr=False)
    backend: str
    functions: Functions = field(repr=False)
    event_names: tuple = ()
    output_names: tuple = ()
    needed: tuple | None = None

    def __call__(self, t, y, p):
        return self.functions.rhs(t, y, p)

    def __repr__(self) -> str:
        return f"Rhs({self.doc!r})"

    @property
    def state_names(self) -> tuple:
        return self.system.state_names

    @property
    def parameter_names(self) -> tuple:
        return self.system.parameter_names

    @property
    def balance(self) -> str:
        """What a motion of this right-hand side is checked by: a name in
        :data:`~dynsym.numeric.motion.BALANCES`, or ``""`` when the energy is not among
        the outputs."""
        return self.system.balance.key if "energy" in self.output_names else ""

    @property
    def doc(self) -> str:
        """The calling convention, with the state and parameter order."""
        return (f"f(t, y, p) -> y' ({self.backend} back end)\n"
                f"y = [{', '.join(self.state_names)}]\n"
                f"p = [{', '.join(self.parameter_names)}]\n"
                "defaults: " + (", ".join(f"{k} = {v}" for k, v in self.system.defaults.items())
                                or "none"))

    def parameter_vector(self, values: dict | None = None) -> np.ndarray:
        """``p`` from ``values`` (name to number), given values filling the rest; a
        parameter the code does not read (see ``needed``) is NaN when it has no value.

        Raises
        ------
        ModelError
            Listing every needed parameter without a value, or an unknown name.
        """
        values = {**self.system.defaults, **(values or {})}
        problems = self.missing(values)
        if problems:
            raise ModelError(problems)
        return np.array([float(values.get(name, float("nan"))) for name in self.parameter_names])

    def missing(self, values: dict) -> list[Diagnostic]:
        """The problems of ``values`` (given values included): needed parameters without a
        value, each at the line that declares it, or unknown names."""
        unread = () if self.needed is None else set(self.parameter_names) - set(self.needed)
        return parameter_problems(self.system.model, self.parameter_names,
                                  {**dict.fromkeys(unread, float("nan")), **values})


def make_rhs(model: Model, *, eom=None, backend: str | None = None, functions=None,
             events=(), baumgarte: tuple = BAUMGARTE, outputs=(), expressions=None,
             before_compile: Callable[[Rhs], None] | None = None, given=()) -> Rhs:
    """The right-hand side of ``model``'s equations of motion.

    Parameters
    ----------
    model : Model
    eom : EquationsOfMotion, optional
        Default: ``derive_eom(model)``.
    backend : str, optional
        A name in ``BACKENDS``; default ``c`` when a compiler is present, else
        ``lambdify``.
    functions : dict, optional
        Each prescribed function's name to its sympy expression in ``t``, or a number for a
        function that keeps that value (``{"omega": 1.0}``); anything else (a
        string, a Python callable) is refused with a :class:`~dynsym.errors.ModelError`.
    events : sequence of sympy expressions
        Model expressions whose zero crossings are events.
    baumgarte : (float, float)
        ``(alpha, beta)`` of the constraint stabilisation.
    outputs : sequence of str
        Groups of :data:`~dynsym.numeric.system.OUTPUTS` to generate code for (default:
        none, the right-hand side alone; :data:`~dynsym.numeric.system.DEFAULT_OUTPUTS`
        are the energy, the constraint errors and the points' positions, what
        :func:`~dynsym.numeric.simulation.simulate` evaluates; ``momentum`` costs more to
        derive).
    expressions : dict, optional
        More outputs: a name to a model expression (what ``dynsym sweep`` records).
    before_compile : callable, optional
        Called with the right-hand side to be (its ``functions`` ``None``) before the back
        end makes them: a check of the values it will run with, which then fails before
        the compiler's seconds.
    given : sequence of str
        The constants the run gives values (``--set``): see
        :meth:`~dynsym.numeric.system.OdeSystem.of`.

    Raises
    ------
    ModelError
        For an unknown back end or a symbol that is neither state nor parameter.
    CompilerError
        When the ``c`` back end was asked for and cannot compile (by default the
        ``lambdify`` back end is then used, with a warning).
    """
    chosen, backend = backend, backend or default_backend()
    if backend not in BACKENDS:
        raise ModelError(Diagnostic(f"unknown back end '{backend}'",
                                    expected="one of " + ", ".join(BACKENDS)))
    system = OdeSystem.of(model, eom or derive_eom(model), functions, baumgarte, given)
    frozen = [system.freeze(e) for e in events]
    extra = {name: system.freeze(e) for name, e in (expressions or {}).items()}
    system.check(frozen + list(extra.values()))
    values = {name: e for name, e in system.outputs(outputs).items() if system.evaluable(e)}
    values.update(extra)
    read = set().union(*(sp.sympify(e).free_symbols for e in [
        *system.rates, *system.mass_matrix, *system.forcing, *frozen, *values.values()]))
    needed = tuple(name for name, p in zip(system.parameter_names, system.parameters)
                   if p in read)
    names = (tuple(str(e) for e in events), tuple(values))
    if before_compile is not None:
        before_compile(Rhs(system, backend, None, *names, needed))
    try:
        made = BACKENDS[backend].make(system, frozen, list(values.values()))
    except CompilerError as exc:
        if chosen:
            raise
        warnings.warn(f"{exc.diagnostics[0].message}; using the lambdify back end",
                      RuntimeWarning, stacklevel=2)
        backend = "lambdify"
        made = BACKENDS[backend].make(system, frozen, list(values.values()))
    return Rhs(system, backend, made, *names, needed)
