"""Contact given as tables: the profile pair's contact search tabulated against the excursion, its splines'
C jets, and the wheel-by-wheel contact functions."""
