"""A standalone C99 simulator: the generated right-hand side (common subexpressions once,
the mass matrix solved by LU), the Dormand-Prince 5(4) stepper of :mod:`dynsym.numeric`,
and a ``main`` writing the trajectory as CSV. It needs only libm:
``cc -std=c99 -O2 sim.c -o sim -lm && ./sim [t_end] > traj.csv``; the constants without a
value come first (``./sim c [t_end]``), each required.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = c_program(Program.of(model))
>>> "int main(int argc, char **argv)" in source
True
"""

from __future__ import annotations

from ..numeric.codegen import rhs_source
from .program import Program


def _array(values) -> str:
    return "{" + ", ".join(repr(float(v)) for v in values) + "}" if values else "{0.0}"


MAIN = r"""
#include <stdio.h>
#include <stdlib.h>

static double P[] = %(parameters)s;
static const double Y0[DYNSYM_N] = %(initial)s;
static const char *HEADER = "%(header)s";

int main(int argc, char **argv)
{
%(arguments)s    double t_end = %(t_end)r;
    if (argc > %(t_end_argument)d + 1) { fputs("%(too_many)s\n", stderr); return 2; }
    if (argc > %(t_end_argument)d) {
        char *end;
        t_end = strtod(argv[%(t_end_argument)d], &end);
        if (end == argv[%(t_end_argument)d] || *end || !(t_end > 0) || !isfinite(t_end)) {
            fputs("%(bad_t_end)s\n", stderr);
            return 2;
        }
    }
    int n_out = %(samples)d;
    double *t_out = malloc(sizeof(double) * n_out);
    double *y_out = malloc(sizeof(double) * n_out * DYNSYM_N);
    double atol[DYNSYM_N], event_t[1], event_y[DYNSYM_N], t_reached, y_end[DYNSYM_N];
    int event_direction[1] = {0}, event_terminal[1] = {0}, event_index[1], n_found;
    long stats[4];
    if (!t_out || !y_out) { fprintf(stderr, "out of memory\n"); return 2; }
    for (int i = 0; i < n_out; ++i) t_out[i] = t_end * i / (n_out - 1);
    for (int i = 0; i < DYNSYM_N; ++i) atol[i] = %(atol)r;
    int status = dynsym_dopri5(0.0, t_end, Y0, P, %(rtol)r, atol, 0.0, INFINITY, 10000000L,
                               t_out, n_out, y_out, event_direction, event_terminal, 0,
                               event_t, event_y, event_index, &n_found, stats, &t_reached,
                               y_end, NULL, 0);
    printf("%%s\n", HEADER);
    for (long i = 0; i < stats[3]; ++i) {
        printf("%%.17g", t_out[i]);
        for (int j = 0; j < DYNSYM_N; ++j) printf(",%%.17g", y_out[i * DYNSYM_N + j]);
        printf("\n");
    }
    free(t_out);
    free(y_out);
    if (status < 0) {
        fprintf(stderr, "integration failed (status %%d) at t = %%g\n", status, t_reached);
        return 1;
    }
    return 0;
}
"""


def _string(text: str) -> str:
    """``text`` as the body of a C string literal."""
    return text.replace("\\", "\\\\").replace('"', '\\"')


ARGUMENT = r"""    if (argc <= %(k)d) { fputs("%(missing)s\n", stderr); return 2; }
    {
        char *end;
        P[%(index)d] = strtod(argv[%(k)d], &end);
        if (end == argv[%(k)d] || *end || !isfinite(P[%(index)d])) {
            fputs("%(not_a_number)s\n", stderr);
            return 2;
        }
    }
"""


def _arguments(program: Program) -> str:
    """``main``'s reading of the arguments into ``P``, each required."""
    return "".join(ARGUMENT % {"k": k + 1, "index": i, "missing": _string(program.missing(k)),
                                "not_a_number": _string(program.not_a_number(k))}
                   for k, i in enumerate(program.arguments))


def c_program(program: Program) -> str:
    """The C source of ``program``."""
    comment = "/*\n" + "\n".join(" * " + line for line in program.header) + "\n */\n"
    return comment + rhs_source(program.system) + MAIN % {
        "parameters": _array(program.stored_parameters), "initial": _array(program.initial),
        "arguments": _arguments(program), "t_end_argument": program.t_end_argument,
        "header": _string(program.csv_header), "t_end": program.t_end,
        "bad_t_end": _string(program.bad_t_end), "too_many": _string(program.too_many),
        "samples": program.samples, "rtol": program.rtol, "atol": program.atol}
