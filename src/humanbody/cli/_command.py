"""A command of the command line, declared in one place: its name and help, its arguments, the
bounds it checks and the outputs it writes before any work, and the function that runs it."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import dataclass
from typing import NoReturn

from humanbody.cli import _args, _output


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line and exit with status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


@dataclass(frozen=True, kw_only=True)
class Command:
    """One ``humanbody NAME``.

    ``arguments`` adds its options to its parser (none without); ``bounds`` refuses, before
    any work, what would not fit in memory or never end; ``file_outputs`` are the (attribute,
    flag) pairs of the files it writes, checked before any work; with ``folder_output`` it
    writes one folder, -o OUTDIR (and --overwrite, added after its own options), into a fresh
    folder that is swapped in at the end. ``run`` returns the exit status.
    """

    name: str
    help: str
    run: Callable[[argparse.Namespace], int]
    arguments: Callable[[argparse.ArgumentParser], None] | None = None
    bounds: Callable[[argparse.Namespace], None] | None = None
    file_outputs: tuple[tuple[str, str], ...] = ()
    folder_output: bool = False

    def add_to(self, subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
        """Its parser, among ``humanbody``'s subcommands."""
        p = subparsers.add_parser(self.name, help=self.help)
        if self.arguments is not None:
            self.arguments(p)
        if self.folder_output:
            _args.add_folder_output(p)

    def __call__(self, args: argparse.Namespace) -> int:
        """Check the inputs' bounds and the outputs before any work, then run the command."""
        from humanbody.files import check_output_dir, check_output_file, output_dir

        if self.bounds is not None:
            self.bounds(args)
        for attr, flag in self.file_outputs:
            if getattr(args, attr, None) is not None:
                check_output_file(getattr(args, attr), flag=flag, inputs=_output.inputs(args))
        if not self.folder_output:
            return int(self.run(args))
        check_output_dir(args.output, overwrite=args.overwrite, inputs=_output.inputs(args))
        final = args.output
        with output_dir(final, overwrite=args.overwrite, command=self.name) as tmp:
            args.output, args.final_output = tmp, final
            return int(self.run(args))
