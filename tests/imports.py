"""Which modules a command imports, run in a fresh interpreter (a start-up's cost)."""

from __future__ import annotations

import subprocess
import sys

_PROBE = ("import sys; from dynsym.cli import main; main(['derive', sys.argv[1], "
          "'--format', 'json']); print(sys.argv[2] in sys.modules, file=sys.stderr)")


def derive_imports(path, module: str) -> bool:
    """Whether ``dynsym derive PATH --format json`` imports ``module``."""
    run = subprocess.run([sys.executable, "-c", _PROBE, str(path), module],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    return run.stderr.strip().endswith("True")
