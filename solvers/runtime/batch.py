"""One CasADi function evaluated at many points in one call, through zero-copy buffers.

A Python call of a compiled function costs ~40 us whatever it computes, and converting a large DM result to
numpy costs ten times the evaluation itself (benchmarks/RESULTS.md: the outputs of a 64 s track run, 0.65 s
through DM, 0.065 s through buffers).  So every "at every sample" evaluation goes through ``rows``: the
function mapped over n points, its arguments and first result bound to numpy arrays.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from railhunt.solvers.runtime import interrupt

_MAPS: dict = {}


def rows(fn: ca.Function, *args: np.ndarray) -> np.ndarray:
    """``fn``'s first output at n points, as an (n, size of the output) array.

    Each argument is either (n, size of that input) (one row per point) or a vector of that input's size,
    used at every point.  The mapped function and its buffers are kept per (function, n) for the process."""
    if fn.size2_out(0) != 1 or fn.nnz_out(0) != fn.size1_out(0):
        raise ValueError(f"batch.rows takes a function with a dense column-vector first output; {fn.name()}'s is "
                         f"{fn.size1_out(0)} x {fn.size2_out(0)} with {fn.nnz_out(0)} nonzeros")
    n = next((a.shape[0] for a in map(np.asarray, args) if a.ndim == 2), 1)
    if n == 0:
        return np.zeros((0, fn.size1_out(0)))
    key = (id(fn), n)
    hit = _MAPS.get(key)
    if hit is None or hit[0] is not fn:
        if len(_MAPS) > 64:
            _MAPS.clear()
        f = fn.map(n)
        buf, trigger = f.buffer()
        ins = [np.zeros((n, fn.size1_in(i))) for i in range(fn.n_in())]
        out = np.zeros((n, fn.size1_out(0)))
        for i, a in enumerate(ins):
            buf.set_arg(i, memoryview(a))
        buf.set_res(0, memoryview(out))
        # fn is kept so that its id cannot be reused by another function while the entry lives
        hit = _MAPS[key] = (fn, f, buf, trigger, ins, out)
    _fn, _f, buf, trigger, ins, out = hit
    for i, a in enumerate(args):
        a = np.asarray(a, dtype=float)
        if a.ndim == 2 and a.shape != ins[i].shape:
            raise ValueError(f"argument {i} of {fn.name()} has shape {a.shape}, expected {ins[i].shape}")
        ins[i][:] = a
    trigger()
    # CasADi polls the signal handlers during the evaluation; through a buffer the interrupt it met may come back
    # only as a return code, or not at all
    interrupt.check()
    if buf.ret() != 0:
        raise RuntimeError(f"evaluation of {fn.name()} at {n} points failed (return code {buf.ret()})")
    return out.copy()
