"""The letters a text names its vectors and matrices by (``M q'' = f``, ``z' = A z + B r``):
the first of a list that no name of the model is, so that a constant ``M`` or a
coordinate ``r`` is never read as the matrix or the vector."""

from __future__ import annotations

#: The letters of ``M q'' = f`` (``M u' = f`` with declared speeds), each the first of its
#: row that the model leaves free.
MASS_LETTERS = ("M", "A", "H", "K")
FORCING_LETTERS = ("f", "F", "b", "h")
COORDINATE_LETTERS = ("q", "x", "z", "p")
SPEED_LETTERS = ("u", "w", "v", "s")


def free_letter(candidates, taken) -> str:
    """The first of ``candidates`` not in ``taken`` (the first of all when none is free).

    Examples
    --------
    >>> free_letter(("M", "A", "H"), {"M", "m", "l"})
    'A'
    >>> free_letter(("q",), {"q"})
    'q'
    """
    return next((c for c in candidates if c not in taken), candidates[0])
