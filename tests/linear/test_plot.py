"""The eigenvalue figure: a PNG of the expected size with the stable range shaded."""

from __future__ import annotations

import matplotlib.image as mpimg
import numpy as np
import sympy as sp

from dynsym.linear.plot import plot_sweep
from dynsym.linear.sweep import Crossing, Sweep


def test_png_with_shaded_stable_range(tmp_path):
    values = np.linspace(0, 10, 11)
    eigen = np.array([[1 - 0.5 * v + 1j, 1 - 0.5 * v - 1j] for v in values])
    sweep = Sweep(sp.Symbol("v"), values, eigen, ("x", "x'"), (Crossing(2.0, True, True),))
    path = plot_sweep(sweep, tmp_path / "eigen.png")
    image = mpimg.imread(path)
    assert image.shape[:2] == (600, 840)
    # the shaded range (green, light) right of v = 2 and not left of it
    row = image[300, :, :3]
    greenish = (row[:, 1] > row[:, 0] + 0.03) & (row[:, 1] > row[:, 2] + 0.03)
    columns = np.flatnonzero(greenish)
    assert columns.size > 300
    assert columns.min() > 840 * 0.2


def test_the_vertical_axis_holds_every_eigenvalue():
    """A gyroscope's eigenvalues reach +-49 over the sweep: the axis was clipped to +-10,
    which left half of the figure empty."""
    from dynsym.linear.plot import vertical_limit
    eigen = np.array([[49 + 0j, -49 + 0j], [0.5 + 33j, 0.5 - 33j], [np.nan, 1]])
    assert 49 < vertical_limit(eigen) < 55
    assert vertical_limit(np.zeros((3, 2), complex)) == 1.0


def test_the_legend_hides_no_point():
    """Below the axes: in their upper right corner it hid the largest eigenvalues."""
    from dynsym.linear.plot import sweep_figure
    values = np.linspace(0, 5, 11)
    eigen = np.array([[np.sqrt(complex(v * v - 9.81)), -np.sqrt(complex(v * v - 9.81))]
                      for v in values])
    figure = sweep_figure(Sweep(sp.Symbol("Omega"), values, eigen, ("x", "x'"), ()))
    figure.canvas.draw()
    (legend,) = figure.legends
    (axes,) = figure.axes
    assert legend.get_window_extent().y1 <= axes.get_window_extent().y0


def test_the_first_and_last_values_are_drawn_whole():
    """The horizontal axis ended at the first and last values: their dots were cut in
    half at the frame. Half a step of room is left at each end."""
    from dynsym.linear.plot import sweep_figure
    values = np.linspace(2, 10, 9)
    eigen = np.array([[-0.1 + v * 1j, -0.1 - v * 1j] for v in values])
    figure = sweep_figure(Sweep(sp.Symbol("K"), values, eigen, ("x", "x'"), ()))
    low, high = figure.axes[0].get_xlim()
    assert low < 2 and high > 10
    assert np.isclose(2 - low, 0.5) and np.isclose(high - 10, 0.5)
