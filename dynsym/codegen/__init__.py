"""Standalone simulators in other languages: a registry of writers of a
:class:`~dynsym.codegen.program.Program`.

Examples
--------
>>> sorted(LANGUAGES)
['c', 'python']
"""

from .c import c_program
from .program import Program
from .python import python_program

#: Language name -> (writer of the source, the file's usual suffix).
LANGUAGES = {"c": (c_program, ".c"), "python": (python_program, ".py")}

__all__ = ["LANGUAGES", "Program", "c_program", "python_program"]
