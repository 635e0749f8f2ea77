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


KPX5 = [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6]
KPX3 = [2.85e5, 9.12e5, 2.85e6]
KPY3 = [1.84e5, 5.84e5, 1.84e6]
KPY4 = [5.84e4, 1.84e5, 5.84e5, 1.84e6]

#: The thesis's other studies (values withheld from this copy): grid in the thesis's table order (outer block,
#: rows, columns) and the fixed settings of the table's note.  SI units.
THESIS_STUDIES = {
    "2-3": {"model": "wheelset_conical", "title": "single wheelset, constant conicity (thesis Table 2-3, sec 2.3.1)",
            "grid": {"lambda_": [0.05, 0.085, 0.125, 0.18, 0.25]}, "set": {}},
    "2-5": {"model": "wheelset", "title": "single wheelset, primary longitudinal damping (thesis Table 2-5)",
            "grid": {"c_px": [1810.0, 4188.0, 8376.9, 25128.0, 41880.0], "k_px": KPX5, "k_py": KPY3},
            "set": {"c_py": 9048.2}},
    "2-6": {"model": "wheelset", "title": "single wheelset, primary lateral damping (thesis Table 2-6)",
            "grid": {"c_py": [1810.0, 4525.0, 9048.2, 27144.0, 45240.0], "k_px": KPX5, "k_py": KPY3},
            "set": {"c_px": 8376.9}},
    "3-4": {"model": "truck", "title": "single truck, primary longitudinal damping (thesis Table 3-4)",
            "grid": {"c_px": [1675.0, 3350.0, 8376.9, 25120.0, 41880.0], "k_px": KPX3, "k_py": KPY4},
            "set": {"c_py": 9048.2}},
    "3-5": {"model": "truck", "title": "single truck, primary lateral damping (thesis Table 3-5)",
            "grid": {"c_py": [1810.0, 9048.2, 45240.0], "k_px": KPX3, "k_py": KPY4},
            "set": {"c_px": 8376.9, "k_sy": 3.5e5, "c_sy": 1.75e4}},
    "3-6": {"model": "truck", "title": "single truck, secondary lateral stiffness (thesis Table 3-6)",
            "grid": {"k_sy": [7e4, 3.5e5, 1.75e6], "k_px": KPX3, "k_py": KPY4},
            "set": {"c_px": 8376.9, "c_py": 9048.2, "c_sy": 1.75e4}},
    "3-7": {"model": "truck", "title": "single truck, centre-plate breakaway torque (thesis Table 3-7)",
            "grid": {"T_0": [10168.0, 15252.0, 20336.0], "c_px": [1675.0, 3350.0, 8376.9, 25120.0, 41880.0],
                     "k_py": KPY4},
            "set": {"k_px": 2.85e6, "c_py": 9048.2, "k_sy": 3.5e5, "c_sy": 1.75e4}},
}


def uniform_inputs(model, k_px: float, k_py: float):
    """Input vector with the same k_px and k_py (N/m) on every wheelset of ``model``."""
    u = model.u_default.copy()
    u[model.input_indices("k_px")] = k_px
    u[model.input_indices("k_py")] = k_py
    return u
