"""Syntax tree to model: every statement kind, the defaults, names and clauses."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.build.builder import RESERVED, build
from dynsym.dsl.parser import parse
from dynsym.errors import ModelError
from dynsym.dsl import nodes as ex
from dynsym.model.model import Find, Solve
from dynsym.model.orientation import AxisRotation, Spin
from dynsym.model.symbols import constant, coordinate, derivative, freeze, t
from dynsym.model.vector import Vector

q, s = coordinate("q"), coordinate("s")

FULL = """
constants a > 0, b >= 0, c = 3, d
coordinates q, s
functions u
frame N
point O
point Q = O + a*N.x
frame A = rotate(N, z, q) origin Q
frame B = euler(A, zxz, q, s, u)
frame C = spin(N, u*C.z)
point P = Q + s*A.x
vector v = a*A.x + b*N.y
instant I: q = 0, q' = 1, t = 2, a = 5
find w = angvel(A, N) in N at I
find vel(P, N) in A at I, s = 1, q' = 3
find vel(P, N) via A in N
find acc(P, N) via A from O
find c*u'
solve s' at I: dot(vel(P, N), N.x) = 7 where s' > 0
"""


@pytest.fixture(scope="module")
def full():
    return dynsym.parse(FULL)


def test_constants(full):
    a, b, c, d = full.constants
    assert a.symbol == constant("a", "positive") and a.symbol.is_positive
    assert b.symbol.is_nonnegative and b.symbol.is_positive is None
    assert c.value == 3 and full.given_values == {c.symbol: 3}
    assert d.symbol == constant("d") and d.value is None


def test_inputs_are_constants_named_as_inputs():
    model = dynsym.parse("constants m\ninputs F, T = 2\nframe N\n")
    assert model.inputs == ("F", "T") and model.input_symbols == (constant("F"), constant("T"))
    assert model.constant("T").value == 2 and model.kind_of("F") == "constant"
    with pytest.raises(ModelError, match="'m' is already declared as a constant"):
        dynsym.parse("constants m\ninputs m\n")


def test_coordinates_and_functions(full):
    assert [c.function for c in full.coordinates] == [q, s]
    assert [f.function for f in full.functions] == [coordinate("u")]
    assert full.kind_of("u") == "function"


def test_first_frame_is_newtonian_and_first_point_is_the_origin(full):
    assert full.newtonian.name == "N" and full.newtonian.kind == "newtonian"
    assert full.newtonian.parent is None and full.newtonian.steps == ()
    assert full.origin.name == "O" and full.origin.parent is None
    assert full.origin.offset == Vector()


def test_frames_record_parent_steps_and_kind(full):
    a = full.frame("A")
    assert (a.parent, a.kind, a.steps) == ("N", "rotate", (AxisRotation((0, 0, 1), q),))
    b = full.frame("B")
    assert (b.parent, b.kind) == ("A", "euler")
    assert [step.axis for step in b.steps] == [(0, 0, 1), (1, 0, 0), (0, 0, 1)]
    assert [step.angle for step in b.steps] == [q, s, coordinate("u")]
    c = full.frame("C")
    assert c.kind == "spin" and isinstance(c.steps[0], Spin)
    assert c.steps[0].omega == (0, 0, coordinate("u"))


def test_frame_origin_clause(full):
    assert full.frame("A").origin == "Q"
    assert full.origin_of("A") == "Q" and full.origin_of("B") == "Q"
    assert full.origin_of("C") == "O"
    k = full.kinematics
    assert k.vel("Q", "A").is_zero
    # P = Q + s A.x: relative to A (origin Q) only the sliding rate remains
    assert k.express(k.vel("P", "A"), "A") == (derivative(s, 1), 0, 0)


def test_points_are_located_from_their_parent(full):
    p = full.point("P")
    assert p.parent == "Q" and p.offset == Vector.from_components("A", [s, 0, 0])
    assert full.point("Q").offset == Vector.from_components("N", [constant("a", "positive"),
                                                                 0, 0])


def test_point_from_a_location_chain():
    m = dynsym.parse("frame N\npoint O\npoint P = O + N.x - 2*N.y + N.z")
    assert m.point("P").offset == Vector.from_components("N", [1, -2, 1])
    m = dynsym.parse("frame N\npoint O\npoint P = O + N.x\npoint R = P")
    assert m.point("R").parent == "P" and m.point("R").offset == Vector()


def test_named_vectors(full):
    a, b = constant("a", "positive"), constant("b", "nonnegative")
    assert full.vector("v").value == Vector.from_components("A", [a, 0, 0]) + \
        Vector.from_components("N", [0, b, 0])


def test_instants_hold_their_assignments(full):
    (instant,) = full.instants
    assert instant.name == "I"
    assert dict(instant.values) == {q: 0, derivative(q, 1): 1, t: 2,
                                    constant("a", "positive"): 5}


def test_finds_are_numbered_and_named(full):
    finds = [x for x in full.queries if isinstance(x, Find)]
    assert [f.index for f in finds] == [1, 2, 3, 4, 5]
    assert [f.name for f in finds] == ["w", None, None, None, None]
    assert finds[0].expr == ex.Call("angvel", (ex.Name("A"), ex.Name("N")))
    assert [f.frame for f in finds] == ["N", "A", "N", None, None]
    assert [(f.via, f.via_origin) for f in finds] == [
        (None, None), (None, None), ("A", None), ("A", "O"), (None, None)]


def test_at_clause_with_an_instant_plus_overrides(full):
    first, second = [x for x in full.queries if isinstance(x, Find)][:2]
    assert first.instant == "I" and first.values.values == ()
    assert second.instant == "I"
    assert dict(second.values.values) == {s: 1, derivative(q, 1): 3}
    # the override wins over the instant's value: v = (s', s q', 0) in A
    result = dynsym.derive(full)["2"]
    assert result.components == (derivative(s, 1), 3, 0)


def test_solve_statement_is_recorded(full):
    (solve,) = [x for x in full.queries if isinstance(x, Solve)]
    assert solve.unknowns == (derivative(s, 1),)
    assert solve.instant == "I"
    assert [e.op for e in solve.equations] == ["="]
    assert [e.op for e in solve.conditions] == [">"]


def test_queries_keep_file_order(full):
    kinds = [type(x).__name__ for x in full.queries]
    assert kinds == ["Find"] * 5 + ["Solve"]


def test_build_accepts_parsed_statements_and_a_source_name():
    m = build(parse("frame N\npoint O"), source_name="demo.dyn")
    assert m.source_name == "demo.dyn"


def test_cylindrical_and_spherical_frames_have_axis_aliases():
    m = dynsym.parse("coordinates th, ph\nframe N\nframe C = cylindrical(N, th)\n"
                     "frame S = spherical(N, th, ph)\nvector e = C.R + C.theta + S.r + S.phi")
    assert m.frame("C").kind == "cylindrical"
    assert dict(m.frame("C").aliases) == {"R": "x", "theta": "y"}
    assert dict(m.frame("S").aliases) == {"r": "x", "phi": "y", "theta": "z"}
    assert dict(m.vector("e").value.parts) == {"C": (1, 1, 0), "S": (1, 1, 0)}


def test_a_constant_may_be_given_by_an_expression_of_earlier_constants():
    m = dynsym.parse("constants a = 2, b = sqrt(a) + 1/2\nframe N")
    assert m.constant("b").value == sp.sqrt(2) + sp.Rational(1, 2)


# ---- declarations that are refused ---------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("frame N\npoint N", "'N' is already declared as a frame (line 1)"),
    ("constants sin", "'sin' is a reserved word"),
    ("coordinates t", "'t' is a reserved word"),
    ("frame N\nframe A", "frame A needs an orientation"),
    ("frame N = rotate(N, z, t)", "the first frame is the Newtonian frame"),
    ("frame N\nframe A = sin(t)", "frame definition"),
    ("point O\npoint P = O", "declare the Newtonian frame before"),
    ("frame N\npoint O\npoint P", "point P needs a position"),
    ("frame N\npoint O = O", "the first point is the origin"),
    ("frame N\npoint O\npoint P = N.x", "a point's position is a vector"),
    ("frame N\nframe A = rotate(N, z, t) origin Q", "unknown point 'Q'"),
    ("frame N\nframe A = rotate(N, w, t)",
     "unknown axis 'w'; expected x, y or z (of N), or a unit vector fixed in N"),
    ("constants c = t", "must not depend on time"),
    ("constants c > 0 = -1", "declared > 0 but its value is -1"),
    ("constants c >= 0\nframe N\ninstant I: c = -2", "c is declared >= 0 but is given -2"),
    ("coordinates r > 0\nframe N\ninstant I: r = 0", "r is declared > 0 but is given 0"),
    ("constants a = 1\ncoordinates r > 0\nframe N\ninitial r = -a, r' = 0",
     "r is declared > 0 but is given -a"),
    ("frame N\nfind x = 1\nfind x = 2", "a result named 'x' is already found (line 2)"),
    ("frame N\nfind 1 in N", "a scalar has no components"),
    ("frame N\nfind N in N", "this is a frame"),
    ("frame N\nfind N.x in Q", "unknown frame 'Q'"),
    ("frame N\nframe A = rotate(N, z, t)\nfind angvel(A, N) via A", "'via' decomposes"),
    ("frame N\ninstant I\ninstant J\nfind 1 at I, J", "at most one instant"),
    ("coordinates q\nframe N\ninstant I\nfind q at q = 1, I", "name the instant first"),
    ("coordinates q\nframe N\nfind q at q = 1, q = 2", "q is assigned twice"),
    ("frame N\nfind 1 at J", "unknown instant 'J'"),
    ("frame N\npoint O\nfind 1 at O = 1", "'O' is a point; it cannot be given a value"),
    ("frame N\nfind q\ncoordinates q", "declared on line 3, after this use"),
    ("coordinates q\nframe N\ninstant I: q = 1\nsolve q at I: q = 2", "already has a value"),
    ("coordinates q\nframe N\ninstant I\nsolve q, q at I: q = 2", "listed twice"),
    ("coordinates q\nframe N\ninstant I\nsolve q at I: q < 2", "an equation uses '='"),
    ("coordinates q\nframe N\ninstant I\nsolve q at I: q = 2 where q = 1",
     "a 'where' condition is an inequality"),
    ("coordinates q\nframe N\ninstant I\nsolve q at I: q = N.x", "the two sides are"),
])
def test_invalid_models_are_refused_with_a_message(text, message):
    with pytest.raises(ModelError) as info:
        dynsym.parse(text)
    assert message in str(info.value)
    assert all(d.span is not None for d in info.value.diagnostics)


def test_all_problems_of_a_file_are_reported_together_without_cascades():
    with pytest.raises(ModelError) as info:
        dynsym.parse("frame N\nframe A = rotate(Q, z, t)\nfind angvel(A, N)\n"
                     "constants sin\npoint O\npoint P")
    lines = [d.span.line for d in info.value.diagnostics]
    assert lines == [2, 4, 6]          # the use of the broken frame A is not reported


def test_the_names_after_a_bad_unit_in_a_declaration_list_do_not_cascade():
    """(trial6) 'constants m = 2 [kgg], F = 3 [N*m], k' failed to parse at the unit; F and k
    were then reported as unknown at every use ('declare it first')."""
    from dynsym.errors import DynsymError
    with pytest.raises(DynsymError) as info:
        dynsym.parse("constants m = 2 [kgg], F = 3 [N*m], k = 5 [N/m]\ncoordinates x [m]\n"
                     "frame N\npoint O\npoint P = O + x*N.x\nparticle P, mass m\n"
                     "force P: F*N.x\nspring P, O: k")
    assert [d.span.line for d in info.value.diagnostics] == [1]
    assert "unknown unit 'kgg'" in str(info.value)


def test_reserved_words_include_builtins_functions_and_keywords():
    assert {"t", "pi", "sin", "vel", "rotate", "frame", "in", "at", "via", "from", "where",
            "origin"} <= RESERVED


ROLLING = """
constants r
coordinates x, y, theta, psi
frame N
frame A = rotate(N, z, psi)
point O
point C = O + x*N.x + y*N.y
point G = C + r*N.z
frame D = rotate(A, y, theta) origin G
body disc: frame D, center G, mass 1, inertia disc(r, y)
"""


def test_rolls_is_no_slip_along_the_ground_axes():
    """``rolls W on N at C``: the two constraints dot(vel(C, N, W), N.x|N.y) = 0."""
    rolled = dynsym.parse(ROLLING + "rolls disc on N at C\n")
    written = dynsym.parse(ROLLING + "constraint dot(vel(C, N, disc), N.x) = 0, "
                                     "dot(vel(C, N, disc), N.y) = 0\n")
    assert [c.kind for c in rolled.constraints] == ["motion", "motion"]
    for a, b in zip(rolled.constraints, written.constraints):
        assert sp.simplify(a.residual - b.residual) == 0
    x, theta, psi = (coordinate(n) for n in ("x", "theta", "psi"))
    r = constant("r")
    # along N.x: x' - r theta' cos(psi) (the disc rolls along A.x)
    assert sp.simplify(rolled.constraints[0].residual
                       - (derivative(x, 1) - r * sp.cos(psi) * derivative(theta, 1))) == 0


def test_rolls_with_a_frame_as_the_wheel():
    model = dynsym.parse(ROLLING + "rolls D on N at C\n")
    assert len(model.constraints) == 2


def test_on_is_reserved():
    assert "on" in RESERVED


# ---- check settings -----------------------------------------------------------------------

def test_a_problem_sets_the_tolerance_its_answers_are_checked_with():
    assert dynsym.parse("frame N\ncheck rtol = 1e-4").check_rtol == pytest.approx(1e-4)
    assert dynsym.parse("frame N").check_rtol is None


@pytest.mark.parametrize("text, message", [
    ("check atol = 1", "unknown check setting 'atol'"),
    ("check rtol = 2", "check rtol must be a number from 0 to 0.5"),
    ("constants a\ncheck rtol = a", "check rtol must be a number"),
    ("check rtol = 1e-3\ncheck rtol = 1e-4", "the check tolerance is already given"),
])
def test_bad_check_settings_are_located_errors(text, message):
    with pytest.raises(ModelError, match=message) as info:
        dynsym.parse(text)
    assert info.value.diagnostics[0].span is not None


def test_building_n_declarations_builds_the_lookup_tables_once(monkeypatch):
    """Each constant's line looks names and given values up; the tables are extended per
    declaration, not rebuilt (10,000 constants took 70 s, quadratic)."""
    from dynsym.model.model import Model
    builds = []
    for table in ("_index", "given_values"):
        built = getattr(Model, table).func
        monkeypatch.setattr(getattr(Model, table), "func",
                            lambda model, built=built: builds.append(1) or built(model))
    for n in (50, 400):
        builds.clear()
        text = "constants c0 = 1\n" + "".join(f"constants c{i} = c{i - 1} + 1\n"
                                               for i in range(1, n))
        model = dynsym.parse(text + "frame N\npoint O\n")
        assert model.given_values[model.constant(f"c{n - 1}").symbol] == n
        assert len(builds) <= 4, (n, len(builds))


# ---- values of constants where they are masses and lengths; coordinates with signs ----------

NEGATIVE = """\
constants m = -1, r = -0.5, I = -2
frame N
frame B = rotate(N, z, t)
point O
point P = O + N.x
particle P, mass m
body b: frame B, center O, mass 2, inertia disc(r)
body c: frame B, center P, mass 1, inertia I, 1, 1
"""


def test_negative_given_values_of_masses_and_lengths_are_refused_all_at_once():
    """Before: ``constants m = -1`` used as a mass was accepted (``mass -2`` was not)."""
    with pytest.raises(ModelError) as info:
        dynsym.parse(NEGATIVE)
    found = [(d.span.line, d.message) for d in info.value.diagnostics]
    assert found == [(6, "the mass m is negative (m = -1 on line 1)"),
                     (7, "disc's r = r is negative (r = -1/2 on line 1)"),
                     (8, "the inertia tensor is not positive semi-definite")]


def test_coordinates_carry_sign_assumptions():
    model = dynsym.parse("coordinates r > 0, s >= 0, q\nframe N")
    r, s, q = model.generalized_coordinates
    assert r.is_positive and s.is_nonnegative and s.is_positive is None
    assert q.is_positive is None and q.is_real is None      # plain: dynamicsymbols('q')
    assert sp.sqrt(r ** 2) == r
    frozen, _ = freeze(r * derivative(r, 1))
    assert {d.name: d.is_positive for d in frozen.free_symbols} == {"r": True, "r'": None}


def test_a_positive_coordinate_prints_without_abs(tmp_path, capsys):
    """Before: ``coordinates r > 0`` was a syntax error, and mag(pos(P)) printed Abs(r)."""
    from dynsym.cli import main
    path = tmp_path / "polar.dyn"
    path.write_text("coordinates r > 0, th\nframe N\nframe A = rotate(N, z, th)\npoint O\n"
                    "point P = O + r*A.x\nfind mag(pos(P))\nfind unit(pos(P)) in N\n")
    assert main(["derive", str(path)]) == 0
    out = capsys.readouterr().out
    assert "Abs" not in out and "sign" not in out
    assert "= r\n" in out and "N.x: cos(th)" in out
