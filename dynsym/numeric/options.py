"""Command-line values for a simulation: ``--set name=value``, ``--init q=value`` /
``--init q'=value`` and event expressions, parsed by dynsym's own grammar (never
``eval``/``sympify``) and checked against the model, every problem reported at once. In a
model with units a plain number is in the model's system (SI, or the file's ``units``); a
number with a unit is converted, after its dimension is checked: ``--set g=32.2[ft/s^2]``.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse("constants k, c\\ncoordinates x\\nfunctions F\\nframe N\\npoint O")
>>> o = simulation_options(m, sets=["k=2", "F=sin(3*t)"], inits=["x=1", "x'=k/2"])
>>> o.params, o.functions, o.initial
({'k': 2}, {'F': sin(3*t)}, {'x': 1, "x'": k/2})
>>> m = dynsym.parse("constants g [m/s^2], l [m]\\nframe N\\npoint O")
>>> simulation_options(m, sets=["g=32.2[ft/s^2]", "l=2"]).params     # 9.81456 and 2
{'g': 61341/6250, 'l': 2}
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..dsl.parser import parse_expression
from ..eom.kane import MULTIPLIER_NAME, multiplier_symbol
from ..errors import Diagnostic, DynsymError, ErrorCollector, ModelError, Source, Span
from ..expr.dimensions import Dimensions, is_plain, model_lookup
from ..expr.evaluate import Evaluator, closest_name
from ..model.model import Model
from ..model.symbols import broken_sign
from ..queries.functions import FUNCTIONS
from ..units.registry import TIME
from .integration import Event


@dataclass(frozen=True)
class SimulationOptions:
    """Parameter values, prescribed functions, initial values (sympy expressions) and
    events, by name."""

    params: dict = field(default_factory=dict)
    functions: dict = field(default_factory=dict)
    initial: dict = field(default_factory=dict)
    events: tuple = ()


def _split(option: str, text: str) -> tuple:
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise ModelError(Diagnostic(f"{option} {text!r} is not name=value",
                                    Span(Source(option, text), 1, 1, 1, len(text) + 1),
                                    expected="name=value, e.g. " +
                                    ("k=2.5" if option == "--set" else "theta'=0")))
    return name.strip(), value.strip()


class _MultiplierNames:
    """``lambda_1, lambda_2, ...`` to their symbols (:func:`~dynsym.eom.kane.multiplier_symbol`):
    what an event may name beyond the model, looked up before the equations of motion
    are derived (a name that they do not make is refused by the system's check).

    Examples
    --------
    >>> names = _MultiplierNames()
    >>> "lambda_2" in names, "lambda_0" in names, "lambda" in names, names["lambda_2"]
    (True, False, False, lambda_2)
    """

    def __contains__(self, name: str) -> bool:
        return MULTIPLIER_NAME.fullmatch(name) is not None

    def __getitem__(self, name: str):
        match = MULTIPLIER_NAME.fullmatch(name)
        if match is None:
            raise KeyError(name)
        return multiplier_symbol(int(match.group(1)))


def event_names(model: Model) -> str:
    """What an event's expression (``--stop-when``, ``--record-when``) may name: the
    state, its rates, the model's declared names and the time; not what the simulation
    does not step (the multipliers of constraints, the finds' names).

    Examples
    --------
    >>> import dynsym
    >>> print(event_names(dynsym.parse("constants k\\ncoordinates x\\nframe N\\npoint O")))
    an event may name t, the constants (k), the coordinates, their rates and accelerations (x, x', x''), the multipliers of Lagrange's equations of a constrained model (lambda_1, ...), and in functions the frames, points and vectors (dot(P - O, N.x)); not a find's name
    """
    def listed(items) -> str:
        return ", ".join(i.name for i in items)
    state = ", ".join(f"{c.name}, {c.name}', {c.name}''" for c in model.coordinates)
    parts = ["t"] + [f"the {word} ({listed(items)})" for word, items in
                     (("constants", model.constants), ("speeds", model.speeds),
                      ("prescribed functions", model.functions)) if items]
    if state:
        parts.append(f"the coordinates, their rates and accelerations ({state})")
    return ("an event may name " + ", ".join(parts) + ", the multipliers of Lagrange's "
            "equations of a constrained model (lambda_1, ...), and in functions the frames, "
            "points and vectors (dot(P - O, N.x)); not a find's name")


def expression(model: Model, option: str, text: str, name: str | None = None):
    """The sympy value of an expression typed on the command line (after ``option``; for
    ``name``, whose dimension a value with units must have: ``x'`` a rate of ``x``; an
    unknown name is hinted with what an event may name, :func:`event_names`)."""
    node = parse_expression(text, option)
    if model.uses_units and name is not None and not is_plain(node):
        base = name.rstrip("'")
        expected = model_lookup(model)(base)
        if expected is not None:
            dims = Dimensions(model_lookup(model), model.unit_system)
            dims.expect(node, expected / TIME ** (len(name) - len(base)), f"{option}")
            if dims.errors:
                raise ModelError(dims.errors)
    return Evaluator(model, functions=FUNCTIONS,
                     unknown_hint=None if name else event_names(model),
                     extra_names=None if name else _MultiplierNames()).scalar(node)


def _set(model: Model, text: str, options: dict) -> None:
    name, value = _split("--set", text)
    kind = model.kind_of(name)
    if kind not in ("constant", "function"):
        raise ModelError(Diagnostic(f"--set {name}: not a constant or prescribed function",
                                    expected="one of " + ", ".join(
                                        [c.name for c in model.constants]
                                        + [f.name for f in model.functions])))
    target = "params" if kind == "constant" else "functions"
    options[target][name] = expression(model, f"--set {name}", value, name)
    relation = kind == "constant" and broken_sign(model.constant(name).symbol,
                                                  options[target][name])
    if relation:
        raise ModelError(Diagnostic(f"--set {name}: {name} is declared {relation} but is "
                                    f"given {options[target][name]}",
                                    model.constant(name).span,
                                    hint="the results use the declared sign (sqrt(l^2) is "
                                         "l): give a value with it"))


def range_sign_problems(model: Model, option: str, name: str, ends) -> list:
    """The problems of a range of the constant ``name`` (``--sweep``, a study's
    ``--set``) whose ``ends`` break its declared sign, at its declaration.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("constants l > 0\\nframe N")
    >>> [d.message for d in range_sign_problems(m, "--sweep", "l", (-1.0, 2.0))]
    ['--sweep l: l is declared > 0 but the range reaches -1']
    """
    constant = model.constant(name)
    return [Diagnostic(f"{option} {name}: {name} is declared {relation} but the range "
                       f"reaches {value:g}", constant.span,
                       hint="give a range with the declared sign")
            for value in ends if (relation := broken_sign(constant.symbol, value))][:1]


def _init(model: Model, text: str, options: dict) -> None:
    name, value = _split("--init", text)
    base = name.rstrip("'")
    if model.kind_of(base) not in ("coordinate", "speed") or len(name) - len(base) > 1:
        states = [c.name for c in (*model.coordinates, *model.speeds)]
        close = closest_name(base, states) if base not in states else None
        raise ModelError(Diagnostic(f"--init {name}: not a state variable",
                                    expected="a coordinate q, its rate q' or a speed: "
                                             + ", ".join(states),
                                    hint=f"did you mean --init {close}{name[len(base):]}={value}?"
                                    if close else None))
    options["initial"][name] = expression(model, f"--init {name}", value, name)


def simulation_options(model: Model, sets=(), inits=(), stop_when=(), record_when=()
                       ) -> SimulationOptions:
    """Parse the command line's simulation values against ``model``.

    Raises
    ------
    DynsymError
        With every bad value, each naming the option.
    """
    options = {"params": {}, "functions": {}, "initial": {}}
    errors = ErrorCollector()
    events = []
    jobs = [(_set, text) for text in sets] + [(_init, text) for text in inits]
    for job, text in jobs:
        try:
            job(model, text, options)
        except DynsymError as exc:
            errors.extend(exc)
    for terminal, texts in ((True, stop_when), (False, record_when)):
        for text in texts:
            try:
                option = "--stop-when" if terminal else "--record-when"
                events.append(Event(expression(model, option, text), text, terminal))
            except DynsymError as exc:
                errors.extend(exc)
    errors.raise_if_any(ModelError)
    return SimulationOptions(options["params"], options["functions"], options["initial"],
                             tuple(events))
