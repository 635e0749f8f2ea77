"""Radau IIA collocation coefficients, for direct-collocation transcriptions of x' = f(x) in the optimisers.

Each interval [t_k, t_k + h] carries its start state x_0 and the states x_1..x_d at the d Radau points
tau_1..tau_d of (0, 1], the last of which is the interval's end (so continuity between intervals is built in).
With the Lagrange polynomials l_r through tau_0 = 0, tau_1..tau_d, the collocation equations are

    sum_r C[r, j] x_r = h f(x_j),   C[r, j] = l_r'(tau_j),   j = 1..d,

and int_0^h g dt = h sum_j b_j g(x_j) with the Radau quadrature weights b_j.  Radau IIA is L-stable and
stiffly accurate, so fast stable modes (the flexible rails, the centre plate's viscous band, time constants
~1e-5 s) need no small steps: their collocation states follow the slow manifold; the order at the interval ends
is 2d - 1 (Hairer & Wanner, Solving Ordinary Differential Equations II, section IV.5).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np


@dataclass(frozen=True)
class Radau:
    degree: int
    tau: np.ndarray        # (d + 1,) 0 and the Radau points on (0, 1]
    C: np.ndarray          # (d + 1, d + 1): C[r, j] = l_r'(tau_j)
    b: np.ndarray          # (d,) quadrature weights of the points tau_1..tau_d (sum 1)


def _lagrange(nodes: np.ndarray, j: int) -> np.poly1d:
    poly = np.poly1d([1.0])
    for r, t in enumerate(nodes):
        if r != j:
            poly *= np.poly1d([1.0, -t]) / (nodes[j] - t)
    return poly


def radau(degree: int = 3) -> Radau:
    """Coefficients of Radau IIA collocation of ``degree`` points (1 to 9)."""
    if not 1 <= degree <= 9:
        raise ValueError(f"collocation degree must be 1 to 9, got {degree}")
    tau = np.array([0.0] + list(ca.collocation_points(degree, "radau")))
    C = np.array([[np.polyder(_lagrange(tau, r))(t) for t in tau] for r in range(degree + 1)])
    b = np.array([np.polyint(_lagrange(tau[1:], j))(1.0) for j in range(degree)])
    return Radau(degree, tau, C, b)


def point_times(radau_: Radau, h: float, n_intervals: int) -> np.ndarray:
    """Times (s) of all collocation states: 0, then the d points of every interval of length ``h`` (s)."""
    return np.concatenate([[0.0]] + [(k + radau_.tau[1:]) * h for k in range(n_intervals)])


def defects(radau_: Radau, X: ca.MX, F: ca.MX, h: float, n_intervals: int) -> list[ca.MX]:
    """Collocation equations sum_r C[r, j] x_r - h f_j (one matrix per point j), for the states ``X``
    (n x (1 + d N), ordered as ``point_times``) and the rates ``F`` at the points 1.. (n x d N)."""
    d = radau_.degree
    starts = np.arange(n_intervals) * d
    cols = [X[:, list(starts + r)] for r in range(d + 1)]
    return [sum(radau_.C[r, j] * cols[r] for r in range(d + 1)) - h * F[:, list(starts + j - 1)]
            for j in range(1, d + 1)]
