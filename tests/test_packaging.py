"""Packaging (issue 15, item 2): the sdist and the wheel are built from a copy of the files
git holds (the wheel from the sdist, as ``python -m build`` does) without a warning; the
sdist holds those files, less a short list said below; the wheel is installed into a fresh
virtual environment that sees only the wheel's declared dependencies, where they are
complete (``pip check``), every module imports and ``dynsym examples`` and ``dynsym derive``
run; the sdist is unpacked and its tests run there.

The fresh environment cannot download its dependencies (the test run has no network) and
building wheels of the running environment's packages is not possible offline, so it sees
the running environment's copies of exactly the distributions dynsym requires, with theirs
(:func:`requirement_closure`), through links in one folder named by a ``.pth`` file. A
``--system-site-packages`` environment would see everything installed (pytest, the test
extra), which hides a dependency missing from the metadata, and on CI, which runs in a
virtual environment, would not see the packages at all."""

from __future__ import annotations

import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from setuptools import find_packages

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
EXAMPLE = "ch2/ex2_05_mass_on_spring_in_rotating_viscous_slot"
#: What git holds that the sdist leaves out, and why (MANIFEST.in says the same).
NOT_IN_SDIST = {
    ".ci/run": "the CI script: it installs system packages and the project from a checkout",
    ".gitignore": "git's own file",
    "docs/notebooks": "a link to notebooks/, held once (docs/conf.py makes the link again)",
}
#: What building adds to an sdist: its metadata and setuptools' record of the files.
BUILT = re.compile(r"PKG-INFO|setup\.cfg|dynsym\.egg-info/.*")


def git_files() -> list[str]:
    """The files git holds in this checkout (as they are in the work tree: a file deleted
    there is left out); the packaging tests are skipped outside a git checkout (such as
    the unpacked sdist), since the sdist is checked against git's list."""
    if not (ROOT / ".git").exists():
        pytest.skip(f"{ROOT} is not a git checkout: the sdist is checked against git's list")
    if shutil.which("git") is None:
        pytest.skip("git is not installed: the sdist is checked against git's file list")
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                            text=True)
    assert listed.returncode == 0, listed.stderr
    return [name for name in listed.stdout.split("\0")
            if name and os.path.lexists(ROOT / name)]


def copy_files(names, target: Path) -> None:
    """``names`` (relative to the checkout) copied under ``target``, links as links."""
    for name in names:
        source, copy = ROOT / name, target / name
        copy.parent.mkdir(parents=True, exist_ok=True)
        if source.is_symlink():
            copy.symlink_to(os.readlink(source))
        else:
            shutil.copy2(source, copy)


def requirement_closure(requirements) -> set[str]:
    """The distributions of the running environment that ``requirements`` (PEP 508 text)
    need, with the ones they need in turn (extras followed, markers evaluated here).

    Examples
    --------
    >>> sorted(requirement_closure(["sympy"]))
    ['mpmath', 'sympy']
    """
    seen: dict[str, set[str]] = {}
    todo = [Requirement(text) for text in requirements]
    while todo:
        requirement = todo.pop()
        name = canonicalize_name(requirement.name)
        extras = set(requirement.extras)
        if name in seen and extras <= seen[name]:
            continue
        seen[name] = seen.get(name, set()) | extras
        for text in importlib.metadata.distribution(name).requires or []:
            needed = Requirement(text)
            if needed.marker is None or any(needed.marker.evaluate({"extra": extra})
                                            for extra in seen[name] or {""}):
                todo.append(needed)
    return set(seen)


def link_distributions(names, folder: Path) -> None:
    """Links in ``folder`` to the installed files of the distributions ``names``: their
    packages, modules, metadata folders and bundled libraries."""
    folder.mkdir()
    for name in names:
        distribution = importlib.metadata.distribution(name)
        for top in {f.parts[0] for f in distribution.files or [] if ".." not in f.parts}:
            installed = Path(distribution.locate_file(top))
            if installed.exists() and not (folder / top).exists():
                (folder / top).symlink_to(installed)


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
    # no invented address: none until the project has a public one, and the reason is said
    assert "urls" in project or "[project.urls]" in (ROOT / "CONTRIBUTING.md").read_text()


@dataclass(frozen=True)
class Built:
    """The files built from a copy of the checkout, and what the build printed."""

    files: tuple[str, ...]       # the files git holds, which were copied
    wheel: Path
    sdist: Path
    log: str


@pytest.fixture(scope="module")
def dist(tmp_path_factory) -> Built:
    """The wheel and the sdist built from a copy of the files git holds."""
    pytest.importorskip("build", reason="the build front end (the test extra) is missing")
    files = git_files()
    work = tmp_path_factory.mktemp("dist")
    copy_files(files, work / "source")
    # PYTHONDONTWRITEBYTECODE (where set) makes setuptools say it skips byte-compiling:
    # a word about the environment, not the project, in the log read for warnings
    env = {k: v for k, v in _env().items() if k != "PYTHONDONTWRITEBYTECODE"}
    run = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir",
                          str(work / "out"), str(work / "source")], capture_output=True,
                         text=True, env=env, timeout=600)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    wheel, = (work / "out").glob("*.whl")
    sdist, = (work / "out").glob("*.tar.gz")
    return Built(tuple(files), wheel, sdist, run.stdout + run.stderr)


def test_the_build_prints_no_warning(dist):
    """Neither setuptools' banners ("Package would be ignored" for data folders reached
    through the manifest) nor the manifest's ``warning:`` lines."""
    warnings = [line for line in dist.log.splitlines()
                if re.search("warn|!!", line, re.IGNORECASE)]
    assert not warnings, "\n".join(warnings)


def test_the_sdist_holds_the_files_git_holds(dist):
    """Nothing forgotten (a new top-level file or folder must be put in MANIFEST.in or in
    ``NOT_IN_SDIST`` with its reason) and nothing left behind by building or running."""
    with tarfile.open(dist.sdist) as archive:
        held = {member.name.split("/", 1)[1] for member in archive.getmembers()
                if not member.isdir()}
    expected = set(dist.files) - set(NOT_IN_SDIST)
    assert {name for name in held - expected if not BUILT.fullmatch(name)} == set()
    assert expected - held == set()
    assert set(NOT_IN_SDIST) <= set(dist.files)      # the list names nothing stale


def test_the_wheel_holds_the_package_and_its_data_and_the_examples_once(dist):
    """Every file git holds under dynsym/ is in the wheel (the package data is listed in
    pyproject, not taken from the manifest), the examples once, under dynsym/problems."""
    names = zipfile.ZipFile(dist.wheel).namelist()
    assert {f for f in dist.files if f.startswith("dynsym/")} - set(names) == set()
    examples = [n for n in names if n.endswith(".dyn")]
    assert len(examples) == len([f for f in dist.files if f.startswith("problems/")])
    assert all(n.startswith("dynsym/problems/") for n in examples)
    assert "dynsym/py.typed" in names
    metadata = zipfile.ZipFile(dist.wheel).read(
        next(n for n in names if n.endswith("METADATA"))).decode()
    assert "License-Expression: MIT" in metadata and "Classifier: Typing :: Typed" in metadata


@pytest.fixture(scope="module")
def venv(dist, tmp_path_factory):
    """A fresh virtual environment with the wheel installed, seeing only the distributions
    the wheel's metadata requires; its bin folder."""
    base = tmp_path_factory.mktemp("venv")
    where = base / "env"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(where)], check=True,
                   timeout=120)
    python = where / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; "
                              "print(sysconfig.get_paths()['purelib'])"], check=True,
                             capture_output=True, text=True).stdout.strip()
    with zipfile.ZipFile(dist.wheel) as wheel:
        metadata = wheel.read(next(n for n in wheel.namelist() if n.endswith("METADATA")))
    required = [value for key, value in
                (line.split(": ", 1) for line in metadata.decode().splitlines()
                 if line.startswith("Requires-Dist: "))
                if "extra ==" not in value]
    link_distributions(requirement_closure(required), base / "dependencies")
    Path(purelib, "dependencies.pth").write_text(f"{base / 'dependencies'}\n")
    run = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install",
                          "--no-deps", "--no-index", "--quiet", str(dist.wheel)],
                         capture_output=True, text=True, env=_env(), timeout=300)
    assert run.returncode == 0, run.stderr
    return where / "bin"


def test_the_wheels_requirements_are_met_and_every_module_imports(venv, tmp_path):
    """``pip check`` in the environment (it sees dynsym and what dynsym requires: its
    metadata names every requirement of the distributions there) and every module of the
    package imports there (no module needs an undeclared distribution, such as pytest)."""
    checked = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "python"),
                              "check"], capture_output=True, text=True, env=_env(),
                             timeout=120)
    assert checked.returncode == 0, checked.stdout + checked.stderr
    imports = subprocess.run(
        [str(venv / "python"), "-c",
         "import importlib, pkgutil, dynsym\n"
         "for m in pkgutil.walk_packages(dynsym.__path__, 'dynsym.'):\n"
         "    if not m.name.endswith('__main__'): importlib.import_module(m.name)\n"
         "import pytest"], capture_output=True, text=True, env=_env(), cwd=tmp_path,
        timeout=300)
    assert imports.stderr.strip().endswith("No module named 'pytest'"), imports.stderr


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
    assert "[3] EOM = eom(y) [N]\n    = a*m*omega' + c*y' + m*y'' + (k - m*omega^2)*y" \
        in derived.stdout


#: Run from the unpacked sdist: a file of each kind of data the tests read from the tree --
#: the README, the DSL's bad-input and bad-unit folders, a documentation page, every
#: worked example of problems/ (its statement), the URDF folder -- and the doctests of one
#: subpackage.
SDIST_RUNS = ["tests/test_readme.py", "tests/dsl/test_bad_input.py",
              "tests/dsl/test_bad_units.py", "tests/check/test_settings.py",
              "tests/output/test_statement.py", "tests/build/test_urdf.py",
              "tests/test_cli_conventions.py::test_examples_list_print_and_copy",
              "dynsym/dsl"]
#: Collected, not run: it derives every worked example while it is collected (40 s).
SDIST_SLOW_TO_COLLECT = "tests/acceptance/test_check.py"


def test_the_unpacked_sdists_tests_collect_and_a_part_of_them_passes(dist, tmp_path):
    """In the unpacked sdist, with this checkout out of sight: every test module and every
    doctest collects (an import error, a missing data file read while collecting, a missing
    conftest or configuration would show), but for the one said in
    ``SDIST_SLOW_TO_COLLECT``; and the tests of ``SDIST_RUNS`` pass, which read the data
    folders the sdist must hold. The whole suite there is five minutes of CI's time."""
    with tarfile.open(dist.sdist) as archive:
        archive.extractall(tmp_path, filter="data")
    tree = next(p for p in tmp_path.iterdir() if p.is_dir())
    env = _env(PYTHONPATH=str(tree), DYNSYM_CACHE=str(tmp_path / "cache"))
    pytest_run = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-n", "0"]
    collected = subprocess.run(pytest_run + ["--collect-only", "--ignore",
                                             SDIST_SLOW_TO_COLLECT],
                               capture_output=True, text=True, cwd=tree, timeout=600, env=env)
    assert collected.returncode == 0, collected.stdout[-3000:] + collected.stderr[-3000:]
    count = int(re.search(r"(\d+) tests collected", collected.stdout).group(1))
    assert count > 2000 and "error" not in collected.stdout.splitlines()[-1]
    run = subprocess.run(pytest_run + SDIST_RUNS, capture_output=True, text=True, cwd=tree,
                         timeout=600, env=env)
    assert run.returncode == 0, run.stdout[-3000:]
    assert re.search(r"\d{3,} passed", run.stdout) and "failed" not in run.stdout
