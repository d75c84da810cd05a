"""Bad input never gives a traceback.

Every malformed file under ``bad_inputs/`` is run through ``dynsym derive``; each must exit
with status 2 and report ``file:line:col: error: message`` with the source line, a caret
under the spot and (where there is one) a hint. Files with several problems must report
all of them together. Inputs too big or too deep to keep as files are generated here.
"""

from __future__ import annotations

import re
import resource
import signal
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from dynsym.cli import main

BAD = Path(__file__).parent / "bad_inputs"
EXIT_INPUT = 2


@dataclass(frozen=True)
class Case:
    """One malformed file and the diagnostic it must produce.

    ``message`` must appear on the ``error:`` line, ``hint`` on the block's ``hint:`` line;
    none of ``absent`` may appear anywhere on stderr. ``line``/``column`` of ``None`` are
    not checked.
    """

    file: str
    message: str | None
    line: int | None
    column: int | None = None
    hint: str | None = None
    absent: tuple[str, ...] = ()
    id: str | None = None


CASES = [
    # ---- syntax -----------------------------------------------------------------------
    Case("syntax_missing_comma.dyn", "unexpected 'z'", 4, 20),
    Case("syntax_missing_comma.dyn", "expected one of", 4, 20, id="syntax_missing_comma-expected"),
    Case("syntax_unclosed_bracket.dyn", "'(' is never closed; expected a matching ')'", 3, 17,
         absent=("']'",)),
    Case("syntax_unclosed_bracket_at_eof.dyn", "'(' is never closed; expected a matching ')'",
         4, 15),
    Case("syntax_trailing_comma.dyn", "unexpected end of statement; expected a name", 1, 13),
    Case("syntax_stray_dollar.dyn", "unexpected character '$'", 1, 15),
    Case("syntax_implicit_product.dyn", "unexpected 'x'", 3, 16),
    Case("syntax_implicit_product.dyn", "unexpected 'x'", 3, 16, hint="for a product",
         id="syntax_implicit_product-hint"),
    Case("syntax_tuple_vector.dyn", "unexpected ','", 3, 12, hint="with unit vectors"),
    Case("syntax_non_ascii_name.dyn", "unexpected character 'θ'", 1, 11, absent=("a*b",)),
    Case("syntax_unknown_statement.dyn", "unknown statement 'frme'", 3, 1,
         hint="did you mean 'frame'?"),
    Case("syntax_error_on_continued_line.dyn", "unexpected 'a'", 4, 8),
    Case("syntax_two_in_clauses.dyn", "a find takes one 'in' clause", 2, 15,
         absent=("'at' clause",)),
    Case("syntax_two_at_clauses.dyn", "a find takes one 'at' clause", 5, 34, hint="commas"),
    # ---- names ------------------------------------------------------------------------
    Case("unknown_frame.dyn", "unknown frame 'Q'; expected a declared frame: N", 3, 18),
    Case("unknown_frame_in_clause.dyn", "unknown frame 'B'", 3, 16),
    Case("unknown_point.dyn", "unknown point 'Q'; expected a declared point: O", 3, 10),
    Case("unknown_via_origin.dyn", "unknown point 'Q'", 5, 27),
    Case("unknown_name_did_you_mean.dyn", "unknown name 'lenght'", 4, 15,
         hint="did you mean 'length'?"),
    Case("unknown_function.dyn", "unknown function 'sinn'", 4, 6, hint="did you mean 'sin'?"),
    Case("unknown_axis.dyn", "frame N has no axis 'w'", 2, 6),
    Case("frame_used_before_declared.dyn", "unknown frame 'A'", 3, 18,
         hint="declared on line 4, after this use"),
    Case("point_used_before_declared.dyn", "unknown name 'Q'", 4, 11,
         hint="declared on line 5, after this use"),
    Case("declared_twice.dyn", "'a' is already declared as a constant (line 1)", 2, 13),
    Case("reserved_word.dyn", "'sin' is a reserved word", 1, 11),
    Case("find_result_named_twice.dyn", "a result named 'x' is already found (line 2)", 3, 6),
    Case("instant_used_as_value.dyn", "this is an instant; expected a scalar, a vector or a matrix", 4, 6),
    # ---- frames and points --------------------------------------------------------------
    Case("axis_not_unit.dyn", "the rotation axis is not a unit vector", 3, 21,
         hint="divide it by its length"),
    Case("axis_not_fixed.dyn", "the rotation axis is not fixed in frame N", 3, 21),
    Case("second_frame_without_orientation.dyn", "frame A needs an orientation", 2, 7),
    Case("first_frame_with_orientation.dyn", "the first frame is the Newtonian frame", 2, 11),
    Case("frame_not_a_constructor.dyn", "this is not a frame definition", 2, 11),
    Case("path_frame_of_point_at_rest.dyn", "the path frame of O in N is undefined: O is at "
         "rest in N", 4, 11, hint="needs a point moving on a curve", absent=("Traceback",)),
    Case("path_frame_of_straight_line.dyn", "P moves on a straight line in N, so its path "
         "has no normal", 5, 11, absent=("Traceback",)),
    Case("second_point_without_position.dyn", "point P needs a position", 3, 7),
    Case("first_point_with_position.dyn", "the first point is the origin", 3, 11),
    Case("point_position_scalar.dyn", "cannot apply '+' to a point and a scalar", 4, 11),
    Case("point_before_any_frame.dyn", "Newtonian frame", 1, 7),
    Case("rotate_wrong_arg_count.dyn", "rotate takes 3 arguments, got 2", 2, 11),
    Case("euler_wrong_arg_count.dyn", "euler takes 5 arguments, got 4", 3, 11),
    Case("euler_unknown_sequence.dyn", "unknown rotation sequence; expected one of xyz", 3, 20),
    # ---- kinds ------------------------------------------------------------------------
    Case("cross_vector_scalar.dyn", "cross cannot take (a vector, a scalar)", 3, 6),
    Case("add_scalar_vector.dyn", "cannot apply '+' to a scalar and a vector", 3, 6),
    Case("vector_times_vector.dyn", "cannot apply '*' to a vector and a vector", 2, 6,
         hint="dot(u, v) or cross(u, v)"),
    Case("component_list.dyn", "a component list needs a basis", 2, 6),
    Case("find_a_frame.dyn", "this is a frame; expected a scalar, a vector or a matrix", 2, 6),
    Case("in_on_scalar.dyn", "a scalar has no components", 2, 23, hint="drop 'in N'"),
    Case("via_not_vel_acc.dyn", "'via' decomposes a velocity or an acceleration", 6, 17),
    Case("constant_with_prime.dyn", "'a' is a constant; it has no time derivative", 3, 6),
    # ---- instants and values ----------------------------------------------------------
    Case("at_undeclared_instant.dyn", "unknown instant 'J'", 6, 24),
    Case("instant_not_first_in_at.dyn", "name the instant first", 6, 36),
    Case("assigned_twice_at.dyn", "theta is assigned twice (first on line 5, column 24)", 5, 35),
    Case("assigned_twice_instant.dyn", "theta is assigned twice (first on line 3, column 12)",
         3, 35),
    Case("assign_to_frame.dyn", "'N' is a frame; it cannot be given a value", 5, 24),
    Case("constant_positive_violated.dyn", "a is declared > 0 but its value is -1", 1, 19),
    Case("constant_nonnegative_violated.dyn", "declared >= 0", 1, 20),
    # ---- solve ------------------------------------------------------------------------
    Case("solve_inequality_in_equations.dyn", "an equation uses '=', not '<'", 6, 20),
    Case("solve_equation_in_where.dyn", "a 'where' condition is an inequality", 6, 46),
    Case("solve_comparison_in_where.dyn", "a 'where' condition is an inequality", 6, 46),
    Case("solve_comparison_as_equation.dyn", "an equation uses '=', not '=='", 6, 19),
    Case("solve_unknown_already_given.dyn", "theta already has a value in instant I", 6, 7),
    Case("solve_sides_differ.dyn", "the two sides are a vector and a scalar", 6, 19),
    Case("solve_no_solution.dyn", "the equations have no solution", 6, 1),
    Case("solve_no_unique_solution.dyn", "2 solutions", 6, 1, hint="where"),
    Case("solve_two_solutions_where.dyn", "2 solutions", 6, 1, hint="where"),
    Case("solve_underdetermined.dyn", "do not determine theta''", 6, 1, absent=("_theta",)),
    # ---- limits -----------------------------------------------------------------------
    Case("exponent_too_large.dyn", "integer exponent 387420489 is larger than the limit", 2, 14),
    Case("integer_literal_too_long.dyn", "number has 101 digits", 1, 15),
    Case("number_exponent_too_large.dyn", "limit", 2, 10),
    Case("number_exponent_too_small.dyn", "limit", 2, 10),
    Case("number_too_many_decimals.dyn", "limit", 2, 10),
    # ---- masses, loads and equations of motion ----------------------------------------
    Case("particle_unknown_point.dyn",
         "unknown point 'Q'; expected a declared point for the particle: O", 4, 10),
    Case("particle_twice_on_a_point.dyn", "point P already carries a particle", 7, 10),
    Case("body_missing_inertia.dyn", "body rod needs its inertia; expected body NAME: frame F",
         7, 6),
    Case("body_missing_frame_center_mass.dyn", "body rod needs its frame, center, mass", 4, 6),
    Case("body_item_given_twice.dyn", "the body's mass is given twice", 7, 43),
    Case("body_value_without_name.dyn", "a value without a name; expected frame F, center P",
         7, 30),
    Case("inertia_four_values.dyn", "the inertia has 4 values; expected three principal "
         "moments", 4, 48),
    Case("inertia_unknown_shape.dyn", "unknown shape 'torus'; expected one of rod, disc", 4, 47),
    Case("inertia_shape_wrong_arguments.dyn", "box takes a, b, c", 4, 48,
         hint="box with sides a, b, c along x, y, z"),
    Case("inertia_shape_bad_axis.dyn", "rod takes l and optionally an axis x, y or z", 4, 46),
    Case("inertia_not_positive_semidefinite.dyn",
         "the inertia tensor is not positive semi-definite", 4, 48,
         hint="products of inertia are integrals of x*y dm"),
    Case("gravity_twice.dyn", "gravity is already given", 6, 1),
    Case("torque_unknown_body.dyn", "unknown body or frame 'D'; expected a declared body or "
         "frame for the torque", 5, 8),
    Case("force_on_frame.dyn", "'A' is a frame, not a point; expected a declared point for "
         "the force: O", 6, 7),
    Case("torque_on_point.dyn", "'O' is a point, not a body or frame; expected a declared "
         "body or frame for the torque", 5, 8),
    Case("damper_one_point.dyn", "the damper's ends P and P are one point: it has no line to "
         "act along; expected two points apart", 8, 11),
    Case("spring_three_values.dyn", "spring takes 1 to 2 values", 7, 20),
    Case("torsion_spring_not_joint_angle.dyn", "x is not the angle of A relative to N", 8, 25,
         hint="angvel(A, N) = x' times a unit vector fixed in N"),
    Case("torsion_spring_angle_not_coordinate.dyn",
         "the angle of a torsion spring is a coordinate", 7, 25),
    Case("torsion_spring_angle_scaled.dyn", "2*theta is not the angle of A relative to N", 7,
         25, hint="angvel(A, N) = (2*theta)' times a unit vector fixed in N"),
    Case("constraint_inequality.dyn", "an equation uses '=', not '<'", 7, 12),
    Case("constraint_with_acceleration.dyn", "a motion constraint must be linear in the rates "
         "(no accelerations)", 7, 12),
    Case("constraint_nonlinear_in_rates.dyn", "a motion constraint must be linear in the rates",
         7, 12),
    Case("rolls_ground_not_frame.dyn", "unknown frame 'C'; expected a declared frame for the "
         "ground", 8, 15),
    Case("rolls_unknown_wheel.dyn", "unknown body or frame 'wheel'; expected a declared body "
         "or frame for the rolling wheel", 8, 7),
    Case("rolls_contact_not_point.dyn", "'D' is a frame, not a point; expected a declared "
         "point for the contact", 8, 20),
    Case("eom_unknown_method.dyn", "unknown method 'hamilton'; expected one of kane, lagrange, "
         "newton", 7, 5),
    Case("eom_twice.dyn", "the equations of motion are already requested", 8, 1,
         hint="one eom line per problem"),
    Case("initial_constant.dyn",
         "m is not a state variable; expected a coordinate, its rate or a speed", 7, 24),
    Case("initial_time.dyn", "t is not a state variable", 7, 9),
    Case("initial_twice.dyn", "the initial state is already given", 8, 1),
    Case("speeds_count_mismatch.dyn", "frame B turns with 3 coordinate rates but 2 speeds are "
         "given; expected 3 speed names", 3, 41),
    Case("speeds_already_governed.dyn", "the rate of c already follows from other speeds", 4, 34),
    Case("lagrange_with_speeds.dyn", "Lagrange's equations need the coordinates' rates", 7, 1,
         hint="drop the frames' 'speeds', or use eom kane"),
    # ---- evaluation (raised by derive) --------------------------------------------------
    Case("unit_of_zero_vector.dyn", None, 2),
    Case("tangent_of_fixed_point.dyn", None, 4),
    Case("ic_of_non_rotating_body.dyn", None, 5),
    # ---- layout -----------------------------------------------------------------------
    Case("crlf_line_endings.dyn", "cannot apply '+' to a scalar and a vector", 3, 6),
    Case("continued_line.dyn", "cannot apply '+' to a scalar and a vector", 3, 6),
    Case("tab_indented.dyn", "cannot apply '+' to a scalar and a vector", 3, 7),
]

#: File -> the (line, column, message) of every error it must report, in order.
MULTI = {
    "multi_syntax.dyn": [(3, 20, "unexpected 'z'"), (5, 16, "unexpected character '$'"),
                         (6, 1, "unknown statement 'frme'")],
    "multi_model.dyn": [(4, 18, "unknown frame 'Q'"), (5, 21, "not a unit vector"),
                        (7, 7, "point P needs a position"), (8, 11, "'sin' is a reserved word"),
                        (9, 6, "cannot apply '+'")],
    "multi_mixed.dyn": [(4, 23, "unexpected 'theta'"), (6, 15, "unknown name 'lenght'"),
                        (7, 6, "cross cannot take"), (8, 23, "theta is assigned twice")],
    "multi_derive.dyn": [(4, 1, "undefined"), (5, 12, "integer exponent"),
                         (6, 1, "undefined")],
    "multi_kinetics.dyn": [(6, 10, "unknown point 'Q'"), (7, 44, "the inertia has 4 values"),
                           (9, 1, "gravity is already given"), (10, 11, "unknown point 'R'"),
                           (11, 5, "unknown method 'hamilton'"),
                           (12, 9, "m is not a state variable")],
}

# ---- helpers ---------------------------------------------------------------------------

def run(path, capsys) -> tuple[int, str]:
    status = main(["derive", str(path)])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return status, err


def diagnostic_block(err: str, path: Path, line: int, column: int | None) -> list[str]:
    """The lines of the diagnostic reported at ``path:line[:column]``."""
    lines = err.splitlines()
    prefix = f"{path}:{line}:" + (f"{column}:" if column is not None else "")
    starts = [i for i, text in enumerate(lines) if " error: " in text]
    for i in starts:
        if lines[i].startswith(prefix):
            end = next((j for j in starts if j > i), len(lines))
            return lines[i:end]
    pytest.fail(f"no diagnostic at {prefix}\nstderr was:\n{err}")


def check_caret(block: list[str], path: Path, line: int, column: int | None) -> None:
    """The source line follows the error line, then a caret line under ``column``."""
    assert len(block) >= 3, "no source line and caret"
    source = path.read_text(encoding="utf-8").splitlines()[line - 1]
    assert block[1] == "    " + source.rstrip()
    assert re.fullmatch(r"[ \t]*\^+", block[2]), f"not a caret line: {block[2]!r}"
    if column is not None:
        # compare display columns, so that a tab in the source line counts as it shows
        shown = len(block[1][:4 + column - 1].expandtabs())
        assert len(block[2][:block[2].index("^")].expandtabs()) == shown, "caret misplaced"


def _param(case: Case):
    return pytest.param(case, id=case.id or case.file.removesuffix(".dyn"))


# ---- the table -------------------------------------------------------------------------

def test_enough_cases():
    files = {c.file for c in CASES} | set(MULTI)
    assert len(files) >= 30
    assert files <= {p.name for p in BAD.glob("*.dyn")}, "a case names a missing file"


def test_every_file_has_a_case():
    files = {c.file for c in CASES} | set(MULTI) | {"not_utf8.dyn"}
    assert {p.name for p in BAD.glob("*.dyn")} <= files


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_bad_file(case: Case, capsys):
    path = BAD / case.file
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    block = diagnostic_block(err, path, case.line, case.column)
    if case.message is not None:
        assert case.message in block[0]
    check_caret(block, path, case.line, case.column)
    if case.hint is not None:
        hints = [text for text in block if text.strip().startswith("hint:")]
        assert hints and case.hint in hints[0]
    for text in case.absent:
        assert text not in err


@pytest.mark.parametrize("name", sorted(MULTI))
def test_all_errors_reported_together(name, capsys):
    path = BAD / name
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    error_lines = [text for text in err.splitlines() if " error: " in text]
    assert len(error_lines) == len(MULTI[name]), err
    for text, (line, column, message) in zip(error_lines, MULTI[name]):
        assert text.startswith(f"{path}:{line}:{column}: error: ")
        assert message in text
        check_caret(diagnostic_block(err, path, line, column), path, line, column)


# ---- files that cannot be read -----------------------------------------------------------

def test_missing_file(tmp_path, capsys):
    path = tmp_path / "nowhere.dyn"
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert err.startswith(f"error: {path}: ")
    assert "No such file" in err


def test_directory_instead_of_file(tmp_path, capsys):
    status, err = run(tmp_path, capsys)
    assert status == EXIT_INPUT
    assert f"{tmp_path}" in err and "error:" in err


def test_not_utf8(capsys):
    path = BAD / "not_utf8.dyn"
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert str(path) in err
    assert "the file is not UTF-8 text (byte 0xe9)" in err


def test_not_utf8_location(capsys):
    path = BAD / "not_utf8.dyn"
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert f"{path}:3:11:" in err


# ---- control characters: a diagnostic cannot send a terminal commands --------------------

CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")


def test_control_characters_in_a_comment_are_shown_inert(tmp_path, capsys):
    """A comment on the line of an error, echoed with the caret: its escape sequences (a
    colour, a window title), bell and bidirectional override are shown as visible
    characters, one for one, so the caret still points at the name."""
    path = tmp_path / "hostile.dyn"
    path.write_text("frame N\npoint O\nfind vel(Q, N)  # \x1b[31mred\x1b]0;title\x07 "
                    "\u202eabc\x9b\n", encoding="utf-8")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT and not CONTROL.search(err), repr(err)
    block = diagnostic_block(err, path, 3, 10)
    assert block[1] == "    find vel(Q, N)  # \u241b[31mred\u241b]0;title\u2407 \ufffdabc\ufffd"
    assert block[2] == "    " + " " * 9 + "^"


def test_a_control_character_in_the_file_name_is_shown_inert(tmp_path, capsys):
    path = tmp_path / "bad\x1b[2Jname.dyn"
    status, err = run(path, capsys)            # missing: the name is all that is printed
    assert status == EXIT_INPUT and not CONTROL.search(err), repr(err)
    assert "bad\u241b[2Jname.dyn" in err


# ---- generated inputs: size and depth limits ---------------------------------------------

def _write(tmp_path, text: str) -> Path:
    path = tmp_path / "generated.dyn"
    path.write_text(text, encoding="utf-8")
    return path


def test_brackets_nested_too_deep(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind " + "(" * 150 + "1" + ")" * 150 + "\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    block = diagnostic_block(err, path, 2, 5 + 101)       # the 101st bracket
    assert "brackets nested deeper than 100" in block[0]
    check_caret(block, path, 2, 106)


def test_calls_nested_too_deep(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind " + "sin(" * 150 + "1" + ")" * 150 + "\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert "nested deeper than 100" in diagnostic_block(err, path, 2, None)[0]


def test_unary_signs_nested_too_deep(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind " + "-" * 150 + "1\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert "nested deeper than 100" in diagnostic_block(err, path, 2, None)[0]


def test_powers_nested_too_deep(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind " + "1^" * 150 + "1\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert "nested deeper than 100" in diagnostic_block(err, path, 2, None)[0]


def test_long_flat_sum_is_not_nesting(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind " + "+".join(["1"] * 400) + "\n")
    status, err = run(path, capsys)
    assert status == 0, err


def test_statement_too_long(tmp_path, capsys):
    path = _write(tmp_path, "frame N\nfind x = " + "1" * 30_000 + "\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    block = diagnostic_block(err, path, 2, 1)
    assert "more than the limit of 20000" in block[0]


def test_file_too_long_names_the_file(tmp_path, capsys):
    path = _write(tmp_path, "frame N\n" + "#" * 1_000_001 + "\n")
    status, err = run(path, capsys)
    assert status == EXIT_INPUT
    assert "more than the limit of 1000000" in err
    assert str(path) in err


def test_long_chain_of_points(tmp_path, capsys):
    lines = ["frame N", "point P0"] + [f"point P{i} = P{i - 1} + N.x" for i in range(1, 400)]
    path = _write(tmp_path, "\n".join(lines + ["find pos(P399) in N", ""]))
    status, err = run(path, capsys)      # either answered, or refused with a location
    assert status == 0 or (status == EXIT_INPUT and f"{path}:" in err), err


def test_long_chain_of_frames(tmp_path, capsys):
    lines = ["frame F0"] + [f"frame F{i} = rotate(F{i - 1}, z, 1)" for i in range(1, 400)]
    path = _write(tmp_path, "\n".join(lines + ["find angvel(F399, F0) in F0", ""]))
    status, err = run(path, capsys)
    assert status == 0 or (status == EXIT_INPUT and f"{path}:" in err), err


def _cpu_seconds(seconds: int):
    """A child's ``preexec_fn`` that limits its CPU time (SIGXCPU past it)."""
    return lambda: resource.setrlimit(resource.RLIMIT_CPU, (seconds, seconds + 1))


def test_exponent_literal_does_not_hang(tmp_path):
    path = _write(tmp_path, "constants a = 1e100000000\nframe N\n")
    code = "import sys; from dynsym.cli import main; sys.exit(main(sys.argv[1:]))"
    done = subprocess.run([sys.executable, "-c", code, "derive", str(path)],
                          capture_output=True, text=True, timeout=600,
                          preexec_fn=_cpu_seconds(5))     # CPU time: whatever the load
    assert done.returncode != -signal.SIGXCPU, "dynsym derive ran for more than 5 CPU seconds"
    assert done.returncode == EXIT_INPUT
    assert f"{path}:1:15:" in done.stderr
