import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture(scope="session")
def ws():
    from railhunt.solvers import load_model

    return load_model("wheelset")


@pytest.fixture(scope="session")
def ws_vm():
    from railhunt.solvers.runtime.model import Model

    return Model("wheelset", backend="vm")


def regime_states(rng, n_each=4):
    """Random wheelset states inside each of the five contact regimes, away from the boundaries."""
    out = {}
    centres = {"tread": [0.003, -0.005], "left_two_point": [0.0085], "left_flange": [0.0097],
               "right_two_point": [-0.0085], "right_flange": [-0.0097]}
    for reg, us in centres.items():
        xs = []
        for k in range(n_each):
            u = us[k % len(us)] + rng.uniform(-2e-4, 2e-4)
            yr = rng.normal(0, 3e-5, 2)
            y = u + yr[0] if u > 0 else u + yr[1]
            xs.append(np.array([y, rng.normal(0, 2e-3), rng.normal(0, 0.05), rng.normal(0, 0.05), yr[0], yr[1]]))
        out[reg] = xs
    return out


def ref_params(model):
    """Reference-implementation parameter dict from a model's defaults (tread = flange coefficients)."""
    d = model.parameter_dict(model.p_default)
    for c in ("f11", "f12", "f22", "f33"):
        d[c] = d[f"{c}_t"]
    d["k_px"] = model.u_default[model.input_indices("k_px")[0]]
    d["k_py"] = model.u_default[model.input_indices("k_py")[0]]
    return d


@pytest.fixture
def track_cli():
    """``railhunt track-test ARGS --out TMP/o`` in-process: (exit status, stdout, stderr)."""
    import contextlib
    import io

    from railhunt.tools.cli import main

    def run(tmp_path, args):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = main(["track-test", "--out", str(tmp_path / "o")] + args)
        return rc, out.getvalue(), err.getvalue()
    return run
