"""Every notebook under notebooks/ executes without error, its stored outputs are those it
shows when executed again (so that it reads as it runs where it is read without running,
such as a repository's page), and it shows the key results of its worked examples: each
executed notebook's outputs are read back (the ``text/plain`` of the results it displays,
the lines it prints) and the values checked against the seed catalogue's verified answers
(``Ex 1.2`` etc. below) at random signed points.

The stored outputs are written by ``python -m tests.test_notebooks`` (from the checkout,
with the checkout on ``PYTHONPATH``): every notebook executed again, in place."""

from __future__ import annotations

import base64
import functools
import io
import math
import random
import re
from pathlib import Path

import nbformat
import pytest
import sympy as sp
from nbclient import NotebookClient
from PIL import Image
from sympy.core.function import AppliedUndef

#: The notebooks are executed once per worker: these tests and the documentation site's
#: (built from the executed notebooks) share one (pyproject's ``--dist loadgroup``).
pytestmark = pytest.mark.xdist_group("notebooks")

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


@functools.cache
def executed(name: str):
    path = next(p for p in NOTEBOOKS if p.name == name)
    notebook = nbformat.read(path, as_version=4)
    # each cell's outputs are replaced as it runs; no timestamps: the notebook is stored
    NotebookClient(notebook, timeout=600, kernel_name="python3", record_timing=False,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    return notebook


#: A number in shown text, compared with a tolerance: the last digits of a simulation's
#: figures (an energy drift of 1e-13) depend on the floating-point library and compiler.
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?\d+[eE][-+]?\d+")


def shown(notebook) -> list:
    """What each code cell shows, to compare: per output its kind, stream, formats, text
    with the numbers taken out (and the numbers), and the pixel size of an image (its
    bytes depend on matplotlib's and FreeType's versions)."""
    cells = []
    for cell in (c for c in notebook.cells if c.cell_type == "code"):
        outputs = []
        for output in _printed_whole(cell.get("outputs", [])):
            data = output.get("data", {})
            texts = [output.get("text", "")] + [data[k] for k in sorted(data)
                                                  if k.startswith("text/")]
            image = data.get("image/png")
            outputs.append((output.output_type, output.get("name"), sorted(data),
                            [NUMBER.sub("#", t) for t in texts],
                            [float(n) for t in texts for n in NUMBER.findall(t)],
                            image and Image.open(io.BytesIO(base64.b64decode(image))).size))
        cells.append(outputs)
    return cells


def _printed_whole(outputs: list) -> list:
    """The outputs with each run of printed text (one stream's consecutive outputs) joined:
    the kernel sends what is printed in chunks at its flush timer's ticks, so on a loaded
    machine one ``print`` can arrive as two outputs."""
    joined = []
    for output in outputs:
        if (joined and output.output_type == "stream" == joined[-1].output_type
                and output.name == joined[-1].name):
            joined[-1] = nbformat.v4.new_output("stream", name=output.name,
                                                text=joined[-1].text + output.text)
        else:
            joined.append(output)
    return joined


def _same_output(stored: tuple, fresh: tuple) -> bool:
    numbers, other = stored[4], fresh[4]
    return (stored[:4] == fresh[:4] and stored[5] == fresh[5] and len(numbers) == len(other)
            and all(math.isclose(x, y, rel_tol=1e-6, abs_tol=1e-9)
                    for x, y in zip(numbers, other)))


def same_outputs(stored: list, fresh: list) -> bool:
    """``shown`` of two notebooks: the same but for numbers within 1e-6 (relative) or
    1e-9 (absolute)."""
    return len(stored) == len(fresh) and all(
        len(s) == len(f) and all(map(_same_output, s, f)) for s, f in zip(stored, fresh))


def shown_text(notebook) -> str:
    """Everything the notebook shows as text: printed lines and results' ``text/plain``."""
    parts = []
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            parts.append(output.get("text", "") + output.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


def _balanced(text: str, start: int) -> str:
    """The expression from ``start`` to the first comma or closing bracket at depth 0."""
    depth, i = 0, start
    while i < len(text):
        if text[i] in "([{":
            depth += 1
        elif text[i] in ")]}":
            if depth == 0:
                break
            depth -= 1
        elif text[i] == "," and depth == 0:
            break
        i += 1
    return text[start:i]


T = sp.Symbol("t")
NAMESPACE = {"t": T, "Derivative": sp.Derivative}


def field(text: str, name: str, what: str):
    """The ``what`` (``value`` or ``components`` of the result named ``name``, ``values``
    of the solve at the instant ``name``) in the shown text, read back with sympy."""
    pattern = (rf"SolveResult\(instant='{re.escape(name)}'" if what == "values"
               else rf"name='{re.escape(name)}'")
    anchor = re.search(pattern, text)
    assert anchor, f"{name} is not shown"
    at = text.index(f"{what}=", anchor.end()) + len(what) + 1
    return sp.sympify(_balanced(text, at), locals=dict(NAMESPACE))


def _flat(value) -> list:
    if isinstance(value, (tuple, list, sp.Tuple)):
        return [x for item in value for x in _flat(item)]
    return [sp.sympify(value)]


def same(shown, expected, positive: str = "", points: int = 4) -> bool:
    """``shown`` equals ``expected`` (an expression or nested tuples of them, ``expected``
    as text) at random values of every symbol, function and derivative in them: signed,
    but for the constants named in ``positive`` (declared ``> 0`` by the problem)."""
    shown, expected = _flat(shown), _flat(sp.sympify(expected, locals=dict(NAMESPACE)))
    if len(shown) != len(expected):
        return False
    rng = random.Random(5)
    for a, b in zip(shown, expected):
        both = sp.Tuple(a, b)
        atoms = both.atoms(sp.Derivative) | both.atoms(AppliedUndef) | both.free_symbols
        for _ in range(points):
            values = {x: sp.Float((1 if str(x) in positive.split() else rng.choice((-1, 1)))
                                  * rng.uniform(0.3, 2.0)) for x in atoms}
            rates = {x: v for x, v in values.items() if isinstance(x, sp.Derivative)}
            # a derivative replaced whole, before its function
            difference = complex(sp.N((a - b).xreplace(rates).xreplace(values)))
            scale = 1 + abs(complex(sp.N(b.xreplace(rates).xreplace(values))))
            if abs(difference) > 1e-9 * scale:
                return False
    return True


#: notebook -> the constants its problems declare positive (``constants m > 0, ...``).
POSITIVE = {"ch1_kinematics.ipynb": "a b Omega", "ch2_kinetics.ipynb": "m",
            "ch3_energy.ipynb": "m g l C k m1 m2", "ch4_momentum.ipynb": "m l g K_T",
            "ch5_rigid_bodies.ipynb": "W g r l Nr A C"}

#: notebook -> [(result name, field, expected value, where the value comes from)]
KEY_RESULTS = {
    "ch1_kinematics.ipynb": [
        ("w_m", "components", "(3/sqrt(2), 3/sqrt(2), 5)", "Ex 1.2"),
        ("wdot_m", "components", "(-9/sqrt(2), 21/sqrt(2), 10)", "Ex 1.2"),
        ("rho", "value", "(a**2*Omega**2 + b**2)/(a*Omega**2)", "Ex 1.7 (sdot/rho)"),
        ("v_P", "components", "(12 + 6*sqrt(21)/7, 0, 0)", "Ex 1.17"),
        ("q1", "value", "10*sqrt(21)/3", "Ex 1.17"),
        ("I", "values", "((phi(t), -asin(2/5)), (Derivative(phi(t), t), 3*sqrt(21)/14),"
                        " (Derivative(phi(t), (t, 2)), 20*sqrt(21)/49))",
         "Ex 1.17 (omega_BP, omegadot_BP; r_BP = sqrt(84) i - 4 j, so sin(phi) = -2/5)"),
    ],
    "ch2_kinetics.ipynb": [
        ("EOM", "value", "m*Derivative(y(t), (t, 2)) + c*Derivative(y(t), t) + (k - m*omega(t)**2)"
                         "*y(t) + m*a*Derivative(omega(t), t)", "Ex 2.5"),
        ("N", "value", "-m*(omega(t)**2*a + Derivative(omega(t), t)*y(t) + 2*omega(t)"
                       "*Derivative(y(t), t))", "Ex 2.5"),
    ],
    "ch3_energy.ipynb": [
        ("preload_moment", "value", "m*g*l*cos(theta0)", "Ex 3.4 (F0*C = W*l*cos(th0))"),
        ("p", "value", "sqrt((k*C**2 + m*g*l*sin(theta0))/(m*l**2))", "Ex 3.4"),
        ("T", "value", "m1/2*(omega**2*q(t)**2 + Derivative(q(t), t)**2) + m2/2*(q(t)**2*omega**2"
                       " + 2*omega**2*q(t)*l*sin(theta(t)) + omega**2*l**2*sin(theta(t))**2"
                       " + Derivative(q(t), t)**2 + 2*Derivative(q(t), t)*l"
                       "*Derivative(theta(t), t)*cos(theta(t)) + l**2*Derivative(theta(t), t)**2)",
         "Ex 3.6"),
    ],
    "ch4_momentum.ipynb": [
        ("H_O", "components", "(0, 0, 3*m*l**2*Derivative(theta(t), t))", "Ex 4.7"),
        ("EOM", "value", "3*m*l**2*Derivative(theta(t), (t, 2)) + m*g*l*(2*sin(theta(t))"
                         " + cos(theta(t))) + K_T*theta(t)", "Ex 4.7"),
        ("Omega", "value", "sqrt(2*g/(3*l) + K_T/(3*m*l**2))", "Ex 4.7"),
    ],
    "ch5_rigid_bodies.ipynb": [
        ("h", "components", "(A*Derivative(theta(t), t), A*Derivative(psi(t), t)*sin(theta(t)),"
                            " C*(Derivative(psi(t), t)*cos(theta(t)) + Derivative(phi(t), t)))",
         "Eq. 5.50"),
        ("n", "value", "-Nr*l/r", "Ex 5.1 (n = -N*l/r)"),
        ("H_O", "components", "(W*r**2*(-Nr*l/r)/(2*g), (W*r**2/(4*g) + W*l**2/g)*Nr, 0)",
         "Ex 5.1"),
        ("M_O", "components", "(0, 0, -W*r**2*(-Nr*l/r)*Nr/(2*g))", "Ex 5.1"),
    ],
}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes(path):
    assert executed(path.name).cells


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_stored_outputs_are_those_shown_when_executed(path):
    notebook = nbformat.read(path, as_version=4)
    stored, fresh = shown(notebook), shown(executed(path.name))
    cells = [c for c in notebook.cells if c.cell_type == "code"]
    stale = [cells[i].source.splitlines()[0] for i in range(len(cells))
             if not same_outputs(stored[i:i + 1], fresh[i:i + 1])]
    assert same_outputs(stored, fresh), (
        f"{path.name}: the stored outputs of the cells starting {stale} are stale; store "
        "them again with `PYTHONPATH=. python -m tests.test_notebooks`")


def test_outputs_compare_numbers_loosely_and_the_rest_exactly():
    def notebook(*texts):
        cells = [nbformat.v4.new_code_cell(outputs=[nbformat.v4.new_output(
            "stream", name="stdout", text=text)]) for text in texts]
        return shown(nbformat.v4.new_notebook(cells=cells))
    drift = notebook("energy drift over 2 s: 1.75e-13\n", "x = 0.5")
    assert same_outputs(drift, notebook("energy drift over 2 s: 2.1e-13\n", "x = 0.5"))
    assert not same_outputs(drift, notebook("energy drift over 3 s: 1.75e-13\n", "x = 0.5"))
    assert not same_outputs(drift, notebook("energy drift over 2 s: 1.75e-13\n", "x = 0.6"))
    assert not same_outputs(drift, notebook("energy drift over 2 s: 1.75e-13\n"))


def test_a_print_sent_in_chunks_is_one_output():
    def shown_as(*chunks, name="stdout"):
        return shown(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(outputs=[
            nbformat.v4.new_output("stream", name=name, text=c) for c in chunks])]))
    whole = shown_as("acc(P, N)\n  = [0, 0, 0]\n")
    assert same_outputs(whole, shown_as("acc(P, N)\n  = [0, ", "0, 0]\n"))
    assert not same_outputs(whole, shown_as("acc(P, N)\n  = [0, 0, 1]\n"))
    assert not same_outputs(whole, shown_as("acc(P, N)\n  = [0, 0, 0]\n", name="stderr"))


@pytest.mark.parametrize("name", sorted(KEY_RESULTS))
def test_notebook_shows_the_catalogue_values(name):
    text = shown_text(executed(name))
    wrong = [f"{result} ({source}): shows {field(text, result, what)}, expected {expected}"
             for result, what, expected, source in KEY_RESULTS[name]
             if not same(field(text, result, what), expected, POSITIVE[name])]
    assert not wrong, "\n".join(wrong)


def test_the_kinetic_energy_three_ways_and_the_energy_drift_are_shown():
    """Ex 3.6: T mass by mass, about the hinge and about the mass centre agree (the notebook
    shows their differences); the heavy top conserves its energy (the notebook prints the
    drift)."""
    assert "[0, 0, 0]" in shown_text(executed("ch3_energy.ipynb")).splitlines()
    drift = re.search(r"energy drift over 2 s: (\S+)",
                      shown_text(executed("ch5_rigid_bodies.ipynb")))
    assert drift and float(drift.group(1)) < 1e-8


def test_reading_back_sees_a_wrong_value():
    text = "FindResult(index=1, name='x', value=2*a + b, matrix=None)"
    assert same(field(text, "x", "value"), "b + 2*a")
    assert not same(field(text, "x", "value"), "b - 2*a")
    assert not same(sp.Tuple(1, 2), "(1, 2, 3)")


def test_results_display_as_latex_and_figures_as_images():
    """Jupyter (issue 15, item 6): no cell shows a bare ``FindResult(...)`` repr -- results,
    tuples of them and equations display as LaTeX (``dynsym.init_printing()``) -- and the
    figures of ``model.simulate`` runs are images with labelled axes."""
    raw, images = [], 0
    for path in NOTEBOOKS:
        for cell in executed(path.name).cells:
            for output in cell.get("outputs", []):
                data = output.get("data", {})
                plain = data.get("text/plain", "")
                if ("FindResult(" in plain or "SolveResult(" in plain) \
                        and "text/latex" not in data:
                    raw.append(f"{path.name}: {plain[:60]}")
                images += "image/png" in data
    assert not raw, raw
    assert images >= 5
    sources = "\n".join(c.source for p in NOTEBOOKS for c in executed(p.name).cells)
    assert "solve_ivp" not in sources and sources.count(".simulate(") >= 3


if __name__ == "__main__":
    for notebook_path in NOTEBOOKS:
        nbformat.write(executed(notebook_path.name), notebook_path)
        print(f"stored the outputs of {notebook_path.name}")
