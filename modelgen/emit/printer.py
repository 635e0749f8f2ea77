"""sympy -> CasADi: a printer of sympy expressions as CasADi source, and the SX expressions it builds.
"""

from __future__ import annotations

import functools

import casadi as ca
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from railhunt.modelgen.tabulated.spline_jets import SplineCalls
from railhunt.modelgen.tabulated.tables import INTERPOLANTS


class CasadiPrinter(PythonCodePrinter):
    """Prints sympy expressions as Python source building CasADi SX expressions.

    Functions map to ``ca.<name>`` (no ``math.`` prefix), Piecewise to nested ``ca.if_else``, boolean
    connectives to ``ca.logic_*`` and rationals to float literals.
    """

    _ca_funcs = {"sin", "cos", "tan", "atan", "asin", "acos", "exp", "log", "sqrt", "tanh", "atan2", "fabs"}

    def _print_Function(self, expr):
        name = expr.func.__name__
        if name.startswith("tab_"):  # a component of a tabulated-contact spline (tabulated/tables.py) or of its
            key, _, j = name.rpartition("__")  # derivative; each call is made once per argument (``pending``)
            table = "tabd" if key.endswith("_d") else "tab"
            key = key[:-2] if key.endswith("_d") else key
            if key not in INTERPOLANTS:
                raise NotImplementedError(f"interpolant {key} is not registered")
            arg = ", ".join(self._print(a) for a in expr.args)
            calls = self.__dict__.setdefault("calls", {})
            var = calls.get((table, key, arg))
            if var is None:
                var = calls[(table, key, arg)] = f"_tv{len(calls)}"
                self.__dict__.setdefault("pending", []).append(f"    {var} = {table}[{key!r}]({arg})")
            return f"{var}[{int(j)}]"
        if name == "Abs":
            name = "fabs"
        if name not in self._ca_funcs:
            raise NotImplementedError(f"no CasADi translation for {name}")
        return f"ca.{name}({', '.join(self._print(a) for a in expr.args)})"

    _print_sin = _print_cos = _print_tan = _print_atan = _print_exp = _print_log = _print_Function
    _print_asin = _print_acos = _print_tanh = _print_atan2 = _print_Abs = _print_Function

    def _print_Pi(self, expr):
        return repr(float(expr))

    def _print_Max(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"ca.fmax({out}, {self._print(a)})"
        return out

    def _print_Min(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"ca.fmin({out}, {self._print(a)})"
        return out

    def _print_Pow(self, expr, rational=False):
        b, e = expr.args
        if e == sp.S.Half:
            return f"ca.sqrt({self._print(b)})"
        if e == -sp.S.Half:
            return f"(1/ca.sqrt({self._print(b)}))"
        if e.is_Integer and e == -1:
            return f"(1/({self._print(b)}))"
        return f"(({self._print(b)})**({self._print(e)}))"

    def _print_Rational(self, expr):
        return repr(float(expr))

    _print_Half = _print_Rational

    def _print_Integer(self, expr):
        return repr(float(expr))

    _print_Zero = _print_One = _print_NegativeOne = _print_Integer

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Piecewise(self, expr):
        out = None
        for e, c in reversed(expr.args):
            if c == sp.true:
                out = self._print(e)
            else:
                if out is None:
                    raise ValueError("Piecewise without a default branch")
                out = f"ca.if_else({self._print(c)}, {self._print(e)}, {out})"
        return out

    def _print_Relational(self, expr):
        op = {"<": "<", "<=": "<=", ">": ">", ">=": ">=", "==": "==", "!=": "!="}[expr.rel_op]
        return f"(({self._print(expr.lhs)}) {op} ({self._print(expr.rhs)}))"

    def _print_And(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"ca.logic_and({out}, {self._print(a)})"
        return out

    def _print_Or(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"ca.logic_or({out}, {self._print(a)})"
        return out

    def _print_Not(self, expr):
        return f"ca.logic_not({self._print(expr.args[0])})"

    def _print_BooleanTrue(self, expr):
        return "1.0"

    def _print_BooleanFalse(self, expr):
        return "0.0"

    def _print_Symbol(self, expr):
        return expr.name


def casadi_source(exprs: list, inputs: dict[str, list[sp.Symbol]], func_name: str = "build") -> str:
    """Python source of ``build(ca, <inputs>) -> list of SX`` for ``exprs``, after common-subexpression
    elimination (deterministic: canonical ordering and a fixed symbol stream)."""
    names = [s.name for group in inputs.values() for s in group]
    if len(set(names)) != len(names):
        raise ValueError("input symbol names collide")
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_c"), order="canonical")
    pr = CasadiPrinter({"fully_qualified_modules": False, "strict": False})
    lines = [f"def {func_name}(ca, {', '.join(inputs)}):"]
    for vec, syms in inputs.items():
        for i, s in enumerate(syms):
            lines.append(f"    {s.name} = {vec}[{i}]")
    def flush():  # spline calls met while printing a line are made just before it
        lines.extend(pr.__dict__.get("pending", []))
        pr.__dict__["pending"] = []

    for s, e in repl:
        text = pr.doprint(e)
        flush()
        lines.append(f"    {s.name} = {text}")
    ret = [pr.doprint(e) for e in reduced]
    flush()
    lines.append("    return [" + ", ".join(ret) + "]")
    return "\n".join(lines) + "\n"


def sx_from_sympy(exprs: list, inputs: dict[str, list[sp.Symbol]], *vectors, splines: SplineCalls | None = None
                  ) -> list:
    """SX expressions of ``exprs`` with the symbol groups of ``inputs`` bound to the SX ``vectors``.

    With ``splines`` every tabulated-contact spline's values and slopes are placeholders recorded there, for the
    caller to differentiate with them held and put in the splines' jets (``SplineCalls.resolve``, as
    ``assembly.build_functions`` does); without, the splines are CasADi's B-spline interpolants, called."""
    src = casadi_source(list(exprs), inputs)
    if splines is None:
        ns: dict = {"tab": {k: f for k, (f, _) in INTERPOLANTS.items()},
                    "tabd": {k: d for k, (_, d) in INTERPOLANTS.items()}}
    else:
        ns = {"tab": {k: functools.partial(splines.value, k) for k in INTERPOLANTS},
              "tabd": {k: functools.partial(splines.slope, k) for k in INTERPOLANTS}}
    exec(compile(src, "<casadi-build>", "exec"), ns)  # noqa: S102 - our own generated source
    return ns["build"](ca, *vectors)
