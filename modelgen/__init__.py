"""railhunt's model generator: sympy derivations from frames and contact geometry, emitted as CasADi
functions and C code.  Wings, bottom up: ``registry``/``options`` (the facts every wing reads), ``physics``,
``tabulated``, ``assembly``, ``emit``."""
