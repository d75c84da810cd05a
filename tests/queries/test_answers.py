"""The queries answered apart from the equations of motion: a file that only derives them
does not import what answers them (the solver); every problem of the queries is reported at
its statement, and the queries at an instant whose solve failed are skipped."""

from __future__ import annotations

import pytest

import dynsym
from dynsym.errors import DynsymError, ErrorCollector
from dynsym.queries.answers import answered
from tests.imports import derive_imports
from tests.models import pendulum


def test_equations_alone_do_not_import_the_solver(tmp_path):
    """(``dynsym derive`` of a file that asks only for the equations of motion.)"""
    path = tmp_path / "pendulum.dyn"
    path.write_text(pendulum(extra="eom kane"), encoding="utf-8")
    assert not derive_imports(path, "dynsym.queries.solve")


def test_each_problem_at_its_statement_and_a_failed_solve_skips_its_instant():
    model = dynsym.parse(pendulum("m, g, l", "instant S: theta = 0, theta' = 0\n"
                                  "solve l at S: theta' = 1\n"            # (line 11)
                                  "find vel(P, N) in N at S\n"
                                  "find mag(vel(P, N))/theta' at theta' = 0\n"))
    errors = ErrorCollector()
    items = answered(model, model.queries, {i.name: i for i in model.instants}, errors)
    assert items == []
    with pytest.raises(DynsymError) as raised:
        errors.raise_if_any(DynsymError)
    spans = [d.span for d in raised.value.diagnostics]
    assert [(s.line, s.column, s.end_line) for s in spans] == [(11, 1, 11), (13, 1, 13)]
    assert "undefined at this instant" in raised.value.render()
