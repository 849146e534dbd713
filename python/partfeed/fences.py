"""Fence designs on a conveyor belt (MODEL.md section 3): design_fences and
its result, FenceDesign."""

from . import _partfeed
from ._atomic_file import write_text_atomically
from ._options import whole_number
from ._report import Report
from .part import Part


class FenceDesign(Report):
    """A fence design, or the finding that none exists (``status`` is
    ``"designed"`` or ``"no_design"``; no design is a result, not an error).

    Its fields are those of ``fence_design PART --format json``, as
    attributes and items (nested objects are read-only Records, lists are
    tuples): ``part``, ``status``, ``fences`` (each with ``index``,
    ``push_direction_deg``, ``wall``, ``fence_angle_deg``, ``tolerance_deg``,
    ``admissible_push_direction_deg``, ``push_direction_exact``,
    ``resting_orientations``, ``tail_margin_deg``), ``final`` (None without a
    design), ``smallest_margin_deg``, ``verified``, ``verification``,
    ``reason`` (without a design), ``stable_orientation_count``,
    ``noise`` (when simulated), ... Belt frame: parts travel toward +y, angles
    counter-clockwise from +x, fence angle f = psi - 270.
    """

    __slots__ = ("_core",)

    def __init__(self, core):
        super().__init__(core.json(), core.text)
        object.__setattr__(self, "_core", core)

    def svg(self, belt_width=0):
        """The design drawn to scale on its belt, with the radius and push
        functions beside it, as an SVG document (str), as ``fence_design
        --svg`` draws it. ``belt_width`` in part units; 0: about 3 part
        diameters, widened when the design needs more room (otherwise it must
        exceed the part's diameter). Raises ``InvalidOption`` when there is
        nothing to draw on a belt (no design, or a push plan) or for a bad
        belt width."""
        return self._core.svg(belt_width)

    def write_svg(self, path, belt_width=0):
        """Writes ``svg(belt_width)`` to ``path`` (whole or not at all) and returns it as a ``pathlib.Path``."""
        return write_text_atomically(path, self.svg(belt_width))


def design_fences(part, *, max_fences=None, final_edge=None, min_fence_angle_degrees=0.0,
                  max_fence_angle_degrees=90.0, fence_friction=0.0, unconstrained=False, tail_lag_degrees=0.0,
                  min_tolerance_degrees=0.0, optimisation_precision_degrees=1e-4, max_states=20_000_000,
                  noise_sigma_degrees=None, noise_trials=None, noise_seed=1):
    """The shortest sequence of fences that leaves ``part`` in one orientation
    (up to its symmetry), as a ``FenceDesign``; among shortest designs the one
    whose smallest tolerance or tail margin is largest. Every design returned
    has passed the library's independent exact verification.

    The keyword arguments are the fields of ``partfeed::Fence_options``
    (angles in degrees) and the options of ``fence_design``:

    - ``min_fence_angle_degrees``, ``max_fence_angle_degrees``: bounds on the
      fence angle |f| (open interval; ``--min-fence-angle``, ``--max-fence-angle``);
    - ``fence_friction``: part-fence friction mu, |f| > atan(mu);
    - ``final_edge``: the 1-based stable orientation that must end against the
      last fence (see ``Part.analysis()``); None: any;
    - ``unconstrained``: any push direction, no tails (a push plan for a robot);
    - ``tail_lag_degrees``, ``min_tolerance_degrees``: every tolerance and tail
      margin of the design exceeds both;
    - ``optimisation_precision_degrees``: when the margin optimisation stops;
    - ``max_fences``, ``max_states``: search limits; reaching one raises
      ``LimitExceeded``. ``max_fences=None`` is the tool's default,
      max(64, 2 N + 2) for a part with N stable orientations;
    - ``noise_sigma_degrees`` with ``noise_trials`` (and ``noise_seed``): a
      Monte Carlo run with normal fence-angle errors, reported in ``noise``
      (``--noise-deg``, ``--trials``, ``--seed``).

    With the same options, ``to_json()`` is what ``fence_design PART --format
    json`` prints. Raises ``InvalidOption`` for out-of-range or contradictory
    values, ``LimitExceeded`` as above, ``TypeError`` for an unknown keyword.
    The GIL is released while the search runs.
    """
    if not isinstance(part, Part):
        raise TypeError(f"part: expected a partfeed.Part, got {type(part).__name__}")
    if max_fences is not None:
        max_fences = whole_number(max_fences, "max_fences", 1)
    if final_edge is not None:
        final_edge = whole_number(final_edge, "final_edge", 1)
    if noise_trials is not None:
        noise_trials = whole_number(noise_trials, "noise_trials", 1)
    core = _partfeed.design_fences(
        part._core, min_fence_angle_degrees=min_fence_angle_degrees, max_fence_angle_degrees=max_fence_angle_degrees,
        fence_friction=fence_friction, final_edge=final_edge, unconstrained=unconstrained,
        tail_lag_degrees=tail_lag_degrees, min_tolerance_degrees=min_tolerance_degrees,
        optimisation_precision_degrees=optimisation_precision_degrees, max_fences=max_fences,
        max_states=whole_number(max_states, "max_states", 1, 2**64 - 1), noise_sigma_degrees=noise_sigma_degrees,
        noise_trials=noise_trials, noise_seed=whole_number(noise_seed, "noise_seed", 0, 2**64 - 1))
    return FenceDesign(core)
