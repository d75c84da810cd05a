"""Simulations prepared once: the compiled module of a model and what is needed to run it,
cached on disk under a key of the DSL text and the options that change the equations.

A second ``dynsym simulate`` of the same file with the same equation options loads the
compiled module and runs it without parsing the DSL, deriving, or importing sympy or
numpy. The key is a SHA-256 of the file's bytes, dynsym's version and the fingerprint of
its installed code (:func:`code_fingerprint`: an edited dynsym, released or not, misses),
:data:`FORMAT`, the Python and platform that built the module, the compiler flags and the
equation options (the outputs and events compiled, the back end and method). Parameter
values, initial values, the end time, tolerances and samples are run-time data, outside
the key.

An entry is ``prepared/KEY.json`` in the compile cache (the private folder of
:func:`dynsym.cache.folder`), naming its module beside it. Entries and modules are
kept with their digests (:func:`dynsym.cache.keep`: concurrent writers leave one
whole entry); an entry or a module whose bytes are not the ones recorded (edited, partial,
planted), or a module that is gone, is a miss (the next cold run writes it anew). Only a
file that once built can hit: a file with errors has a new key, so it is parsed and its
errors reported with their line and column.

Examples
--------
>>> a = cache_key(b"frame N\\n", {"outputs": ["energy"]})
>>> a == cache_key(b"frame N\\n", {"outputs": ["energy"]})
True
>>> a == cache_key(b"frame N \\n", {"outputs": ["energy"]}), a == cache_key(b"frame N\\n", {})
(False, False)
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import sys
import sysconfig
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from .. import cache
from . import compiled, motion
from .stepper import Event, Settings, dopri5, labelled, output_times, reporter

#: The version of the entries' layout and of the generated code they name: raise it when
#: either changes, so older entries miss.
FORMAT = 5
#: A number as the DSL writes one (what a cached run accepts for --set and --init).
NUMBER = re.compile(r"-?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")


def code_fingerprint(root: Path = Path(__file__).resolve().parents[1]) -> str:
    """A digest of the names, sizes and modification times of dynsym's code under
    ``root`` (its Python, C and grammar files): it changes when any of them does."""
    digest = hashlib.sha256()
    for folder, folders, files in os.walk(root):
        folders[:] = sorted(f for f in folders if f != "__pycache__")
        for name in sorted(f for f in files if f.endswith((".py", ".c", ".lark"))):
            path = os.path.join(folder, name)
            status = os.stat(path)
            digest.update(f"{os.path.relpath(path, root)}:{status.st_size}:"
                          f"{status.st_mtime_ns};".encode())
    return digest.hexdigest()


def cache_key(source: bytes, equations: dict) -> str:
    """The key of a model's DSL text ``source`` built with the options ``equations``
    (JSON-serialisable: what changes the generated code)."""
    from ..version import __version__

    identity = {"source": hashlib.sha256(source).hexdigest(), "dynsym": __version__,
                "code": code_fingerprint(), "format": FORMAT, "python": sys.version,
                "platform": sysconfig.get_platform(), "compile": list(compiled.COMPILE_ARGS),
                "equations": equations}
    return hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:32]


def _entry(key: str) -> Path:
    return cache.folder() / "prepared" / f"{key}.json"


def _strings(values) -> bool:
    return isinstance(values, list) and all(isinstance(v, str) for v in values)


def _numbers(values) -> bool:
    return isinstance(values, dict) and all(
        isinstance(k, str) and isinstance(v, (int, float)) for k, v in values.items())


@dataclass(frozen=True)
class Prepared:
    """What a cached run needs besides the compiled module.

    Attributes
    ----------
    module : str
        The compiled library's file name in the compile cache.
    state_names, parameter_names : list of str
        The order of ``y`` and ``p``.
    defaults : dict
        The constants' given values.
    initial : dict
        The ``initial`` line's values that are numbers; ``symbolic_initial`` names the
        others (expressions in constants: a cached run needs them given with ``--init``).
    output_names : list of str
        The columns of the compiled outputs (energy, constraint errors, positions).
    events : list
        ``[label, terminal, direction]`` of each compiled event.
    conservative : bool
        True when the energy is conserved.
    tree : list
        ``[point, parent point]`` pairs.
    balance : str
        What is checked along the motion (a name in
        :data:`~dynsym.numeric.motion.BALANCES`).
    unread : list of str
        The parameters the compiled code does not read (they need no value).
    units : list of str
        The unit of each state, in a model with units (else empty).
    energy_unit : str
        The unit of an energy, in a model with units (else empty).
    interface : str
        The file name of the library's cffi interface in the compile cache.
    switching : list of str
        The rates a switching function of the equations holds
        (:attr:`~dynsym.numeric.system.OdeSystem.switching`).
    """

    module: str
    state_names: list
    parameter_names: list
    defaults: dict
    initial: dict
    symbolic_initial: list
    output_names: list
    events: list = field(default_factory=list)
    conservative: bool = False
    tree: list = field(default_factory=list)
    balance: str = ""
    unread: list = field(default_factory=list)
    units: list = field(default_factory=list)
    energy_unit: str = ""
    interface: str = ""
    switching: list = field(default_factory=list)

    def __post_init__(self):
        lists = (self.state_names, self.parameter_names, self.symbolic_initial,
                 self.output_names, self.unread, self.units, self.switching)
        if not (all(map(_strings, lists)) and _numbers(self.defaults)
                and _numbers(self.initial) and isinstance(self.conservative, bool)
                and all(isinstance(f, str) and f and Path(f).name == f
                        for f in (self.module, self.interface))
                and isinstance(self.energy_unit, str)
                and (self.balance in motion.BALANCES or self.balance == "")
                and all(isinstance(e, list) and len(e) == 3 for e in self.events)
                and all(_strings(pair) and len(pair) == 2 for pair in self.tree)):
            raise ValueError("not a prepared simulation")

    @staticmethod
    def of(rhs, model, events=()) -> "Prepared":
        """The entry of a compiled :class:`~dynsym.numeric.rhs.Rhs` of ``model`` with the
        :class:`~dynsym.numeric.stepper.Event` values ``events``."""
        import sympy as sp

        from ..queries.dimensions import energy_unit, state_units
        from .initial import initial_values

        given = {name: sp.sympify(value) for name, value in initial_values(model).items()}
        return Prepared(rhs.functions.module.path.name, list(rhs.state_names),
                        list(rhs.parameter_names), dict(rhs.system.defaults),
                        {k: float(v) for k, v in given.items() if v.is_number},
                        [k for k, v in given.items() if not v.is_number],
                        list(rhs.output_names),
                        [[e.label, e.terminal, e.direction] for e in events],
                        bool(rhs.system.conservative),
                        [[pt.name, pt.parent] for pt in model.points if pt.parent],
                        rhs.balance, [name for name in rhs.parameter_names
                                      if rhs.needed is not None and name not in rhs.needed],
                        list(state_units(model, rhs.state_names)), energy_unit(model),
                        rhs.functions.module.interface.name, list(rhs.system.switching))

    def values(self, sets=(), inits=()) -> tuple | None:
        """``(p, y0)`` as lists from ``--set name=value`` and ``--init q=value`` texts, or
        ``None`` unless every value is a number and every name known (the full path then
        evaluates them, or reports what is wrong)."""
        params, initial = dict(self.defaults), dict(self.initial)
        for texts, names, target in ((sets, self.parameter_names, params),
                                     (inits, self.state_names, initial)):
            for text in texts:
                name, _, value = (part.strip() for part in text.partition("="))
                if name not in names or not NUMBER.fullmatch(value):
                    return None
                target[name] = float(value)
        if set(self.parameter_names) - set(params) - set(self.unread) or \
                set(self.state_names) - set(initial):
            return None
        return ([float(params.get(n, "nan")) for n in self.parameter_names],
                [float(initial[n]) for n in self.state_names])


def lookup(key: str):
    """``(Prepared, module)`` of the entry ``key``, or ``None`` (no entry, or one that is
    not as recorded, or its module gone or not as recorded)."""
    data = cache.read(_entry(key))
    try:
        prepared = Prepared(**json.loads(data))
        path = cache.folder() / prepared.module
        if cache.read(path) is None:
            return None
        module = compiled.load_library(path, cache.folder() / prepared.interface)
        module.lib.dynsym_dopri5, module.lib.dynsym_outputs_along
    except (OSError, ValueError, TypeError, ImportError, AttributeError):
        return None
    return prepared, module


def store(key: str, prepared: Prepared) -> Path | None:
    """Write the entry ``key`` (atomically: readers see the old entry or the new one);
    ``None`` when the cache cannot be written (no error: the next run derives again)."""
    try:
        return cache.keep(_entry(key), json.dumps(asdict(prepared)).encode("utf-8"))
    except OSError:
        return None


@dataclass(frozen=True, eq=False)
class CachedRun:
    """The motion from a cached module, in lists: what ``dynsym simulate`` reports and
    writes (a :class:`~dynsym.numeric.trajectory.Trajectory` for plots and animations)."""

    t: list
    y: list
    names: tuple
    parameters: dict
    outputs: dict
    events: tuple
    conservative: bool
    tree: tuple
    message: str
    success: bool
    nfev: int
    steps: int
    seconds: float
    balance: str
    units: tuple = ()
    energy_unit: str = ""
    switching: tuple = ()
    reached: float | None = None

    @property
    def energy_drift(self) -> float | None:
        return motion.energy_drift(self.outputs)

    @property
    def balance_error(self) -> float | None:
        return motion.checked_balance(self.balance, self.t, self.outputs)

    @property
    def constraint_error(self) -> float | None:
        return motion.constraint_error(self.outputs)

    def to_csv(self, path) -> Path:
        return motion.write_csv(path, self.names, self.t, self.y, self.units)

    def trajectory(self):
        """The same motion as a :class:`~dynsym.numeric.trajectory.Trajectory`."""
        import numpy as np

        from .trajectory import Trajectory

        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(t=np.array(self.t), y=np.array(self.y).reshape(len(self.t), -1),
                      outputs={k: np.array(v) for k, v in self.outputs.items()},
                      events=tuple((a, b, np.array(c)) for a, b, c in self.events))
        return Trajectory(**values)

    def plot(self, path=None):
        return self.trajectory().plot(path)

    def animate(self, path, **options):
        return self.trajectory().animate(path, **options)


def satisfied(prepared: Prepared, module, p, y0) -> bool:
    """True when the state ``y0`` at ``t = 0`` breaks none of the compiled constraint
    residuals (a cached run that does not is left to the full path, which says where)."""
    ffi, stride = module.ffi, max(len(prepared.output_names), 1)
    out = ffi.new("double[]", stride)
    module.lib.dynsym_outputs_along(1, ffi.new("double[]", [0.0]), ffi.new("double[]", y0),
                                    ffi.new("double[]", p), out)
    named = [(name, out[j]) for j, name in enumerate(prepared.output_names)
             if motion.is_constraint_error(name)]
    return not motion.violations([n for n, _ in named], [v for _, v in named], y0)


def run(prepared: Prepared, module, p, y0, t_end: float, samples: int = 1001,
        settings: Settings = Settings(), progress=None) -> CachedRun:
    """Integrate with the cached ``module`` from ``y0`` with parameters ``p`` (lists in
    the prepared order) to ``t_end``, and evaluate the outputs along the motion."""
    ffi, lib = module.ffi, module.lib
    events = tuple(Event(None, label, terminal, direction)
                   for label, terminal, direction in prepared.events)
    watch, start = reporter(progress, float(t_end)), time.perf_counter()
    solution = labelled(dopri5(module, y0, p, output_times(float(t_end), samples), settings,
                               events, watch), [e.label for e in events])
    seconds = time.perf_counter() - start
    if watch:
        watch(t_end)
    m, width = len(solution.t), len(prepared.output_names)
    stride = max(width, 1)
    out = ffi.new("double[]", m * stride)
    lib.dynsym_outputs_along(m, ffi.new("double[]", solution.t),
                             ffi.new("double[]", [v for row in solution.y for v in row]),
                             ffi.new("double[]", p), out)
    flat = ffi.unpack(out, m * stride)
    outputs = {name: flat[j::stride] for j, name in enumerate(prepared.output_names)}
    return CachedRun(solution.t, solution.y, tuple(prepared.state_names),
                     {name: v for name, v in zip(prepared.parameter_names, p)
                      if not math.isnan(v)}, outputs, solution.events,
                     prepared.conservative, tuple(map(tuple, prepared.tree)), solution.message,
                     solution.success, solution.nfev, solution.steps, seconds, prepared.balance,
                     tuple(prepared.units), prepared.energy_unit, tuple(prepared.switching),
                     solution.reached)
