"""Standalone simulators in other languages: a registry of writers of a
:class:`~dynsym.codegen.program.Program`.

Examples
--------
>>> sorted(LANGUAGES)
['c', 'python', 'rust']
"""

from .c import c_program
from .program import Program
from .python import python_program
from .rust import rust_program

#: Language name -> (writer of the source, the file's usual suffix).
LANGUAGES = {"c": (c_program, ".c"), "python": (python_program, ".py"),
             "rust": (rust_program, ".rs")}

__all__ = ["LANGUAGES", "Program", "c_program", "python_program", "rust_program"]
