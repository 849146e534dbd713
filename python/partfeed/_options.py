"""Checks of the whole-number options that the library holds in unsigned
types, so that a bad value is an InvalidOption naming the option rather than
a conversion error."""

import operator

from .errors import InvalidOption


# The smallest of the C++ types these options are held in (int).
_largest_whole_number = 2**31 - 1


def whole_number(value, name, minimum, maximum=_largest_whole_number):
    """``value`` as an int in [``minimum``, ``maximum``]; ``TypeError`` for
    what is not an integer (a bool included), ``InvalidOption`` outside."""
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"{name}: expected an int, got {type(value).__name__}")
    value = operator.index(value)
    if value < minimum:
        raise InvalidOption(f"{name} must be at least {minimum}, not {value}")
    if value > maximum:
        raise InvalidOption(f"{name} must be at most {maximum}, not {value}")
    return value
