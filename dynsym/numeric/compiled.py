"""Compile generated C through cffi, cached on disk by a hash of the source.

The generated unit (``COMPILE_ARGS``) and cffi's wrapper around its functions
(``WRAPPER_ARGS``: glue, not worth optimising) are compiled at the same time by two
compiler processes, then linked into one extension module.

The cache directory is ``$DYNSYM_CACHE``, else ``$XDG_CACHE_HOME/dynsym``, else
``~/.cache/dynsym``. A module is named ``_dynsym_<hash>`` after the SHA-256 of its source
and the compiler flags, so a second run with the same equations loads the shared library
without compiling; a different equation can never load a stale one.

Examples
--------
>>> import tempfile, os
>>> os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp()
>>> source = "double twice(double x) { return 2 * x; }"
>>> module, hit = build(source, "double twice(double x);")
>>> module.lib.twice(1.5), hit
(3.0, False)
>>> build(source, "double twice(double x);")[1]
True
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import sysconfig
from pathlib import Path

from ..errors import Diagnostic, DynsymError

#: Flags of the generated code (part of the cache key). No fast-math: results stay IEEE.
#: -O1 runs the generated right-hand sides as fast as -O2 and compiles in about half the
#: time (measured by ``benchmarks/simulation.py``); X/Open for ``M_PI`` and POSIX clocks.
COMPILE_ARGS = ("-O1", "-std=c99", "-D_XOPEN_SOURCE=700")
#: Flags of cffi's wrapper (part of the cache key).
WRAPPER_ARGS = ("-O0",)


class CompilerError(DynsymError, RuntimeError):
    """No C compiler, or the generated code did not compile."""


def cache_dir() -> Path:
    """Where compiled modules are kept."""
    explicit = os.environ.get("DYNSYM_CACHE")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "dynsym"


def compiler() -> list | None:
    """The C compiler's command (``$CC``, else cc, gcc or clang on the path), or None."""
    import shlex
    import shutil

    if os.environ.get("CC"):
        command = shlex.split(os.environ["CC"])
        return command if shutil.which(command[0]) else None
    found = next((shutil.which(name) for name in ("cc", "gcc", "clang") if shutil.which(name)),
                 None)
    return [found] if found else None


def have_compiler() -> bool:
    """True when a C compiler is on the path."""
    return compiler() is not None


def module_name(source: str, cdef: str) -> str:
    key = "\0".join((source, cdef, " ".join(COMPILE_ARGS), " ".join(WRAPPER_ARGS), sys.version,
                     sysconfig.get_platform()))
    return "_dynsym_" + hashlib.sha256(key.encode()).hexdigest()[:24]


def load_module(path: Path):
    """The compiled module in the file ``path`` (named by the file).

    Raises
    ------
    ImportError
        When the file is not a loadable module (a damaged cache entry).
    """
    name = Path(path).name.partition(".")[0]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or not Path(path).is_file():
        raise ImportError(f"not a compiled module: {path}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _library_path(directory: Path, name: str) -> Path | None:
    path = directory / (name + sysconfig.get_config_var("EXT_SUFFIX"))
    return path if path.is_file() else None


def build(source: str, cdef: str):
    """``(module, cache_hit)``: the compiled cffi module of ``source`` declaring ``cdef``
    (``module.lib`` holds the functions, ``module.ffi`` converts buffers).

    Raises
    ------
    CompilerError
        When there is no compiler or compilation fails.
    """
    import tempfile     # (here and below: a cached run loads modules, never builds one)

    import cffi

    name = module_name(source, cdef)
    directory = cache_dir()
    cached = _library_path(directory, name)
    if cached is not None:
        try:
            return load_module(cached), True
        except ImportError:
            pass        # a damaged file (a partial copy, a full disk): built again below
    command = compiler()
    if command is None:
        raise CompilerError(Diagnostic("no C compiler found",
                                       hint="install gcc or clang, or use --backend lambdify"))
    directory.mkdir(parents=True, exist_ok=True)
    ffi = cffi.FFI()
    ffi.cdef(cdef)
    ffi.set_source(name, cdef, compiler_verbose=False)      # the wrapper declares, source defines
    filename = name + sysconfig.get_config_var("EXT_SUFFIX")
    with tempfile.TemporaryDirectory(dir=directory) as folder:
        work = Path(folder)
        (work / "source.c").write_text(source, encoding="utf-8")
        ffi.emit_c_code(str(work / "wrapper.c"))
        # compiled directly (not through setuptools, which takes longer to start)
        _compile([[*command, *COMPILE_ARGS, "-fPIC", "-c", str(work / "source.c"), "-o",
                   str(work / "source.o")],
                  [*command, *WRAPPER_ARGS, "-fPIC", "-I", sysconfig.get_paths()["include"],
                   "-c", str(work / "wrapper.c"), "-o", str(work / "wrapper.o")]])
        _compile([[*command, "-shared", str(work / "source.o"), str(work / "wrapper.o"), "-o",
                   str(work / filename), "-lm"]])
        target = directory / filename
        os.replace(work / filename, target)     # atomic: a parallel run sees all or none
    return load_module(target), False


def _compile(commands) -> None:
    """Run the compiler commands at the same time.

    Raises
    ------
    CompilerError
        With the messages of the first that failed.
    """
    import subprocess

    runs = [subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for c in commands]
    failures = [errors for run in runs for _, errors in [run.communicate()] if run.returncode]
    if failures:
        raise CompilerError(Diagnostic("the generated C did not compile: "
                                       + failures[0].strip()[-2000:],
                                       hint="use --backend lambdify"))
