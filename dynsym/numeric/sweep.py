"""Parameter studies: many simulations of one compiled model, a table of the parameters
and what each run recorded, on this machine's processes or on a Dask cluster.

A study is prepared once (parsed, derived, compiled: :func:`prepare`) and runs each row
with the compiled Dormand-Prince stepper (:func:`dynsym.numeric.stepper.dopri5`). A row
records, for each ``--record`` expression, its final value and its minimum and maximum
over the output times, and for each ``--record-when`` expression the time of its first
zero crossing (NaN when there is none) and the number of crossings. A run that fails (a
step size that collapses, a state that is no longer finite, a parameter the model
refuses) spoils only its own row: its ``status`` says why and its records are NaN.

Rows run in chunks: on ``jobs`` forked processes of this machine (each inherits the
compiled study) or, with a scheduler address, on a Dask cluster whose workers prepare the
study once each from the model's text (the compile cache on disk is shared where the
workers share a disk).

Examples
--------
>>> import tempfile, os
>>> os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp()
>>> text = '''constants m = 1, k, c = 0
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... spring P, O: k
... damper P, O: c
... initial x = 1, x' = 0'''
>>> spec = Spec(ranges=(Range.parse("k=1:4:2"),), t_end=1.0, records=("x",))
>>> table = run_study(text.encode(), "oscillator.dyn", spec)
>>> [round(v, 6) for v in table["x final"]]             # cos(sqrt(k) t) at t = 1
[0.540302, -0.416147]
>>> table["status"]
['ok', 'ok']
"""

from __future__ import annotations

import itertools
import math
import os
import uuid
from dataclasses import dataclass, field

import numpy as np

from ..errors import Diagnostic, DynsymError, ModelError
from .stepper import Event, Settings, dopri5, output_times

#: Rows per chunk sent to a process or a Dask worker (at most).
CHUNK = 250


@dataclass(frozen=True)
class Range:
    """The values of one constant in a study: ``count`` equally spaced from ``start`` to
    ``stop`` (``NAME=START:STOP:COUNT``), or one value (``NAME=VALUE``: ``count`` 1)."""

    name: str
    start: float
    stop: float
    count: int = 1

    def __post_init__(self):
        if self.count < 1 or not (math.isfinite(self.start) and math.isfinite(self.stop)):
            raise ValueError(f"{self.name}: a range has finite ends and at least one value")

    @staticmethod
    def parse(text: str) -> "Range":
        """``k=1:10:50`` or ``k=2.5``.

        Raises
        ------
        ValueError
            Saying what was expected.

        Examples
        --------
        >>> Range.parse("k=1:10:4").values, Range.parse("c=0.5").values
        ([1.0, 4.0, 7.0, 10.0], [0.5])
        """
        name, sep, span = text.partition("=")
        parts = span.split(":")
        try:
            if not sep or not name.strip() or len(parts) not in (1, 3):
                raise ValueError
            if len(parts) == 1:
                return Range(name.strip(), float(parts[0]), float(parts[0]))
            return Range(name.strip(), float(parts[0]), float(parts[1]), int(parts[2]))
        except ValueError:
            raise ValueError(f"{text!r}: expected NAME=START:STOP:COUNT (k=1:10:50) or "
                             "NAME=VALUE") from None

    @property
    def values(self) -> list:
        return [float(v) for v in np.linspace(self.start, self.stop, self.count)]


@dataclass(frozen=True)
class Spec:
    """What a study runs: the constants' ranges, ``random`` rows drawn uniformly in the
    ranges (0: the grid of every combination), the initial values (``--init`` texts),
    the ``records`` and ``record_when`` expressions (texts), the end time, output times
    and tolerances."""

    ranges: tuple = ()
    random: int = 0
    seed: int = 0
    inits: tuple = ()
    records: tuple = ()
    record_when: tuple = ()
    t_end: float = 10.0
    samples: int = 201
    settings: Settings = field(default_factory=lambda: Settings(rtol=1e-6, atol=1e-8))

    def __post_init__(self):
        problems = [text for text, bad in (
            (f"--random {self.random}: not a count of rows", self.random < 0),
            (f"--t-end {self.t_end:g}: not after t = 0", not self.t_end > 0),
            (f"--samples {self.samples}: fewer than 2 output times", self.samples < 2))
            if bad]
        if problems:
            raise ModelError([Diagnostic(text) for text in problems])

    def rows(self) -> list:
        """Each row's values of the ranged constants, by name.

        >>> Spec((Range("k", 1, 2, 2), Range("c", 0, 1, 2))).rows()
        [{'k': 1.0, 'c': 0.0}, {'k': 1.0, 'c': 1.0}, {'k': 2.0, 'c': 0.0}, {'k': 2.0, 'c': 1.0}]
        """
        names = [r.name for r in self.ranges]
        if self.random:
            rng = np.random.default_rng(self.seed)
            draws = [rng.uniform(r.start, r.stop, self.random) for r in self.ranges]
            return [dict(zip(names, map(float, row))) for row in zip(*draws)] if draws \
                else [{} for _ in range(self.random)]
        return [dict(zip(names, map(float, row)))
                for row in itertools.product(*(r.values for r in self.ranges))]


@dataclass(frozen=True, eq=False)
class Study:
    """A study's compiled model: the right-hand side, the parameter defaults and the
    initial state (``None`` when it depends on a ranged constant: then solved per row)."""

    rhs: object
    spec: Spec
    initial: dict
    y0: list | None

    def columns(self) -> list:
        names = [r.name for r in self.spec.ranges]
        for text in self.spec.records:
            names += [f"{text} final", f"{text} min", f"{text} max"]
        for text in self.spec.record_when:
            names += [f"{text} first", f"{text} count"]
        return names + ["status", "steps"]

    def run(self, values: dict) -> dict:
        """One row: the ranged ``values`` and what the run recorded (NaN and the reason
        in ``status`` when it failed)."""
        row = dict.fromkeys(self.columns(), math.nan)
        row.update(values, steps=0)
        try:
            row.update(self._run(values))
        except (DynsymError, ValueError, ArithmeticError) as exc:
            message = exc.diagnostics[0].message if isinstance(exc, DynsymError) else str(exc)
            row["status"] = f"error: {message}"
        return row

    def _run(self, values: dict) -> dict:
        from .initial import initial_state

        rhs, spec = self.rhs, self.spec
        p = rhs.parameter_vector(values)
        y0 = self.y0 if self.y0 is not None else initial_state(
            rhs.system, self.initial, dict(zip(rhs.parameter_names, map(float, p))))
        module = rhs.functions.module
        times = output_times(spec.t_end, spec.samples)
        events = [Event(None, label) for label in rhs.event_names]
        solution = dopri5(module, list(y0), list(p), times, spec.settings, events, flat=True)
        out = {"status": "ok" if solution.success else solution.message,
               "steps": solution.steps}
        width = len(rhs.output_names)
        if not solution.success:        # what it reached is not the motion asked for
            return out
        if spec.records:
            flat = module.ffi.new("double[]", len(solution.t) * width)
            module.lib.dynsym_outputs_along(
                len(solution.t), module.ffi.new("double[]", solution.t),
                module.ffi.new("double[]", solution.y),
                module.ffi.new("double[]", list(p)), flat)
            table = np.frombuffer(module.ffi.buffer(flat), dtype=float).reshape(-1, width)
            for j, text in enumerate(spec.records):
                column = table[:, j]
                out.update({f"{text} final": float(column[-1]), f"{text} min":
                            float(column.min()), f"{text} max": float(column.max())})
        for k, text in enumerate(spec.record_when):
            times_k = [when for index, when, _ in solution.events if index == k]
            out.update({f"{text} first": times_k[0] if times_k else math.nan,
                        f"{text} count": len(times_k)})
        return out


def prepare(data: bytes, name: str, spec: Spec) -> Study:
    """Parse, derive and compile the model of the file ``name`` whose bytes are ``data``
    (a ``.urdf`` robot is converted) for ``spec``.

    Raises
    ------
    DynsymError
        For a bad model, an unknown constant in a range, an expression that is not one of
        the model's, or no C compiler.
    """
    import sympy as sp

    from ..build.source import parse, source_text
    from .options import expression, range_sign_problems, simulation_options
    from .rhs import make_rhs

    model = parse(source_text(name, data), name)
    options = simulation_options(model, (), spec.inits, (), spec.record_when)
    constants = {c.name for c in model.constants}
    unknown = [r.name for r in spec.ranges if r.name not in constants]
    if unknown:
        raise ModelError(Diagnostic(f"--set {', '.join(unknown)}: not a constant of {name}",
                                    expected="one of " + ", ".join(sorted(constants))))
    signs = [d for r in spec.ranges
             for d in range_sign_problems(model, "--set", r.name, (r.start, r.stop))]
    if signs:
        raise ModelError(signs)
    records = {f"r{j}": expression(model, "--record", t) for j, t in enumerate(spec.records)}
    rhs = make_rhs(model, backend="c", events=[e.expr for e in options.events],
                   expressions=records, given=tuple(r.name for r in spec.ranges))
    from .initial import initial_state, initial_values

    # every needed constant has a value (else the whole study is refused, not each row)
    first = dict(zip(rhs.parameter_names, map(float, rhs.parameter_vector(
        {r.name: r.start for r in spec.ranges}))))
    ranged = {r.name for r in spec.ranges}
    given = {**initial_values(model), **options.initial}
    fixed = not any(str(s) in ranged for v in given.values()
                    for s in getattr(sp.sympify(v), "free_symbols", ()))
    y0 = initial_state(rhs.system, options.initial, first) if fixed else None
    return Study(rhs, spec, options.initial, y0)


#: The study this process runs (a forked child inherits it); Dask workers' studies by run.
_LOCAL: dict = {}
_DASK_STUDIES: dict = {}


def _local_chunk(rows: list) -> list:
    return [_LOCAL["study"].run(row) for row in rows]


def _dask_chunk(data: bytes, name: str, spec: Spec, run: str, rows: list) -> list:
    if run not in _DASK_STUDIES:
        _DASK_STUDIES.clear()
        _DASK_STUDIES[run] = prepare(data, name, spec)
    return [_DASK_STUDIES[run].run(row) for row in rows]


def _chunks(rows: list, parts: int) -> list:
    size = max(1, min(CHUNK, math.ceil(len(rows) / max(parts, 1))))
    return [rows[i:i + size] for i in range(0, len(rows), size)]


def run_study(data: bytes, name: str, spec: Spec, jobs: int | None = 1, scheduler=None,
              progress=None) -> dict:
    """The table of the study ``spec`` of the model in the file ``name`` (its bytes
    ``data``): a column
    (list) per name of :meth:`Study.columns`, a row per run in :meth:`Spec.rows` order.

    ``jobs`` processes of this machine run it (``None``: one per CPU), or the Dask
    cluster of ``scheduler`` (``tcp://host:8786``). ``progress`` (optional) is called with
    the fraction of rows done.
    """
    rows = spec.rows()
    if jobs is not None and jobs < 1:
        raise ModelError(Diagnostic(f"--jobs {jobs}: not a number of processes",
                                    expected="1 or more"))
    if scheduler is not None:
        done = _on_dask(data, name, spec, rows, scheduler, progress)
    else:
        study = prepare(data, name, spec)
        jobs = jobs or os.cpu_count() or 1
        done = _on_processes(study, rows, jobs, progress)
    columns = prepare_columns(spec)
    return {c: [row[c] for row in done] for c in columns}


def prepare_columns(spec: Spec) -> list:
    """The columns of a study's table (as :meth:`Study.columns`, without compiling)."""
    return Study(None, spec, {}, None).columns()


def _on_processes(study: Study, rows: list, jobs: int, progress) -> list:
    chunks = _chunks(rows, 4 * jobs if jobs > 1 else 1)
    done = []
    if jobs == 1 or len(chunks) == 1:
        for chunk in chunks:
            done += [study.run(row) for row in chunk]
            _report(progress, len(done), len(rows))
        return done
    import multiprocessing

    _LOCAL["study"] = study
    try:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            for result in pool.imap(_local_chunk, chunks):
                done += result
                _report(progress, len(done), len(rows))
    finally:
        _LOCAL.clear()
    return done


def _report(progress, done: int, total: int) -> None:
    if progress is not None:
        progress(done / total if total else 1.0)


def _on_dask(data: bytes, name: str, spec: Spec, rows: list, scheduler, progress) -> list:
    try:
        from dask.distributed import Client, as_completed
    except ImportError:
        raise DynsymError("a study on a Dask cluster needs dask: pip install "
                          "'dynsym[dask]'") from None
    try:
        client = Client(scheduler, timeout=30)
    except OSError as exc:
        raise DynsymError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
    run, chunks = uuid.uuid4().hex, _chunks(rows, 8 * 4)
    with client:
        futures = {client.submit(_dask_chunk, data, name, spec, run, chunk, pure=False): k
                   for k, chunk in enumerate(chunks)}
        results, count = {}, 0
        for future in as_completed(futures):
            results[futures[future]] = future.result()
            count += len(results[futures[future]])
            _report(progress, count, len(rows))
    return [row for k in range(len(chunks)) for row in results[k]]


def write_table(table: dict, path) -> None:
    """Write ``table`` (columns by name) as Parquet (``.parquet``, needs pyarrow) or CSV
    (``-``: on standard output).

    Raises
    ------
    DynsymError
        For Parquet without pyarrow.
    """
    import csv
    import sys
    from pathlib import Path

    from ..streams import is_stdio

    def rows(out, **options) -> None:
        writer = csv.writer(out, **options)
        writer.writerow(list(table))
        writer.writerows(zip(*table.values()))
    if is_stdio(path):
        rows(sys.stdout, lineterminator="\n")
        return
    path = Path(path)
    if path.suffix.lower() == ".parquet":
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            raise DynsymError("writing Parquet needs pyarrow: pip install 'dynsym[sweep]', "
                              "or write CSV (-o results.csv)") from None
        pq.write_table(pa.table(table), str(path))
        return
    with open(path, "w", newline="", encoding="utf-8") as out:
        rows(out)
