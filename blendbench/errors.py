"""The one exception type that reaches a researcher as a one-line message."""

from __future__ import annotations

import functools
import sys


class BlendbenchError(Exception):
    """Bad input or a broken file: the message names the value and what is allowed.

    The command-line entry points print it on one line and exit with status 2;
    every other exception is a bug and keeps its traceback.
    """


INTERRUPTED = 130  # the shell's status for a command ended by Ctrl-C (128 + SIGINT)


def one_line_errors(prog: str, interrupted: str = "stopped before it finished"):
    """Decorate an entry point: a BlendbenchError becomes `<prog>: error: ...` on stderr and exit status 2.

    Ctrl-C becomes `<prog>: interrupted (Ctrl-C): <interrupted>` and exit status 130.
    """

    def decorate(task):
        @functools.wraps(task)
        def wrapped(*args, **kwargs):
            try:
                return task(*args, **kwargs)
            except BlendbenchError as err:
                print(f"{prog}: error: {err}", file=sys.stderr)
                sys.exit(2)
            except KeyboardInterrupt:
                print(f"\n{prog}: interrupted (Ctrl-C): {interrupted}", file=sys.stderr)
                sys.exit(INTERRUPTED)

        return wrapped

    return decorate
