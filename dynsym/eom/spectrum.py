"""Eigenvalues of a numeric state matrix, its zero eigenvalues exactly 0.

A free coordinate (a rotor's angle, a position on the ground) gives the state matrix a
zero eigenvalue whose eigenvector is not alone: the block ``[[0, 1], [0, 0]]`` of the
angle and its rate. A numerical eigenvalue solver moves such a ``k``-fold defective zero
by about ``(n eps)^(1/k) |A|`` (a ``+-8e-9j`` pair beside a nutation of 11.6 rad/s), so
that rounding relative to the largest eigenvalue keeps it. The zeros are counted from
the matrix itself instead: their algebraic multiplicity is the dimension of the kernel of
``A^k``, ``k`` the first power whose kernel ``A^(k+1)``'s does not grow
(:func:`zero_kernel`). That kernel is invariant: the other eigenvalues are those of ``A``
on its orthogonal complement, each matched to the nearest computed eigenvalue, and the
computed eigenvalues left over are 0 (when within ``(n eps)^(1/k) |A|`` times a margin
of 100). A small eigenvalue that the matrix resolves (a slow decay ``-1e-9`` beside a
free coordinate's ``+-3e-9`` split) is kept.

Examples
--------
>>> import numpy as np
>>> jordan = np.array([[0.0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -4, 0]])
>>> t = np.array([[1.0, 2, 0, 1], [0, 1, 1, 0], [3, 0, 1, 0], [0, 1, 0, 2]])
>>> a = t @ jordan @ np.linalg.inv(t)           # a free coordinate and a mode at 2 rad/s
>>> float(np.abs(np.linalg.eigvals(a)).min()) > 1e-9     # the zeros split by ~2.7e-8
True
>>> [complex(round(z.real, 9), round(z.imag, 9)) for z in np.sort_complex(eigenvalues(a))]
[0j, 0j, -2j, 2j]
"""

from __future__ import annotations

import numpy as np

#: How far past the perturbation bound ``(n eps)^(1/k) |A|`` a computed zero may lie.
MARGIN = 100.0


def zero_kernel(matrix: np.ndarray) -> tuple[np.ndarray, int]:
    """``(K, k)``: an orthonormal basis ``K`` (columns) of the generalized kernel of
    ``matrix``, whose dimension is the eigenvalue 0's algebraic multiplicity, and ``k``,
    the size of its largest Jordan block (0 without a zero).

    The kernels of ``A, A^2, ...`` are grown one from the other, without forming the
    powers (whose rounding would hide a small eigenvalue's square): ``ker A^(j+1)`` is the
    kernel of ``(I - P_j) A``, ``P_j`` the projection on ``ker A^j``; a kernel counts the
    singular values at most ``n eps |A|``."""
    n = matrix.shape[0]
    tolerance = n * np.finfo(float).eps * np.linalg.norm(matrix, 2)
    kernel, k = np.zeros((n, 0)), 0
    while True:
        _, values, rows = np.linalg.svd(matrix - kernel @ (kernel.T @ matrix))
        size = int(np.sum(values <= tolerance))
        if size == kernel.shape[1]:
            return kernel, k
        kernel, k = rows[n - size:].T, k + 1


def eigenvalues(matrix) -> np.ndarray:
    """The eigenvalues of a square numeric ``matrix`` (numpy's, in its order), those that
    its generalized kernel says are zero set to exactly 0 (see the module's
    description)."""
    matrix = np.asarray(matrix, dtype=float)
    if not matrix.size:
        return np.zeros(0, dtype=complex)
    roots = np.linalg.eigvals(matrix).astype(complex)
    kernel, k = zero_kernel(matrix)
    n, zeros = matrix.shape[0], kernel.shape[1]
    if not zeros:
        return roots
    complement = np.linalg.svd(kernel, full_matrices=True)[0][:, zeros:]
    left = list(range(n))
    for other in np.linalg.eigvals(complement.T @ matrix @ complement):
        left.remove(min(left, key=lambda i: abs(roots[i] - other)))
    bound = MARGIN * (n * np.finfo(float).eps) ** (1.0 / k) * np.linalg.norm(matrix, 2)
    for i in left:
        if abs(roots[i]) <= bound:
            roots[i] = 0
    return roots
