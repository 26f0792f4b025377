"""Exception types of exurotor.

Every error raised for bad input or numerical trouble is one of these, so that a script (or the
command line) can tell a user mistake from a bug.
"""

__all__ = ["ExurotorError", "InputError", "ModelFileError", "ConvergenceError", "NumericalError"]


class ExurotorError(Exception):
    """Base class of all exurotor errors."""


class InputError(ExurotorError, ValueError):
    """An argument is outside its allowed range or of the wrong kind.

    The message names the argument, the value and the allowed range.
    """


class ModelFileError(InputError):
    """A model file is missing, unreadable, or has a missing or out-of-range key.

    Attributes:
        path: the file.
        key: the dotted key (e.g. ``shaft[2].outerDiameter``), or '' for the whole file.
    """

    def __init__(self, path, key, message):
        self.path = str(path)
        self.key = key
        where = f"{self.path}: {key}" if key else self.path
        # "key = value: ..." reads better than "key: = value: ..."
        sep = " " if key and message.startswith("=") else ": "
        super().__init__(where + sep + message)


class ConvergenceError(ExurotorError, RuntimeError):
    """An iterative solver did not converge.

    Attributes:
        history: residual norms per iteration (list of float), as far as they were computed.
    """

    def __init__(self, message, history=()):
        self.history = list(history)
        if self.history:
            shown = ", ".join(f"{r:.3e}" for r in self.history[-8:])
            message = f"{message} (residual history, last {min(8, len(self.history))}: {shown})"
        super().__init__(message)


class NumericalError(ExurotorError, RuntimeError):
    """A computation produced NaN/inf or an unstable result (e.g. an explicit solver blew up)."""
