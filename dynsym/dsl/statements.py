"""The DSL's statements: each keyword and the form it takes, as docs/dsl.md's table of
every statement gives it (a test keeps the two the same). A syntax error inside a
statement shows its form.

Examples
--------
>>> FORMS["particle"]
'particle P, mass m'
"""

from __future__ import annotations

#: ``{keyword: form}``, brackets marking what may be left out.
FORMS = {
    "constants": "constants m > 0, g = 9.81, l = 3 [ft]",
    "inputs": "inputs F, T = 2",
    "coordinates": "coordinates x, r > 0",
    "functions": "functions Omega",
    "frame": "frame B = rotate(N, z, q) [origin Q] [speeds w]",
    "point": "point P = O + l*A.x",
    "vector": "vector r = l*A.x",
    "instant": "instant I: theta = pi/6",
    "particle": "particle P, mass m",
    "body": "body B: frame D, center G, mass m, inertia I1, I2, I3",
    "gravity": "gravity -g*N.z",
    "force": "force P[, Q]: F*N.x",
    "torque": "torque D[, A]: T*D.z",
    "spring": "spring P, Q: k[, L0]",
    "damper": "damper P, Q: c",
    "torsion_spring": "torsion_spring D, A: K, theta[, theta0]",
    "drag": "drag P: c1[, c2]",
    "potential": "potential k*x^4/4",
    "constraint": "constraint x^2 + y^2 = l^2",
    "rolls": "rolls D on N at C",
    "eom": "eom kane",
    "initial": "initial x = 0, x' = 10",
    "find": "find v = vel(P, N) in A [via B from Q] [at I]",
    "solve": "solve theta', theta'' at I: ... where ...",
    "impact": "impact S2 at S1: P, Q[, restitution e][, along N.x]",
    "check": "check rtol = 1e-6",
    "units": "units US",
}
