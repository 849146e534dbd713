#!/usr/bin/env python3
"""Write large part outlines as partfeed part JSON (docs: data/parts/README.md).

Two shapes, both simple polygons that are star-shaped about the origin:

  ellipse  a polygonal ellipse with semi-axes A and B: vertex k lies at
           parameter angle 2*pi*k/N, rounded to DECIMALS decimal places
           (integers when DECIMALS is 0). Decimals are written as JSON
           strings, "12.345", which partfeed reads exactly.
  star     a random star-shaped polygon: N distinct sorted angles (one in
           each of N equal sectors, jittered), random radii between
           MIN_RADIUS_FRACTION * RADIUS and RADIUS, integer coordinates.
           The same --seed always gives the same file.

After rounding, every outline is checked exactly: consecutive vertices must
turn strictly counter-clockwise about the origin and wind around it once,
which makes the polygon simple. When rounding breaks that (too many vertices
for the coordinate scale), the script stops and says which option to raise.
The center of mass is left out, so partfeed uses the exact area centroid.

Examples:
  scripts/generate_parts.py --shape ellipse --vertices 10000 --a 1000 --b 600 \\
      --decimals 3 --output /tmp/ellipse_1e4.json
  scripts/generate_parts.py --shape star --vertices 100000 --seed 7 \\
      --output /tmp/star_1e5.json

Standard library only.
"""

import argparse
import json
import math
import random
import sys
from decimal import Decimal, InvalidOperation


def positive_decimal(text):
    try:
        value = Decimal(text)
    except InvalidOperation:
        raise argparse.ArgumentTypeError(f"not a decimal number: {text!r}")
    if not value.is_finite() or value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive: {text!r}")
    return value


def vertex_count(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}")
    if value < 3:
        raise argparse.ArgumentTypeError("a polygon needs at least 3 vertices")
    return value


def ellipse_points(count, a, b, decimals):
    """Integer points in units of 10**-decimals."""
    scale = 10 ** decimals
    a_scaled, b_scaled = float(a * scale), float(b * scale)
    points = []
    for k in range(count):
        t = 2.0 * math.pi * k / count
        points.append((round(a_scaled * math.cos(t)), round(b_scaled * math.sin(t))))
    return points


def star_points(count, seed, radius, min_fraction):
    rng = random.Random(seed)
    sector = 2.0 * math.pi / count
    points = []
    for k in range(count):
        # One angle per sector keeps the angles distinct and sorted; a jitter
        # below the full sector keeps neighbours apart after rounding.
        angle = sector * (k + 0.9 * rng.random())
        r = radius * (min_fraction + (1.0 - min_fraction) * rng.random())
        points.append((round(r * math.cos(angle)), round(r * math.sin(angle))))
    return points


def check_star_shaped(points, hint):
    """Strict CCW turns about the origin and a single winding make a simple polygon."""
    n = len(points)
    turned = 0.0
    for k in range(n):
        (x0, y0), (x1, y1) = points[k], points[(k + 1) % n]
        if x0 * y1 - y0 * x1 <= 0:
            sys.exit(f"generate_parts.py: vertices {k} and {(k + 1) % n} are not in strict "
                     f"counter-clockwise order about the origin after rounding; {hint}")
        turned += math.atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1)
    if abs(turned - 2.0 * math.pi) > 1e-6:
        sys.exit(f"generate_parts.py: the outline winds {turned / (2 * math.pi):.3f} times about the origin; {hint}")


def coordinate_text(value, decimals):
    if decimals == 0:
        return value
    sign = "-" if value < 0 else ""
    whole, fraction = divmod(abs(value), 10 ** decimals)
    return f"{sign}{whole}.{fraction:0{decimals}d}"


def part_json(name, points, decimals):
    lines = ",\n    ".join(
        f"[{json.dumps(coordinate_text(x, decimals))}, {json.dumps(coordinate_text(y, decimals))}]" for x, y in points)
    return f'{{\n  "name": {json.dumps(name)},\n  "units": "mm",\n  "vertices": [\n    {lines}\n  ]\n}}\n'


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Write a large polygonal ellipse or random star-shaped part as partfeed part JSON "
                    "(exact integer or decimal coordinates, no center of mass).",
        epilog="examples:\n"
               "  %(prog)s --shape ellipse --vertices 10000 --a 1000 --b 600 --decimals 3 --output ellipse.json\n"
               "  %(prog)s --shape star --vertices 100000 --seed 7 --output star.json\n"
               "The same arguments always produce the same file.",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shape", choices=("ellipse", "star"), required=True, help="outline to generate")
    parser.add_argument("--vertices", type=vertex_count, required=True, metavar="N", help="number of vertices (>= 3)")
    parser.add_argument("--output", required=True, metavar="FILE", help="output file, or - for standard output")
    parser.add_argument("--name", help="the part's name (default: ellipse_N or star_N_sS)")
    ellipse = parser.add_argument_group("ellipse")
    ellipse.add_argument("--a", type=positive_decimal, default=Decimal(1000), metavar="A",
                         help="semi-axis along x (default 1000)")
    ellipse.add_argument("--b", type=positive_decimal, default=Decimal(600), metavar="B",
                         help="semi-axis along y (default 600)")
    ellipse.add_argument("--decimals", type=int, default=0, choices=range(0, 10), metavar="D",
                         help="decimal places of the coordinates, 0 for integers (default 0)")
    star = parser.add_argument_group("star")
    star.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    star.add_argument("--radius", type=int, default=100_000_000, metavar="R",
                      help="largest vertex radius, integer (default 100000000)")
    star.add_argument("--min-radius-fraction", type=float, default=0.5, metavar="F",
                      help="smallest vertex radius as a fraction of R, in (0, 1] (default 0.5)")
    args = parser.parse_args(argv)

    if args.shape == "ellipse":
        points = ellipse_points(args.vertices, args.a, args.b, args.decimals)
        decimals = args.decimals
        name = args.name or f"ellipse_{args.vertices}"
        hint = "raise --a/--b or --decimals"
    else:
        if args.radius < 1 or not 0 < args.min_radius_fraction <= 1:
            parser.error("--radius must be positive and --min-radius-fraction in (0, 1]")
        points = star_points(args.vertices, args.seed, args.radius, args.min_radius_fraction)
        decimals = 0
        name = args.name or f"star_{args.vertices}_s{args.seed}"
        hint = "raise --radius or --min-radius-fraction"
    check_star_shaped(points, hint)

    text = part_json(name, points, decimals)
    if args.output == "-":
        sys.stdout.write(text)
    else:
        with open(args.output, "w", encoding="utf-8", newline="\n") as out:
            out.write(text)


if __name__ == "__main__":
    main()
