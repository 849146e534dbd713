"""partfeed: fences on a conveyor belt and guillotine traps on a vibratory-bowl
track that orient a part, designed from its outline and center of mass.

    import partfeed
    part = partfeed.Part.from_file("data/parts/seed000_example.json")
    design = partfeed.design_fences(part)
    print(design.status, [f.fence_angle_deg for f in design.fences])
    design.write_svg("fences.svg")
    trap = partfeed.design_guillotine_trap(part)
    print(trap.status, trap.trap.phi_deg if trap.trap else trap.reason)

Results have the fields of the command-line tools' JSON (``to_json()`` is
their ``--format json`` output); coordinates are exact (points come back as
pairs of fractions.Fraction); failures raise partfeed.Error subclasses (see
partfeed.errors); no design is a result whose ``status`` says so.
"""

# The extension raises these classes: it looks them up in partfeed.errors by name.
from .errors import Error, InvalidOption, InvalidPart, LimitExceeded, ParseError, PartFileWarning
from . import _partfeed
from ._record import Record
from ._report import Report
from .fences import FenceDesign, design_fences
from .part import Part, PartAnalysis
from .traps import TrapDesign, design_guillotine_trap


def version():
    """The version of the partfeed library linked, "MAJOR.MINOR.PATCH"."""
    return _partfeed.version()


__version__ = version()

__all__ = [
    "Part", "PartAnalysis", "design_fences", "FenceDesign", "design_guillotine_trap", "TrapDesign",
    "Record", "Report", "Error", "ParseError", "InvalidPart", "InvalidOption", "LimitExceeded", "PartFileWarning",
    "version", "__version__",
]
