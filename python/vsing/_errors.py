"""The exception vsing raises for bad input read through a scenario parser (kept apart from the compiled
module so that the module can raise it)."""


class InputError(ValueError):
    """Bad input in a scenario (file or dict) or a section mapping (e.g. a controller dict).

    ``str(e)`` is the CLI's message, ``FILE:LINE: column 'FIELD': MESSAGE``. Attributes:
    ``message`` (what was expected), ``field`` (dotted path such as ``"servo.experiments[0].controller.visual.gain"``,
    or None), ``line`` (1-based line in the file, None for a dict), ``file`` (None for a dict).
    """

    def __init__(self, text, message=None, field=None, line=None, file=None):
        super().__init__(text)
        self.message = message if message is not None else text
        self.field = field
        self.line = line
        self.file = file
