"""The benchmark bicycle end to end: dynsym against sympy.physics.mechanics.

Run as ``python benchmarks/bicycle.py [--json out.json] [--speeds 101]``.

Both tools do the same job on the same model (the Whipple bicycle of Meijaard et al. 2007,
in the parametrization of ``problems/benchmark_bicycle.dyn``: yaw, roll, pitch, steer, the
wheels' angles and the rear contact's position; the pitch dependent through the front
contact's height; five velocity constraints: that height's rate and the wheels' rolling):

1. derive the equations of motion with the parameters as symbols;
2. linearize about the upright, straight-ahead motion at speed ``v`` with the dependent
   coordinate and speeds eliminated;
3. compute the eigenvalues of the roll and steer states at ``--speeds`` speeds from 0 to
   10 m/s.

``dynsym``: ``dynsym.load`` of the file (parsing and building the model, with its
kinematics), the compiled constrained system (Kane's equations for all speeds, the
constraints and their Jacobians, see ``dynsym/linear/system.py``), then, at each speed,
the operating point (the pitch, given, checked against the loop closure; the dependent
speeds) and the reduced state matrix in floating point (``dynsym/linear/reduction.py``).

``sympy``: ``KanesMethod`` with ``q_dependent``, ``configuration_constraints``,
``u_dependent`` and ``velocity_constraints``, ``kanes_equations``, then
``KanesMethod.linearize(A_and_B=True)`` (its Linearizer, Peterson, Gede and Hubbard 2014)
at the symbolic operating point, the numbers substituted into the 10 x 10 matrix, which is
lambdified in ``v``. The columns are wall times (``time.perf_counter``) of each stage and
the total; ``ratio`` is sympy's total over dynsym's. The eigenvalues of the two are
compared (``max diff``) and with the paper's at 5 m/s.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import sympy as sp

FILE = Path(__file__).resolve().parents[1] / "problems" / "benchmark_bicycle.dyn"
#: The paper's Table 2 at 5 m/s: castering, weave (pair), capsize.
PUBLISHED_5 = np.array([-14.07838969279822, -0.77534188219585 - 4.46486771378823j,
                        -0.77534188219585 + 4.46486771378823j, -0.32286642900409])


def _sorted(values):
    return np.array(sorted(values, key=lambda z: (round(z.real, 9), z.imag)))


def run_dynsym(speeds):
    import dynsym
    from dynsym.eom.reduction import linear_model
    from dynsym.eom.system import ConstrainedSystem
    start = time.perf_counter()
    model = dynsym.load(FILE)
    loaded = time.perf_counter()
    system = ConstrainedSystem.of(model)
    compiled = time.perf_counter()
    values = dict(model.instant("upright").values)
    v = next(c.symbol for c in model.constants if c.name == "v")
    eigen = []
    for speed in speeds:
        linear = linear_model(model, {**values, v: speed}, system)
        eigen.append(_sorted(linear.essential().eigenvalues()))
    done = time.perf_counter()
    return {"parse": loaded - start, "derive": compiled - loaded,
            "linearize+eigen": done - compiled, "total": done - start}, np.array(eigen)


def _sympy_model():
    """The same bicycle in sympy.physics.mechanics: (KanesMethod, op point, v, numbers)."""
    from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                         dynamicsymbols, inertia)
    names = ("w c lam g rR mR IRxx IRyy xB zB mB IBxx IByy IBzz IBxz xH zH mH IHxx IHyy "
             "IHzz IHxz rF mF IFxx IFyy v")
    (w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH, mH,
     IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, v) = sp.symbols(names, real=True)
    numbers = {w: 1.02, c: 0.08, lam: sp.pi / 10, g: 9.81, rR: 0.3, mR: 2, IRxx: 0.0603,
               IRyy: 0.12, xB: 0.3, zB: -0.9, mB: 85, IBxx: 9.2, IByy: 11, IBzz: 2.8,
               IBxz: 2.4, xH: 0.9, zH: -0.7, mH: 4, IHxx: 0.05892, IHyy: 0.06,
               IHzz: 0.00708, IHxz: -0.00756, rF: 0.35, mF: 3, IFxx: 0.1405, IFyy: 0.28}
    phi, delta, thR, psi, theta, thF, x, y = dynamicsymbols(
        "phi delta theta_R psi theta theta_F x y")
    q = [phi, delta, thR, psi, theta, thF, x, y]
    u = dynamicsymbols("u_phi u_delta u_thR u_psi u_theta u_thF u_x u_y")
    u_phi, u_delta, u_thR, u_psi, u_theta, u_thF, u_x, u_y = u
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [psi, N.z])
    B = A.orientnew("B", "Axis", [phi, A.x])
    C = B.orientnew("C", "Axis", [theta, B.y])
    S = C.orientnew("S", "Axis", [lam, C.y])
    E = S.orientnew("E", "Axis", [delta, S.z])
    H = E.orientnew("H", "Axis", [-lam, E.y])
    R = C.orientnew("R", "Axis", [thR, C.y])
    F = E.orientnew("F", "Axis", [thF, E.y])
    A.set_ang_vel(N, u_psi * N.z)
    B.set_ang_vel(A, u_phi * A.x)
    C.set_ang_vel(B, u_theta * B.y)
    E.set_ang_vel(S, u_delta * S.z)
    R.set_ang_vel(C, u_thR * C.y)
    F.set_ang_vel(E, u_thF * E.y)
    P = Point("P")
    P.set_vel(N, u_x * N.x + u_y * N.y)
    Gr = P.locatenew("Gr", -rR * B.z)
    Gr.set_vel(N, P.vel(N) + (-rR * B.z).dt(N))
    Gb = Gr.locatenew("Gb", xB * C.x + (zB + rR) * C.z)
    Gb.v2pt_theory(Gr, N, C)
    Ps = Gr.locatenew("Ps", (w + c) * C.x + rR * C.z)
    Ps.v2pt_theory(Gr, N, C)
    Gf = Ps.locatenew("Gf", -c * H.x - rF * H.z)
    Gf.v2pt_theory(Ps, N, H)
    Gh = Ps.locatenew("Gh", (xH - w - c) * H.x + zH * H.z)
    Gh.v2pt_theory(Ps, N, H)
    down = E.y.cross(E.y.cross(-N.z)).normalize()
    Q = Gf.locatenew("Q", rF * down)
    rear = Gr.vel(N) + R.ang_vel_in(N).cross(rR * B.z)
    front = Gf.vel(N) + F.ang_vel_in(N).cross(rF * down)
    height = Q.pos_from(P).dot(N.z)
    rates = {qi.diff(): ui for qi, ui in zip(q, u)}
    constraints = [height.diff(dynamicsymbols._t).subs(rates), rear.dot(A.x), rear.dot(A.y),
                   front.dot(N.x), front.dot(N.y)]
    bodies = [RigidBody("rear_wheel", Gr, R, mR, (inertia(R, IRxx, IRyy, IRxx), Gr)),
              RigidBody("rear_frame", Gb, C, mB, (inertia(C, IBxx, IByy, IBzz, 0, 0, IBxz),
                                                  Gb)),
              RigidBody("fork", Gh, H, mH, (inertia(H, IHxx, IHyy, IHzz, 0, 0, IHxz), Gh)),
              RigidBody("front_wheel", Gf, F, mF, (inertia(F, IFxx, IFyy, IFxx), Gf))]
    loads = [(body.masscenter, body.mass * g * N.z) for body in bodies]
    kane = KanesMethod(N, q_ind=[phi, delta, thR, psi, thF, x, y], u_ind=[u_phi, u_delta, u_thR],
                       kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)], q_dependent=[theta],
                       configuration_constraints=[height],
                       u_dependent=[u_psi, u_theta, u_thF, u_x, u_y],
                       velocity_constraints=constraints)
    kane.kanes_equations(bodies, loads)
    point = {qi: 0 for qi in q} | {ui: 0 for ui in u}
    point |= {u_thR: -v / rR, u_thF: -v / rF, u_x: v}
    point |= {ui.diff(): 0 for ui in u}
    return kane, point, v, numbers


def run_sympy(speeds):
    """Times of the stages (each printed as soon as it ends: the linearization takes long)
    and the eigenvalues (NaN where sympy's matrix does not evaluate to finite numbers)."""
    times = {}
    start = time.perf_counter()
    kane, point, v, numbers = _sympy_model()
    times["derive"] = time.perf_counter() - start
    print(f"sympy derive: {times['derive']:.3f}s", flush=True)
    matrix = kane.linearize(A_and_B=True, op_point=point)[0]
    times["linearize"] = time.perf_counter() - start - times["derive"]
    print(f"sympy linearize: {times['linearize']:.3f}s", flush=True)
    # independent states (phi, delta, theta_R, psi, theta_F, x, y, u_phi, u_delta, u_thR)
    roll_steer = matrix.extract([0, 1, 7, 8], [0, 1, 7, 8]).xreplace(numbers)
    function = sp.lambdify(v, roll_steer, "numpy")
    eigen = []
    for speed in speeds:
        a = np.array(function(speed), dtype=float)
        eigen.append(_sorted(np.linalg.eigvals(a)) if np.isfinite(a).all()
                     else np.full(4, np.nan, dtype=complex))
    times["eigen"] = time.perf_counter() - start - times["derive"] - times["linearize"]
    times["total"] = time.perf_counter() - start
    return times, np.array(eigen)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=int, default=101, help="speeds from 0 to 10 m/s")
    parser.add_argument("--json", help="write the figures to this file")
    parser.add_argument("--skip-sympy", action="store_true")
    args = parser.parse_args(argv)
    speeds = np.linspace(0, 10, args.speeds)
    ours, eigen = run_dynsym(speeds)
    at5 = eigen[int(np.argmin(np.abs(speeds - 5)))]
    report = {"speeds": args.speeds, "dynsym": ours,
              "dynsym_vs_published_at_5": float(np.abs(at5 - PUBLISHED_5).max())}
    print(f"{'tool':<8} " + "  ".join(f"{k:>16}" for k in ours))
    print(f"{'dynsym':<8} " + "  ".join(f"{t:>15.3f}s" for t in ours.values()))
    if not args.skip_sympy:
        theirs, sympy_eigen = run_sympy(speeds)
        report["sympy"] = theirs
        report["ratio"] = theirs["total"] / ours["total"]
        finite = np.isfinite(sympy_eigen).all(axis=1)
        report["sympy_nonfinite_speeds"] = [float(s) for s in speeds[~finite]]
        report["max_diff_dynsym_sympy"] = (float(np.abs(eigen[finite] - sympy_eigen[finite])
                                                 .max()) if finite.any() else None)
        print(f"{'sympy':<8} " + "  ".join(f"{k}={t:.3f}s" for k, t in theirs.items()))
        if not finite.all():
            print(f"sympy's matrix is not finite at v = {report['sympy_nonfinite_speeds']}")
        print(f"ratio (sympy total / dynsym total): {report['ratio']:.1f}")
        difference = report["max_diff_dynsym_sympy"]
        print("max |eigenvalue difference| dynsym - sympy: "
              + ("n/a (no finite sympy matrix)" if difference is None else f"{difference:.2e}"))
    print(f"max |dynsym - published| at 5 m/s: {report['dynsym_vs_published_at_5']:.2e}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
