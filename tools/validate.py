"""Command-line input checks: every bad value becomes one line naming the option, its unit and what is allowed.

Checks run before any computation: option values as argparse types (a rejected value never reaches a
command), and the checks that need the model's manifest (speed ranges, parameter names) in ``bounded``.
"""

from __future__ import annotations

import argparse
import difflib
import math
import os
from pathlib import Path

#: The model every command takes without --model: the thesis's full vehicle (chapter 4).
DEFAULT_MODEL = "vehicle"
#: Figure formats matplotlib's Agg backend writes.
FIGURE_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".eps", ".ps", ".tif", ".tiff", ".webp")


class InputError(ValueError):
    """A bad command-line value; the message is the whole one-line explanation."""


def _interval(lo: float | None, hi: float | None, lo_open: bool, hi_open: bool, unit: str) -> str:
    a = "(" if lo_open or lo is None else "["
    b = ")" if hi_open or hi is None else "]"
    lo_s = "-inf" if lo is None else f"{lo:g}"
    hi_s = "inf" if hi is None else f"{hi:g}"
    return f"{a}{lo_s}, {hi_s}{b}" + (f" {unit}" if unit else "")


def number(unit: str, lo: float | None = None, hi: float | None = None, lo_open: bool = False,
           hi_open: bool = False, integer: bool = False):
    """argparse ``type``: a finite number (or integer) in the stated range; the error states unit and range."""
    allowed = _interval(lo, hi, lo_open, hi_open, unit)
    kind = "an integer" if integer else "a number"

    def parse(text: str):
        try:
            v = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {kind}; allowed {allowed}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{text} is not finite; allowed {allowed}")
        low_bad = lo is not None and (v <= lo if lo_open else v < lo)
        high_bad = hi is not None and (v >= hi if hi_open else v > hi)
        if low_bad or high_bad:
            raise argparse.ArgumentTypeError(f"{v:g}{' ' + unit if unit else ''} is out of range; allowed {allowed}")
        return v

    parse.__name__ = "integer" if integer else "number"
    return parse


def cpu_count() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def workers(text: str) -> int:
    """--workers / --jobs: 1 .. the number of CPUs this process may use (more only oversubscribes them)."""
    n = cpu_count()
    try:
        return number("processes", 1, n, integer=True)(text)
    except argparse.ArgumentTypeError as e:
        raise argparse.ArgumentTypeError(f"{e} (this machine gives railhunt {n} CPUs)") from None


def scheduler(text: str) -> str:
    """--scheduler: 'local' or a Dask address such as tcp://host:8786."""
    if text == "local" or "://" in text or (":" in text and text.rsplit(":", 1)[1].isdigit()):
        return text
    raise argparse.ArgumentTypeError(f"{text!r} is not a scheduler address; give one such as tcp://host:8786, "
                                     f"or 'local'")


def model_name(available: list[str]):
    """argparse ``type`` for --model: a known model, with "did you mean" for a near miss."""

    def parse(text: str) -> str:
        if text in available:
            return text
        close = difflib.get_close_matches(text, available, n=3)
        hint = f"did you mean {', '.join(close)}? " if close else ""
        raise argparse.ArgumentTypeError(f"unknown model {text!r}; {hint}choose from {', '.join(available)}")

    parse.__name__ = "model"
    return parse


#: largest --disturbance offset per unit: 50 mm (beyond every flange and its climb) and 0.1 rad (far beyond the
#: small angles the models are derived for)
DISTURBANCE_LIMITS = {"m": 0.05, "rad": 0.1}


def disturbance(model, pairs: list[str] | None):
    """The initial state of ``simulate --disturbance COORD@BODY=VALUE`` (m, rad; repeatable): the centred
    equilibrium's state with each named coordinate offset by VALUE, for every coordinate a body of the model has
    (``y``, ``psi``, ``phi`` of ``w1``, ``f2``, ``c``, ...).  None without pairs (the thesis disturbance)."""
    if not pairs:
        return None
    bodies = {b.name: b for b in model.structure.bodies}
    out: dict[int, float] = {}
    for item in pairs:
        coord, _, rest = item.partition("@")
        body, eq, text = rest.partition("=")
        if not eq or not coord or not body:
            raise InputError(f"--disturbance expects COORD@BODY=VALUE (m or rad), e.g. y@w1=0.005, got {item!r}")
        if body not in bodies:
            raise InputError(f"--disturbance {item}: {model.name} has no body {body!r} (bodies: "
                             f"{', '.join(bodies)})")
        b = bodies[body]
        if coord not in b.coordinates:
            raise InputError(f"--disturbance {item}: {body} has no coordinate {coord!r} (it has "
                             f"{', '.join(b.coordinates)})")
        k = b.coordinates[coord]
        unit = model.state_units[k]
        try:
            v = float(text)
        except ValueError:
            raise InputError(f"--disturbance {item}: {text!r} is not a number ({unit})") from None
        lim = DISTURBANCE_LIMITS.get(unit, DISTURBANCE_LIMITS["rad"])
        if not math.isfinite(v) or abs(v) > lim:
            raise InputError(f"--disturbance {item}: {text} {unit} is out of range; allowed [-{lim:g}, {lim:g}] "
                             f"{unit}")
        if k in out:
            raise InputError(f"--disturbance {coord}@{body} is given twice")
        out[k] = v
    return out


def settings(pairs: list[str] | None) -> dict[str, float]:
    """``--set NAME=VALUE`` pairs as a dict (values in SI units); names are checked against the model later."""
    out: dict[str, float] = {}
    for item in pairs or []:
        if "=" not in item:
            raise InputError(f"--set expects NAME=VALUE (SI units), got {item!r}")
        k, v = (s.strip() for s in item.split("=", 1))
        if not k:
            raise InputError(f"--set {item!r}: the parameter name is empty")
        try:
            val = float(v)
        except ValueError:
            raise InputError(f"--set {k}: value {v!r} is not a number (SI units)") from None
        if k in out:
            raise InputError(f"--set {k} is given twice ({out[k]:g} and {val:g})")
        out[k] = val
    return out


def out_folder(path: str | None, option: str = "--out") -> Path | None:
    """An output folder: may exist (as a folder) or be creatable; nothing is created here."""
    if path is None:
        return None
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{option} {path}: exists and is not a folder; give a folder")
    parent = p
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(f"{option} {path}: {parent} is not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{option} {path}: folder {parent} is not writable")
    return p


def figure_file(path: str | None, option: str = "--plot") -> Path | None:
    """A figure file: its folder must exist and be writable, the suffix a format matplotlib writes."""
    return output_file(path, option, FIGURE_SUFFIXES, "figure format")


def output_file(path: str | None, option: str, suffixes: tuple[str, ...], what: str = "file type") -> Path | None:
    """An output file: its folder must exist and be writable, its suffix one of ``suffixes``."""
    if path is None:
        return None
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise InputError(f"{option} {path}: unknown {what} {p.suffix or '(none)'!r}; use one of "
                         f"{', '.join(suffixes)}")
    if p.is_dir():
        raise InputError(f"{option} {path}: is a folder; give a file name such as {p / 'figure.png'}")
    folder = p.parent
    if not folder.is_dir():
        raise InputError(f"{option} {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise InputError(f"{option} {path}: not writable")
    return p


def speed(model, value: float, option: str) -> float:
    """A speed (m/s) inside the model's valid range for its parameter V."""
    info = model.params["V"]
    try:
        return info.check(value)
    except ValueError:
        lo = "(" if info.lower_open else "["
        raise InputError(f"{option} {value:g} m/s is outside the valid range of the forward speed V of "
                         f"{model.name}: {lo}{info.lower:g}, {info.upper:g}] m/s") from None


def speed_and_settings(model, given: float | None, pairs: list[str] | None, default: float | None = None):
    """(u, p, V in m/s) from --speed (``given``) and --set; V given both ways is refused rather than silently
    picking one."""
    st = settings(pairs)
    if given is not None and "V" in st:
        raise InputError(f"--set V={st['V']:g} conflicts with --speed {given:g}; give the speed (m/s) once")
    v = st.pop("V") if "V" in st else given if given is not None else default
    if v is None:
        raise InputError("--speed is required (forward speed, m/s)")
    v = speed(model, v, "--speed")
    u, p = model_settings(model, {**st, "V": v})
    return u, p, v


def settings_without_speed(model, pairs: list[str] | None, why: str):
    """(u, p) from --set for a command that chooses the speed itself; --set V is refused with ``why``."""
    st = settings(pairs)
    if "V" in st:
        raise InputError(f"--set V: {why}")
    return model_settings(model, st)


def model_settings(model, pairs: dict[str, float]):
    """(u, p) from ``--set`` values, every error prefixed with ``--set``."""
    try:
        return model.split_settings(pairs)
    except ValueError as e:
        raise InputError(f"--set: {e}") from None
