"""Benchmark (not a test): how fast Ctrl-C (SIGINT) stops a study, for every analysis method and both paths (the
in-process loop and the process pool), and how fast SIGKILL's pool workers die with their parent.

Each run starts ``railhunt study`` on a small grid, waits for the first finished case, sends the signal and
measures until the process has exited (and, for SIGKILL, until no worker is left).  The baseline in the same run
is the interpreter's own start-to-exit time (``python -c pass``), so the ratios say how much of a stop is
railhunt's.  Usage: python benchmarks/bench_interrupt.py [--load N] (N busy-loop processes beside it, to measure
the stop on a loaded machine).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RAILHUNT = str(Path(sys.executable).with_name("railhunt"))
STUDIES = {
    "linear": 'model = "vehicle"\nmethod = "linear"\n[grid]\nk_px = [2.85e5, 5e5, 9.12e5, 1.5e6, 2.85e6, 5e6]\n',
    "thesis": 'model = "wheelset"\nmethod = "thesis"\n[grid]\nk_px = [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6, 5e6]\n',
    "ramp": 'model = "truck"\nmethod = "ramp"\n[grid]\nk_px = [2.85e5, 9.12e5, 2.85e6]\n',
    "continuation": 'model = "wheelset"\nmethod = "continuation"\n[grid]\nk_px = [2.85e5, 9.12e5, 2.85e6]\n',
    "semi-active": 'model = "vehicle"\nmethod = "semi-active"\n[set]\nlaw = "relative_yaw"\n[grid]\n'
                   'threshold = [0.002, 0.004, 0.006]\n',
}


def _spin() -> None:
    while True:
        pass


def _workers(marker: str) -> int:
    return len(subprocess.run(["pgrep", "-f", marker], capture_output=True, text=True).stdout.split())


def stop_time(method: str, workers: str, sig: int, root: Path) -> tuple[float, float | None]:
    """(seconds from the signal to the exit, seconds until no worker is left) of one run; first case must finish."""
    f = root / f"bench_{method}_{workers}_{sig}.toml"
    f.write_text(STUDIES[method])
    out = root / f"o_{method}_{workers}_{sig}"
    proc = subprocess.Popen([RAILHUNT, "study", str(f), "--out", str(out), "--workers", workers],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    recs = out / "cases.jsonl"
    t0 = time.monotonic()
    while not (recs.exists() and recs.read_text().strip()) and time.monotonic() - t0 < 600:
        time.sleep(0.02)
    proc.send_signal(sig)
    t_sig = time.monotonic()
    proc.wait()
    exit_s = time.monotonic() - t_sig
    while _workers(str(f)) and time.monotonic() - t_sig < 60:
        time.sleep(0.02)
    return exit_s, time.monotonic() - t_sig


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--load", type=int, default=0, help="busy processes beside the benchmark")
    args = ap.parse_args()
    load = [mp.Process(target=_spin, daemon=True) for _ in range(args.load)]
    for p in load:
        p.start()
    try:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        base = time.perf_counter() - t0
        print(f"Ctrl-C and SIGKILL of `railhunt study`, {args.load} busy process(es) beside; baseline: the "
              f"interpreter's start-to-exit {base:.3f} s")
        print()
        print("| method | path | signal | to exit (s) | to the last worker gone (s) | exit / baseline |")
        print("|---|---|---|---|---|---|")
        with tempfile.TemporaryDirectory() as td:
            for method in STUDIES:
                for workers, sig in (("1", signal.SIGINT), ("2", signal.SIGINT), ("2", signal.SIGKILL)):
                    ex, gone = stop_time(method, workers, sig, Path(td))
                    path = "in-process" if workers == "1" else "pool of 2"
                    print(f"| {method} | {path} | {signal.Signals(sig).name} | {ex:.2f} | {gone:.2f} | "
                          f"{ex / base:.1f} |", flush=True)
    finally:
        for p in load:
            p.terminate()


if __name__ == "__main__":
    main()
