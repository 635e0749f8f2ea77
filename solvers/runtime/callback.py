"""A numpy function as a CasADi function, for the optimisers (``nlpsol``) of the control wing: its value, and its
Jacobian either given (exact) or by central differences.

CasADi asks a ``Callback`` for its Jacobian as another callback of (inputs, nominal outputs); this is that pair,
written once."""

from __future__ import annotations

from collections.abc import Callable

import casadi as ca
import numpy as np


class NumpyFunction(ca.Callback):
    """``fn``: R^n -> R^m (numpy arrays in and out) as a CasADi function named ``name``.  ``jacobian``: z -> the
    (m x n) Jacobian; without it, central differences of step ``step`` in each input."""

    def __init__(self, name: str, fn: Callable, n: int, m: int, jacobian: Callable | None = None,
                 step: float = 1e-4, _is_jacobian: bool = False):
        ca.Callback.__init__(self)
        self.fn, self.n, self.m, self.jacobian, self.step = fn, n, m, jacobian, step
        self._is_jacobian = _is_jacobian
        self._jac_cb = None  # CasADi keeps no reference to the Jacobian callback: it must outlive its use
        self.construct(name, {"enable_fd": False})

    def get_n_in(self) -> int:
        return 2 if self._is_jacobian else 1  # the Jacobian callback receives (z, nominal output)

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self.n, 1) if i == 0 else ca.Sparsity.dense(self.m, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(self.m, self.n) if self._is_jacobian else ca.Sparsity.dense(self.m, 1)

    def eval(self, args):
        z = np.asarray(args[0], dtype=float).ravel()
        if not self._is_jacobian:
            return [ca.DM(np.atleast_1d(self.fn(z)))]
        if self.jacobian is not None:
            return [ca.DM(np.reshape(self.jacobian(z), (self.m, self.n)))]
        J = np.zeros((self.m, self.n))
        for i in range(self.n):
            zp, zm = z.copy(), z.copy()
            zp[i] += self.step
            zm[i] -= self.step
            J[:, i] = (np.atleast_1d(self.fn(zp)) - np.atleast_1d(self.fn(zm))) / (2 * self.step)
        return [ca.DM(J)]

    def has_jacobian(self) -> bool:
        return not self._is_jacobian

    def get_jacobian(self, name, inames, onames, opts):
        self._jac_cb = NumpyFunction(name, self.fn, self.n, self.m, self.jacobian, self.step, _is_jacobian=True)
        return self._jac_cb
