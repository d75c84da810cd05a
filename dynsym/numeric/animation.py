"""GIF animations of a trajectory's points, joined as the model locates them (each point
to the point it is located from), drawn with matplotlib (Agg) and written by Pillow.

Planar motions (one Newtonian axis constant for every point) are drawn in that plane,
others in 3-D.

Examples
--------
>>> import numpy as np, tempfile, pathlib
>>> from dynsym.numeric.trajectory import Trajectory
>>> t = np.linspace(0, 1, 4)
>>> out = {"O.x": 0 * t, "O.y": 0 * t, "O.z": 0 * t,
...        "P.x": np.cos(t), "P.y": np.sin(t), "P.z": 0 * t}
>>> tr = Trajectory(t, np.column_stack([t, t]), ("q", "q'"), outputs=out, tree=(("P", "O"),))
>>> path = animate_trajectory(tr, pathlib.Path(tempfile.mkdtemp()) / "a.gif")
>>> path.read_bytes()[:3]
b'GIF'
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import Diagnostic, ModelError


def _planar_axes(positions: np.ndarray) -> tuple | None:
    """The two axes spanning the motion when the third is constant, else ``None``."""
    spread = np.ptp(positions.reshape(-1, 3), axis=0)
    flat = np.flatnonzero(spread <= 1e-9 * max(float(spread.max()), 1.0))
    if len(flat) == 0:
        return None
    return tuple(i for i in range(3) if i != flat[-1])


def _limits(values: np.ndarray) -> tuple:
    low, high = float(values.min()), float(values.max())
    pad = 0.1 * max(high - low, 1e-6)
    return low - pad, high + pad


def _place(line, coordinates) -> None:
    """Move a line (2-D or 3-D) to new coordinates."""
    line.set_data(coordinates[0], coordinates[1])
    if len(coordinates) == 3:
        line.set_3d_properties(coordinates[2])


def animate_trajectory(trajectory, path, frames: int = 100, fps: int = 20) -> Path:
    """Save a GIF of at most ``frames`` frames, ``fps`` frames per second, at ``path`` (a
    file name or a binary stream)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from PIL import Image

    names = trajectory.points
    if not names:
        raise ModelError(Diagnostic("the model has no point positions to animate"))
    positions = np.stack([trajectory.positions(p) for p in names], axis=1)   # (m, k, 3)
    index = {name: i for i, name in enumerate(names)}
    links = [(index[a], index[b]) for a, b in trajectory.tree if a in index and b in index]
    plane = _planar_axes(positions)
    drawn = plane or (0, 1, 2)
    figure = Figure(figsize=(5, 5), layout="constrained")
    canvas = FigureCanvasAgg(figure)
    ax = figure.add_subplot(projection=None if plane else "3d")
    if plane:
        ax.set_aspect("equal")
    sticks = [ax.plot(*([0, 0] for _ in drawn), color="tab:blue", lw=2)[0] for _ in links]
    dots = ax.plot(*([0] for _ in drawn), "o", color="tab:red", ms=5)[0]
    setters = zip((ax.set_xlim, ax.set_ylim, getattr(ax, "set_zlim", None)),
                  (ax.set_xlabel, ax.set_ylabel, getattr(ax, "set_zlabel", None)), drawn)
    for set_limits, set_label, axis in setters:
        set_limits(*_limits(positions[:, :, axis]))
        set_label("xyz"[axis])
    title = ax.set_title(" ")
    images = []
    for row in np.unique(np.linspace(0, len(trajectory.t) - 1, frames).astype(int)):
        frame = positions[row]
        for stick, (a, b) in zip(sticks, links):
            _place(stick, [frame[[a, b], i] for i in drawn])
        _place(dots, [frame[:, i] for i in drawn])
        title.set_text(f"t = {trajectory.t[row]:.2f}")
        canvas.draw()
        figure.set_layout_engine("none")        # the layout of the first frame, kept
        images.append(Image.fromarray(np.asarray(canvas.buffer_rgba())).convert(
            "P", palette=Image.Palette.ADAPTIVE))
    path = path if hasattr(path, "write") else Path(path)     # a file, or a binary stream
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:],
                   duration=int(1000 / fps), loop=0)
    return path
