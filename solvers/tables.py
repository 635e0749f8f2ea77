"""The thesis's printed critical-speed tables (nonlinear, by time simulation), for side-by-side reports."""

THESIS_TABLES = {
    "2-4": {
        "model": "wheelset",
        "title": "single wheelset, C_PX = 8376.9 N s/m, C_PY = 9048.2 N s/m (thesis Table 2-4)",
        "k_px": [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6],
        "k_py": [5.84e4, 1.84e5, 5.84e5, 1.84e6],
        "set": {"c_px": 8376.9, "c_py": 9048.2},
        "thesis": [[11, 18, 31, 56], [14, 20, 32, 56], [21, 25, 35, 58], [35, 37, 45, 64], [63, 64, 69, 82]],
    },
    "3-3": {
        "model": "truck",
        "title": "single truck, C_PX = 8376.9 N s/m, C_PY = 9048.2 N s/m (thesis Table 3-3; values withheld)",
        "k_px": [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6],
        "k_py": [5.84e4, 1.84e5, 5.84e5, 1.84e6],
        "set": {"c_px": 8376.9, "c_py": 9048.2},
        "thesis": [[None] * 4 for _ in range(5)],
    },
    "4-3": {
        "model": "vehicle",
        "title": "full vehicle, C_PX = 8376.9 N s/m, C_PY = 9048.2 N s/m (thesis Table 4-3)",
        "k_px": [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6],
        "k_py": [5.84e4, 1.84e5, 5.84e5, 1.84e6],
        "set": {"c_px": 8376.9, "c_py": 9048.2},
        "thesis": [[12, 15, 15, 16], [14, 16, 17, 18], [20, 21, 21, 20], [33, 35, 32, 28], [61, 65, 71, 52]],
    },
}


def uniform_inputs(model, k_px: float, k_py: float):
    """Input vector with the same k_px and k_py (N/m) on every wheelset of ``model``."""
    import numpy as np

    return np.array([k_px if n.startswith("k_px") else k_py for n in model.input_names])
