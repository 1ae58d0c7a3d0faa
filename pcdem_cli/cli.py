"""The `pcdem` command line: a thin typer app.

Each command lives in its own module under ``pcdem_cli/commands/`` and exposes
``register(app)``; this file only discovers them, so adding a command never edits it.
User mistakes (bad configs, bad data files) raise ``UserError`` and end with exit code 2 and
one line per problem on stderr, never a traceback.
"""

import importlib
import pkgutil
import sys

import typer

from . import commands, jit
from .errors import UserError

app = typer.Typer(
    name="pcdem",
    help="DEM simulation of the fresh-state compaction of pervious concrete.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _register_commands() -> None:
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(app)


_register_commands()


def main() -> None:
    jit.prepare()  # before any compiled kernel runs: stale cache cleared, threading layer chosen
    try:
        app()
    except UserError as err:
        for line in err.lines:
            typer.echo(line, err=True)
        sys.exit(2)
