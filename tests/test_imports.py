"""Each command imports what it uses: the modules of other commands, formats and options
are not loaded (each costs its start-up time, issue 13)."""

from __future__ import annotations

import pytest

from tests.imports import command_imports
from tests.models import chain


def _loaded(modules: set, packages) -> list:
    """The ``packages`` (or modules in them) among ``modules``."""
    return sorted(m for m in modules for p in packages if m == p or m.startswith(p + "."))


#: What no derive of a file without robots, finds or --explain needs.
NOT_DERIVE = ("dynsym.serve", "dynsym.numeric", "dynsym.build.urdf", "dynsym.model.robot",
              "dynsym.trace", "dynsym.eom.linearize", "dynsym.eom.operating",
              "dynsym.check", "dynsym.codegen", "dynsym.linear")


@pytest.fixture(scope="module")
def pendulum(tmp_path_factory):
    path = tmp_path_factory.mktemp("imports") / "chain.dyn"
    path.write_text(chain(3), encoding="utf-8")
    return path


def test_a_json_derive_loads_no_other_command_nor_the_latex_printer(pendulum):
    modules = command_imports("derive", pendulum, "--format", "json")
    assert _loaded(modules, NOT_DERIVE + ("dynsym.output.result_latex",)) == []


def test_a_text_derive_loads_no_other_command(pendulum):
    modules = command_imports("derive", pendulum)
    assert _loaded(modules, NOT_DERIVE) == []


def test_check_loads_neither_the_web_checker_nor_the_simulator(tmp_path):
    answers = tmp_path / "answers.toml"
    answers.write_text("[answers]\nv = '[-3, 3*sqrt(3), 0]'\n", encoding="utf-8")
    modules = command_imports("check", "problems/ch1/ex1_06_slotted_guide.dyn",
                              "--answers", answers)
    assert _loaded(modules, ("dynsym.serve", "dynsym.numeric", "dynsym.codegen",
                             "dynsym.linear", "dynsym.build.urdf")) == []


def test_simulate_loads_neither_the_web_checker_nor_the_answer_checker(pendulum, tmp_path,
                                                                     monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / "cache"))
    modules = command_imports("simulate", pendulum, "--t-end", "0.1", "-o",
                              tmp_path / "motion.csv")
    assert _loaded(modules, ("dynsym.serve", "dynsym.check", "dynsym.codegen",
                             "dynsym.linear")) == []
