"""Constants that appear in the equations without mattering to them: a contact's unknown
reaction, projected out by the rolling constraint once sin^2 + cos^2 is 1."""

import sympy as sp

import dynsym
from dynsym.numeric import simulate
from dynsym.numeric.inert import inert
from dynsym.numeric.rhs import make_rhs

from ..models import ROLLING_OFF_A_CIRCLE



def test_a_constant_whose_terms_cancel_is_inert_and_one_that_matters_is_not():
    x, y, F, m = sp.symbols("x y F m")
    assert inert([F * sp.sin(x)**2 + F * sp.cos(x)**2 - F + m * y, m], [F, m, y]) == (F,)
    assert inert([F * (sp.sin(x)**2 + sp.cos(x)**2)], [F]) == ()
    assert inert([m * y], [F]) == ()           # held by no expression: nothing to say


def test_a_contact_reaction_needs_no_value_to_simulate():
    """The rolling disc's Nf and Ff were parameters without values: simulate refused to
    run until they were given numbers that changed nothing."""
    model = dynsym.parse(ROLLING_OFF_A_CIRCLE)
    rhs = make_rhs(model, backend="lambdify")
    assert "Nf" not in rhs.needed and "Ff" not in rhs.needed
    assert set(rhs.needed) == {"m", "r", "R", "g"}
    run = simulate(model, 1.0, backend="lambdify", samples=11)
    assert run.success and run.constraint_error < 1e-8


def test_a_contact_reaction_is_no_argument_of_a_generated_simulator():
    """``dynsym code`` made Nf and Ff the simulator's required arguments."""
    from dynsym.codegen.program import Program
    program = Program.of(dynsym.parse(ROLLING_OFF_A_CIRCLE), t_end=1.0)
    assert program.argument_names == ()


def test_the_constants_a_run_gives_are_not_screened(monkeypatch):
    """Only a constant without a value can need none: screening those a run gives
    (``--set``) took the 48-link pendulum's simulation 7 CPU s, 97 constants each
    evaluated in its equations."""
    from dynsym.numeric import system

    screened = []
    monkeypatch.setattr(system, "inert", lambda exprs, candidates: screened.extend(
        map(str, candidates)) or inert(exprs, candidates))
    model = dynsym.parse(ROLLING_OFF_A_CIRCLE)              # Nf, Ff have no values
    order = [c.name for c in model.constants]
    simulate(model, 0.1, {"Nf": 2}, backend="lambdify", samples=3)
    assert screened == [f"p{order.index('Ff')}_"]
