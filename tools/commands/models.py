"""`railhunt regenerate-model`, `models`, `parameters`: the models, where each comes from, and what
each takes."""

from __future__ import annotations

import difflib
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from railhunt.solvers import load_model
from railhunt.solvers.runtime.interrupt import ignore_in_worker, stop_pool
from railhunt.solvers.runtime.paths import PACKAGED_MODELS, available_models, model_sources, writable_models_folder
from railhunt.tools import validate as val
from railhunt.tools.commands import shared
from railhunt.tools.validate import InputError


def add_parsers(sub) -> None:
    r = sub.add_parser("regenerate-model", help="derive models from their specs into the models folder")
    r.add_argument("model", nargs="?", help="shipped model to regenerate (default: all shipped specs)")
    r.add_argument("--all", action="store_true", help="regenerate every model")
    r.add_argument("--check", action="store_true",
                   help="exit 1 naming stale or damaged models (sha256 of every file) instead of writing")
    r.add_argument("--options", help="derivation option set overriding the spec's own: thesis or consistent")
    r.add_argument("--spec", action="append", metavar="FILE",
                   help="generate the vehicle described in a spec file (TOML, see docs/spec.md); repeatable")
    r.add_argument("--jobs", type=val.workers, help=f"worker processes, 1-{val.cpu_count()} (default: one per core)")
    r.add_argument("--full", action="store_true",
                   help="with --check: regenerate and compare every byte (slow) instead of the hashes")
    r.add_argument("--models-dir", metavar="DIR",
                   help="folder to write the models to (default: for --spec the user's models folder, "
                        "RAILHUNT_MODELS; for a shipped model the installed folder if writable, else the user's)")
    r.add_argument("--replace", action="store_true",
                   help="with --spec: let a user model take the name of a shipped one (it then wins in every "
                        "command; `railhunt models` shows which)")
    r.set_defaults(func=cmd_regenerate)

    mo = sub.add_parser("models", help="list the available models and where each is loaded from")
    mo.add_argument("--json", action="store_true", help="print JSON")
    mo.set_defaults(func=cmd_models)

    pa = sub.add_parser("parameters", help="list a model's parameters and inputs: unit, default, valid range")
    shared.add_model(pa)
    pa.add_argument("--json", action="store_true", help="print JSON")
    pa.set_defaults(func=cmd_parameters)


def _regenerate_one(model: str, option_name: str | None, check: bool, full: bool, root: str
                    ) -> tuple[str, list[str], list[str], float]:
    """Check or regenerate one model, a shipped spec's name or a spec file (in a worker process); returns
    (model name, stale files, log lines, seconds)."""
    # deferred: the generator (sympy) only when a model is derived or checked
    from railhunt.modelgen.emit import writer as emit
    from railhunt.modelgen.options import option_set

    lines: list[str] = []
    t0 = time.perf_counter()
    spec = emit.resolve(model)
    opts = option_set(option_name) if option_name else None
    if check:
        stale = emit.check(spec, opts, target_root=Path(root), log=lines.append, full=full)
    else:
        emit.regenerate(spec, opts, target_root=Path(root), log=lines.append)
        stale = []
    return spec.name, stale, lines, time.perf_counter() - t0


def cmd_regenerate(args) -> int:

    # deferred: the generator (sympy) only when a model is derived or checked
    from railhunt.modelgen.assembly.spec import SpecError, load_spec, shipped_specs
    from railhunt.modelgen.emit.writer import model_names
    from railhunt.modelgen.options import OPTION_SETS

    known = model_names()
    if args.model and args.model not in known:
        close = difflib.get_close_matches(args.model, known, n=3)
        raise InputError(f"unknown model {args.model!r}; {'did you mean ' + ', '.join(close) + '? ' if close else ''}"
                         f"the generator knows {', '.join(known)} (or give --spec FILE)")
    if args.options is not None and args.options not in OPTION_SETS:
        raise InputError(f"--options {args.options!r}: choose one of {', '.join(sorted(OPTION_SETS))}")
    if args.full and not args.check:
        raise InputError("--full applies only with --check")
    if args.spec and (args.model or args.all):
        raise InputError("--spec FILE names the model itself; give either a model name, --all or --spec")
    for f in args.spec or []:
        try:
            spec = load_spec(f)  # every spec error before anything is derived or written
        except SpecError as e:
            raise InputError(f"--spec {e}") from None
        shipped = shipped_specs().get(spec.name)
        if shipped is not None and shipped.resolve() != Path(f).resolve() and not (args.replace or args.check):
            raise InputError(f"--spec {f}: name = {spec.name!r} is a shipped model's; a user model of that name would "
                             f"take its place in every command: rename it, or give --replace to shadow it on purpose")
    if args.replace and not args.spec:
        raise InputError("--replace applies only with --spec FILE")
    models = list(args.spec) if args.spec else (known if args.all or not args.model else [args.model])
    if args.models_dir:
        root = val.out_folder(args.models_dir, "--models-dir")
    elif args.spec:  # a user's spec goes to the user's models folder, never into the installed package
        root = writable_models_folder(user_spec=True)
    else:
        root = PACKAGED_MODELS if args.check else writable_models_folder()
    if not args.check:
        try:
            root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"--models-dir {root}: cannot be created ({e.strerror})") from None
        if not os.access(root, os.W_OK):
            raise InputError(f"models folder {root} is not writable; give --models-dir DIR (a writable folder)")
    # each spec names its option set; --options overrides it
    jobs = [(m, args.options, args.check, args.full, str(root)) for m in models]
    n_proc = max(1, min(len(jobs), args.jobs or val.cpu_count()))
    print(f"{'checking' if args.check else 'regenerating'} {', '.join(models)} in {root} ({n_proc} process(es)) ...")
    if n_proc == 1:
        results = [_regenerate_one(*j) for j in jobs]
    else:  # derivation is CPU-bound sympy work: one process per model
        ex = ProcessPoolExecutor(n_proc, initializer=ignore_in_worker, initargs=(os.getpid(),))
        try:
            results = list(ex.map(_regenerate_one, *zip(*jobs, strict=True)))
        except KeyboardInterrupt:
            stop_pool(ex)
            raise
        ex.shutdown()
    stale_models = []
    for m, stale, lines, dt in results:
        for line in lines:
            print(f"  [{m}] {line.strip()}")
        if args.check and stale:
            stale_models.append(m)
            print(f"STALE: {root / m} differs from its source in {', '.join(stale)}; "
                  f"run `railhunt regenerate-model {m}`")
        elif args.check:
            print(f"  {m} is up to date ({dt:.1f} s)")
        else:
            print(f"  {m} done in {dt:.1f} s -> {root / m}")
    if stale_models:
        print(f"stale models: {', '.join(stale_models)}", file=sys.stderr)
        return 1
    return 0


def cmd_models(args) -> int:

    rows = []
    for name in available_models():
        folder, *shadowed = model_sources(name)
        man = json.loads((folder / "manifest.json").read_text())
        structure = man.get("structure", {})
        rows.append({"name": name, "model": name, "spec": man.get("spec"), "description": man["description"],
                     "states": len(man["states"]), "inputs": len(man["inputs"]),
                     "wheelsets": len(structure.get("wheelsets", [])), "folder": str(folder),
                     "shadows": [str(f) for f in shadowed],
                     "parameters": [{k: q[k] for k in ("name", "meaning", "unit", "default", "lower", "upper",
                                                       "lower_open")} for q in man["parameters"]]})
    if args.json:
        print(json.dumps(rows, indent=1))
        return 0
    for r in rows:
        print(f"  {r['name']:20s} {r['states']:3d} states, {r['wheelsets']} wheelset(s), {len(r['parameters'])} "
              f"parameters  {r['description']}")
        print(f"  {'':20s} {r['folder']}")
        for f in r["shadows"]:
            print(f"  {'':20s} (wins over {f})")
    print("  (railhunt parameters --model NAME lists a model's parameters with units and ranges)")
    return 0


def cmd_parameters(args) -> int:
    m = load_model(args.model)
    if args.json:
        print(json.dumps({"model": m.name, "parameters": m.manifest["parameters"], "inputs": m.manifest["inputs"]},
                         indent=1))
        return 0
    print(f"{m.name}: parameters (set with --set NAME=VALUE, SI units)")
    print(f"  {'name':10s} {'unit':8s} {'default':>12s}  {'valid range':24s} meaning")
    for q in m.manifest["parameters"]:
        rng = f"{'(' if q['lower_open'] else '['}{q['lower']:g}, {q['upper']:g}]"
        print(f"  {q['name']:10s} {q['unit']:8s} {q['default']:12.6g}  {rng:24s} {q['meaning']}")
    print(f"{m.name}: inputs (also --set NAME=VALUE; per wheelset where numbered)")
    for q in m.manifest["inputs"]:
        lo, hi = m.structure.input_range(q["index"])
        print(f"  {q['name']:10s} {q['unit']:8s} {q['default']:12.6g}  {f'[{lo:g}, {hi:g}]':24s} {q['description']}")
    return 0
