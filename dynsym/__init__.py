"""dynsym: equations of motion derived symbolically, from a small DSL or from Python.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse('''
... constants a, l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + a*A.y + l*sin(theta)*A.z
... find vel(P, N) in A
... ''')
>>> dynsym.derive(model).finds[0].components
(-a*Derivative(theta(t), t), 0, l*cos(theta(t))*Derivative(theta(t), t))
"""

from __future__ import annotations

from importlib import import_module

from .errors import DslSyntaxError, DynsymError, KinematicsError, LimitError, ModelError
from .limits import Limits
from .version import __version__

#: Names imported on first use, so that ``import dynsym`` (and the ``dynsym`` command
#: before it knows what it will do) does not import sympy and lark.
_LAZY = {"Model": ".model", "derive": ".queries.derive", "Results": ".queries.results",
         "parse": ".build.source", "load": ".build.source", "source_text": ".build.source",
         "to_sympy": ".interop", "from_sympy": ".interop", "init_printing": ".jupyter"}


def __getattr__(name: str):
    if name in _LAZY:
        _conveniences()
        return getattr(import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    """The module's names and the lazy ones (``dir(dynsym)``, tab completion)."""
    return sorted(set(globals()) | set(_LAZY))


__all__ = ["DslSyntaxError", "DynsymError", "KinematicsError", "LimitError", "Limits",
           "Model", "ModelError", "Results", "__version__", "derive", "from_sympy",
           "init_printing", "load", "parse", "source_text", "to_sympy"]


def _simulate(model, t_end: float, params: dict | None = None, initial: dict | None = None,
              functions: dict | None = None, **options):
    """The motion from the initial state, as a Trajectory: see
    :func:`dynsym.numeric.simulate` for the options."""
    from .numeric.simulation import simulate
    return simulate(model, t_end, params, initial, functions, **options)


def _to_sympy(model):
    """The model as a ``sympy.physics.mechanics.System``: see
    :func:`dynsym.interop.to_sympy`."""
    from .interop import to_sympy
    return to_sympy(model)


def _model_latex(model) -> str:
    """The model at a glance, Jupyter's display: see
    :func:`dynsym.output.model_latex.model_latex`."""
    from .output.model_latex import model_latex
    return f"$\\displaystyle {model_latex(model)}$"


def _conveniences() -> None:
    """Give :class:`~dynsym.model.Model` its conveniences from the higher layers
    (``model.simulate``, ``model.to_sympy``, its LaTeX display ``_repr_latex_``), once,
    when the public API first hands out a model: the model layer itself imports nothing
    above it."""
    from .model.model import Model
    if "simulate" not in vars(Model):
        Model.simulate = _simulate
        Model.to_sympy = _to_sympy
        Model._repr_latex_ = _model_latex
