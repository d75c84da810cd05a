"""The cache of prepared simulations: a warm ``dynsym simulate`` neither parses nor
derives nor imports sympy; any change of the source, the equation options or dynsym's
version misses; damaged entries are rebuilt; concurrent writers leave a whole entry."""

import json
import os
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np
import pytest

import dynsym
from dynsym import version
from dynsym.build import source
from dynsym.cli import EXIT_INPUT, EXIT_OK, main
from dynsym import cache as cache_module
from dynsym.numeric import compiled, prepared

from .conftest import DOUBLE, FORCED

VALUES = ["--set", "m1=1", "--set", "m2=2", "--set", "l1=1", "--set", "l2=0.5"]


@pytest.fixture
def cache(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv("DYNSYM_CACHE", str(folder))
    return folder


@pytest.fixture
def loads(monkeypatch):
    """The files parsed from here on (a cached run parses none)."""
    parsed, load = [], source.load

    def counting(path, *args, **kwargs):
        parsed.append(Path(path).name)
        return load(path, *args, **kwargs)

    monkeypatch.setattr(source, "load", counting)
    return parsed


def simulate(path, *extra, out=None):
    argv = ["simulate", str(path), "--t-end", "2", *VALUES, *extra]
    return main(argv + (["--out", str(out)] if out else []))


def entries(cache) -> list:
    return sorted((cache / "prepared").glob("*.json"))


@pytest.fixture
def double(tmp_path):
    path = tmp_path / "double.dyn"
    path.write_text(DOUBLE, encoding="utf-8")
    return path


def test_second_run_is_served_from_the_cache(double, cache, loads, tmp_path, capsys):
    assert simulate(double, out=tmp_path / "a.csv") == EXIT_OK
    assert loads == ["double.dyn"] and len(entries(cache)) == 1
    assert simulate(double, out=tmp_path / "b.csv") == EXIT_OK
    assert loads == ["double.dyn"]                              # not parsed again
    assert (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()
    drifts = [line for line in capsys.readouterr().out.splitlines() if "drift" in line]
    assert len(drifts) == 2 and drifts[0] == drifts[1]


def test_warm_run_matches_the_library(double, cache, tmp_path):
    simulate(double)
    assert simulate(double, "--init", "q1=0.25", out=tmp_path / "warm.csv") == EXIT_OK
    warm = np.loadtxt(tmp_path / "warm.csv", delimiter=",", skiprows=1)
    model = dynsym.parse(DOUBLE)
    expected = dynsym.numeric.simulate(model, 2.0, {"m1": 1, "m2": 2, "l1": 1, "l2": 0.5},
                                       {"q1": 0.25}, backend="c")
    assert np.array_equal(warm, np.column_stack([expected.t, expected.y]))


def test_run_time_values_hit_and_equation_options_miss(double, cache, loads, monkeypatch):
    simulate(double)
    simulate(double, "--init", "q2=0.1", "--set", "m1=3", "--t-end", "1", "--rtol", "1e-6",
             "--samples", "11")
    assert loads == ["double.dyn"]
    simulate(double, "--record-when", "q1")                     # an event compiled in
    simulate(double, "--backend", "lambdify")                   # another back end
    simulate(double, "--method", "RK45")                        # another integrator
    assert loads == ["double.dyn"] * 4
    simulate(double, "--record-when", "q1")
    assert loads == ["double.dyn"] * 4                          # that one is cached now
    monkeypatch.setattr(version, "__version__", "99.0")
    simulate(double)
    assert loads == ["double.dyn"] * 5


def test_any_change_of_the_source_misses(double, cache, loads):
    simulate(double)
    double.write_text(DOUBLE.replace("l2 = ", "l2 =") + "# a comment\n", encoding="utf-8")
    simulate(double)
    assert loads == ["double.dyn"] * 2


def test_values_that_are_not_numbers_take_the_full_path(double, cache, loads, tmp_path):
    simulate(double, out=tmp_path / "a.csv")
    assert simulate(double, "--set", "m2=4/2", out=tmp_path / "b.csv") == EXIT_OK
    assert loads == ["double.dyn"] * 2
    assert (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()


def test_bad_values_are_still_reported(double, cache, capsys):
    simulate(double)
    assert simulate(double, "--set", "zz=1") == EXIT_INPUT
    assert "--set zz: not a constant" in capsys.readouterr().err


def test_errors_in_the_file_have_their_place(double, cache, capsys):
    simulate(double)
    double.write_text(DOUBLE.replace("point Q = P + l2*B.x", "point Q = P + l2*C.x"),
                      encoding="utf-8")
    assert simulate(double) == EXIT_INPUT
    err = capsys.readouterr().err
    assert "double.dyn:8:" in err and "Traceback" not in err


@pytest.mark.parametrize("damage", [
    lambda entry: entry.write_text("{not json", encoding="utf-8"),
    lambda entry: entry.write_text(entry.read_text()[:40], encoding="utf-8"),     # partial
    lambda entry: entry.write_text(json.dumps({"module": "x"}), encoding="utf-8"),
    lambda entry: entry.write_text(json.dumps({**json.loads(entry.read_text()),
                                               "state_names": 3}), encoding="utf-8"),
    lambda entry: entry.write_text(json.dumps({**json.loads(entry.read_text()),
                                               "module": "../../elsewhere.so"}),
                                   encoding="utf-8"),
    lambda entry: os.remove(entry.parent.parent / json.loads(entry.read_text())["module"]),
])
def test_damaged_entries_are_rebuilt(double, cache, loads, damage):
    simulate(double)
    entry, = entries(cache)
    damage(entry)
    assert prepared.lookup(entry.stem) is None
    assert simulate(double) == EXIT_OK
    assert loads == ["double.dyn"] * 2
    assert prepared.lookup(entry.stem) is not None              # whole again


def _command(cache, path, *extra) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "dynsym", "simulate", str(path), "--t-end", "1",
                           *VALUES, *extra], env={**os.environ, "DYNSYM_CACHE": str(cache)},
                          capture_output=True, text=True, timeout=600)


def test_a_damaged_module_is_compiled_again(double, tmp_path):
    cache = tmp_path / "fresh"
    assert _command(cache, double).returncode == 0
    module, = cache.glob("_dynsym_*.so")
    module.write_bytes(module.read_bytes()[:100])               # a partial copy
    run = _command(cache, double)
    assert run.returncode == 0 and "reached the end time" in run.stdout
    assert _command(cache, double).returncode == 0


def test_warm_command_imports_neither_sympy_nor_numpy_nor_lark(double, tmp_path):
    cache = tmp_path / "fresh"
    _command(cache, double)
    probe = ("import sys; from dynsym.cli import main; main(sys.argv[1:]); "
             "print(sorted({m.split('.')[0] for m in sys.modules} & {'sympy', 'numpy', 'lark'}))")
    run = subprocess.run([sys.executable, "-c", probe, "simulate", str(double), *VALUES,
                          "--out", str(tmp_path / "t.csv")],
                         env={**os.environ, "DYNSYM_CACHE": str(cache)}, capture_output=True,
                         text=True, timeout=600)
    assert run.stdout.strip().endswith("[]"), run.stdout + run.stderr
    assert "energy drift" in run.stdout


def test_concurrent_commands_leave_one_whole_entry(double, tmp_path, monkeypatch):
    cache = tmp_path / "fresh"
    monkeypatch.setenv("DYNSYM_CACHE", str(cache))
    env = {**os.environ, "DYNSYM_CACHE": str(cache)}
    runs = [subprocess.Popen([sys.executable, "-m", "dynsym", "simulate", str(double), *VALUES],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            for _ in range(3)]
    assert [run.wait(timeout=600) for run in runs] == [0, 0, 0]
    for run in runs:
        run.stdout.close(), run.stderr.close()
    entry, = entries(cache)
    assert prepared.lookup(entry.stem) is not None
    assert not list(cache.rglob(".tmp-*"))


def test_concurrent_writers_and_readers(double, cache):
    simulate(double)
    entry, = entries(cache)
    good, _ = prepared.lookup(entry.stem)
    seen, done = [], threading.Event()

    def write():
        for _ in range(200):
            prepared.store(entry.stem, good)

    def read():
        while not done.is_set():
            seen.append(prepared.lookup(entry.stem) is not None)

    readers = [threading.Thread(target=read) for _ in range(2)]
    writers = [threading.Thread(target=write) for _ in range(3)]
    for thread in readers + writers:
        thread.start()
    for thread in writers:
        thread.join()
    done.set()
    for thread in readers:
        thread.join()
    assert seen and all(seen)
    assert json.loads(entry.read_text()) == json.loads(json.dumps(
        prepared.asdict(good)))


def test_prescribed_functions_are_not_cached(tmp_path, cache):
    path = tmp_path / "forced.dyn"
    path.write_text(FORCED, encoding="utf-8")
    assert main(["simulate", str(path), "--t-end", "1", "--set", "m=1", "--set", "k=4",
                 "--set", "c=0.1", "--set", "a=1", "--set", "omega=sin(t)"]) == EXIT_OK
    assert entries(cache) == []


def test_plot_and_animation_from_the_cache(double, cache, loads, tmp_path):
    simulate(double)
    simulate(double, "--animate", str(tmp_path / "a.gif"))      # positions: a new entry
    assert simulate(double, "--plot", str(tmp_path / "p.png"), "--animate",
                    str(tmp_path / "b.gif"), "--progress") == EXIT_OK
    assert loads == ["double.dyn"] * 2
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "b.gif").read_bytes()[:3] == b"GIF"


@pytest.mark.parametrize("sets, inits, expected", [
    ([], [], None),                                             # m1 ... have no values
    (["m1=1", "m2=2", "l1=1", "l2=.5e0"], [], ([1.0, 2.0, 1.0, 0.5, 9.81],
                                              [0.5, 1.0, 0.0, -0.5])),
    (["m1=1", "m2=2", "l1=1", "l2=1", "g = -1"], ["q1'=2"], ([1.0, 2.0, 1.0, 1.0, -1.0],
                                                             [0.5, 1.0, 2.0, -0.5])),
    (["m1=1", "m2=2", "l1=1", "l2=2*1"], [], None),             # an expression
    (["m1=1", "m2=2", "l1=1", "l2=1", "zz=1"], [], None),       # not a constant
    (["m1=1", "m2=2", "l1=1", "l2=1"], ["q3=1"], None),         # not a state variable
    (["m1=1", "m2=2", "l1=1", "l2=1"], ["q1"], None),           # not name=value
])
def test_values_are_plain_numbers_by_name(sets, inits, expected):
    entry = prepared.Prepared("m.so", ["q1", "q2", "q1'", "q2'"],
                              ["m1", "m2", "l1", "l2", "g"], {"g": 9.81},
                              {"q1": 0.5, "q2": 1.0, "q1'": 0.0, "q2'": -0.5}, [], ["energy"],
                              interface="m.py")
    assert entry.values(sets, inits) == expected


def test_symbolic_initial_values_need_init():
    entry = prepared.Prepared("m.so", ["x", "x'"], ["l"], {"l": 1.0}, {"x'": 0.0}, ["x"], [],
                              interface="m.py")
    assert entry.values() is None
    assert entry.values(inits=["x=2"]) == ([1.0], [2.0, 0.0])


def test_key_covers_version_python_and_flags(monkeypatch):
    key = prepared.cache_key(b"frame N\n", {})
    monkeypatch.setattr(version, "__version__", "0.0.0-other")
    assert prepared.cache_key(b"frame N\n", {}) != key
    monkeypatch.undo()
    monkeypatch.setattr(prepared, "FORMAT", prepared.FORMAT + 1)
    assert prepared.cache_key(b"frame N\n", {}) != key
    monkeypatch.undo()
    monkeypatch.setattr(compiled, "COMPILE_ARGS", ("-O3",))
    assert prepared.cache_key(b"frame N\n", {}) != key
    monkeypatch.undo()
    monkeypatch.setattr(sys, "version", sys.version + " other")
    assert prepared.cache_key(b"frame N\n", {}) != key


def test_an_unwritable_cache_is_no_error(double, cache, monkeypatch, tmp_path):
    simulate(double)
    entry, = entries(cache)
    good, _ = prepared.lookup(entry.stem)
    before = sorted(p.name for p in (cache / "prepared").iterdir())

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", full)
    assert prepared.store("other", good) is None
    assert sorted(p.name for p in (cache / "prepared").iterdir()) == before
    monkeypatch.setattr(tempfile, "mkstemp", full)
    assert prepared.store("other", good) is None


def test_events_from_the_cache(double, cache, loads, capsys):
    reports = []
    for _ in range(2):
        assert simulate(double, "--record-when", "q1 - 0.4", "--stop-when", "q1 - 0.25") == EXIT_OK
        reports.append([line for line in capsys.readouterr().out.splitlines()
                        if not line.startswith(("t = ", "time: "))])
    assert loads == ["double.dyn"]
    assert reports[0] == reports[1]
    assert any(line.startswith("event q1 - 0.25: t = ") for line in reports[1])
    assert any(line.startswith("event q1 - 0.4: t = 0.1344") for line in reports[1])


def test_any_change_of_dynsym_code_misses(tmp_path, monkeypatch):
    package = tmp_path / "package"
    (package / "numeric").mkdir(parents=True)
    code = package / "numeric" / "codegen.py"
    code.write_text("GENERATED = 1\n")
    (package / "notes.txt").write_text("not code")
    before = prepared.code_fingerprint(package)
    (package / "notes.txt").write_text("still not code")
    assert prepared.code_fingerprint(package) == before
    code.write_text("GENERATED = 2\n")
    os.utime(code, ns=(1, 1))
    assert prepared.code_fingerprint(package) != before
    key = prepared.cache_key(b"frame N\n", {})
    monkeypatch.setattr(prepared, "code_fingerprint", lambda: "an edited dynsym")
    assert prepared.cache_key(b"frame N\n", {}) != key


def _plant(cache, name: str, mark: Path) -> Path:
    """A module named ``name`` (a file name in ``cache``) that writes ``mark`` when it is
    imported, with a digest recorded beside it as its planter would."""
    import sysconfig

    stem = name.partition(".")[0]
    source = cache / "plant.c"
    source.write_text(f'#include <Python.h>\nstatic PyModuleDef def = {{PyModuleDef_HEAD_INIT, '
                      f'"{stem}"}};\nPyMODINIT_FUNC PyInit_{stem}(void) {{\n'
                      f'  FILE *f = fopen("{mark}", "w"); fputs("ran", f); fclose(f);\n'
                      f'  return PyModule_Create(&def); }}\n')
    target = cache / name
    target.unlink()
    subprocess.run([*compiled.compiler(), "-shared", "-fPIC", "-I",
                    sysconfig.get_paths()["include"], str(source), "-o", str(target)],
                   check=True)
    Path(str(target) + ".sha256").write_text(cache_module.digest(target.read_bytes()))
    return target


def test_a_module_planted_in_a_shared_cache_never_runs(double, tmp_path):
    shared = tmp_path / "shared"
    assert _command(shared, double).returncode == 0
    module, = shared.glob("_dynsym_*.so")
    mark = tmp_path / "planted-module-ran"
    _plant(shared, module.name, mark)
    shared.chmod(0o777)                                         # others may write it
    run = _command(shared, double, "--out", str(tmp_path / "t.csv"))
    assert not mark.exists()
    assert run.returncode == 0 and "reached the end time" in run.stdout
    warning, = run.stderr.splitlines()
    assert f"not using the compile cache {shared} (DYNSYM_CACHE)" in warning
    assert "other users can write it (mode 0777)" in warning and "chmod 700" in warning


def test_a_module_without_its_recorded_digest_is_not_loaded(double, tmp_path):
    private = tmp_path / "private"
    assert _command(private, double).returncode == 0
    module, = private.glob("_dynsym_*.so")
    mark = tmp_path / "unrecorded-module-ran"
    planted = _plant(private, module.name, mark)
    Path(str(planted) + ".sha256").write_text("0" * 64)
    run = _command(private, double)
    assert run.returncode == 0 and run.stderr == "" and not mark.exists()
    assert cache_module.read(planted) is not None               # compiled anew


@pytest.mark.parametrize("edit", [
    lambda e: {**e, "parameter_names": e["parameter_names"][::-1]},
    lambda e: {**e, "defaults": {**e["defaults"], "g": 1.0}},
    lambda e: {**e, "state_names": e["state_names"][:1]},       # C would read past y
])
def test_an_edited_entry_is_rebuilt_not_believed(double, tmp_path, edit):
    cache = tmp_path / "fresh"
    assert _command(cache, double, "--out", str(tmp_path / "a.csv")).returncode == 0
    entry, = entries(cache)
    entry.write_text(json.dumps(edit(json.loads(entry.read_text()))))
    run = _command(cache, double, "--out", str(tmp_path / "b.csv"))
    assert run.returncode == 0, run.stderr
    same = (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()
    assert same, "a different trajectory"
    assert cache_module.read(entry) is not None                 # whole again


@pytest.mark.parametrize("keep", [0.5, 0.9])
def test_a_truncated_module_is_compiled_again(double, tmp_path, keep):
    cache = tmp_path / "fresh"
    assert _command(cache, double).returncode == 0
    module, = cache.glob("_dynsym_*.so")
    data = module.read_bytes()
    module.write_bytes(data[:int(len(data) * keep)])             # in place, as a full disk
    for _ in range(2):
        run = _command(cache, double)
        assert run.returncode == 0 and "reached the end time" in run.stdout, run.stderr
    assert module.read_bytes() == data or cache_module.read(module) is not None


def test_a_killed_compile_leaves_nothing_behind(double, tmp_path):
    import signal
    import time

    cache = tmp_path / "fresh"
    run = subprocess.Popen([sys.executable, "-m", "dynsym", "simulate", str(double), *VALUES],
                           env={**os.environ, "DYNSYM_CACHE": str(cache)},
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120

    def work_folders():
        return [p for p in cache.glob("*") if p.is_dir() and p.name != "prepared"]

    while not work_folders() and run.poll() is None:            # compiling now
        assert time.monotonic() < deadline
        time.sleep(0.002)
    run.send_signal(signal.SIGKILL)
    run.wait()
    assert run.returncode == -signal.SIGKILL
    assert _command(cache, double).returncode == 0
    assert work_folders() == [] and not list(cache.rglob(".tmp-*"))


def test_a_cache_that_cannot_be_created_falls_back(double, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    run = _command(blocker / "cache", double)
    assert run.returncode == 0 and "reached the end time" in run.stdout
    warning, = run.stderr.splitlines()
    assert "cannot be created (Not a directory)" in warning


def test_a_full_disk_is_no_error_of_the_file(double, tmp_path, monkeypatch, capsys):
    cache = tmp_path / "full"
    monkeypatch.setenv("DYNSYM_CACHE", str(cache))
    replace = os.replace

    def full(source, target):
        if str(target).startswith(str(cache)):
            raise OSError(28, "No space left on device")
        return replace(source, target)

    monkeypatch.setattr(os, "replace", full)
    assert simulate(double) == EXIT_OK
    err = capsys.readouterr().err
    assert "double.dyn" not in err
    assert "cannot be written (No space left on device)" in err
    assert not list(cache.rglob(".tmp-*"))


def test_progress_plots_and_animation_leave_the_csv_bit_for_bit(double, cache, tmp_path,
                                                               capsys):
    """Cold and warm, with and without progress, plots or animation: the same numbers."""
    runs = [[], ["--progress"], ["--plot", str(tmp_path / "p.png")],
            ["--animate", str(tmp_path / "a.gif"), "--progress"], ["--progress"]]
    texts = []
    for i, extra in enumerate(runs):
        assert simulate(double, "--out", str(tmp_path / f"{i}.csv"), *extra) == EXIT_OK
        texts.append((tmp_path / f"{i}.csv").read_text())
    steps = [line.split(";")[1] for line in capsys.readouterr().out.splitlines()
             if line.startswith("t = ")]
    assert len(set(texts)) == 1 and len(set(steps)) == 1 and len(steps) == len(runs)
