"""The bundled files, mutated as a student's slip would (a line lost or doubled, a frame or
an axis swapped, a number changed, a token dropped or a bracket added), through ``dynsym
derive``: every one ends in a result or in an error at its file, line and column, never in
a traceback or without end. The mutations come from a fixed seed; they found a singular
mass matrix raised from sympy, a solve that did not end and whole-model errors without the
file."""

from __future__ import annotations

import random
import re
from pathlib import Path

import pytest

from dynsym.budget import OverBudget, cpu_budget
from dynsym.cli import EXIT_INPUT, EXIT_OK, main

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted([*ROOT.glob("problems/*/*.dyn"), *ROOT.glob("tests/acceptance/trial*/*.dyn")])
TOKEN = re.compile(r"[A-Za-z_][A-Za-z_0-9']*|\d+(?:\.\d+)?|\S")
#: CPU seconds one mutated file may take (the slowest bundled file takes about 5).
SECONDS = 40.0


def _swap_frames(lines, i, rng):
    frames = sorted({m for line in lines for m in re.findall(r"^\s*frame\s+(\w+)", line)})
    if len(frames) > 1:
        a, b = rng.sample(frames, 2)
        lines[i] = re.sub(rf"\b{a}\b", b, lines[i])


def _swap_axes(lines, i, rng):
    lines[i] = re.sub(r"\.([xyz])\b", lambda m: "." + rng.choice("xyz"), lines[i])


def _change_number(lines, i, rng):
    numbers = list(re.finditer(r"(?<![\w.])\d+(?:\.\d+)?", lines[i]))
    if numbers:
        m = rng.choice(numbers)
        lines[i] = lines[i][:m.start()] + rng.choice(["0", "2.5", "1e-9", "(-1)"]) + \
            lines[i][m.end():]


def _drop_token(lines, i, rng):
    tokens = list(TOKEN.finditer(lines[i]))
    if tokens:
        m = rng.choice(tokens)
        lines[i] = lines[i][:m.start()] + lines[i][m.end():]


def _insert_character(lines, i, rng):
    j = rng.randrange(len(lines[i]) + 1)
    lines[i] = lines[i][:j] + rng.choice("()[],=:*+-/^'.") + lines[i][j:]


def _lose_line(lines, i, rng):
    del lines[i]


def _double_line(lines, i, rng):
    lines.insert(rng.randrange(len(lines) + 1), lines[i])


def _rename(lines, i, rng):
    tokens = [m for m in TOKEN.finditer(lines[i]) if m.group()[0].isalpha()]
    names = sorted({t for line in lines for t in TOKEN.findall(line) if t[0].isalpha()})
    if tokens:
        m = rng.choice(tokens)
        lines[i] = lines[i][:m.start()] + rng.choice(names) + lines[i][m.end():]


MUTATIONS = [_swap_frames, _swap_axes, _change_number, _drop_token, _insert_character,
             _lose_line, _double_line, _rename]


def mutated(seed: int) -> tuple[Path, str, str]:
    """``(file, mutation's name, text)`` for ``seed``."""
    rng = random.Random(seed)
    path = rng.choice(FILES)
    lines = path.read_text(encoding="utf-8").splitlines()
    statements = [i for i, line in enumerate(lines)
                  if line.strip() and not line.lstrip().startswith("#")]
    mutation = rng.choice(MUTATIONS)
    mutation(lines, rng.choice(statements), rng)
    return path, mutation.__name__, "\n".join(lines) + "\n"


@pytest.mark.parametrize("seed", range(48))
def test_a_mutated_file_gives_a_result_or_a_located_error(seed, tmp_path, capsys):
    original, how, text = mutated(seed)
    path = tmp_path / original.name
    path.write_text(text, encoding="utf-8")
    try:
        with cpu_budget(SECONDS):
            status = main(["derive", str(path), "--format", "json"])
    except OverBudget:
        pytest.fail(f"{original.name} after {how}: no end within {SECONDS:g} CPU s")
    err = capsys.readouterr().err
    assert status in (EXIT_OK, EXIT_INPUT), err
    if status == EXIT_INPUT:
        assert re.match(rf"{re.escape(str(path))}(:\d+:\d+)?: error: ", err), \
            f"{original.name} after {how}: {err}"
