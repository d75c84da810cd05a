"""A standalone Fortran 2008 simulator (free form, no library): a module with the
constants, the right-hand side (common subexpressions once, the mass matrix solved per
call by LU with partial pivoting) and the Dormand-Prince 5(4) step of the Rust writer,
and a program that adapts the step size, lands on each output time and writes the CSV:
``gfortran -std=f2008 -O2 sim.f90 -o sim && ./sim [t_end] > traj.csv`` (the constants
without a value first, each required: ``./sim c [t_end]``). Long expressions
are broken with ``&`` continuation lines, every line within the standard's 132
characters.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = fortran_program(Program.of(model))
>>> print(source[source.index("    f(1) ="):source.index("    call solve")].strip())
f(1) = -p0_*y0_
"""

from __future__ import annotations

import textwrap

from sympy.printing.fortran import FCodePrinter

from .layout import (ERROR_WEIGHTS, NODES, constants, indented, rhs_statements,
                     stage_columns)
from .program import Program

#: Where the generated lines are broken (the standard allows 132 characters).
WIDTH = 100


class _Printer(FCodePrinter):
    """sympy's Fortran printer with the unit step in double precision (sympy's mixes
    integer and real arguments of ``merge``)."""

    def _print_Heaviside(self, expr):
        x = self._print(expr.args[0])
        return f"merge(0d0, merge(0.5d0, 1d0, {x} == 0), {x} < 0)"


def _real(value) -> str:
    """A double precision literal: ``0.5d0``, ``1d-08``."""
    mantissa, _, exponent = repr(float(value)).partition("e")
    return f"{mantissa}d{exponent or 0}"


def _continued(head: str, items, separator: str = ", ", tail: str = "",
               indent: str = "  ") -> list[str]:
    """``head`` followed by ``items`` joined by ``separator`` and ``tail``, broken with
    ``&`` into lines of at most :data:`WIDTH` characters."""
    lines, line = [], indent + head
    for i, item in enumerate(items):
        piece = item + (separator if i < len(items) - 1 else tail)
        if len(line) + len(piece) + 2 > WIDTH and line.strip():
            lines.append(line.rstrip() + " &")
            line = indent + "    "
        line += piece
    return lines + [line if items else line + tail]


def _declaration(name: str, value, kind: str = ", parameter") -> list[str]:
    """A named constant (``kind`` empty: a variable with its first value)."""
    if isinstance(value, int):
        return [f"  integer, parameter :: {name} = {value}"]
    if isinstance(value, float):
        return [f"  real(real64), parameter :: {name} = {_real(value)}"]
    if isinstance(value, str):
        chunks = [f'"{value[i:i + 60]}"' for i in range(0, len(value), 60)] or ['""']
        return _continued(f"character(len=*), parameter :: {name} = ", chunks, " // ")
    return _continued(f"real(real64){kind} :: {name}({len(value)}) = [real(real64) :: ",
                      [_real(v) for v in value], tail="]")


SOLVE = """\
  !> Solve m x = f in place (f becomes x): LU with partial pivoting.
  pure subroutine solve(m, f)
    real(real64), intent(inout) :: m(NM, NM), f(NM)
    real(real64) :: k
    integer :: c, r, pivot
    do c = 1, NM
      pivot = maxloc(abs(m(c:, c)), 1) + c - 1
      m([c, pivot], :) = m([pivot, c], :)
      f([c, pivot]) = f([pivot, c])
      do r = c + 1, NM
        k = m(r, c) / m(c, c)
        m(r, c:) = m(r, c:) - k * m(c, c:)
        f(r) = f(r) - k * f(c)
      end do
    end do
    do r = NM, 1, -1
      f(r) = (f(r) - dot_product(m(r, r + 1:), f(r + 1:))) / m(r, r)
    end do
  end subroutine solve
"""

STEP = """\
  !> One Dormand-Prince 5(4) step of size h from (t, y): the new state and the scaled
  !> error norm.
  subroutine step(t, y, h, y_new, norm)
    real(real64), intent(in) :: t, y(N), h
    real(real64), intent(out) :: y_new(N), norm
    real(real64) :: k(N, 7), tolerance(N)
    integer :: s
    k(:, 1) = rhs(t, y, P)
    do s = 2, 7
      y_new = y + h * matmul(k(:, 1:s - 1), DP_A(1:s - 1, s))
      k(:, s) = rhs(t + DP_C(s) * h, y_new, P)
    end do
    tolerance = ATOL + RTOL * max(abs(y), abs(y_new))
    norm = sqrt(sum((h * matmul(k, DP_E) / tolerance)**2) / N)
  end subroutine step
end module dynsym_model
"""

MAIN = """
program simulate
  use, intrinsic :: iso_fortran_env, only: real64, error_unit
  use dynsym_model
  implicit none
  real(real64) :: t, t_final, t_next, h, h_try, norm, factor, y(N), y_new(N)
  integer :: i, status
  character(len=64) :: argument
%(messages)s  t = 0
  t_final = T_END
%(arguments)s  if (command_argument_count() >= %(t_end_argument)d) then
    call get_command_argument(%(t_end_argument)d, argument)
    read (argument, *, iostat=status) t_final
    if (status /= 0 .or. .not. (t_final > 0 .and. t_final <= huge(t_final))) then
      write (error_unit, "(a)") BAD_T_END
      stop 2
    end if
  end if
  if (command_argument_count() > %(t_end_argument)d) then
    write (error_unit, "(a)") TOO_MANY
    stop 2
  end if
  y = Y0
  h = min(1d-3, t_final / 100)
  write (*, "(a)") HEADER
  write (*, "(*(g0.17, :, ','))") t, y
  do i = 1, SAMPLES - 1
    t_next = t_final * i / (SAMPLES - 1)
    do while (t < t_next)
      h_try = min(h, t_next - t)
      call step(t, y, h_try, y_new, norm)
      if (.not. norm <= huge(norm)) call fail("the state is no longer finite")
      if (norm <= 1) then
        if (t_next - t - h_try <= 1d-14 * abs(t_next)) then
          t = t_next
        else
          t = t + h_try
        end if
        y = y_new
      end if
      factor = 10
      if (norm > 0) factor = min(max(0.9d0 * norm**(-0.2d0), 0.2d0), 10d0)
      h = h_try * factor
      if (h < 1d-14) call fail("step size too small")
    end do
    write (*, "(*(g0.17, :, ','))") t, y
  end do
contains
  subroutine fail(message)
    character(len=*), intent(in) :: message
    write (error_unit, "(a, g0)") message // " at t = ", t
    stop 1
  end subroutine fail
%(refuse)send program simulate
"""


def fortran_program(program: Program) -> str:
    """The Fortran 2008 source of ``program``."""
    printer = _Printer({"standard": 2008, "source_format": "free", "human": False,
                        "name_mangling": False})  # the names are y0_, p0_, x0, t
    rhs = rhs_statements(program, printer, "{}({})", "Fortran")
    comment = [f"! {line}" for text in program.header
               for line in textwrap.wrap(text, WIDTH - 2, break_on_hyphens=False)]
    lines = comment + ["module dynsym_model",
                       "  use, intrinsic :: iso_fortran_env, only: real64",
                       "  implicit none"]
    for name, value in constants(program):      # P: the run writes the arguments in it
        lines += _declaration(name, value, "" if name == "P" else ", parameter")
    lines += _declaration("DP_C", NODES)
    lines += _continued("real(real64), parameter :: DP_A(6, 7) = reshape([real(real64) :: ",
                        [_real(v) for v in stage_columns()], tail="], [6, 7])")
    lines += _declaration("DP_E", ERROR_WEIGHTS)
    lines += ["contains", "  !> y' at time t: y in the state order, p in the parameter order "
              "(see the top).",
              "  pure function rhs(t, y, p) result(dy)",
              "    real(real64), intent(in) :: t, y(N), p(NP)",
              "    ! the locals take the kinds of t and p: so t and p count as used (for",
              "    ! gfortran -Wall) where the equations do not depend on them",
              "    real(kind(t)) :: dy(N), m(NM, NM), f(NM)"]
    lines += _continued("real(kind(p)) :: ", list(rhs.names), indent="    ")
    lines += [f"    real(real64), parameter :: {name} = {value}"
              for name, value in rhs.numbers]
    lines += ["    m = 0", "    f = 0"]
    lines += indented(rhs.unpack + rhs.common + rhs.mass + rhs.forcing)
    lines += ["    call solve(m, f)"] + indented(rhs.rates)
    lines += ["    dy(NQ + 1:) = f(:NQ)", "  end function rhs", ""]
    return "\n".join(lines) + "\n" + SOLVE + "\n" + STEP + MAIN % {
        "messages": "".join(line + "\n" for line in _messages(program)),
        "arguments": "".join(ARGUMENT % {"k": k + 1, "index": i + 1}
                             for k, i in enumerate(program.arguments)),
        "t_end_argument": program.t_end_argument,
        "refuse": REFUSE if program.arguments else ""}


#: The main program's stop on a missing or bad argument (only where it takes some: an
#: unused subroutine is a warning).
REFUSE = """\
  subroutine refuse(message)
    character(len=*), intent(in) :: message
    write (error_unit, "(a)") message
    stop 2
  end subroutine refuse
"""


def _messages(program: Program) -> list[str]:
    """The declarations of the messages of a run without argument k or with one that is
    not a number (``MISSING_k``, ``NOT_A_NUMBER_k``)."""
    return [line for k in range(len(program.arguments))
            for line in _declaration(f"MISSING_{k + 1}", program.missing(k))
            + _declaration(f"NOT_A_NUMBER_{k + 1}", program.not_a_number(k))]


#: The main program's reading of argument k into ``P(index)``: required, a number.
ARGUMENT = """\
  if (command_argument_count() < %(k)d) call refuse(MISSING_%(k)d)
  call get_command_argument(%(k)d, argument)
  read (argument, *, iostat=status) P(%(index)d)
  if (status /= 0 .or. .not. abs(P(%(index)d)) <= huge(P)) call refuse(NOT_A_NUMBER_%(k)d)
"""
