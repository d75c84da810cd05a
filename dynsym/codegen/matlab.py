"""A standalone MATLAB / GNU Octave simulator in one function file: the main function
``NAME(t_end)`` first (the program's name, ``simulate`` unless the file is written under
another; the parameter and state order in its help text; the constants without a value
are its first arguments, each required: ``NAME(c, t_end)``), then the
local functions ``rhs`` (common subexpressions once, the mass matrix solved by ``\\``) and
``step`` (the Dormand-Prince 5(4) step of the Rust writer); the main function adapts the
step size, lands on each output time and prints the CSV.

A function file rather than a script because the two disagree on scripts: MATLAB (since
R2016b) wants a script's local functions at its end, Octave defines them only when the
script reaches them. A function file with local functions runs in both, written in their
common syntax (``%`` comments, ``end``, no ``++``): Octave runs it with ``octave
--no-gui --quiet sim.m [t_end] > traj.csv`` (the arguments from ``argv``), MATLAB calls it
by its file name, ``sim(t_end)`` or ``sim``.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = matlab_program(Program.of(model))
>>> source.splitlines()[0], source.count("\\nfunction ")
('function simulate(varargin)', 2)
"""

from __future__ import annotations

from sympy.printing.octave import OctaveCodePrinter

from .layout import (ERROR_WEIGHTS, NODES, constants, indented, rhs_statements,
                     stage_columns)
from .program import Program


class _Printer(OctaveCodePrinter):
    """sympy's Octave printer with the unit step in arithmetic (``heaviside`` is neither
    in core Octave nor in MATLAB without the Symbolic Math Toolbox)."""

    def _print_Heaviside(self, expr):
        x = self._print(expr.args[0])
        return f"((({x}) > 0) + 0.5*(({x}) == 0))"


def _literal(value) -> str:
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    if isinstance(value, tuple):
        return "[" + "; ".join(repr(float(v)) for v in value) + "]"
    return repr(value)


MAIN = """\
  given = {};
  if exist('OCTAVE_VERSION', 'builtin') && nargin == 0
    given = argv();
  end
  for k = 1:numel(ARGUMENTS)
    if nargin >= k
      value = varargin{k};
    elseif numel(given) >= k
      value = str2double(given{k});
    else
      error('dynsym:argument', '%s', ARGUMENTS{k}{2});
    end
    if ~isnumeric(value) || ~isscalar(value) || ~isfinite(value)
      error('dynsym:argument', '%s', ARGUMENTS{k}{3});
    end
    P(ARGUMENTS{k}{1}) = value;
  end
  if nargin > numel(ARGUMENTS) + 1 || numel(given) > numel(ARGUMENTS) + 1
    error('dynsym:argument', '%s', TOO_MANY);
  end
  t_end = T_END;
  if nargin > numel(ARGUMENTS)
    t_end = varargin{numel(ARGUMENTS) + 1};
  elseif numel(given) > numel(ARGUMENTS)
    t_end = str2double(given{numel(ARGUMENTS) + 1});
  end
  if ~isnumeric(t_end) || ~isscalar(t_end) || ~(t_end > 0) || ~isfinite(t_end)
    error('dynsym:argument', '%s', BAD_T_END);
  end
  dp = struct('p', P, 'rtol', RTOL, 'atol', ATOL, 'c', DP_C, 'a', DP_A, 'e', DP_E);
  t = 0;
  y = Y0;
  h = min(1e-3, t_end / 100);
  fprintf('%s\\n', HEADER);
  fprintf('%.17g', t);
  fprintf(',%.17g', y);
  fprintf('\\n');
  for i = 1:SAMPLES - 1
    t_next = t_end * i / (SAMPLES - 1);
    while t < t_next
      h_try = min(h, t_next - t);
      [y_new, err] = step(t, y, h_try, dp);
      if ~isfinite(err)
        error('dynsym:state', 'the state is no longer finite at t = %g', t);
      end
      if err <= 1
        if t_next - t - h_try <= 1e-14 * abs(t_next)
          t = t_next;
        else
          t = t + h_try;
        end
        y = y_new;
      end
      if err == 0
        factor = 10;
      else
        factor = min(max(0.9 * err^(-0.2), 0.2), 10);
      end
      h = h_try * factor;
      if h < 1e-14
        error('dynsym:step', 'step size too small at t = %g', t);
      end
    end
    fprintf('%.17g', t);
    fprintf(',%.17g', y);
    fprintf('\\n');
  end
end

function [y_new, err] = step(t, y, h, dp)
  % One Dormand-Prince 5(4) step of size h from (t, y): the new state and the scaled
  % error norm; dp holds the parameters, tolerances and the tableau.
  k = zeros(numel(y), 7);
  k(:, 1) = rhs(t, y, dp.p);
  y_new = y;
  for s = 2:7
    y_new = y + h * (k(:, 1:s - 1) * dp.a(1:s - 1, s));
    k(:, s) = rhs(t + dp.c(s) * h, y_new, dp.p);
  end
  tolerance = dp.atol + dp.rtol * max(abs(y), abs(y_new));
  err = sqrt(sum((h * (k * dp.e) ./ tolerance) .^ 2) / numel(y));
end
"""


def matlab_program(program: Program) -> str:
    """The MATLAB / Octave source of ``program``: a function file whose function is named
    ``program.name`` (save it as ``NAME.m``)."""
    rhs = rhs_statements(program, _Printer({"human": False}), "{}({})", "MATLAB")
    values = dict(constants(program))
    lines = [f"function {program.name}(varargin)"] + [f"% {line}" for line in program.header]
    lines += [f"% Called as {program.name}({', '.join(program.usage.split())}) (MATLAB, the "
              f"arguments as numbers) or run as octave {program.name}.m {program.usage}."]
    lines += [f"  {name} = {_literal(value)};" for name, value in constants(program)
              if name not in ("NQ", "N", "NM", "NP")]
    lines += ["  % the constants the call gives: {index in P, message without it, message when",
              "  % it is not a finite number}",
              "  ARGUMENTS = {" + ", ".join(
                  f"{{{i + 1}, {_literal(program.missing(k))}, "
                  f"{_literal(program.not_a_number(k))}}}"
                  for k, i in enumerate(program.arguments)) + "};"]
    lines += [f"  DP_C = {_literal(NODES)};",
              f"  DP_A = reshape({_literal(stage_columns())}, 6, 7);",
              f"  DP_E = {_literal(ERROR_WEIGHTS)};", MAIN,
              "function dy = rhs(t, y, p)",
              "  % y' at time t: y in the state order, p in the parameter order (see the",
              "  % top).",
              *indented(rhs.unpack + rhs.common, "  "),
              f"  m = zeros({values['NM']}, {values['NM']});", *indented(rhs.mass, "  "),
              f"  f = zeros({values['NM']}, 1);", *indented(rhs.forcing, "  "),
              f"  dy = zeros({values['N']}, 1);", *indented(rhs.rates, "  "),
              "  x = m \\ f;",
              f"  dy({values['NQ'] + 1}:{values['N']}) = x(1:{values['NQ']});",
              "end"]
    return "\n".join(lines) + "\n"
