"""partfeed's exceptions: one per kind of failure, as in the C++ library's
``partfeed/errors.h``, each carrying the library's message (which names the
file, the JSON path, the vertex, edge or option at fault).

"No design exists" is not an error: ``design_fences`` and
``design_guillotine_trap`` return a result whose ``status`` says so.
Wrong Python types (a string where a number is expected, an unknown keyword
argument) raise ``TypeError`` as usual.
"""

__all__ = ["Error", "ParseError", "InvalidPart", "InvalidOption", "LimitExceeded", "PartFileWarning"]


class Error(Exception):
    """Base class of every error partfeed raises (``partfeed::Error``)."""


class ParseError(Error):
    """A part file or text could not be read: missing, unreadable, malformed,
    or a coordinate that is not an exact number (``partfeed::Parse_error``).
    The message names the file (or source) and, where known, the JSON path or
    WKT position."""


class InvalidPart(Error):
    """The outline or the center of mass cannot describe a part:
    self-intersection, zero area, center of mass not strictly inside the hull,
    a coordinate that is not finite (``partfeed::Invalid_part``). The message
    names the offending vertices or edges by their 0-based input index."""


class InvalidOption(Error):
    """An option value is out of range or contradicts another option
    (``partfeed::Invalid_option``); also raised by ``svg()`` for a result that
    has nothing to draw."""


class LimitExceeded(Error):
    """The input is valid but exceeds a documented limit: vertex count,
    coordinate size, search depth, a trap part's proportions
    (``partfeed::Limit_exceeded``)."""


class PartFileWarning(UserWarning):
    """Something in a part file that is not an error but may be a mistake,
    such as an unknown key (a typo of "center_of_mass"). Also listed in
    ``Part.warnings``."""
