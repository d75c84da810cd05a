"""Trajectory files: CSV, PNG, GIF."""

import csv
import io

import numpy as np
import pytest
from PIL import Image

from dynsym.numeric import simulate


@pytest.fixture(scope="module")
def double(models):
    return simulate(models["double"], 2.0, {"m1": 1, "m2": 1, "l1": 1, "l2": 1}, samples=41)


def test_csv_has_the_state_header_and_every_row(double, tmp_path):
    path = double.to_csv(tmp_path / "traj.csv")
    rows = list(csv.reader(path.open()))
    assert rows[0] == ["t", "q1", "q2", "q1'", "q2'"]
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (41, 5)
    assert np.array_equal(data[:, 0], double.t) and np.array_equal(data[:, 1:], double.y)


def test_plot_is_a_png_with_energy_drift(double, tmp_path):
    from dynsym.numeric.plots import _panels

    assert [title for title, _ in _panels(double)] == ["coordinates", "energy drift E(t) - E(0)"]
    figure = double.plot(tmp_path / "traj.png")
    with Image.open(tmp_path / "traj.png") as image:
        assert image.format == "PNG" and image.size[1] > image.size[0] / 2
    assert [ax.get_ylabel() for ax in figure.axes] == ["coordinates", "energy (model units)"]
    assert figure.axes[-1].get_xlabel() == "time t"


def test_plot_without_a_path_writes_nothing_and_shows_inline(double, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    figure = double.plot()
    assert list(tmp_path.iterdir()) == []
    with Image.open(io.BytesIO(figure._repr_png_())) as image:     # what Jupyter shows
        assert image.format == "PNG"


def test_animation_is_a_gif_of_the_points(double, tmp_path):
    path = double.animate(tmp_path / "anim.gif", frames=10)
    with Image.open(path) as image:
        assert image.format == "GIF" and image.n_frames == 10
    assert double.points == ("O", "P", "Q") and double.tree == (("P", "O"), ("Q", "P"))
    assert np.allclose(np.linalg.norm(double.positions("P"), axis=1), 1.0)


def test_three_dimensional_animation(models, tmp_path):
    tr = simulate(models["top"], 1.0, initial={"a": 0.1, "b": 0.2, "c": 0.3, "w1": 1.0,
                                                "w2": 0.1, "w3": 0.5}, samples=11)
    with Image.open(tr.animate(tmp_path / "top.gif", frames=5)) as image:
        assert image.n_frames == 5


def test_printed_a_run_is_one_line_of_what_it_holds(double):
    shown = repr(double)
    assert shown == ("<Trajectory t = 0 .. 2 (41 samples), states q1, q2, q1', q2': "
                     f"{double.message}>") and "\n" not in shown and "array" not in shown


def test_constraint_errors_are_labelled_as_derive_names_the_constraints(models, tmp_path):
    """The plot's legend says ``constraint 1`` (derive's row label), not the output
    column ``C1``."""
    from dynsym.numeric.plots import _panels

    tr = simulate(models["circle"], 0.5, initial={"x": 0.6, "y": -0.8, "x'": 0.0},
                  samples=11)
    title, curves = _panels(tr)[-1]
    assert title == "constraint error"
    assert list(curves) == ["constraint 1", "constraint 1 at velocity level"]
    figure = tr.plot(tmp_path / "circle.png")
    assert [t.get_text() for t in figure.axes[-1].get_legend().get_texts()] == list(curves)
