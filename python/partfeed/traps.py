"""Guillotine traps on a vibratory-bowl track (MODEL.md section 4):
design_guillotine_trap and its result, TrapDesign."""

from . import _partfeed
from ._atomic_file import write_text_atomically
from ._options import whole_number
from ._report import Report
from .part import Part


class TrapDesign(Report):
    """A guillotine trap, or the finding that none exists (``status`` is
    ``"designed"`` or ``"no_trap"``; no trap is a result, not an error).

    Its fields are those of ``guillotine_trap PART --format json``, as
    attributes and items (nested objects are read-only Records, lists are
    tuples): ``part``, ``status``, ``preferred``, ``stable_orientations``
    (each with ``index``, ``contact_normal_deg``, ``alpha_deg``,
    ``probability``, ``safe_width``, ``passes``, ``physically_carried``),
    ``trap`` (``phi_deg``, ``width``, ``phi_range_deg``, ``width_range``,
    ``phi_tolerance_deg``, ``width_tolerance``, ``opening_length``; None
    without a trap), ``verified``, ``physical_disagreements``, and without a
    trap ``reason`` ("parallel_stable_edges", "no_separating_shift",
    "single_orientation"), ``message`` and ``parallel_to`` or
    ``best_phi_deg`` and ``best_shortfall``. Track frame: parts travel toward
    +x, the wall is y = 0, angles counter-clockwise from +x, widths in the
    part's units.
    """

    __slots__ = ("_core",)

    def __init__(self, core):
        super().__init__(core.json(), core.text)
        object.__setattr__(self, "_core", core)

    def svg(self):
        """The track with the cut and the part in each stable orientation, and
        F_safe with the orientations marked, as an SVG document (str), as
        ``guillotine_trap --svg`` draws it. Raises ``InvalidOption`` when
        there is no trap."""
        return self._core.svg()

    def write_svg(self, path):
        """Writes ``svg()`` to ``path`` (whole or not at all) and returns it as a ``pathlib.Path``."""
        return write_text_atomically(path, self.svg())


def design_guillotine_trap(part, *, orientation=None, gap_only=False, min_trap_angle_degrees=10.0):
    """A guillotine trap T(phi, g) that lets ``part`` through in one stable
    orientation and drops it in every other, as a ``TrapDesign``, with the
    ranges of phi and g over which it still does; checked by the library's
    independent brute-force sweep before it is returned.

    The keyword arguments are the fields of ``partfeed::Trap_options`` and the
    options of ``guillotine_trap``:

    - ``orientation``: the 1-based stable orientation to feed (see
      ``Part.analysis()``); None: the most probable one that a trap can feed;
    - ``gap_only``: phi = 90 degrees only, a gap trap (``--gap``);
    - ``min_trap_angle_degrees``: keep phi within [value, 180 - value], value
      in [0, 90) (0: any angle in (0, 180)).

    With the same options, ``to_json()`` is what ``guillotine_trap PART
    --format json`` prints. Raises ``InvalidOption`` for out-of-range values
    (the library's message names the option, e.g. "orientation 7: ..."),
    ``LimitExceeded`` for a part more than 10^6 times as long as it is wide
    (or reaching beyond 1e150 or within 1e-140 from its center of mass),
    ``TypeError`` for an unknown keyword. The
    GIL is released while the design runs.
    """
    if not isinstance(part, Part):
        raise TypeError(f"part: expected a partfeed.Part, got {type(part).__name__}")
    # The library reads 0 as "choose"; in Python that is None, and 0 is an error.
    orientation = 0 if orientation is None else whole_number(orientation, "orientation", 1)
    core = _partfeed.design_guillotine_trap(part._core, orientation=orientation, gap_only=gap_only,
                                            min_trap_angle_degrees=min_trap_angle_degrees)
    return TrapDesign(core)
