"""railhunt runtime: loads generated models and analyses them.  Never imports sympy or modelgen."""

from railhunt.solvers.runtime.model import Model, ModelError, load_model

__all__ = ["Model", "ModelError", "load_model"]
