"""Compile generated C into a shared library called through cffi, cached on disk by a hash
of the source.

A unit is compiled into a plain shared library (no Python headers, no wrapper to compile)
that cffi's ABI mode opens through an interface: cffi's out-of-line Python module of the
declarations (data for ``_cffi_backend``, no C parser when loaded), one for every library
that declares the same functions. Parts shared by many libraries (the stepper) are
compiled once each into an object, kept, and linked in: a new model then costs one
compiler process (compile and link). cffi's API mode would compile a wrapper including
``Python.h`` as well: 0.07 CPU s more per model and a link step (calls through the ABI cost
0.15 us more each, nothing beside a right-hand side's evaluation).

The cache folder is :func:`dynsym.cache.folder` (private; a temporary one when
the configured folder is shared or cannot be written). A library is named
``_dynsym_<hash>.so`` after the SHA-256 of its sources, its declarations and the compiler
flags (an interface ``_dynsym_ffi_<hash>.py``, an object ``_dynsym_object_<hash>.o``
likewise), so a second run with the same equations loads it without compiling; a
different equation can never load a stale one. Every file is used only when its bytes
match the digest recorded when it was made; anything else under its name is made again.

Examples
--------
>>> import tempfile, os
>>> os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp()
>>> source = "double twice(double x) { return 2 * x; }"
>>> library, hit = build(source, "double twice(double x);")
>>> library.lib.twice(1.5), hit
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
from dataclasses import dataclass
from pathlib import Path

from ..errors import Diagnostic, DynsymError
from .. import cache

#: Flags of the generated code (part of the cache key). No fast-math: results stay IEEE.
#: -O1 runs the generated right-hand sides as fast as -O2 and compiles in about half the
#: time (measured by ``benchmarks/simulation.py``); X/Open for ``M_PI`` and POSIX clocks.
COMPILE_ARGS = ("-O1", "-std=c99", "-D_XOPEN_SOURCE=700")
#: The suffix of a compiled library (cffi's ABI mode opens it with ``dlopen``).
LIBRARY_SUFFIX = ".so"


class CompilerError(DynsymError, RuntimeError):
    """No C compiler, or the generated code did not compile."""


@dataclass(frozen=True, eq=False)
class Library:
    """A compiled unit: ``lib`` holds its functions, ``ffi`` converts buffers (cffi's ABI
    mode), ``path`` is the shared library's file, ``interface`` the file of its cffi
    interface."""

    ffi: object
    lib: object
    path: Path
    interface: Path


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


def _digest(*parts: str) -> str:
    key = "\0".join((*parts, " ".join(COMPILE_ARGS), sys.version, sysconfig.get_platform()))
    return hashlib.sha256(key.encode()).hexdigest()[:24]


def module_name(source: str, cdef: str) -> str:
    return "_dynsym_" + _digest(source, cdef)


def interface_name(cdef: str) -> str:
    """The file name of the cffi interface of the declarations ``cdef`` (one for every
    library that declares them)."""
    import cffi

    return f"_dynsym_ffi_{_digest(cdef, cffi.__version__)}.py"


def _object_name(part: str) -> str:
    return f"_dynsym_object_{_digest(part)}.o"


def load_module(path: Path):
    """The compiled extension module in the file ``path`` (named by the file).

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


def load_library(path: Path, interface: Path) -> Library:
    """The compiled library in the file ``path``, through the cffi interface in the file
    ``interface``.

    Raises
    ------
    ImportError
        When the interface is not the one recorded (cache digest), or the library cannot
        be opened (a damaged cache entry).
    """
    code = cache.read(interface)
    if code is None:
        raise ImportError(f"no recorded interface {interface}")
    # the interface is cffi's generated module (data for _cffi_backend), run from the
    # bytes whose digest was recorded: never a bytecode file beside it
    namespace: dict = {}
    exec(compile(code, str(interface), "exec"), namespace)   # noqa: S102
    ffi = namespace["ffi"]
    try:
        return Library(ffi, ffi.dlopen(str(path)), Path(path), Path(interface))
    except OSError as exc:
        raise ImportError(f"cannot open {path}: {exc}") from None


def _write_interface(cdef: str, path: Path) -> None:
    """Write cffi's out-of-line ABI interface of ``cdef`` to ``path``."""
    import cffi     # (here: a cached run loads the written interface, never parses C)

    ffi = cffi.FFI()
    ffi.cdef(cdef)
    ffi.set_source(path.stem, None, compiler_verbose=False)
    ffi.emit_python_code(str(path))


def build(source: str, cdef: str, linked=()):
    """``(library, cache_hit)``: the compiled :class:`Library` of ``source`` declaring
    ``cdef`` (``library.lib`` holds the functions, ``library.ffi`` converts buffers).
    ``linked`` are more C units, the same for many libraries (the stepper): each is
    compiled once into an object the compile cache keeps, and linked in.

    A library whose objects and interface are in the cache is compiled and linked by one
    compiler process; missing objects are compiled at the same time as the unit, then
    all are linked.

    Raises
    ------
    CompilerError
        When there is no compiler, compilation fails, or no folder can hold the library.
    """
    name = module_name("\0".join((source, *linked)), cdef)
    interface = interface_name(cdef)

    def unit(directory: Path, work: Path, command: list, target: Path):
        kept, meanwhile = [], None
        if cache.read(directory / interface) is None:
            kept.append(interface)
            meanwhile = lambda: _write_interface(cdef, work / interface)  # noqa: E731
        (work / "source.c").write_text(source, encoding="utf-8")
        objects, compiles = [], []
        for part in linked:
            obj = _object_name(part)
            objects.append(str(work / obj))
            data = cache.read(directory / obj)
            if data is not None:
                (work / obj).write_bytes(data)      # (the bytes recorded, not the file)
                continue
            (work / f"{obj}.c").write_text(part, encoding="utf-8")
            compiles.append([*command, *COMPILE_ARGS, "-fPIC", "-c", str(work / f"{obj}.c"),
                             "-o", str(work / obj)])
            kept.append(obj)
        flags = [*command, *COMPILE_ARGS, "-fPIC"]
        if not compiles:
            return [[[*flags, "-shared", str(work / "source.c"), *objects, "-o", str(target),
                      "-lm"]]], kept, meanwhile
        return [[[*flags, "-c", str(work / "source.c"), "-o", str(work / "source.o")],
                 *compiles],
                [[*command, "-shared", str(work / "source.o"), *objects, "-o", str(target),
                  "-lm"]]], kept, meanwhile
    return _built(name + LIBRARY_SUFFIX, unit,
                  lambda path: load_library(path, path.parent / interface))


def build_extension(source: str, include=()):
    """``(module, cache_hit)``: ``source`` compiled as a CPython extension module of its
    own (no cffi: for functions called from Python millions of times). The source
    defines its init function as ``DYNSYM_INIT`` and its name as ``DYNSYM_NAME`` (macros
    this function defines); ``include`` are more header folders (numpy's).

    Raises
    ------
    CompilerError
        As :func:`build`.
    """
    name = module_name(source, "extension " + " ".join(include))

    def unit(directory: Path, work: Path, command: list, target: Path):
        (work / "source.c").write_text(f"#define DYNSYM_INIT PyInit_{name}\n"
                                       f"#define DYNSYM_NAME \"{name}\"\n{source}",
                                       encoding="utf-8")
        folders = [sysconfig.get_paths()["include"], *include]
        return [[[*command, *COMPILE_ARGS, "-fPIC", "-shared", *(f"-I{f}" for f in folders),
                  str(work / "source.c"), "-o", str(target), "-lm"]]], [], None
    return _built(name + sysconfig.get_config_var("EXT_SUFFIX"), unit, load_module)


def _built(filename: str, unit, load):
    """``(loaded, cache_hit)``: ``load(path)`` of the file ``filename`` in the compile
    cache, loaded from there, or made by what ``unit(directory, work, compiler, target)``
    gives (after writing the sources in the folder ``work``): the stages, each a list of
    commands run at the same time, the last making the file ``target``; the names of the
    files to keep beside it; and a function making some of them (or ``None``), called
    while the first stage compiles."""
    directory = cache.folder()
    cached = directory / filename
    if cache.read(cached) is not None:
        try:
            return load(cached), True
        except ImportError:
            pass        # recorded, yet not loadable here: built again below
    command = compiler()
    if command is None:
        raise CompilerError(Diagnostic("no C compiler found",
                                       hint="install gcc or clang, or use --backend lambdify"))
    try:
        target = _compiled(directory, filename, unit, command)
    except OSError as exc:      # a full disk, a folder turned read-only: not the model's fault
        fallback = cache.fallback(directory, f"it cannot be written ({exc.strerror})",
                                  "the compile cache")
        try:
            target = _compiled(fallback, filename, unit, command)
        except OSError as again:
            raise CompilerError(Diagnostic(f"cannot write the compiled module in {fallback}: "
                                           f"{again.strerror}",
                                           hint="free disk space, or set DYNSYM_CACHE to a "
                                                "writable folder")) from None
    return load(target), False


def _compiled(directory: Path, filename: str, unit, command) -> Path:
    """Make the ``unit`` in a temporary folder of ``directory`` and keep the file
    ``filename`` there (with its digest, after the files the unit names); its path.

    Raises
    ------
    OSError
        When ``directory`` cannot be written.
    """
    import shutil
    import tempfile

    directory.mkdir(mode=0o700, parents=True, exist_ok=True)
    cache.sweep(directory)                      # the leftovers of killed compiles
    work = Path(tempfile.mkdtemp(prefix=Path(cache.temporary_name(directory)).name,
                                 dir=directory))
    try:
        stages, kept, meanwhile = unit(directory, work, command, work / filename)
        for k, commands in enumerate(stages):   # (compiled directly: setuptools is slower)
            _compile(commands, meanwhile if k == 0 else None)
        for name in kept:           # (kept first: the file uses them)
            cache.keep(directory / name, source=work / name)
        # atomic: a parallel run sees all or none
        return cache.keep(directory / filename, source=work / filename)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _compile(commands, meanwhile=None) -> None:
    """Run the compiler commands at the same time (and ``meanwhile()``, if given, while
    they run).

    Raises
    ------
    CompilerError
        With the messages of the first that failed.
    """
    import subprocess

    runs = [subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for c in commands]
    try:
        if meanwhile is not None:
            meanwhile()
    finally:
        done = [(run, run.communicate()[1]) for run in runs]
    failures = [errors for run, errors in done if run.returncode]
    if failures:
        raise CompilerError(Diagnostic("the generated C did not compile: "
                                       + failures[0].strip()[-2000:],
                                       hint="use --backend lambdify"))
