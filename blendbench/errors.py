"""The one exception type that reaches a researcher as a one-line message."""


class BlendbenchError(Exception):
    """Bad input or a broken file: the message names the value and what is allowed.

    The command-line entry points print it on one line and exit with status 2;
    every other exception is a bug and keeps its traceback.
    """
