"""A tabulated spline's values and derivatives in one call (its "jet"), and the placeholders that stand for them
while a contact expression is built and differentiated.

CasADi's B-spline interpolant gives a spline's value and its derivative as two lookups, each a general de Boor
recursion (0.25 us per 33-column lookup measured in compiled code on this machine).  On the table's uniform grid
the same cubic spline is, on each interval, four numbers per column: the values y_i, y_i+1 and second
derivatives y''_i, y''_i+1 at its two knots (Press et al., *Numerical Recipes*, 3rd ed., section 3.3, eq 3.3.3
and its derivatives 3.3.5), so that after one index computation value, slope and curvature of each column cost
four multiply-adds each (0.05 us measured for value and slope of 33 columns).  Two implementations of the one
function, ``jet(name, order, backend)``:

* ``"casadi"``: CasADi's B-spline interpolant (``tabulated.INTERPOLANTS``) and its derivatives, differentiable
  by CasADi and serializable: the functions the virtual machine runs and the optimisers differentiate;
* ``"c"``: a CasADi JIT function whose C body evaluates the knot form above, for the generated C code only: it
  is created with CasADi's just-in-time compilation off, so that generation compiles nothing (nor leaves
  CasADi's compiler files in the working folder); it cannot be evaluated in Python, and it has no CasADi
  derivatives: its callers' chain rule, in ``SplineCalls.resolve``, uses its outputs.

Both are the not-a-knot interpolating cubic spline through the table (CasADi's interpolant and scipy's
``make_interp_spline`` agree to 2e-14 of the largest value), zero outside the table's range as CasADi's B-spline
is; the compiled models are tested against the serialized ones (``tests/modelgen/test_assembly.py``).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from scipy.interpolate import make_interp_spline

from railhunt.modelgen.tabulated.tables import INTERPOLANTS, SPLINE_DATA

BACKENDS = ("casadi", "c")
OUTPUTS = ("v", "d", "d2")
_JETS: dict[tuple[str, int, str], ca.Function] = {}


def knot_form(u: np.ndarray, values: np.ndarray) -> tuple[float, float, np.ndarray]:
    """(u0 (m), h (m), rows) of the not-a-knot cubic spline through (u, values) on a uniform grid: row i holds
    the values at knot i, then the second derivatives there (n_u x 2m)."""
    u = np.asarray(u, dtype=float)
    h = (u[-1] - u[0]) / (len(u) - 1)
    if np.max(np.abs(np.diff(u) - h)) > 1e-9 * h:
        raise ValueError("a tabulated spline's grid must be uniform")
    second = make_interp_spline(u, values, k=3)(u, 2).reshape(len(u), -1)
    return float(u[0]), float(h), np.hstack([np.asarray(values, dtype=float).reshape(len(u), -1), second])


def _num(x: float) -> str:
    return format(float(x), ".17g")


def c_body(u: np.ndarray, values: np.ndarray, order: int) -> str:
    """The C body of a jet (inputs ``s``, outputs ``v``, ``d``, ``d2`` up to ``order``; unbuffered, so that
    a null output is skipped), for ``casadi.Function.jit``."""
    u0, h, rows = knot_form(u, values)
    n, m = rows.shape[0], rows.shape[1] // 2
    table = ",\n".join(", ".join(_num(x) for x in r) for r in rows)
    out = OUTPUTS[: order + 1]
    lines = [
        f"  static const casadi_real k[{rows.size}] = {{\n{table}}};",
        f"  const casadi_real u0 = {_num(u0)}, u1 = {_num(u[-1])}, h = {_num(h)}, ih = {_num(1.0 / h)};",
        "  casadi_real x = s ? s[0] : 0, a, b, wa, wb;",
        "  const casadi_real *lo, *hi;",
        "  casadi_int i, j;",
        "  if (!(x >= u0 && x <= u1)) {",
        "    /* outside the table: zero, as CasADi's B-spline; a NaN stays NaN */",
        "    a = x == x ? 0 : x;",
        f"    for (j = 0; j < {m}; ++j) {{ " + " ".join(f"if ({o}) {o}[j] = a;" for o in out) + " }",
        "    return 0;",
        "  }",
        "  b = (x - u0) * ih;",
        "  i = (casadi_int) b;",
        f"  if (i > {n - 2}) i = {n - 2};",
        "  b -= i;",
        "  a = 1 - b;",
        f"  lo = k + {2 * m} * i;",
        f"  hi = lo + {2 * m};",
        "  if (v) {",
        "    wa = (a * a * a - a) * h * h / 6;",
        "    wb = (b * b * b - b) * h * h / 6;",
        f"    for (j = 0; j < {m}; ++j) v[j] = a * lo[j] + b * hi[j] + wa * lo[{m} + j] + wb * hi[{m} + j];",
        "  }",
    ]
    if order >= 1:
        lines += [
            "  if (d) {",
            "    wa = (1 - 3 * a * a) * h / 6;",
            "    wb = (3 * b * b - 1) * h / 6;",
            f"    for (j = 0; j < {m}; ++j) d[j] = (hi[j] - lo[j]) * ih + wa * lo[{m} + j] + wb * hi[{m} + j];",
            "  }",
        ]
    if order >= 2:
        lines += [f"  if (d2) for (j = 0; j < {m}; ++j) d2[j] = a * lo[{m} + j] + b * hi[{m} + j];"]
    lines.append("  return 0;")
    return "\n".join(lines) + "\n"


def jet(name: str, order: int, backend: str = "casadi") -> ca.Function:
    """``<name>_jet<order>(s) -> (v, d, d2)``: registered spline ``name``'s values (its columns), first and
    second derivatives (per m) at s (m), up to ``order`` (0-2), by ``backend`` (``BACKENDS``); one Function per
    (name, order, backend), so that the code generator emits each once."""
    if backend not in BACKENDS:
        raise ValueError(f"spline backend {backend!r}: one of {', '.join(BACKENDS)}")
    if not 0 <= order <= 2:
        raise ValueError(f"jet order {order}: 0, 1 or 2")
    key = (name, order, backend)
    if key not in _JETS:
        u, values = SPLINE_DATA[name]
        m = values.shape[1]
        names = list(OUTPUTS[: order + 1])
        if backend == "c":
            _JETS[key] = ca.Function.jit(f"{name}_jet{order}_c", c_body(u, values, order), ["s"], names,
                                         [ca.Sparsity.dense(1)], [ca.Sparsity.dense(m)] * (order + 1),
                                         {"never_inline": True, "buffered": False, "jit": False})
        else:
            f, df = INTERPOLANTS[name]
            s = ca.SX.sym("s")
            outs = [f(s)]
            if order >= 1:
                outs.append(df(s))
            if order >= 2:
                outs.append(ca.jacobian(outs[1], s))
            _JETS[key] = ca.Function(f"{name}_jet{order}", [s], outs, ["s"], names)
    return _JETS[key]


class SplineCalls:
    """The tabulated splines one expression build calls, each (spline, argument) once, on placeholders: SX
    symbols standing for its values and, where the expression uses them, its slopes (``emit.sx_from_sympy``'s
    ``tab`` and ``tabd``).  ``resolve`` differentiates the expression with the placeholders held and puts in the
    jets' outputs, so that a spline's derivatives come from its own jet, one call per argument, instead of CasADi
    differentiating through it."""

    def __init__(self) -> None:
        self.calls: list[dict] = []

    def _call(self, key: str, arg) -> dict:
        text = str(arg)
        for c in self.calls:
            if c["key"] == key and c["text"] == text:
                return c
        m = SPLINE_DATA[key][1].shape[1]
        c = {"key": key, "text": text, "arg": arg, "v": ca.SX.sym(f"{key}_v{len(self.calls)}", m), "d": None}
        self.calls.append(c)
        return c

    def value(self, key: str, arg) -> ca.SX:
        return self._call(key, arg)["v"]

    def slope(self, key: str, arg) -> ca.SX:
        c = self._call(key, arg)
        if c["d"] is None:
            c["d"] = ca.SX.sym(f"{key}_d{self.calls.index(c)}", c["v"].numel())
        return c["d"]

    def resolve(self, w: ca.SX, wrt: list, backend: str = "casadi") -> tuple:
        """(w, [dw/dz for z in wrt]) with the jets (``backend``) in place of the placeholders: dw/dz =
        dw/dz|held + sum over the calls of (dw/dv v' + dw/dd v'') darg/dz."""
        if not self.calls:
            return w, [ca.jacobian(w, z) for z in wrt]
        held, vals, rates, args = [], [], [], []
        for c in self.calls:
            order = (c["d"] is not None) + bool(wrt)
            o = jet(c["key"], order, backend)(c["arg"])
            o = o if isinstance(o, tuple) else (o,)
            held.append(c["v"])
            vals.append(o[0])
            if c["d"] is not None:
                held.append(c["d"])
                vals.append(o[1])
            if wrt:
                rates.append(o[1:])
                args.append(c["arg"])
        p = ca.vertcat(*held)
        js = []
        if wrt:
            dw_dp = ca.jacobian(w, p)
            for z in wrt:
                dp_dz = ca.vertcat(*[ca.mtimes(r, ca.jacobian(a, z)) for rs, a in zip(rates, args, strict=True)
                                     for r in rs])
                js.append(ca.jacobian(w, z) + ca.mtimes(dw_dp, dp_dz))
        out = ca.substitute([w, *js], [p], [ca.vertcat(*vals)])
        return out[0], out[1:]
