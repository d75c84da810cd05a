"""A standalone Python simulator needing only numpy and scipy: the right-hand side with
common subexpressions once and the mass matrix solved per call, ``solve_ivp`` (RK45) as
the driver, the trajectory as CSV: ``python sim.py [t_end] > traj.csv``; the constants
without a value come first (``python sim.py c [t_end]``), each required.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = python_program(Program.of(model))
>>> [line for line in source.splitlines() if line.startswith("    return")][0]
'    return numpy.concatenate((rates, numpy.linalg.solve(M, F)[:1]))'
"""

from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter

from .program import Program

DRIVER = '''

def number(text):
    """The number text reads as, NaN where it reads as none."""
    try:
        return float(text)
    except ValueError:
        return numpy.nan


def main(argv):
    """Integrate from Y0 to t_end and print the CSV: argv[1:] are the ARGUMENTS (the
    constants without a value, each required), then t_end (default T_END)."""
    p = P.copy()
    for k, (index, missing, not_a_number) in enumerate(ARGUMENTS):
        if len(argv) <= k + 1:
            print(missing, file=sys.stderr)
            return 2
        p[index] = number(argv[k + 1])
        if not numpy.isfinite(p[index]):
            print(not_a_number, file=sys.stderr)
            return 2
    rest = argv[len(ARGUMENTS) + 1:]
    if len(rest) > 1:
        print(TOO_MANY, file=sys.stderr)
        return 2
    t_end = number(rest[0]) if rest else T_END
    if not 0 < t_end < numpy.inf:
        print(BAD_T_END, file=sys.stderr)
        return 2
    times = numpy.linspace(0.0, t_end, SAMPLES)
    run = solve_ivp(rhs, (0.0, t_end), Y0, t_eval=times, args=(p,), rtol=RTOL, atol=ATOL)
    print(HEADER)
    for t, row in zip(run.t, run.y.T):
        print(",".join(repr(float(v)) for v in (t, *row)))
    if not run.success:
        print(f"integration failed: {run.message}", file=sys.stderr)
    return 0 if run.success else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
'''


def _unpack(names, array: str) -> str:
    if not names:
        return ""
    return f"    {', '.join(names)}, = {array}\n"


def _arguments(program: Program) -> tuple:
    return tuple((i, program.missing(k), program.not_a_number(k))
                 for k, i in enumerate(program.arguments))


def python_program(program: Program) -> str:
    """The Python source of ``program``."""
    s = program.system
    n, size = s.n_coordinates, s.mass_matrix.rows
    replacements, rates, mass, forcing = program.reduced()
    printer = NumPyPrinter({"fully_qualified_modules": True})
    body = "".join(f"    {name} = {printer.doprint(value)}\n" for name, value in replacements)
    rows = ", ".join("[" + ", ".join(printer.doprint(e) for e in mass[r * size:(r + 1) * size])
                     + "]" for r in range(size))
    lines = ['r"""' + "\n".join(program.header) + '\n"""\n',  # raw: escapes read as written
             "import sys\n\nimport numpy\nfrom scipy.integrate import solve_ivp\n",
             f"STATE = {tuple(s.state_names)!r}",
             f"PARAMETERS = {tuple(s.parameter_names)!r}",
             f"HEADER = {program.csv_header!r}",
             f"P = numpy.array({list(program.stored_parameters)!r})",
             "# the constants the command line gives: (index in P, message without it,",
             "# message when it is not a finite number)",
             f"ARGUMENTS = {_arguments(program)!r}",
             f"BAD_T_END, TOO_MANY = {program.bad_t_end!r}, {program.too_many!r}",
             f"Y0 = numpy.array({list(program.initial)!r})",
             f"T_END, SAMPLES, RTOL, ATOL = {program.t_end!r}, {program.samples!r}, "
             f"{program.rtol!r}, {program.atol!r}\n\n",
             "def rhs(t, y, p):\n"
             '    """y\' at time t: y in the order STATE, p in the order PARAMETERS."""\n'
             + _unpack([str(v) for v in s.state], "y")
             + _unpack([str(v) for v in s.parameters], "p") + body
             + f"    M = numpy.array([{rows}], dtype=float)\n"
             + "    F = numpy.array([" + ", ".join(printer.doprint(e) for e in forcing)
             + "], dtype=float)\n"
             + "    rates = [" + ", ".join(printer.doprint(e) for e in rates) + "]\n"
             + f"    return numpy.concatenate((rates, numpy.linalg.solve(M, F)[:{n}]))"]
    return "\n".join(lines) + DRIVER
