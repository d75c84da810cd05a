"""Simulations of models with units: a US customary model moves as its SI twin; numbers
with units on the command line are converted; the CSV says each column's unit."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

import dynsym
from dynsym.cli import EXIT_INPUT, EXIT_OK, main
from dynsym.numeric import plots

TWIN = Path(__file__).parent / "units_twin"
FOOT = 0.3048


@pytest.fixture(scope="module")
def twins():
    return tuple(dynsym.load(TWIN / f"cart_pendulum_{s}.dyn").simulate(3.0, samples=301)
                 for s in ("si", "us"))


def test_the_us_model_moves_as_its_si_twin(twins):
    si, us = twins
    assert np.ptp(si["x"]) > 0.5 and np.ptp(si["theta"]) > 0.5      # it does move
    np.testing.assert_allclose(us["x"] * FOOT, si["x"], atol=1e-7)
    np.testing.assert_allclose(us["x'"] * FOOT, si["x'"], atol=1e-7)
    np.testing.assert_allclose(us["theta"], si["theta"], atol=1e-7)
    np.testing.assert_allclose(us["theta'"], si["theta'"], atol=1e-7)


def test_each_twin_keeps_its_own_numbers(twins):
    si, us = twins
    assert us.parameters == pytest.approx({"m": 1, "l": 3, "g": 32.174048556430446,
                                           "k": 10, "c": 1})
    assert si.parameters["l"] == pytest.approx(0.9144)
    assert (si.units, us.units) == (("m", "rad", "m/s", "rad/s"), ("ft", "rad", "ft/s", "rad/s"))


def test_the_csv_header_carries_units_and_set_converts(tmp_path):
    out = tmp_path / "us.csv"
    status = main(["simulate", str(TWIN / "cart_pendulum_us.dyn"), "--t-end", "0.1",
                   "--samples", "3", "--set", "l=0.9144[m]", "--init", "x=0.6096 [m]",
                   "--out", str(out)])
    assert status == EXIT_OK
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["t [s]", "x [ft]", "theta [rad]", "x' [ft/s]", "theta' [rad/s]"]
    assert float(rows[1][1]) == pytest.approx(2)


def test_a_value_of_the_wrong_dimension_is_refused(capsys):
    status = main(["simulate", str(TWIN / "cart_pendulum_us.dyn"), "--set", "g=9.8[m/s]",
                   "--init", "theta'=1[rad]"])
    assert status == EXIT_INPUT
    err = capsys.readouterr().err
    assert "--set g:1:1: error: 9.8 [m/s] has the dimension of a velocity (ft/s)" in err
    assert "expected an angular velocity or a frequency (1/s) for --init theta'" in err


def test_the_energy_axis_of_the_plot_is_in_the_files_system(tmp_path, monkeypatch):
    """The balance panel's vertical axis says its unit (lbf*ft in a US file, N*m in SI),
    on a run and on one served from the compile cache (the PNG dynsym simulate --plot
    writes); a file without units keeps its label."""
    def labels(figure):
        return [ax.get_ylabel() for ax in figure.axes]
    for system, unit in (("us", "lbf*ft"), ("si", "N*m")):
        run = dynsym.load(TWIN / f"cart_pendulum_{system}.dyn").simulate(0.1, samples=3)
        assert labels(run.plot()) == ["coordinates", f"energy [{unit}]"]
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / "cache"))
    drawn, real = [], plots.plot_trajectory
    monkeypatch.setattr(plots, "plot_trajectory", lambda *a: drawn.append(real(*a)) or drawn[-1])
    command = ["simulate", str(TWIN / "cart_pendulum_us.dyn"), "--t-end", "0.1", "--samples", "3"]
    assert main(command) == EXIT_OK                                 # fills the cache
    assert main(command + ["--plot", str(tmp_path / "us.png")]) == EXIT_OK
    assert [labels(figure) for figure in drawn] == [["coordinates", "energy [lbf*ft]"]]
    assert (tmp_path / "us.png").read_bytes()[:4] == b"\x89PNG"
    plain = dynsym.parse("constants k = 4\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\nparticle P, mass 1\nspring P, O: k\n"
                         "initial x = 1, x' = 0")
    assert labels(plain.simulate(0.1, samples=3).plot()) == ["coordinates",
                                                             "energy (model units)"]
