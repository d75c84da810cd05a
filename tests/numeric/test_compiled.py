"""The compile cache: a second build of the same source loads it without compiling."""

import os

import pytest

from dynsym import cache
from dynsym.numeric import compiled
from dynsym.numeric.rhs import make_rhs

SOURCE = "double triple(double x) { return 3 * x; }"
CDEF = "double triple(double x);"


def test_second_build_is_a_cache_hit(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    module, hit = compiled.build(SOURCE, CDEF)
    assert (module.lib.triple(2.0), hit) == (6.0, False)
    files = sorted(os.listdir(tmp_path))
    monkeypatch.setattr(compiled, "compiler", lambda: None)    # no compiling now
    module, hit = compiled.build(SOURCE, CDEF)
    assert (module.lib.triple(2.0), hit) == (6.0, True)
    assert sorted(os.listdir(tmp_path)) == files


def test_key_depends_on_the_source():
    assert compiled.module_name(SOURCE, CDEF) != compiled.module_name(SOURCE + " ", CDEF)


def test_rhs_from_the_cache(models):
    first = make_rhs(models["double"], backend="c")
    second = make_rhs(models["double"], backend="c")
    assert second.functions.cache_hit
    assert first.functions.module.path == second.functions.module.path


def test_no_compiler_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    monkeypatch.setattr(compiled, "compiler", lambda: None)
    with pytest.raises(compiled.CompilerError, match="no C compiler"):
        compiled.build(SOURCE, CDEF)


def test_cache_dir_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.delenv("DYNSYM_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache.location() == (tmp_path / "dynsym", "XDG_CACHE_HOME")
    assert cache.folder() == tmp_path / "dynsym"


def test_default_backend_falls_back_when_compiling_fails(models, monkeypatch):
    from dynsym.numeric import backends

    def broken(source, cdef, linked=()):
        raise compiled.CompilerError("the generated C did not compile: test")

    monkeypatch.setattr(backends, "build", broken)
    with pytest.warns(RuntimeWarning, match="using the lambdify back end"):
        f = make_rhs(models["pendulum"])
    assert f.backend == "lambdify" and f.functions.module is None
    with pytest.raises(compiled.CompilerError):
        make_rhs(models["pendulum"], backend="c")


def test_compile_errors_are_reported(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    with pytest.raises(compiled.CompilerError, match="did not compile: .*error"):
        compiled.build("double broken(double x) { return x +; }", "double broken(double);")


def test_compiler_from_the_environment(monkeypatch):
    monkeypatch.setenv("CC", "no-such-compiler-here -O0")
    assert compiled.compiler() is None and not compiled.have_compiler()
    monkeypatch.delenv("CC")
    assert compiled.have_compiler()


def test_generated_code_has_m_pi_and_posix_clocks(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    source = ("#include <math.h>\n#include <time.h>\n"
              "double half_turn(void) { struct timespec now; clock_gettime(CLOCK_MONOTONIC, "
              "&now); return M_PI; }")
    module, _ = compiled.build(source, "double half_turn(void);")
    assert module.lib.half_turn() == pytest.approx(3.141592653589793)


def _compiles(monkeypatch) -> list:
    """The compiler commands of the builds that follow, stage by stage."""
    seen = []
    real = compiled._compile
    monkeypatch.setattr(compiled, "_compile", lambda commands, meanwhile=None:
                        seen.append(commands) or real(commands, meanwhile))
    return seen


SHARED = "double shared_twice(double x) { return 2 * x; }"


def test_a_shared_part_is_compiled_once_then_one_process_builds_a_library(tmp_path,
                                                                          monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    seen = _compiles(monkeypatch)
    declared = CDEF + "double shared_twice(double x);"
    library, _ = compiled.build(SOURCE, declared, (SHARED,))
    assert library.lib.triple(2.0) + library.lib.shared_twice(2.0) == 10.0
    (unit, part), (link,) = seen           # the unit and the part at the same time, a link
    assert "-c" in unit and "-c" in part and "-shared" in link
    seen.clear()
    library, hit = compiled.build(SOURCE.replace("3", "4"), declared, (SHARED,))
    assert (library.lib.triple(2.0), library.lib.shared_twice(2.0), hit) == (8.0, 4.0, False)
    ((command,),) = seen                   # compiled and linked by one process
    assert "-O1" in command and "-shared" in command and "-c" not in command
    assert not any(part.startswith("-I") for part in command)     # no Python headers


def test_a_library_whose_interface_is_not_as_recorded_is_built_again(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    library, _ = compiled.build(SOURCE, CDEF)
    library.interface.write_text(library.interface.read_text() + "\nraise SystemExit(1)\n")
    library, hit = compiled.build(SOURCE, CDEF)
    assert (library.lib.triple(2.0), hit) == (6.0, False)
    assert "SystemExit" not in library.interface.read_text()


def test_a_shared_object_not_as_recorded_is_compiled_again(tmp_path, monkeypatch):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path))
    declared = CDEF + "double shared_twice(double x);"
    compiled.build(SOURCE, declared, (SHARED,))
    (obj,) = tmp_path.glob("_dynsym_object_*.o")
    obj.write_bytes(b"planted")
    library, _ = compiled.build(SOURCE.replace("3", "5"), declared, (SHARED,))
    assert library.lib.shared_twice(1.5) == 3.0
    assert obj.read_bytes() != b"planted"


def test_the_unit_step_compiles_and_follows_the_closed_form():
    """x'' + 4 x = 2 H(t - 1) from rest: x = (1 - cos 2(t - 1))/2 after t = 1."""
    import numpy as np

    import dynsym
    from dynsym.numeric import simulate
    model = dynsym.parse("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                         "particle P, mass 1\nspring P, O: 4\n"
                         "force P: 2*unit_step(t - 1)*N.x\ninitial x = 0, x' = 0")
    run = simulate(model, 3.0, samples=31, backend="c", rtol=1e-10, atol=1e-12)
    t = np.asarray(run.t)
    expected = np.where(t > 1, (1 - np.cos(2 * (t - 1))) / 2, 0.0)
    np.testing.assert_allclose(run.y[:, 0], expected, atol=1e-8)
