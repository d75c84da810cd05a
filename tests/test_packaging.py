"""Packaging (issue 15, item 2): the wheel and the sdist are built from a copy of the
source tree (the wheel from the sdist, as ``python -m build`` does); the wheel is installed
into a fresh virtual environment, where ``dynsym examples`` and ``dynsym derive`` run; the
sdist is unpacked and a subset of its own tests passes there.

The fresh environment gets dynsym from the wheel alone; its dependencies (sympy, numpy,
...) are those of the environment running the tests, made visible through a ``.pth``
file, since the test run cannot download them again."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import tomllib
import zipfile
from pathlib import Path

import pytest
from setuptools import find_packages

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
EXAMPLE = "ch2/ex2_05_mass_on_spring_in_rotating_viscous_slot"
_CACHES = shutil.ignore_patterns(".git", "__pycache__", "*.egg-info", "_build",
                                 ".pytest_cache", ".hypothesis")


def left_behind(folder, names) -> set:
    """What copying the source tree skips: what building or running leaves behind (the
    top-level ``build`` and ``dist`` only: ``dynsym/build`` is a package)."""
    top = {"build", "dist"} & set(names) if Path(folder) == ROOT else set()
    return set(_CACHES(folder, names)) | top


def _env(**extra) -> dict:
    """The environment of a child that must not see this checkout through PYTHONPATH."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    return {**env, **extra}


def test_the_package_list_names_every_package_and_chapter_folder():
    listed = set(PYPROJECT["tool"]["setuptools"]["packages"])
    code = set(find_packages(str(ROOT), include=["dynsym", "dynsym.*"]))
    chapters = {"dynsym.problems"} | {
        "dynsym.problems." + p.name for p in (ROOT / "problems").iterdir()
        if p.is_dir() and any(p.glob("*.dyn"))}
    assert listed == code | chapters
    data = PYPROJECT["tool"]["setuptools"]["package-data"]
    assert all(data.get(name) == ["*.dyn"] for name in chapters)


def test_the_metadata_is_complete():
    project = PYPROJECT["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    assert "MIT License" in (ROOT / "LICENSE").read_text()
    assert project["authors"] and "Operating System :: POSIX :: Linux" in project["classifiers"]
    assert not any(c.startswith("License ::") for c in project["classifiers"])   # PEP 639
    assert (ROOT / "dynsym" / "py.typed").is_file()


@pytest.fixture(scope="module")
def dist(tmp_path_factory):
    """``(wheel, sdist)`` built from a copy of the source tree."""
    pytest.importorskip("build", reason="the build front end (the test extra) is missing")
    work = tmp_path_factory.mktemp("dist")
    source = work / "source"
    shutil.copytree(ROOT, source, ignore=left_behind, symlinks=True)
    out = work / "out"
    run = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir",
                          str(out), str(source)], capture_output=True, text=True,
                         env=_env(), timeout=600)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    wheel, = out.glob("*.whl")
    sdist, = out.glob("*.tar.gz")
    return wheel, sdist


def test_the_wheel_holds_the_examples_once_and_the_type_marker(dist):
    names = zipfile.ZipFile(dist[0]).namelist()
    examples = [n for n in names if n.endswith(".dyn")]
    assert len(examples) == len(list((ROOT / "problems").rglob("*.dyn")))
    assert all(n.startswith("dynsym/problems/") for n in examples)
    assert "dynsym/py.typed" in names
    metadata = zipfile.ZipFile(dist[0]).read(
        next(n for n in names if n.endswith("METADATA"))).decode()
    assert "License-Expression: MIT" in metadata and "Classifier: Typing :: Typed" in metadata


@pytest.fixture(scope="module")
def venv(dist, tmp_path_factory):
    """A fresh virtual environment with the wheel installed; its bin folder."""
    where = tmp_path_factory.mktemp("venv") / "env"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(where)], check=True,
                   timeout=120)
    python = where / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; "
                              "print(sysconfig.get_paths()['purelib'])"], check=True,
                             capture_output=True, text=True).stdout.strip()
    ours = {sysconfig.get_paths()[key] for key in ("purelib", "platlib")}
    Path(purelib, "test-dependencies.pth").write_text("\n".join(sorted(ours)) + "\n")
    # --ignore-installed: where the running environment holds dynsym itself (CI installs
    # it), pip would see it through the .pth file and install nothing
    run = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install",
                          "--no-deps", "--no-index", "--ignore-installed", "--quiet",
                          str(dist[0])],
                         capture_output=True, text=True, env=_env(), timeout=300)
    assert run.returncode == 0, run.stderr
    return where / "bin"


def test_the_installed_command_lists_copies_and_derives_the_examples(venv, tmp_path):
    env = _env(DYNSYM_CACHE=str(tmp_path / "cache"))
    where = subprocess.run([str(venv / "python"), "-c", "import dynsym; print(dynsym.__file__)"],
                           capture_output=True, text=True, env=env, cwd=tmp_path, check=True)
    assert where.stdout.startswith(str(venv.parent)), where.stdout    # the wheel's dynsym
    listed = subprocess.run([str(venv / "dynsym"), "examples"], capture_output=True,
                            text=True, env=env, cwd=tmp_path, timeout=120)
    assert listed.returncode == 0 and EXAMPLE in listed.stdout, listed.stderr
    copied = subprocess.run([str(venv / "dynsym"), "examples", EXAMPLE, "-o", "."],
                            capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert copied.returncode == 0, copied.stderr
    derived = subprocess.run([str(venv / "dynsym"), "derive", f"{EXAMPLE}.dyn"],
                             capture_output=True, text=True, env=env, cwd=tmp_path,
                             timeout=300)
    assert derived.returncode == 0, derived.stderr
    assert "[3] EOM = eom(y) [N]\n    = c*y' + k*y - m*(-a*omega' + omega^2*y) + m*y''" \
        in derived.stdout


def test_the_sdist_is_complete_and_its_tests_pass(dist, tmp_path):
    with tarfile.open(dist[1]) as archive:
        archive.extractall(tmp_path, filter="data")
    tree, = tmp_path.iterdir()
    for part in ("LICENSE", "CHANGELOG.md", "tests/docs/test_examples.py", "problems/ch1",
                 "notebooks/ch1_kinematics.ipynb", "docs/conf.py", "benchmarks"):
        assert (tree / part).exists(), part
    assert not (tree / "docs" / "notebooks").exists()      # the notebooks once: notebooks/
    assert (len(list((tree / "tests").rglob("test_*.py")))
            == len(list((ROOT / "tests").rglob("test_*.py"))))
    run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                          "tests/test_readme.py", "tests/test_sourcetext.py",
                          "tests/test_cli_conventions.py::test_examples_list_print_and_copy"],
                         capture_output=True, text=True, cwd=tree, timeout=600,
                         env=_env(PYTHONPATH=str(tree), DYNSYM_CACHE=str(tmp_path / "cache")))
    assert run.returncode == 0, run.stdout[-3000:]
    assert " passed" in run.stdout and "failed" not in run.stdout
