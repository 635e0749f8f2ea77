"""`railhunt` command line: the parser and the one place failures become messages; each command lives in
``tools/commands/`` with its own parser and handler.

Every bad input is one line on stderr naming the option, its unit and what is allowed, with exit status 2,
before anything is computed or written.  An interrupt (Ctrl-C, SIGTERM) exits with status 130 after keeping
finished work; any other failure is one line with status 1, and ``--debug`` shows its traceback.
"""

from __future__ import annotations

import argparse
import sys
import warnings

from railhunt.solvers.dynamics.stability import EquilibriumError
from railhunt.solvers.runtime.interrupt import install_handlers
from railhunt.solvers.runtime.model import ModelError
from railhunt.solvers.runtime.paths import available_models
from railhunt.solvers.studies.store import StudyInterrupted
from railhunt.tools.commands import bifurcation, critical, demo, models, profile, schedule, simulate, study, track
from railhunt.tools.validate import InputError

#: the commands in the order ``railhunt --help`` lists them; each module adds its parsers
COMMANDS = (models, demo, critical, simulate, study, bifurcation, schedule, profile, track)


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error (argparse itself prints the usage block before its message)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="railhunt", description="Lateral stability (hunting) of railway vehicles. "
                                             f"Models: {', '.join(available_models())}.")
    ap.add_argument("--debug", action="store_true", help="show the Python traceback of a failure")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for command in COMMANDS:
        command.add_parsers(sub)
    return ap


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"warning: {_one_line(message)}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:  # --help, or a bad option (already reported on one line)
        return int(e.code or 0)
    if not args.debug:
        warnings.showwarning = _show_warning
    install_handlers()
    try:
        return args.func(args)
    except KeyboardInterrupt as e:
        what = str(e) if isinstance(e, StudyInterrupted) else "interrupted; nothing half-written is kept"
        print(f"railhunt {args.command}: {what}", file=sys.stderr)
        return 130
    except (InputError, ModelError) as e:
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except ValueError as e:
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except EquilibriumError as e:  # the model itself (its spec), not a numerical accident: no traceback hint
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - the command line never shows a traceback unless asked
        if args.debug:
            raise
        print(f"railhunt {args.command}: failed: {type(e).__name__}: {_one_line(e)} (rerun with --debug for the "
              f"traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
