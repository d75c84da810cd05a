"""A linearized model as a python-control ``StateSpace`` (the optional ``control`` extra).

``z' = A z + B r``, ``y = C z + D r`` with the outputs the states themselves (``C = I``,
``D = 0``) unless other ``C`` and ``D`` are given; the states, inputs and outputs keep their
names, so that python-control's design functions (``lqr``, ``place``, ``feedback``) can be
used at once.

Examples
--------
>>> import dynsym
>>> from dynsym.eom.reduction import linear_model
>>> m = dynsym.parse('''
... inputs T
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + A.x
... particle P, mass 1
... gravity -9.81*N.x
... torque A: T*N.z
... instant down: theta = 0
... ''')
>>> system = to_statespace(linear_model(m, dict(m.instant("down").values)))
>>> system.input_labels, system.state_labels, system.B.T.tolist()
(['T'], ['theta', "theta'"], [[0.0, 1.0]])
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError, ToolError
from ..eom.reduction import LinearModel


def _control():
    try:
        import control
    except ImportError:
        raise ToolError(Diagnostic("python-control is not installed",
                                   hint='pip install "dynsym[control]" (or pip install '
                                        'control)')) from None
    return control


def to_statespace(linear: LinearModel, C=None, D=None):
    """``linear`` as ``control.StateSpace(A, B, C, D)``, named after its states and inputs.

    Parameters
    ----------
    linear : LinearModel
        From :func:`dynsym.eom.reduction.linear_model`.
    C, D : array_like, optional
        The output matrices; by default every state is an output (``C = I``, ``D = 0``).

    Raises
    ------
    ModelError
        When the model has no inputs (declare them: ``inputs F, T``).
    ToolError
        When python-control is not installed.
    """
    if not linear.inputs:
        raise ModelError(Diagnostic("the model has no inputs: B has no column",
                                    hint="declare the inputs, e.g. inputs F, T"))
    control = _control()
    n = len(linear.states)
    C = np.eye(n) if C is None else np.asarray(C, dtype=float)
    D = np.zeros((C.shape[0], len(linear.inputs))) if D is None else np.asarray(D, dtype=float)
    outputs = list(linear.states) if C.shape[0] == n and np.array_equal(C, np.eye(n)) \
        else None
    return control.ss(linear.matrix, linear.B, C, D, states=list(linear.states),
                      inputs=list(linear.inputs), outputs=outputs)


__all__ = ["to_statespace"]
