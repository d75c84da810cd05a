"""Standalone simulators in other languages: a registry of writers of a
:class:`~dynsym.codegen.program.Program`.

Examples
--------
>>> sorted(LANGUAGES)
['c', 'fortran', 'julia', 'matlab', 'python', 'rust']
"""

from .c import c_program
from .fortran import fortran_program
from .julia import julia_program
from .matlab import matlab_program
from .program import Program
from .python import python_program
from .rust import rust_program

#: Language name -> (writer of the source, the file's usual suffix).
LANGUAGES = {"c": (c_program, ".c"), "fortran": (fortran_program, ".f90"),
             "julia": (julia_program, ".jl"), "matlab": (matlab_program, ".m"),
             "python": (python_program, ".py"), "rust": (rust_program, ".rs")}

__all__ = ["LANGUAGES", "Program", "c_program", "fortran_program", "julia_program",
           "matlab_program", "python_program", "rust_program"]
