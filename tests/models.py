"""DSL models that several test modules share."""

#: The double pendulum in relative angles: q2 is the second link's angle from the first.
DOUBLE_PENDULUM = """
constants m1, m2, l1, l2, g
coordinates q1, q2
frame N
frame A = rotate(N, z, q1)
frame B = rotate(A, z, q2)
point O
point P1 = O + l1*A.x
point P2 = P1 + l2*B.x
particle P1, mass m1
particle P2, mass m2
gravity -g*N.y
"""

#: The pendulum as a particle held on a circle, in Cartesian coordinates.
CARTESIAN_PENDULUM = """
constants m, g, l
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
constraint x^2 + y^2 = l^2
"""


def pendulum(constants: str = "m, g, l", extra: str = "") -> str:
    """The simple pendulum: a bob P of mass m at the distance l from O, turning with the
    frame A about N.z by theta, under gravity -g N.y; ``constants`` declares m, g and l
    (with their signs or values), ``extra`` lines follow."""
    return f"""
constants {constants}
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x
particle P, mass m
gravity -g*N.y
{extra}"""

def chain(n: int) -> str:
    """The planar n-link pendulum: particles P1..Pn of masses m_i at the ends of links
    l_i turned about N.z by the absolute angles q_i, under gravity -g N.y, with ``eom``:
    equations whose lines run far beyond a page."""
    k = range(1, n + 1)
    return "\n".join([f"constants g, {', '.join(f'm{i}, l{i}' for i in k)}",
                      f"coordinates {', '.join(f'q{i}' for i in k)}", "frame N", "point P0"]
                     + [f"frame A{i} = rotate(N, z, q{i})\npoint P{i} = P{i - 1} + l{i}*A{i}.x\n"
                        f"particle P{i}, mass m{i}" for i in k] + ["gravity -g*N.y", "eom kane\n"])


def oscillator(constants: str = "m, k, c", extra: str = "") -> str:
    """A mass m on a spring (stiffness k) and a damper (c) along N.x from O; ``constants``
    declares m, k and c (with their values), ``extra`` lines follow."""
    return f"""constants {constants}
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
spring P, O: k
damper P, O: c
{extra}"""


#: An Atwood machine whose pulley (a disc of mass mp, radius a) turns with the string: x is
#: A's height (B's is -x), beta the pulley's angle; x'' = g*(m2 - m1)/(m1 + m2 + mp/2).
ATWOOD_PULLEY = """
constants m1, m2, mp, a, g
coordinates x, beta
frame N
frame P = rotate(N, z, beta)
point O
point A = O + x*N.y
point B = O - x*N.y
particle A, mass m1
particle B, mass m2
body pulley: frame P, center O, mass mp, inertia disc(a)
gravity -g*N.y
constraint x + a*beta = 0
"""


def chaplygin_sleigh(constants: str = "m, I, b") -> str:
    """The Chaplygin sleigh: a body on a knife edge at C that cannot slide sideways (along
    B.y), its mass centre G at the distance b ahead of C; with u = dot(vel(C, N), B.x) and
    w = theta', m*u' = m*b*w^2 and (I + m*b^2)*w' = -m*b*u*w. ``constants`` declares m, I
    and b (with their values)."""
    return f"""constants {constants}
coordinates x, y, theta
frame N
frame B = rotate(N, z, theta)
point O
point C = O + x*N.x + y*N.y
point G = C + b*B.x
body sleigh: frame B, center G, mass m, inertia I, I, I
constraint dot(vel(C, N), B.y) = 0
"""


#: The sleigh in symbols.
CHAPLYGIN_SLEIGH = "\n" + chaplygin_sleigh()


#: A heavy top in Tait-Bryan angles, its angular velocity's components in its own axes as
#: the speeds w1, w2, w3.
#: The heavy symmetric top on zxz Euler angles, its mass centre G a distance h up its axis.
SYMMETRIC_TOP = """
constants m, g, h, I1, I3
coordinates psi, theta, phi
frame N
frame E = euler(N, zxz, psi, theta, phi)
point O
point G = O + h*E.z
body top: frame E, center G, mass m, inertia I1, I1, I3
gravity -g*N.z
"""

HEAVY_TOP = """constants l, m, g, I1, I2, I3
coordinates a, b, c
frame N
frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3
point O
point G = O + l*B.z
body top: frame B, center G, mass m, inertia I1, I2, I3
gravity -g*N.z"""


#: A pendulum on a support shaken at w (Kapitza's): equations that hold time.
SHAKEN_SUPPORT = """constants m = 1, l = 1, g = 9.81, a = 0.05, w = 200
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point S = O + a*cos(w*t)*N.y
point P = S + l*A.y
particle P, mass m
gravity -g*N.y
eom lagrange
instant up: theta = 0
initial theta = 0.1, theta' = 0
"""


#: A disc rolling inside a fixed cylinder (rolling as a motion constraint): Kane's row
#: of theta holds the dependent phi'', which the rolling fixes, phi'' = -(R - r) theta''/r.
ROLLING_IN_CYLINDER = """constants m > 0, r > 0, R > 0, g
coordinates theta, phi
frame N
frame A = rotate(N, z, theta)
frame D = rotate(N, z, phi)
point O
point G = O - (R - r)*A.y
point C = O - R*A.y
body disc: frame D, center G, mass m, inertia disc(r)
gravity -g*N.y
constraint dot(vel(C, N, disc), A.x) = 0
eom kane
"""

#: A disc rolling off a fixed circle of radius R, its contact pushed by the unknown normal
#: force Nf and friction Ff: Kane's projection leaves them in the forcing multiplied by
#: 1 - sin^2 - cos^2 of the disc's and the line of centres' angles.
ROLLING_OFF_A_CIRCLE = """\
constants m = 1, r = 0.2, R = 1, g = 9.81, Nf, Ff
coordinates theta, phi
frame N
frame A = rotate(N, z, -theta)
frame D = rotate(N, z, -phi)
point O
point G = O + (R + r)*A.y
point C = G - r*A.y
body wheel: frame D, center G, mass m, inertia cylinder(r, 0)
gravity -g*N.y
force C: Nf*A.y + Ff*A.x
constraint dot(vel(C, N, wheel), A.x) = 0
initial theta = 0.3, phi = 0, theta' = 0
"""

