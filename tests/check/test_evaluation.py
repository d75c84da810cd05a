import pytest
import sympy as sp

from dynsym.check.evaluation import WrongShape, given
from dynsym.check.reading import read
from dynsym.errors import ModelError

from .models import pendulum


def _given(text, name):
    ref = pendulum()
    return given(read(text), ref[name], ref.model)


def test_unit_vectors_of_any_frame_are_expressed_in_the_finds_basis():
    ref = pendulum()["omega"]
    got = _given("theta'*A.x + w*N.z", "omega")
    assert all(sp.simplify(a - b) == 0 for a, b in zip(got, ref.values))


def test_component_lists_are_in_the_finds_basis():
    got = _given("[theta', w*sin(theta), w*cos(theta)]", "omega")
    assert got == pendulum()["omega"].values


def test_an_equation_is_moved_to_one_side():
    (got,) = _given("m*l^2*theta'' = -m*g*l*sin(theta)", "eom_1")
    (plain,) = _given("m*l^2*theta'' + m*g*l*sin(theta)", "eom_1")
    assert sp.simplify(got - plain) == 0


@pytest.mark.parametrize("text, name, message", [
    ("3", "v_P", "a scalar was given"),
    ("N.x", "x", "a vector was given"),
    ("[1, 2]", "v_P", "2 components"),
    ("[1, 2, 3]", "x", "a component list was given"),
    ("a = 1", "x", "an equation was given"),
])
def test_the_wrong_kind_of_value_is_a_wrong_answer(text, name, message):
    with pytest.raises(WrongShape, match=message):
        _given(text, name)


def test_undeclared_names_are_errors():
    with pytest.raises(ModelError, match="unknown name 'q'"):
        _given("q*N.x", "v_P")


def test_an_unknown_name_in_an_answer_is_hinted_with_the_problem_s_names():
    """A student declares nothing: 'declare it first (constants, ...)' was the hint."""
    with pytest.raises(ModelError) as info:
        _given("zzz*N.x", "v_P")
    message = str(info.value)
    assert "declare it first" not in message
    names = [c.name for c in (*pendulum().model.constants, *pendulum().model.coordinates)]
    assert "the problem's constants and coordinates are " + ", ".join(names) in message


@pytest.mark.parametrize("text, name", [
    ("vel(P, N)", "v_P"),                          # the find's own query
    ("dt(P - O, N)", "v_P"),                       # the rotating-frame rule, done for them
    ("kinetic_energy()", "K"),
    ("eom(theta) = 0", "eom_1"),
    ("dot(pos(P), A.y)", "x"),
])
def test_an_answer_that_calls_the_models_queries_is_refused(text, name):
    """Each was judged correct: the answer was the question."""
    with pytest.raises(ModelError, match=r"computes from the model: an answer writes out"):
        _given(text, name)


def test_an_answer_may_call_the_mathematical_functions_and_dt_of_a_scalar():
    got = _given("dt(theta)*A.x + w*cos(theta)*N.z + mag(A.x)*unit(N.y)*0", "omega")
    assert len(got) == 3


def test_latex_subscripts_find_the_declared_name():
    ref = pendulum()
    assert given(read(r"\mathrm{a} + l \sin{\theta}"), ref["x"], ref.model) == ref["x"].values


def test_e_to_a_power_is_the_exponential_unless_e_is_declared():
    import sympy as sp
    ref = pendulum()
    (value,) = given(read(r"e^{-l}"), ref["x"], ref.model)
    assert value == sp.exp(-ref.model.constant("l").symbol)


PLATE = """\
constants m > 0, a > 0, b > 0
frame N
point O
point G = O + a/2*N.x + b/2*N.y
body plate: frame N, center G, mass m, inertia plate(a, b)
find IK = inertia(plate, O)
find pm = principal_moments(plate)
"""


@pytest.mark.parametrize("name, answer", [("IK", "m*b^2/3"), ("pm", "a^2*m/12")])
def test_one_entry_of_a_matrix_is_a_wrong_answer_to_the_matrix(name, answer):
    """A scalar answer to a 3x3 inertia matrix was compared with its first entry alone and
    judged correct; to an unordered matrix (principal moments) the check failed with
    'KeyError: 0' (trial8)."""
    import dynsym
    from dynsym.check.answers import parse_answers
    from dynsym.check.checker import check
    from dynsym.check.reference import reference
    ref = reference(dynsym.parse(PLATE, "plate.dyn"))
    report = check(ref, parse_answers(f'[answers]\n{name} = "{answer}"\n'), isolate=False)
    (verdict,) = [v for v in report.results if v.name == name]
    assert not verdict.correct
    assert verdict.feedback == "a scalar was given; expected a 3x3 matrix [[...], ...]" \
        if name == "IK" else "a scalar was given; expected a 3x1 matrix [[...], ...]"
