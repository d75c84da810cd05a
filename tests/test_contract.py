"""The fixed contracts of the issues: the core DSL forms and the JSON of `dynsym derive`."""

import json

import sympy as sp

from dynsym.cli import main

CORE = """\
# comment
constants a, l, m, g          # real symbols
coordinates theta, phi, psi   # functions of time t; theta' and theta'' are derivatives
frame N                       # the first frame declared is the Newtonian frame
frame A = rotate(N, z, theta) # A = N rotated about N.z (= A.z) by theta, right-hand rule
frame B = rotate(A, (A.x + A.y)/sqrt(2), phi)   # about a unit vector fixed in A
frame C = euler(N, zxz, psi, theta, phi)          # body-fixed sequence, any of the 12
point O                       # the first point: fixed at the origin of the Newtonian frame
point P = O + a*A.y + l*sin(theta)*A.z           # position from another point
find angvel(B, N) in A        # angular velocity of B relative to N, in A's basis
find angacc(B, N) in N
find pos(P, O) in N
find vel(P, N) in A           # velocity of P relative to frame N
find acc(P, N) in A at theta' = 5, theta'' = 10, phi = pi/4
"""

t = sp.Symbol("t")
theta, phi = sp.Function("theta")(t), sp.Function("phi")(t)
a, l = sp.symbols("a l")


def _derive_json(tmp_path, capsys, text):
    path = tmp_path / "core.dyn"
    path.write_text(text)
    assert main(["derive", str(path), "--format", "json"]) == 0
    return json.loads(capsys.readouterr().out)


def _parsed(component: str):
    """Parse a component string as a third party would (plain sympy symbols)."""
    return sp.sympify(component, locals={"theta": sp.Function("theta"),
                                         "phi": sp.Function("phi"), "t": t})


def test_core_forms_give_the_json_contract(tmp_path, capsys):
    out = _derive_json(tmp_path, capsys, CORE)
    assert list(out) == ["finds"]
    finds = out["finds"]
    assert [f["query"] for f in finds] == [
        "angvel(B, N)", "angacc(B, N)", "pos(P, O)", "vel(P, N)", "acc(P, N)"]
    assert [f["frame"] for f in finds] == ["A", "N", "N", "A", "A"]
    assert all(len(f["components"]) == 3 for f in finds)
    w = [_parsed(c) for c in finds[0]["components"]]
    expected = [phi.diff(t) / sp.sqrt(2), phi.diff(t) / sp.sqrt(2), theta.diff(t)]
    assert all(sp.simplify(x - y) == 0 for x, y in zip(w, expected))
    v = [_parsed(c) for c in finds[3]["components"]]
    expected = [-a * theta.diff(t), 0, l * sp.cos(theta) * theta.diff(t)]
    assert all(sp.simplify(x - y) == 0 for x, y in zip(v, expected))
    # rates substituted before the angle; the acceleration of P in A at the instant
    acc = [_parsed(c) for c in finds[4]["components"]]
    assert "Derivative(theta(t), t)" in finds[3]["components"][0]
    assert sp.simplify(acc[0] + 10 * a) == 0 and sp.simplify(acc[1] + 25 * a) == 0


def test_scalar_results_have_value(tmp_path, capsys):
    out = _derive_json(tmp_path, capsys, CORE + "find dot(pos(P, O), N.z)\n")
    last = out["finds"][-1]
    assert set(last) == {"query", "value"}
    assert sp.simplify(_parsed(last["value"]) - l * sp.sin(theta)) == 0


def test_eom_json_contract(tmp_path, capsys):
    text = """constants m, g, l
coordinates q1
frame N
frame A = rotate(N, z, q1)
point O
point P = O + l*A.x
particle P, mass m
gravity g*N.x
eom kane
"""
    out = _derive_json(tmp_path, capsys, text)
    eom = out["eom"]
    assert eom["method"] == "kane" and eom["coordinates"] == ["q1"]
    q1 = sp.Function("q1")(t)
    m, g = sp.symbols("m g")
    mass = sp.sympify(eom["mass_matrix"][0][0])
    forcing = sp.sympify(eom["forcing"][0], locals={"q1": sp.Function("q1"), "t": t})
    assert sp.simplify(mass - m * sp.Symbol("l") ** 2) == 0
    assert sp.simplify(forcing + m * g * sp.Symbol("l") * sp.sin(q1)) == 0
