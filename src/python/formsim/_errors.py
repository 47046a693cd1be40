"""formsim's exceptions. The C++ core raises them with the fields of its own errors."""


class ConfigError(ValueError):
    """Bad input: a scenario file, a ``set=`` override or a value in one.

    ``str(error)`` is the message ``formsim`` prints before exiting with code 2. Attributes:

    - ``file``: the scenario file, ``"--set"`` for an override, ``""`` when unknown;
    - ``line``: 1-based line in ``file``, 0 when unknown;
    - ``key``: the dotted key, e.g. ``"robots.follower.controller.speed"``, or ``""``;
    - ``message``: the problem alone, without file, line and key.
    """

    def __init__(self, text, file="", line=0, key="", message=None):
        super().__init__(text)
        self.file = file
        self.line = line
        self.key = key
        self.message = text if message is None else message
