"""A result of the library as its JSON report says it, with the report's
text forms beside it."""

import json

from ._record import Record


class Report(Record):
    """A Record of the library's one-line JSON report (the fields the
    command-line tools print with ``--format json``), which also gives the
    report itself: ``to_json()`` and, as ``str()``, ``to_text()``."""

    __slots__ = ("_json", "_text")

    def __init__(self, json_text, text):
        """``text``: a function of no arguments that returns the text report
        (made only when asked for)."""
        super().__init__(json.loads(json_text))
        object.__setattr__(self, "_json", json_text)
        object.__setattr__(self, "_text", text)

    def to_json(self):
        """The JSON report, one line without a line break: what the command-line
        tool prints with ``--format json`` for the same part and options, minus
        its final newline."""
        return self._json

    def to_text(self):
        """The readable report the command-line tool prints by default."""
        return self._text()

    def __str__(self):
        return self.to_text()

    def __reduce__(self):
        # The library's objects behind a design do not pickle; its fields do.
        raise TypeError(f"cannot pickle a {type(self).__name__}; pickle its to_dict() or to_json() instead")
