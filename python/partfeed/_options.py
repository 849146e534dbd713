"""Checks of the whole-number options that the library holds in unsigned
types, so that a bad value is an InvalidOption naming the option rather than
a conversion error."""

import operator

from .errors import InvalidOption


def whole_number(value, name, minimum):
    """``value`` as an int of at least ``minimum``; ``TypeError`` for what is
    not an integer (a bool included), ``InvalidOption`` below the minimum."""
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"{name}: expected an int, got {type(value).__name__}")
    value = operator.index(value)
    if value < minimum:
        raise InvalidOption(f"{name} must be at least {minimum}, not {value}")
    return value
