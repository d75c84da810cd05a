"""Compile generated C through cffi, cached on disk by a hash of the source.

The generated unit (``COMPILE_ARGS``) and cffi's wrapper around its functions
(``WRAPPER_ARGS``: glue, not worth optimising) are compiled at the same time by two
compiler processes, then linked into one extension module.

The cache folder is :func:`dynsym.numeric.cache.folder` (private; a temporary one when
the configured folder is shared or cannot be written). A module is named
``_dynsym_<hash>`` after the SHA-256 of its source and the compiler flags, so a second run
with the same equations loads the shared library without compiling; a different equation
can never load a stale one. A module is loaded only when its bytes match the digest
recorded when it was built; any other file under its name is compiled again.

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
from . import cache

#: Flags of the generated code (part of the cache key). No fast-math: results stay IEEE.
#: -O1 runs the generated right-hand sides as fast as -O2 and compiles in about half the
#: time (measured by ``benchmarks/simulation.py``); X/Open for ``M_PI`` and POSIX clocks.
COMPILE_ARGS = ("-O1", "-std=c99", "-D_XOPEN_SOURCE=700")
#: Flags of cffi's wrapper (part of the cache key).
WRAPPER_ARGS = ("-O0",)


class CompilerError(DynsymError, RuntimeError):
    """No C compiler, or the generated code did not compile."""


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
        When there is no compiler, compilation fails, or no folder can hold the module.
    """
    import cffi     # (here and below: a cached run loads modules, never builds one)

    name = module_name(source, cdef)

    def units(work: Path, command: list) -> list:
        ffi = cffi.FFI()
        ffi.cdef(cdef)
        ffi.set_source(name, cdef, compiler_verbose=False)  # the wrapper declares, source defines
        (work / "source.c").write_text(source, encoding="utf-8")
        ffi.emit_c_code(str(work / "wrapper.c"))
        return [[*command, *COMPILE_ARGS, "-fPIC", "-c", str(work / "source.c"), "-o",
                 str(work / "source.o")],
                [*command, *WRAPPER_ARGS, "-fPIC", "-I", sysconfig.get_paths()["include"],
                 "-c", str(work / "wrapper.c"), "-o", str(work / "wrapper.o")]]
    return _built(name, units)


def build_extension(source: str, include=()):
    """``(module, cache_hit)``: ``source`` compiled as a CPython extension module of its
    own (no cffi wrapper: for functions called from Python millions of times). The
    source defines its init function as ``DYNSYM_INIT`` and its name as ``DYNSYM_NAME``
    (macros this function defines); ``include`` are more header folders (numpy's).

    Raises
    ------
    CompilerError
        As :func:`build`.
    """
    name = module_name(source, "extension " + " ".join(include))

    def units(work: Path, command: list) -> list:
        (work / "source.c").write_text(f"#define DYNSYM_INIT PyInit_{name}\n"
                                       f"#define DYNSYM_NAME \"{name}\"\n{source}",
                                       encoding="utf-8")
        folders = [sysconfig.get_paths()["include"], *include]
        return [[*command, *COMPILE_ARGS, "-fPIC", *(f"-I{f}" for f in folders), "-c",
                 str(work / "source.c"), "-o", str(work / "source.o")]]
    return _built(name, units)


def _built(name: str, units):
    """``(module, cache_hit)`` of the module ``name``: loaded from the compile cache, or
    compiled from the commands ``units(work, compiler)`` gives (after writing their sources
    in the folder ``work``), each making an object file ``work/*.o``, then linked."""
    directory = cache.folder()
    cached = _library_path(directory, name)
    if cached is not None and cache.read(cached) is not None:
        try:
            return load_module(cached), True
        except ImportError:
            pass        # recorded, yet not loadable here: built again below
    command = compiler()
    if command is None:
        raise CompilerError(Diagnostic("no C compiler found",
                                       hint="install gcc or clang, or use --backend lambdify"))
    try:
        target = _compiled(directory, name, units, command)
    except OSError as exc:      # a full disk, a folder turned read-only: not the model's fault
        fallback = cache.fallback(directory, f"it cannot be written ({exc.strerror})",
                                  "the compile cache")
        try:
            target = _compiled(fallback, name, units, command)
        except OSError as again:
            raise CompilerError(Diagnostic(f"cannot write the compiled module in {fallback}: "
                                           f"{again.strerror}",
                                           hint="free disk space, or set DYNSYM_CACHE to a "
                                                "writable folder")) from None
    return load_module(target), False


def _compiled(directory: Path, name: str, units, command) -> Path:
    """Compile the ``units`` in a temporary folder of ``directory`` and keep the module
    there (with its digest); its path.

    Raises
    ------
    OSError
        When ``directory`` cannot be written.
    """
    import shutil
    import tempfile

    directory.mkdir(mode=0o700, parents=True, exist_ok=True)
    cache.sweep(directory)                      # the leftovers of killed compiles
    filename = name + sysconfig.get_config_var("EXT_SUFFIX")
    work = Path(tempfile.mkdtemp(prefix=Path(cache.temporary_name(directory)).name,
                                 dir=directory))
    try:
        # compiled directly (not through setuptools, which takes longer to start)
        _compile(units(work, command))
        _compile([[*command, "-shared", *map(str, sorted(work.glob("*.o"))), "-o",
                   str(work / filename), "-lm"]])
        # atomic: a parallel run sees all or none
        return cache.keep(directory / filename, source=work / filename)
    finally:
        shutil.rmtree(work, ignore_errors=True)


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
