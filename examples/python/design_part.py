#!/usr/bin/env python3
"""Designs both devices for a part file with the partfeed Python module, and
draws them: fences on a conveyor belt (DIR/NAME_fences.svg) and a guillotine
trap on a vibratory-bowl track (DIR/NAME_trap.svg). A device that cannot be
designed for the part is reported, and not drawn.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/design_part.py data/parts/seed000_example.json --out drawings

Exit status: 0 when both devices were designed, 1 when one or both do not
exist for the part, 2 for a bad part file or option.
"""

import argparse
import sys
from pathlib import Path

import partfeed


def summarise_fences(design):
    if design.status != "designed":
        return f"fences: no design ({design.reason})"
    angles = ", ".join(f"{fence.fence_angle_deg:+.3f}" for fence in design.fences)
    return (f"fences: {len(design.fences)} (fence angles {angles} degrees), "
            f"smallest tolerance or tail margin {design.smallest_margin_deg:.3f} degrees; "
            f"parts leave in orientation {design.final.orientation}")


def summarise_trap(trap, trap_units):
    if trap.status != "designed":
        return f"trap: none ({trap.reason}: {trap.message})"
    cut = trap.trap
    return (f"trap: feeds orientation {trap.preferred} at phi = {cut.phi_deg:.3f} (+-{cut.phi_tolerance_deg:.3f}) degrees, "
            f"width g = {cut.width:.6g} (+-{cut.width_tolerance:.6g}) {trap_units}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("part", help="part file, JSON or WKT (docs/FORMATS.md)")
    parser.add_argument("--out", default=".", help="folder for the drawings (made if missing; default: here)")
    arguments = parser.parse_args(argv)

    try:
        part = partfeed.Part.from_file(arguments.part)
        fences = partfeed.design_fences(part)
        trap = partfeed.design_guillotine_trap(part)
    except partfeed.Error as error:
        print(f"design_part.py: {error}", file=sys.stderr)
        return 2

    out = Path(arguments.out)
    # The part's name comes from its file: keep only its last component, so
    # that a name such as "../x" cannot write outside the output folder.
    stem = Path(part.name).name or "part"
    out.mkdir(parents=True, exist_ok=True)
    analysis = part.analysis()
    print(f"part {part.name}: {len(part.vertices)} vertices, "
          f"{len(analysis.stable_orientations)} stable orientations, symmetry order {analysis.symmetry_order}")
    print(summarise_fences(fences))
    if fences.status == "designed":
        print(f"  drawn in {fences.write_svg(out / f'{stem}_fences.svg')}")
    else:
        print("  no fence drawing: there is no design to draw")
    print(summarise_trap(trap, part.units))
    if trap.status == "designed":
        print(f"  drawn in {trap.write_svg(out / f'{stem}_trap.svg')}")
    else:
        print("  no trap drawing: there is no trap to draw")
    return 0 if fences.status == "designed" and trap.status == "designed" else 1


if __name__ == "__main__":
    sys.exit(main())
