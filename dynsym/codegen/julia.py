"""A standalone Julia 1.x simulator with no package (the standard library's
``LinearAlgebra`` for the mass matrix solve): the right-hand side with common
subexpressions once, the Dormand-Prince 5(4) step of the Rust writer, and a ``main`` that
adapts the step size, lands on each output time and prints the CSV:
``julia sim.jl [t_end] > traj.csv`` (the constants without a value first, each
required: ``julia sim.jl c [t_end]``). Not run in dynsym's tests (no Julia there): they
check that the source is well formed and defines every name it uses.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = julia_program(Program.of(model))
>>> [line.strip() for line in source.splitlines() if "f[1] =" in line]
['f[1] = -p0_ .* y0_']
"""

from __future__ import annotations

from sympy.printing.julia import JuliaCodePrinter

from .layout import (ERROR_WEIGHTS, NODES, constants, indented, rhs_statements,
                     stage_columns)
from .program import Program


class _Printer(JuliaCodePrinter):
    """sympy's Julia printer with Euler's number and the unit step spelled as Julia 1.x
    has them (sympy's ``e`` is not defined there)."""

    def _print_Exp1(self, expr):
        return "MathConstants.e"

    def _print_Heaviside(self, expr):
        x = self._print(expr.args[0])
        return f"ifelse({x} < 0, 0.0, ifelse({x} == 0, 0.5, 1.0))"


def _literal(value) -> str:
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("$", "\\$") + '"'
    if isinstance(value, tuple):
        return "Float64[" + ", ".join(repr(float(v)) for v in value) + "]"
    return repr(value)


DRIVER = '''
"""
    step(t, y, h)

One Dormand-Prince 5(4) step of size `h` from `(t, y)`: the new state and the scaled
error norm.
"""
function step(t, y, h)
    k = zeros(N, 7)
    k[:, 1] = rhs(t, y, P)
    y_new = y
    for s in 2:7
        y_new = y + h * (k[:, 1:s-1] * DP_A[1:s-1, s])
        k[:, s] = rhs(t + DP_C[s] * h, y_new, P)
    end
    tolerance = ATOL .+ RTOL .* max.(abs.(y), abs.(y_new))
    return y_new, sqrt(sum((h * (k * DP_E) ./ tolerance) .^ 2) / N)
end

function fail(message, t)
    println(stderr, message, " at t = ", t)
    exit(1)
end

"""
    main(args)

Integrate from `Y0` to `t_end` and print the CSV: `args` are the `ARGUMENTS` (the
constants without a value, each required), then `t_end` (default `T_END`).
"""
function main(args)
    for k in 1:length(ARGUMENTS)
        index, absent, not_a_number = ARGUMENTS[k]
        if length(args) < k
            println(stderr, absent)
            return 2
        end
        value = tryparse(Float64, args[k])
        if value === nothing || !isfinite(value)
            println(stderr, not_a_number)
            return 2
        end
        P[index] = value        # a constant binding; its elements change
    end
    given = length(ARGUMENTS) + 1
    if length(args) > given
        println(stderr, TOO_MANY)
        return 2
    end
    t_end = length(args) < given ? T_END : tryparse(Float64, args[given])
    if t_end === nothing || !(t_end > 0 && isfinite(t_end))
        println(stderr, BAD_T_END)
        return 2
    end
    t, y = 0.0, copy(Y0)
    h = min(1e-3, t_end / 100)
    println(HEADER)
    println(join([t; y], ","))
    for i in 1:SAMPLES-1
        t_next = t_end * i / (SAMPLES - 1)
        while t < t_next
            h_try = min(h, t_next - t)
            y_new, err = step(t, y, h_try)
            isfinite(err) || fail("the state is no longer finite", t)
            if err <= 1
                t = t_next - t - h_try <= 1e-14 * abs(t_next) ? t_next : t + h_try
                y = y_new
            end
            h = h_try * (err == 0 ? 10.0 : clamp(0.9 * err^(-0.2), 0.2, 10.0))
            h < 1e-14 && fail("step size too small", t)
        end
        println(join([t; y], ","))
    end
    return 0
end

if abspath(PROGRAM_FILE) == @__FILE__
    exit(main(ARGS))
end
'''


def julia_program(program: Program) -> str:
    """The Julia source of ``program``."""
    rhs = rhs_statements(program, _Printer({"human": False}), "{}[{}]", "Julia")
    lines = [f"# {line}" for line in program.header] + ["", "using LinearAlgebra", ""]
    lines += [f"const {name} = {_literal(value)}" for name, value in constants(program)]
    lines += ["# the constants the command line gives: (index in P, message without it, "
              "message when", "# it is not a finite number)",
              "const ARGUMENTS = [" + ", ".join(
                  f"({i + 1}, {_literal(program.missing(k))}, "
                  f"{_literal(program.not_a_number(k))})"
                  for k, i in enumerate(program.arguments)) + "]"]
    lines += [f"const DP_C = {_literal(NODES)}",
              f"const DP_A = reshape({_literal(stage_columns())}, 6, 7)",
              f"const DP_E = {_literal(ERROR_WEIGHTS)}",
              '\n"""\n    rhs(t, y, p)\n\n'
              "y' at time `t`: `y` in the state order, `p` in the parameter order (see the "
              'top).\n"""',
              "function rhs(t, y, p)"]
    lines += indented(rhs.unpack + rhs.common)
    lines += ["    m = zeros(NM, NM)"] + indented(rhs.mass)
    lines += ["    f = zeros(NM)"] + indented(rhs.forcing)
    lines += ["    dy = zeros(N)"] + indented(rhs.rates)
    lines += ["    dy[NQ+1:N] = (m \\ f)[1:NQ]", "    return dy", "end"]
    return "\n".join(lines) + "\n" + DRIVER
