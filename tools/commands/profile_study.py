"""Studies over a model's wheel/rail profile pair (``[profile_grid]`` in a study file).

A profile pair is baked into a generated model (its contact tables), so each combination of the grid's profile
settings is a model of its own: the study's model spec extended with those settings (``profile = {...}``),
generated once into ``<out>/models`` (a rerun finds it up to date), then the study's ordinary cases run on each
variant into ``<out>/<variant>/``.  The merged ``results.csv`` has one column per profile setting.

    model = "wheelset_s1002"
    method = "linear"
    [profile_grid]
    inclination = ["1:40", "1:30", "1:20"]
    gauge = [1.432, 1.435, 1.440]       # m
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import json
import os
import sys
import tempfile
from pathlib import Path

from railhunt.solvers.studies.runner import run_study
from railhunt.solvers.studies.schema import study_from_data
from railhunt.solvers.wheelrail.profile_io import tomllib
from railhunt.tools import validate as val
from railhunt.tools.output import atomic_text
from railhunt.tools.validate import InputError


def has_profile_grid(path: str) -> bool:
    p = Path(path)
    if p.suffix != ".toml" or not p.is_file():
        return False

    try:
        return "profile_grid" in tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError:
        return False


def _variants(data: dict, origin: str) -> tuple[str, list[dict]]:
    # deferred: the generator (sympy) only when a model is derived or checked
    from railhunt.modelgen.assembly.spec import shipped_specs
    from railhunt.modelgen.tabulated.tables import KEYS

    grid = data.pop("profile_grid")
    model = data.get("model")
    if model not in shipped_specs():
        raise InputError(f"{origin}: model: a profile study extends a shipped spec with a profile table "
                         f"(e.g. wheelset_s1002), not {model!r}")
    if not isinstance(grid, dict) or not grid:
        raise InputError(f"{origin}: [profile_grid] must be a table of lists of profile settings")
    for k, v in grid.items():
        if k not in KEYS or k == "closed_form":
            raise InputError(f"{origin}: profile_grid.{k}: unknown profile setting (known: "
                             f"{', '.join(k for k in KEYS if k != 'closed_form')})")
        if not isinstance(v, list) or not v:
            raise InputError(f"{origin}: profile_grid.{k} must be a non-empty list")
    keys = list(grid)
    return model, [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(grid[k] for k in keys))]


def _spec_text(model: str, name: str, settings: dict) -> str:
    items = ", ".join(f"{k} = {json.dumps(v)}" for k, v in settings.items())
    return f'extends = "{model}"\nname = "{name}"\nprofile = {{ {items} }}\n'


def run_profile_study(args) -> int:
    """`railhunt study FILE` for a study file with a ``[profile_grid]``."""
    # deferred: the generator (sympy) only when a model is derived or checked
    from railhunt.modelgen.assembly.spec import SpecError, load_spec
    from railhunt.modelgen.emit import writer as emit

    origin = args.study
    data = tomllib.loads(Path(origin).read_text())
    model, variants = _variants(data, origin)
    name = data.get("name", Path(origin).stem)
    out = val.out_folder(args.out or f"out/{name}")
    models = out / "models"

    specs = []
    with tempfile.TemporaryDirectory() as td:  # every variant checked before anything is written
        for s in variants:
            tag = hashlib.sha256(json.dumps(s, sort_keys=True).encode()).hexdigest()[:8]
            vname = f"{model}_{tag}"
            probe = Path(td) / f"{vname}.toml"
            probe.write_text(_spec_text(model, vname, s))
            try:
                load_spec(probe)
            except SpecError as e:
                raise InputError(f"{origin}: profile_grid {s}: {e}") from None
            specs.append((vname, out / "specs" / f"{vname}.toml", s))
    for vname, f, s in specs:
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(_spec_text(model, vname, s))
    models.mkdir(parents=True, exist_ok=True)
    for k, (vname, f, _s) in enumerate(specs):
        stale = emit.check(str(f), None, target_root=models, log=lambda _: None) if (models / vname).is_dir() \
            else ["missing"]
        if stale:
            print(f"  generating profile variant {k + 1}/{len(specs)}: {vname} ({_s})", file=sys.stderr)
            emit.regenerate(str(f), None, target_root=models, log=lambda _: None)
    os.environ["RAILHUNT_MODELS"] = str(models)

    merged, keys = [], list(variants[0])
    for vname, _f, s in specs:
        sub = dict(data, model=vname, name=f"{name}-{vname}")
        if "grid" not in sub and "cases" not in sub:
            sub["cases"] = [{}]  # the model's own settings
        st = study_from_data(sub, origin, sub["name"], method=args.method)
        rows = run_study(st, out / vname, workers=args.workers, method=args.method)
        for r in rows:
            merged.append({**{f"profile_{k}": v for k, v in s.items()}, "model": vname, **r})
    _write(out / "results.csv", merged)
    for r in merged:
        vc = r.get("critical_speed_mps")
        settings = ", ".join(f"{k}={r['profile_' + k]}" for k in keys)
        print(f"  {settings}: "
              f"{'-' if vc is None else f'{vc:.2f}'} m/s ({r.get('method')})  [{r['model']}]")
    print(f"{name}: {len(merged)} cases on {len(specs)} profile variants -> {out / 'results.csv'}")
    return 1 if any(r.get("error") for r in merged) else 0


def _write(path: Path, rows: list[dict]) -> None:
    cols = list(dict.fromkeys(k for r in rows for k in r))
    with atomic_text(path) as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: (json.dumps(v) if isinstance(v, (list, dict)) else v) for k, v in r.items()})
