"""C source of an :class:`~dynsym.numeric.system.OdeSystem`: common subexpressions once,
the mass matrix solved per call by an LU factorization with partial pivoting.

The generated unit defines

- ``void dynsym_rhs(double t, const double *y, const double *p, double *dy)``: ``y'``;
- ``void dynsym_events(double t, const double *y, const double *p, double *g)``: the event
  functions (zero crossings are events);
- ``int dynsym_dopri5(...)`` from ``dopri5.c``: the compiled Dormand-Prince stepper.

CSE runs in symengine (fast) and falls back to sympy for functions symengine does not
know.

Examples
--------
>>> import sympy as sp
>>> y0, y1 = sp.symbols("y0_ y1_")
>>> print(c_block([sp.sin(y0) * y1, sp.sin(y0) ** 2], ["dy[0]", "dy[1]"]))
    const double x0 = sin(y0_);
    dy[0] = x0*y1_;
    dy[1] = pow(x0, 2);
"""

from __future__ import annotations

import re
from importlib import resources

import sympy as sp
import symengine as se

from .system import OdeSystem


#: The unit step, which C99 lacks, as the unit defines it (sympy's value 1/2 at 0).
_STEP = sp.Function("dynsym_step")
STEP = r"""
static inline double dynsym_step(double x) { return x < 0.0 ? 0.0 : (x > 0.0 ? 1.0 : 0.5); }
"""


def _c_functions(expr):
    """``expr`` with the functions C lacks replaced by the unit's own (the unit step)."""
    expr = sp.sympify(expr)
    if not expr.has(sp.Heaviside):          # (a quick test: replace() rebuilds the tree)
        return expr
    return expr.replace(lambda e: isinstance(e, sp.Heaviside), lambda e: _STEP(e.args[0]))


def _cse(exprs):
    """``(replacements, reduced, printer)``: the common subexpressions of ``exprs`` (in
    symengine, or sympy's objects) and the C printer of their kind."""
    exprs = [_c_functions(e) for e in exprs]
    try:
        converted = [se.sympify(e) for e in exprs]
        replacements, reduced = se.cse(converted)
        return replacements, reduced, se.ccode
    except (RuntimeError, TypeError, NotImplementedError, AttributeError):
        replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
        return replacements, reduced, sp.ccode


_IDENTIFIER = re.compile(r"\b[A-Za-z_]\w*\b")


def _printed(cse, targets, scratch: str | None = None) -> list[str]:
    """C statements of ``_cse``'s result assigning the reduced expressions to ``targets``,
    the common subexpressions first: local constants, or with ``scratch`` the elements of
    that array (renamed in the printed text, so that the expressions, and the order of
    their terms, stay those printed as constants)."""
    replacements, reduced, printer = cse
    statements = ([f"const double {name} = {printer(value)};" for name, value in replacements]
                  + [f"{target} = {printer(value)};" for target, value in zip(targets, reduced)])
    if not scratch:
        return statements
    names = {str(name): f"{scratch}[{k}]" for k, (name, _) in enumerate(replacements)}

    def renamed(text: str) -> str:
        return _IDENTIFIER.sub(lambda m: names.get(m.group(0), m.group(0)), text)
    return [renamed(s.removeprefix("const double ")) for s in statements]


def c_block(exprs, targets, indent: str = "    ") -> str:
    """C statements assigning each of ``exprs`` to the lvalue in ``targets``, common
    subexpressions first (local constants)."""
    return _indented(_printed(_cse(list(exprs)), targets), indent)


def _indented(statements, indent: str = "    ") -> str:
    return "\n".join(indent + line for line in statements)


def _unpack(system: OdeSystem, exprs, names: set | None = None) -> str:
    """Read the state and parameters that ``exprs`` use (or with ``names``, those so
    named) into named locals; the speeds' rates and the multipliers they use from the
    solution of ``M x = f``, evaluated first."""
    if names is not None:
        used = {s for s in system.state + system.parameters if str(s) in names}
    else:
        used = set().union(*(sp.sympify(e).free_symbols for e in exprs)) if exprs else set()
    lines = [f"    const double {s} = {array}[{i}];"
             for array, symbols in (("y", system.state), ("p", system.parameters))
             for i, s in enumerate(symbols) if s in used]
    solved = system.solved
    if used & set(solved):
        lines += ["    double rates_[DYNSYM_N], solved_[DYNSYM_SOLVED];",
                  "    dynsym_solved(t, y, p, rates_, solved_);"]
        lines += [f"    const double {x} = solved_[{i}];"
                  for i, x in enumerate(solved) if x in used]
    lines.append("    (void)t; (void)y; (void)p;")
    return "\n".join(lines)


SOLVE = r"""
/* Solve A x = b in place (A k x k, row-major; b becomes x): LU with partial pivoting. */
static void dynsym_solve(int k, double *A, double *b)
{
    for (int c = 0; c < k; ++c) {
        int pivot = c;
        double best = fabs(A[c * k + c]);
        for (int r = c + 1; r < k; ++r) {
            double v = fabs(A[r * k + c]);
            if (v > best) { best = v; pivot = r; }
        }
        if (pivot != c) {
            for (int j = 0; j < k; ++j) {
                double tmp = A[c * k + j]; A[c * k + j] = A[pivot * k + j]; A[pivot * k + j] = tmp;
            }
            double tmp = b[c]; b[c] = b[pivot]; b[pivot] = tmp;
        }
        double inv = 1.0 / A[c * k + c];
        for (int r = c + 1; r < k; ++r) {
            double f = A[r * k + c] * inv;
            if (f == 0.0) continue;
            for (int j = c + 1; j < k; ++j) A[r * k + j] -= f * A[c * k + j];
            b[r] -= f * b[c];
        }
    }
    for (int r = k - 1; r >= 0; --r) {
        double s = b[r];
        for (int j = r + 1; j < k; ++j) s -= A[r * k + j] * b[j];
        b[r] = s / A[r * k + r];
    }
}
"""

DECLARATIONS = """
void dynsym_rhs(double t, const double *y, const double *p, double *dy);
void dynsym_events(double t, const double *y, const double *p, double *g);
void dynsym_outputs_along(int m, const double *t, const double *y, const double *p,
                          double *out);
int dynsym_dopri5(double t0, double t_end, const double *y0, const double *p,
                  double rtol, const double *atol, double first_step, double max_step,
                  long max_steps, const double *t_out, int n_out, double *y_out,
                  const int *event_direction, const int *event_terminal, int max_events,
                  double *event_t, double *event_y, int *event_index, int *n_found,
                  long *stats, double *t_reached, double *y_end,
                  void (*progress)(double), int progress_reports);
"""


def _function(name: str, system: OdeSystem, exprs, target: str) -> str:
    """``void name(t, y, p, target)`` assigning ``exprs`` to ``target[i]``."""
    body = c_block(exprs, [f"{target}[{i}]" for i in range(len(exprs))]) if exprs else ""
    return "\n".join([f"void {name}(double t, const double *y, const double *p, double *{target})"
                      "\n{", _unpack(system, exprs), body or f"    (void){target};", "}\n"])


ALONG = r"""
/* The outputs at m states (row-major m x DYNSYM_N) into out (m x DYNSYM_OUTPUTS). */
void dynsym_outputs_along(int m, const double *t, const double *y, const double *p,
                          double *out)
{
    for (int i = 0; i < m; ++i)
        dynsym_outputs(t[i], y + (long)i * DYNSYM_N, p, out + (long)i * DYNSYM_OUTPUTS);
}
"""


#: Statements of the right-hand side in one C function at most. The compiler's time and
#: memory grow faster than a function's length: the 48-link pendulum's right-hand side
#: (5300 statements) took gcc -O1 16 CPU s and 800 MB in one function; in parts of 200
#: statements 2.5 s and 220 MB, and the same values bit for bit (the same statements).
PART_STATEMENTS = 200

#: The parts of a long right-hand side: functions the compiler keeps apart.
PART = r"""
#if defined(__GNUC__)
#define DYNSYM_PART static __attribute__((noinline)) void
#else
#define DYNSYM_PART static void
#endif
"""


def _rhs_function(system: OdeSystem, exprs, targets, size: int) -> list[str]:
    """``dynsym_solved``: the rates into ``dy`` and the solution ``F`` of ``M x = F`` (the
    speeds' rates, then the multipliers) from the mass matrix ``M`` and forcing ``F``; a
    long one as parts (of :data:`PART_STATEMENTS`) sharing the common subexpressions in
    the array ``x``. ``dynsym_rhs``: ``y'`` from it."""
    n = system.n_coordinates
    head = ("static void dynsym_solved(double t, const double *y, const double *p, "
            "double *dy, double *F)\n{")
    tail = [f"    dynsym_solve({size}, M, F);", "}\n",
            "void dynsym_rhs(double t, const double *y, const double *p, double *dy)\n{",
            f"    double F[{size}];", "    dynsym_solved(t, y, p, dy, F);",
            f"    memcpy(dy + {n}, F, {n} * sizeof(double));", "}\n"]
    cse = _cse(exprs)
    if len(cse[0]) + len(targets) <= PART_STATEMENTS:
        return [head, _unpack(system, exprs), f"    double M[{size * size}];",
                _indented(_printed(cse, targets))] + tail
    statements, scratch = _printed(cse, targets, scratch="x"), len(cse[0])
    parts, calls = [PART], []
    for k, start in enumerate(range(0, len(statements), PART_STATEMENTS)):
        part = statements[start:start + PART_STATEMENTS]
        names = {name for line in part for name in _IDENTIFIER.findall(line)}
        parts += [f"DYNSYM_PART dynsym_rhs_{k}(double t, const double *y, const double *p, "
                  "double *x, double *dy, double *M, double *F)\n{",
                  _unpack(system, (), names), "    (void)x; (void)dy; (void)M; (void)F;",
                  _indented(part), "}\n"]
        calls.append(f"    dynsym_rhs_{k}(t, y, p, x, dy, M, F);")
    return parts + [head, f"    double x[{max(scratch, 1)}], M[{size * size}];",
                    *calls] + tail


#: The sizes the stepper reads (it is compiled apart, once for every model).
SIZES = "const int dynsym_n = DYNSYM_N, dynsym_event_count = DYNSYM_EVENTS;\n"


def stepper_source() -> str:
    """The C of the compiled Dormand-Prince stepper (``dopri5.c``): the same for every
    model, linked with a unit that defines :data:`SIZES` and the right-hand side."""
    return resources.files(__package__).joinpath("dopri5.c").read_text(encoding="utf-8")


def model_source(system: OdeSystem, events=(), outputs=()) -> str:
    """The C unit of ``system``, the (frozen) event expressions ``events`` and the output
    expressions ``outputs``, without the stepper (:func:`stepper_source`, linked with
    it)."""
    n, size = system.n_coordinates, system.mass_matrix.rows
    exprs = list(system.rates) + list(system.mass_matrix) + list(system.forcing)
    targets = ([f"dy[{i}]" for i in range(n)] + [f"M[{i}]" for i in range(size * size)]
               + [f"F[{i}]" for i in range(size)])
    return "\n".join([
        "#include <math.h>",
        "#include <string.h>",
        f"#define DYNSYM_N {2 * n}",
        f"#define DYNSYM_EVENTS {len(events)}",
        f"#define DYNSYM_OUTPUTS {max(len(outputs), 1)}",
        f"#define DYNSYM_SOLVED {size}",
        SIZES,
        STEP,
        SOLVE,
        *_rhs_function(system, exprs, targets, size),
        _function("dynsym_events", system, list(events), "g"),
        _function("dynsym_outputs", system, list(outputs), "out"),
        ALONG,
    ])


def rhs_source(system: OdeSystem, events=(), outputs=()) -> str:
    """:func:`model_source` and the stepper in one unit (a standalone program's)."""
    return model_source(system, events, outputs) + "\n" + stepper_source()
