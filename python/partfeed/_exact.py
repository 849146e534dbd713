"""Exact coordinates: Python numbers to the exact text the library parses,
and the library's exact text back to ``fractions.Fraction``. Nothing passes
through rounding: a float is a binary rational and is taken at its exact
value (``0.1`` is 3602879701896397/36028797018963968, not 1/10; write
``"0.1"`` or ``Fraction(1, 10)`` for a tenth)."""

import numbers
import operator
from fractions import Fraction

from . import _partfeed
from .errors import InvalidPart, LimitExceeded


def rational_text(value, where):
    """The exact value of a coordinate as text for ``partfeed::parse_rational``.

    ``value`` is an int, a ``fractions.Fraction`` (any ``numbers.Rational``),
    a float or ``decimal.Decimal`` (its exact value), or a str, which is
    passed on to be read exactly ("0.1", "3/8", "2.5e-3"). ``where`` names the
    coordinate in messages, e.g. "vertices[3][1]".
    """
    if isinstance(value, bool):
        raise TypeError(f"{where}: expected a number, got a bool")
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Rational):
        numerator, denominator = value.numerator, value.denominator
    elif hasattr(value, "as_integer_ratio"):
        try:
            numerator, denominator = value.as_integer_ratio()
        except (ValueError, OverflowError):  # nan and the infinities
            raise InvalidPart(f"{where}: {value!r} is not a finite number") from None
    elif hasattr(value, "__index__"):
        numerator, denominator = operator.index(value), 1
    else:
        raise TypeError(f"{where}: expected an int, Fraction, float or numeric str, got {type(value).__name__}")
    # Python's int-to-text conversion has its own digit limit, far above the
    # library's; checking the library's first gives its error, not Python's.
    bits = abs(numerator).bit_length() + denominator.bit_length()
    if bits > _partfeed.max_coordinate_bits:
        raise LimitExceeded(f"{where}: number needs {bits} bits (numerator plus denominator), "
                            f"more than the limit of {_partfeed.max_coordinate_bits}")
    return str(numerator) if denominator == 1 else f"{numerator}/{denominator}"


def point_text(point, where):
    """An (x, y) pair as a pair of exact texts (see rational_text)."""
    if isinstance(point, (str, bytes)) or not hasattr(point, "__len__"):
        raise TypeError(f"{where}: expected a pair (x, y), got {type(point).__name__}")
    if len(point) != 2:
        raise TypeError(f"{where}: expected a pair (x, y), got {len(point)} values")
    x, y = point
    return rational_text(x, f"{where}[0]"), rational_text(y, f"{where}[1]")


def fraction(text):
    """The library's exact text ("p/q" or "p") as a Fraction."""
    return Fraction(text)


def fraction_point(text_pair):
    return fraction(text_pair[0]), fraction(text_pair[1])

