"""rhs + jac_x of generated models called in a C loop (no Python between calls), beside the same library called
once per evaluation from Python (``Model.timing``, the buffered path), in one process.

The C driver links the model's own library from the compile cache, sizes the work vectors from the functions'
``_work`` entries and times ``N`` calls of ``<model>_rhs`` then ``<model>_jac_x`` at the thesis disturbance.
Also times the library's ``<model>_outputs`` and, as the baseline every figure is a ratio to, an empty loop
calling a no-op through the same function pointer.  Usage: python benchmarks/bench_c_loop.py [MODEL ...]"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from railhunt.solvers import load_model

DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <dlfcn.h>
#include <time.h>
typedef long long casadi_int;
typedef int (*fn_t)(const double**, double**, casadi_int*, double*, int);
typedef int (*work_t)(casadi_int*, casadi_int*, casadi_int*, casadi_int*);
static int noop(const double** a, double** r, casadi_int* iw, double* w, int m) { return 0; }
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static fn_t get(void* lib, const char* model, const char* fn, double** w, casadi_int** iw, const double*** arg,
                double*** res) {
    char name[256]; snprintf(name, sizeof name, "%s_%s", model, fn);
    fn_t f = (fn_t) dlsym(lib, name);
    snprintf(name, sizeof name, "%s_%s_work", model, fn);
    work_t wk = (work_t) dlsym(lib, name);
    casadi_int na, nr, ni, nw; wk(&na, &nr, &ni, &nw);
    *w = calloc(nw + 1, sizeof(double)); *iw = calloc(ni + 1, sizeof(casadi_int));
    *arg = calloc(na + 1, sizeof(double*)); *res = calloc(nr + 1, sizeof(double*));
    return f;
}
int main(int argc, char** argv) {
    void* lib = dlopen(argv[1], RTLD_NOW); const char* model = argv[2];
    int nx = atoi(argv[3]), nu = atoi(argv[4]), np_ = atoi(argv[5]), ny = atoi(argv[6]); long N = atol(argv[7]);
    double *x = calloc(nx, 8), *u = calloc(nu, 8), *p = calloc(np_, 8), *xd = calloc(nx, 8), *J = calloc(nx * nx, 8),
           *y = calloc(ny, 8);
    FILE* f = fopen(argv[8], "rb"); fread(x, 8, nx, f); fread(u, 8, nu, f); fread(p, 8, np_, f); fclose(f);
    const char* fns[3] = {"rhs", "jac_x", "outputs"}; double* outs[3] = {xd, J, y};
    fn_t fp[3]; double* w[3]; casadi_int* iw[3]; const double** arg[3]; double** res[3];
    for (int k = 0; k < 3; k++) {
        fp[k] = get(lib, model, fns[k], &w[k], &iw[k], &arg[k], &res[k]);
        arg[k][0] = x; arg[k][1] = u; arg[k][2] = p; res[k][0] = outs[k];
    }
    fn_t nf = noop; double t0 = now();
    for (long i = 0; i < N; i++) { nf(arg[0], res[0], iw[0], w[0], 0); nf(arg[1], res[1], iw[1], w[1], 0); }
    double t_empty = (now() - t0) / N;
    double best[4] = {1e9, 1e9, 1e9, 1e9};
    for (int rep = 0; rep < 5; rep++) {
        t0 = now();
        for (long i = 0; i < N; i++) { fp[0](arg[0], res[0], iw[0], w[0], 0); fp[1](arg[1], res[1], iw[1], w[1], 0); }
        double t = (now() - t0) / N; if (t < best[0]) best[0] = t;
        for (int k = 0; k < 3; k++) {
            t0 = now();
            for (long i = 0; i < N; i++) fp[k](arg[k], res[k], iw[k], w[k], 0);
            t = (now() - t0) / N; if (t < best[k + 1]) best[k + 1] = t;
        }
    }
    printf("%.9g %.9g %.9g %.9g %.9g\n", best[0], best[1], best[2], best[3], t_empty);
    return 0;
}
"""


def c_loop(model_name: str, n: int = 20000) -> dict:
    """Per-call times (s) of rhs + jac_x, rhs, jac_x and outputs in a C loop, and the empty loop's."""
    m = load_model(model_name)
    lib = m.library
    with tempfile.TemporaryDirectory() as td:
        drv = Path(td, "drv.c")
        drv.write_text(DRIVER)
        exe = Path(td, "drv")
        subprocess.run(["cc", "-O2", str(drv), "-o", str(exe), "-ldl"], check=True)
        data = Path(td, "xup.bin")
        x = m.initial_state() if "thesis" in m.manifest["initial_states"] else np.zeros(m.nx)
        np.concatenate([x, m.u_default, m.p_default]).astype(float).tofile(data)
        out = subprocess.run([str(exe), str(lib), model_name, str(m.nx), str(m.nu), str(m.np),
                              str(len(m.output_names)), str(n), str(data)], check=True, capture_output=True,
                             text=True).stdout.split()
    both, rhs, jac, outs, empty = map(float, out)
    return {"rhs+jac_x": both, "rhs": rhs, "jac_x": jac, "outputs": outs, "empty": empty,
            "python": m.timing(repeat=20000)}


def main(models: list[str]) -> None:
    print("| model | states | rhs + jac_x, C loop us | rhs us | jac_x us | outputs us | from Python (buffered) us | "
          "Python / C loop |")
    print("|---|---|---|---|---|---|---|---|")
    for name in models:
        r = c_loop(name)
        m = load_model(name)
        print(f"| {name} | {m.nx} | {1e6 * r['rhs+jac_x']:.2f} | {1e6 * r['rhs']:.2f} | {1e6 * r['jac_x']:.2f} | "
              f"{1e6 * r['outputs']:.2f} | {1e6 * r['python']:.2f} | {r['python'] / r['rhs+jac_x']:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1:] or ["wheelset", "truck", "vehicle"])
