"""partfeed.Part: reading part files and text, exact coordinates from every
kind of Python number, and the analysis as the tools print it."""

import json
import warnings
from decimal import Decimal
from fractions import Fraction

import pytest

import partfeed
from conftest import PART_FILES, assert_fields_match, part_file


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.name)
def test_every_example_part_loads(path):
    part = partfeed.Part.from_file(path)
    description = json.loads(path.read_text())
    assert part.name == description.get("name", path.stem)
    assert len(part.vertices) >= 3
    assert all(isinstance(c, Fraction) for vertex in part.vertices for c in vertex)
    assert part.area > 0
    assert part.center_of_mass_given == ("center_of_mass" in description)
    assert part.warnings == ()


def test_file_coordinates_are_exact():
    part = partfeed.Part.from_file(part_file("seed000_example.json"))
    assert part.vertices[0] == (0, 0)
    assert part.vertices[1] == (1950, 0)
    assert part.center_of_mass == (650, 1300)
    assert part.area == Fraction(10040625, 2)
    assert part.units == "mm"


def test_decimal_strings_are_exact_tenths():
    part = partfeed.Part([("0", "0"), ("0.1", "0"), ("0.1", "0.1"), ("0", "0.1")])
    assert part.vertices[1] == (Fraction(1, 10), 0)
    assert part.area == Fraction(1, 100)
    assert part.center_of_mass == (Fraction(1, 20), Fraction(1, 20))
    assert not part.center_of_mass_given


def test_fraction_and_exponent_strings():
    part = partfeed.Part([(0, 0), ("3/2", 0), ("3/2", "2.5e-3"), (0, ".0025")])
    assert part.vertices[2] == (Fraction(3, 2), Fraction(1, 400))


def test_floats_are_taken_at_their_exact_binary_value():
    part = partfeed.Part([(0.0, 0.0), (0.1, 0.0), (0.1, 0.1), (0.0, 0.1)])
    assert part.vertices[1][0] == Fraction(0.1) == Fraction(3602879701896397, 36028797018963968)
    assert part.vertices[1][0] != Fraction(1, 10)


def test_ints_fractions_decimals_mix():
    part = partfeed.Part([(0, 0), (Fraction(7, 3), 0), (Decimal("2.5"), 2), (0, 2)],
                         center_of_mass=(1, Fraction(1, 1)), name="mixed")
    assert part.vertices[1] == (Fraction(7, 3), 0)
    assert part.vertices[2] == (Fraction(5, 2), 2)
    assert part.center_of_mass == (1, 1)
    assert part.center_of_mass_given
    assert part.name == "mixed"


def test_integers_beyond_a_double_stay_exact():
    big = 10**30 + 1
    part = partfeed.Part([(0, 0), (big, 0), (big, big), (0, big)])
    assert part.vertices[2] == (big, big)


def test_outline_is_cleaned_and_counter_clockwise():
    # Clockwise, with a repeated vertex and one where the outline goes straight on.
    part = partfeed.Part([(0, 0), (0, 1), (1, 1), (1, 1), (2, 1), (2, 0)])
    assert part.input_was_clockwise
    assert part.removed_vertex_count == 2
    assert len(part.vertices) == 4
    assert part.area == 2
    (x0, y0), (x1, y1), (x2, y2) = part.vertices[:3]
    assert (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0) > 0
    assert part.hull[0] == (0, 0)


def test_from_text_json_and_wkt():
    text = '{"name": "plate", "units": "in", "vertices": [[0, 0], ["0.5", 0], [0, "1/3"]]}'
    part = partfeed.Part.from_text(text, source="plugin.json")
    assert part.name == "plate" and part.units == "in"
    assert part.vertices[2] == (0, Fraction(1, 3))
    wkt = partfeed.Part.from_text("POLYGON((0 0, 2 0, 2 1, 0 1, 0 0))", source="drawings/slab.wkt")
    assert wkt.name == "slab"
    assert wkt.vertices == ((0, 0), (2, 0), (2, 1), (0, 1))


def test_unknown_keys_are_warnings():
    text = '{"vertices": [[0, 0], [1, 0], [0, 1]], "centre_of_mass": [0, 0]}'
    with pytest.warns(partfeed.PartFileWarning, match="centre_of_mass"):
        part = partfeed.Part.from_text(text, source="typo.json")
    # The source named once.
    assert part.warnings == ('typo.json: unknown key "centre_of_mass" ignored',)


def test_part_from_file_accepts_path_objects_and_str():
    path = part_file("triangle.json")
    assert partfeed.Part.from_file(str(path)).vertices == partfeed.Part.from_file(path).vertices


def test_symmetry_tolerance_is_the_parts():
    hexagon = part_file("hexagon.json")
    assert partfeed.Part.from_file(hexagon).analysis().symmetry_order == 6
    strict = partfeed.Part.from_file(hexagon, symmetry_tolerance_degrees=0)
    assert strict.symmetry_tolerance_degrees == 0
    assert strict.analysis().symmetry_order < 6


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.name)
def test_analysis_is_what_the_tool_prints(path, run_fence_design):
    analysis = partfeed.Part.from_file(path).analysis()
    status, out, _ = run_fence_design(path, "--analyze", "--format", "json")
    assert status == 0
    assert out == analysis.to_json() + "\n"
    assert_fields_match(analysis, json.loads(out))
    status, text, _ = run_fence_design(path, "--analyze")
    assert text == analysis.to_text() == str(analysis)


def test_parts_are_read_only():
    part = partfeed.Part.from_file(part_file("square.json"))
    with pytest.raises(AttributeError):
        part.name = "other"
    with pytest.raises(AttributeError):
        part.analysis().symmetry_order = 1
