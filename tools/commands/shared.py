"""What several commands share: the model and --set options and the speed, time and stiffness types."""

from __future__ import annotations

from railhunt.solvers.runtime.paths import available_models
from railhunt.tools import validate as val
from railhunt.tools.validate import number

#: forward speed (m/s), > 0
SPEED = number("m/s", 0.0, None, lo_open=True)
#: a positive time (s)
POSITIVE_S = number("s", 0.0, None, lo_open=True)
#: a spring stiffness (N/m), (0, 1e12]
STIFFNESS = number("N/m", 0.0, 1e12, lo_open=True)


def add_model(p) -> None:
    """``--model NAME``, checked against the available models."""
    models = available_models()
    p.add_argument("--model", default=val.DEFAULT_MODEL, type=val.model_name(models),
                   help=f"model name, one of: {', '.join(models)} (default {val.DEFAULT_MODEL})")


def add_set(p, extra: str = "") -> None:
    """``--set NAME=VALUE`` (repeatable): a parameter or input in SI units."""
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help=f"override a parameter or input, SI units (see `railhunt parameters`){extra}")
