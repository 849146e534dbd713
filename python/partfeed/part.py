"""partfeed.Part: a part given by its outline and center of mass, checked and
exact, with its push function ready for designs."""

import functools
import os
import warnings

from . import _partfeed
from ._exact import fraction, fraction_point, point_text
from ._report import Report
from .errors import PartFileWarning

DEFAULT_SYMMETRY_TOLERANCE_DEGREES = 0.01


def _computed_once(function):
    """A read-only property computed on first use: converting a large outline
    to Fractions takes time, and functools.cached_property would let the
    value be assigned."""
    cache_key = "_" + function.__name__

    @functools.wraps(function)
    def get(self):
        try:
            return self.__dict__[cache_key]
        except KeyError:
            value = self.__dict__[cache_key] = function(self)
            return value

    return property(get)


class PartAnalysis(Report):
    """The part analysis, with the fields of ``fence_design PART --analyze
    --format json``: ``part``, ``hull``, ``stable_orientations`` (each with
    ``index``, ``contact_normal_deg``, ``contact_normal_exact``, ``basin_deg``,
    ``probability``, ...), ``symmetry_order`` and so on. ``str()`` is the
    ``--analyze`` text."""

    __slots__ = ()


class Part:
    """A simple polygon and its center of mass, exact.

    Each coordinate may be an int; a Fraction (any numbers.Rational); a str
    of exact decimal or fraction text (``"0.1"``, ``"2.5e-3"``, ``"3/8"``),
    read as the part files' strings are, so ``"0.1"`` is exactly 1/10; or a
    float or decimal.Decimal, taken at its exact value. A float is a binary
    rational: ``0.1`` is 3602879701896397/36028797018963968, so write
    ``"0.1"`` or ``Fraction(1, 10)`` for a tenth. Nothing is ever rounded.

    ``Part(vertices, center_of_mass=None, *, name="part",
    symmetry_tolerance_degrees=0.01)`` builds a part from its outline, a
    sequence of (x, y) pairs in either orientation without repeating the
    first, and its center of mass (default: the exact area centroid).
    Repeated vertices and vertices where the outline goes straight on are
    removed. Raises ``InvalidPart`` (naming 0-based input vertex indices) for
    fewer than three distinct vertices, zero area, an outline that crosses or
    touches itself, a center of mass not strictly inside the convex hull, or a
    coordinate that is not finite; ``ParseError`` for a str that is not an
    exact number; ``LimitExceeded`` beyond the limits of docs/FORMATS.md;
    ``TypeError`` for what is not a pair or a number.

    ``symmetry_tolerance_degrees`` (in [0, 1)): orientations whose push
    function agrees to within this many degrees count as symmetric, as the
    tools' ``--symmetry-tolerance``; it belongs to the part because its push
    function, which all designs use, is computed once, here.

    A Part is immutable and may be shared between threads; designs of
    different parts run in parallel (the GIL is released while they run).
    """

    def __init__(self, vertices, center_of_mass=None, *, name="part",
                 symmetry_tolerance_degrees=DEFAULT_SYMMETRY_TOLERANCE_DEGREES):
        outline = [point_text(p, f"vertices[{i}]") for i, p in enumerate(vertices)]
        center = None if center_of_mass is None else point_text(center_of_mass, "center_of_mass")
        if not isinstance(name, str):
            raise TypeError(f"name: expected a str, got {type(name).__name__}")
        self._core = _partfeed.Part.from_outline(outline, center, name, symmetry_tolerance_degrees)

    @classmethod
    def from_file(cls, path, *, symmetry_tolerance_degrees=DEFAULT_SYMMETRY_TOLERANCE_DEGREES):
        """The part in a file, JSON or WKT ``POLYGON`` (docs/FORMATS.md), read
        as the command-line tools read it. Messages start with the path.
        Raises ``ParseError`` (also for a missing file), ``InvalidPart`` or
        ``LimitExceeded``. The file's warnings (such as unknown keys) are in
        ``warnings`` and issued as ``PartFileWarning``."""
        return cls._from_core(_partfeed.Part.from_file(os.fspath(path), symmetry_tolerance_degrees))

    @classmethod
    def from_text(cls, text, source="part", *, symmetry_tolerance_degrees=DEFAULT_SYMMETRY_TOLERANCE_DEGREES):
        """The part described by ``text``, the contents of a part file: WKT
        when it starts with ``POLYGON``, JSON otherwise. ``source`` names it in
        messages and, without extension, is the default name (as a file name
        is). Raises as ``from_file``."""
        return cls._from_core(_partfeed.Part.from_text(text, source, symmetry_tolerance_degrees))

    @classmethod
    def _from_core(cls, core):
        part = cls.__new__(cls)
        part._core = core
        for message in core.warnings:
            warnings.warn(message, PartFileWarning, stacklevel=3)
        return part

    @property
    def name(self):
        """The name used in reports and drawings: the ``name`` argument, or a
        file's "name" key, else the file's stem."""
        return self._core.name

    @property
    def units(self):
        """The length units of a part file's "units" key (default "mm"); lengths are reported in them."""
        return self._core.units

    @property
    def warnings(self):
        """The file's warnings, each prefixed with its path or source (empty for a Part built from vertices)."""
        return tuple(self._core.warnings)

    @_computed_once
    def vertices(self):
        """The cleaned outline, counter-clockwise: a tuple of (Fraction, Fraction)."""
        return tuple(fraction_point(p) for p in self._core.vertices)

    @_computed_once
    def input_indices(self):
        """For each of ``vertices``, its 0-based index in the input outline."""
        return tuple(self._core.input_indices)

    @_computed_once
    def center_of_mass(self):
        """The center of mass given, else the area centroid: (Fraction, Fraction)."""
        return fraction_point(self._core.center_of_mass)

    @property
    def center_of_mass_given(self):
        """True when the center of mass was given rather than the area centroid."""
        return self._core.center_of_mass_given

    @_computed_once
    def area(self):
        """The exact area of the outline, a Fraction."""
        return fraction(self._core.area)

    @_computed_once
    def area_centroid(self):
        """The exact area centroid of the outline: (Fraction, Fraction)."""
        return fraction_point(self._core.area_centroid)

    @_computed_once
    def hull(self):
        """The strictly convex hull, counter-clockwise from its lowest point: a tuple of (Fraction, Fraction)."""
        return tuple(fraction_point(p) for p in self._core.hull)

    @property
    def input_was_clockwise(self):
        return self._core.input_was_clockwise

    @property
    def removed_vertex_count(self):
        """How many input vertices the cleaning removed (repeats, straight-on vertices)."""
        return self._core.removed_vertex_count

    @property
    def diameter(self):
        """The largest distance between two vertices, a float (for drawing and defaults)."""
        return self._core.diameter

    @property
    def symmetry_tolerance_degrees(self):
        return self._core.symmetry_tolerance_degrees

    def analysis(self):
        """The part analysis (hull, stable orientations, symmetry) as a
        ``PartAnalysis``: the fields of ``fence_design PART --analyze --format json``."""
        return PartAnalysis(self._core.analysis_json(), self._core.analysis_text)

    def __repr__(self):
        return f"<partfeed.Part {self.name!r}: {len(self._core.vertices)} vertices>"
