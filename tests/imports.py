"""Which modules a command imports, run in a fresh interpreter (a start-up's cost)."""

from __future__ import annotations

import json
import subprocess
import sys

_PROBE = ("import json, sys; from dynsym.cli import main; main(sys.argv[1:]); "
          "print(json.dumps(sorted(sys.modules)), file=sys.stderr)")


def command_imports(*argv) -> set:
    """The modules the command ``dynsym ARGV...`` has imported when it ends."""
    run = subprocess.run([sys.executable, "-c", _PROBE, *map(str, argv)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode in (0, 1), run.stderr
    return set(json.loads(run.stderr.strip().splitlines()[-1]))


def derive_imports(path, module: str) -> bool:
    """Whether ``dynsym derive PATH --format json`` imports ``module``."""
    return module in command_imports("derive", path, "--format", "json")
