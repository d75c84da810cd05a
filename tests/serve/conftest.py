"""A folder of problems for the web checker's tests, and clients of its application."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from dynsym.serve.app import RequestLimits, create_app
from dynsym.serve.store import Store

SLOTTED = Path("problems/ch1/ex1_06_slotted_guide.dyn")
#: Right answers of the slotted guide (the catalogue's).
RIGHT = {"v": "[-3, 3*sqrt(3), 0]", "a": "-36*N.y", "sdot": "6", "a_n": "18"}


@pytest.fixture(scope="session")
def problems(tmp_path_factory) -> Path:
    """``slotted`` (Example 1.6), ``ch9/broken`` (an unusable file) and a hidden file."""
    folder = tmp_path_factory.mktemp("problems")
    shutil.copyfile(SLOTTED, folder / "slotted.dyn")
    (folder / "ch9").mkdir()
    (folder / "ch9" / "broken.dyn").write_text("frame N\nfind vel(P, N)\n")
    (folder / ".hidden.dyn").write_text("frame N\n")
    (folder / "spin.dyn").write_text("# A disc spins at $\\omega = 3$ rad/s. Its angular velocity?\n"
                                     "frame N\nframe A = rotate(N, z, 3*t)\n"
                                     "find w = angvel(A, N) in N\n")
    return folder


def client_of(app):
    from starlette.testclient import TestClient      # needs httpx2 (the test extra)
    return TestClient(app)


@pytest.fixture
def store():
    return Store("sqlite://")


@pytest.fixture
def served(problems, store):
    """A client of a server with tokens: ``(client, store, student token, instructor
    token)``."""
    app = create_app(problems, store, jobs=2, limits=RequestLimits(check_burst=100))
    with client_of(app) as client:
        yield client, store, store.issue("ada"), store.issue("prof", role="instructor")
