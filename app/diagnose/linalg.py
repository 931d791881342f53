"""Least-squares building blocks of the identification: products over samples, bases, projections
and the bounded solve.

Products over samples go through einsum: a threaded BLAS stalls on matrix-vector and
vector-vector products when the machine is busy (hundreds of times slower than this loop).
"""

from __future__ import annotations

import numpy as np


def inner(a: np.ndarray, b: np.ndarray) -> float:
    """aᵀb of two sample vectors."""
    return float(np.einsum("i,i->", a, b))


def apply(x: np.ndarray, q: np.ndarray) -> np.ndarray:
    """x q: a regressor times its coefficients."""
    return np.einsum("ij,j->i", x, q)


def project(x: np.ndarray, r: np.ndarray) -> np.ndarray:
    """xᵀr: the columns' inner products with a sample vector."""
    return np.einsum("ij,i->j", x, r)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """aᵀb of two sets of columns."""
    if a.shape[1] > 1 and b.shape[1] > 1:  # matrix-matrix BLAS does not stall; the rest can
        return a.T @ b
    return np.einsum("ij,ik->jk", a, b)


def combine(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a b for a sample-long a (n × k) and a small b (k × m)."""
    return np.einsum("ij,jk->ik", a, b)


def correlation(a: np.ndarray, b: np.ndarray) -> float:
    """Pearson correlation, 0 when either is constant."""
    a, b = a - a.mean(), b - b.mean()
    den = np.sqrt(inner(a, a) * inner(b, b))
    return inner(a, b) / den if den > 0 else 0.0


def orthonormal(x: np.ndarray) -> np.ndarray:
    """An orthonormal basis of the columns of x, from the eigenvectors of their scaled Gram
    matrix (rank-revealing: directions below 1e-18 of the largest are dropped)."""
    if x.shape[1] == 0:
        return x
    scale = np.sqrt(np.einsum("ij,ij->j", x, x) / x.shape[0])
    xs = x / np.where(scale > 0, scale, 1.0)
    lam, vec = np.linalg.eigh(cross(xs, xs))
    keep = lam > 1e-18 * max(float(lam[-1]), 1e-300)
    return combine(xs, vec[:, keep] / np.sqrt(lam[keep]))


def projection_gain(c: np.ndarray, basis: np.ndarray, residual: np.ndarray) -> float:
    """How much of `residual` the columns c explain beyond the orthonormal basis (SSE drop)."""
    bc = cross(basis, c)
    gram = cross(c, c) - bc.T @ bc
    v = project(c, residual) - bc.T @ project(basis, residual)
    return float(v @ np.linalg.pinv(gram, rcond=1e-10, hermitian=True) @ v)


def regularised(g: np.ndarray) -> np.ndarray:
    """G with a ridge of 1e-12 of its trace (each of a stack of them): a singular Gram matrix
    (two columns the same on this trace) still solves."""
    p = g.shape[-1]
    trace = np.maximum(np.trace(g, axis1=-2, axis2=-1), 1e-300)
    return g + 1e-12 * np.asarray(trace)[..., None, None] * np.eye(p)


def solve_bounded_many(gs: np.ndarray, bs: np.ndarray, lo: np.ndarray,
                       hi: np.ndarray) -> np.ndarray:
    """`solve_bounded` of each of a stack of problems (k × p × p, k × p): the unconstrained
    solutions in one batched solve, the active-set method only for those out of bounds."""
    if bs.shape[-1] == 0:
        return np.zeros(bs.shape)
    q = np.linalg.solve(regularised(gs), bs[..., None])[..., 0]
    if bs.shape[-1] == 1:  # a convex parabola's minimum on an interval: the clipped vertex
        return np.clip(q, lo, hi)
    out = np.flatnonzero(np.any((q < lo) | (q > hi), axis=1))
    for i in out:
        q[i] = solve_bounded(gs[i], bs[i], lo, hi)
    return q


def solve_bounded(g: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """min qᵀGq − 2bᵀq on lo ≤ q ≤ hi (columns pre-scaled): the unconstrained solution when it is
    admissible, else an active-set method (free variables solved, fixed ones freed by KKT)."""
    p = b.size
    if p == 0:
        return np.zeros(0)
    g = regularised(g)
    q = np.linalg.solve(g, b)
    if np.all(q >= lo) and np.all(q <= hi):
        return q
    q = np.clip(q, lo, hi)
    free = (q > lo) & (q < hi)
    for _ in range(4 * p + 8):
        fixed = ~free
        target = q.copy()
        if free.any():
            rhs = b[free] - g[np.ix_(free, fixed)] @ q[fixed]
            target[free] = np.linalg.solve(g[np.ix_(free, free)], rhs)
        out = free & ((target < lo) | (target > hi))
        if out.any():
            step = target - q
            with np.errstate(divide="ignore", invalid="ignore"):
                room = np.where(step < 0, (lo - q) / step, (hi - q) / step)
            room = np.where(out, room, np.inf)
            a = float(np.clip(np.min(room), 0.0, 1.0))
            q = np.clip(q + a * step, lo, hi)
            free = free & ~(out & (room <= a + 1e-12))
            continue
        q = target
        grad = g @ q - b
        wrong = fixed & (((q <= lo) & (grad < 0)) | ((q >= hi) & (grad > 0)))
        if not wrong.any():
            return q
        free[int(np.argmax(np.where(wrong, np.abs(grad), -1.0)))] = True
    return q
