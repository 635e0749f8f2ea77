"""matplotlib with the Agg backend (files only, no display needed): every figure module takes ``plt`` from here."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt"]
