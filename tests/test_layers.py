"""The layers of the data flow (docs/architecture.md) hold: import-linter's contracts of
pyproject.toml are kept, and no module of dynsym imports itself through others."""

from __future__ import annotations

import tomllib
from pathlib import Path

import grimp
import pytest
from importlinter import cli

ROOT = Path(__file__).resolve().parents[1]
CONFIG = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]


@pytest.fixture(scope="module")
def graph():
    return grimp.build_graph("dynsym", cache_dir=None)


def test_import_linter_contracts_are_kept(monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    status = cli.lint_imports(no_cache=True, no_logo=True)
    report = capsys.readouterr().out
    assert status == cli.EXIT_STATUS_SUCCESS, report


def test_the_contracts_ignore_no_import_of_dynsym():
    for contract in CONFIG["contracts"]:
        ignored = [i for i in contract.get("ignore_imports", []) if "dynsym" in i]
        assert not ignored, f"{contract['id']} ignores {ignored}"


def _layers() -> tuple:
    (contract,) = (c for c in CONFIG["contracts"] if c["type"] == "layers")
    return tuple({f"dynsym.{name.strip()}" for name in layer.split("|")}
                 for layer in contract["layers"])


def test_the_layers_name_every_module_and_package_of_dynsym(graph):
    named = set().union(*_layers())
    children = {m for m in graph.modules if m.count(".") == 1}
    assert children == named


def test_an_upward_import_breaks_the_layers(graph):
    """The layers as configured catch an import from a low layer into a high one (the
    lazy ``model.simulate`` import this contract was written against)."""
    layers = _layers()
    assert not graph.find_illegal_dependencies_for_layers(layers=layers)
    graph.add_import(importer="dynsym.model.model", imported="dynsym.numeric.simulation")
    try:
        broken = graph.find_illegal_dependencies_for_layers(layers=layers)
    finally:
        graph.remove_import(importer="dynsym.model.model",
                            imported="dynsym.numeric.simulation")
    assert {(d.importer, d.imported) for d in broken} == {("dynsym.model", "dynsym.numeric")}


def test_no_import_circle_among_dynsyms_modules(graph):
    circles = []
    for module in sorted(graph.modules):
        for imported in sorted(graph.find_modules_directly_imported_by(module)):
            if imported.startswith("dynsym") and graph.chain_exists(importer=imported,
                                                                   imported=module):
                back = graph.find_shortest_chain(importer=imported, imported=module)
                circles.append(" -> ".join((module, *back)))
    assert not circles, "import circles:\n" + "\n".join(circles)
