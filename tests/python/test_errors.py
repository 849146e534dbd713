"""Failures raise partfeed.Error subclasses with the library's message;
wrong Python types and unknown keywords raise TypeError."""

import pytest

import partfeed
from conftest import bad_file, part_file

BOWTIE = [(0, 0), (2, 2), (2, 0), (0, 2)]


def test_exception_hierarchy():
    for error in (partfeed.ParseError, partfeed.InvalidPart, partfeed.InvalidOption, partfeed.LimitExceeded):
        assert issubclass(error, partfeed.Error)
    assert issubclass(partfeed.Error, Exception)


def test_self_intersecting_outline_names_vertices():
    with pytest.raises(partfeed.InvalidPart, match="crosses itself") as caught:
        partfeed.Part(BOWTIE)
    assert "vertex" in str(caught.value) or "edge" in str(caught.value)
    assert any(str(i) in str(caught.value) for i in range(4))


def test_bad_part_files_name_the_file(run_fence_design):
    path = bad_file("bowtie.json")
    with pytest.raises(partfeed.InvalidPart) as caught:
        partfeed.Part.from_file(path)
    assert str(caught.value).startswith(str(path) + ": ")
    _, _, err = run_fence_design(path)
    assert err == f"fence_design: {caught.value}\n"


@pytest.mark.parametrize("name, error", [
    ("not_json.json", partfeed.ParseError),
    ("truncated.json", partfeed.ParseError),
    ("nan.json", partfeed.ParseError),
    ("duplicate_key.json", partfeed.ParseError),
    ("wkt_malformed.wkt", partfeed.ParseError),
    ("thousands_of_digits.json", partfeed.ParseError),  # a JSON number beyond a double's range
    ("huge_exponent.json", partfeed.ParseError),
    ("com_outside_hull.json", partfeed.InvalidPart),
    ("zero_area_spike.json", partfeed.InvalidPart),
    ("wkt_bowtie.wkt", partfeed.InvalidPart),
])
def test_each_bad_file_raises_its_kind(name, error):
    with pytest.raises(error):
        partfeed.Part.from_file(bad_file(name))


def test_missing_file_is_a_parse_error():
    with pytest.raises(partfeed.ParseError, match="cannot open"):
        partfeed.Part.from_file(part_file("no_such_part.json"))


def test_malformed_text_is_a_parse_error():
    with pytest.raises(partfeed.ParseError, match=r"^plugin\.json: invalid JSON"):
        partfeed.Part.from_text('{"vertices": [[0, 0], [1, 0]', source="plugin.json")
    with pytest.raises(partfeed.ParseError, match=r"vertices\[1\]\[0\]"):
        partfeed.Part.from_text('{"vertices": [[0, 0], ["1,5", 0], [0, 1]]}', source="plugin.json")


def test_bad_coordinates_name_their_place():
    with pytest.raises(partfeed.ParseError, match=r"^vertices\[2\]\[1\]: invalid number \"1/0\""):
        partfeed.Part([(0, 0), (1, 0), (0, "1/0")])
    with pytest.raises(partfeed.ParseError, match=r"^center_of_mass\[0\]"):
        partfeed.Part([(0, 0), (1, 0), (0, 1)], center_of_mass=("nan", 0))
    with pytest.raises(partfeed.InvalidPart, match=r"^vertices\[1\]\[0\]: nan is not a finite number"):
        partfeed.Part([(0, 0), (float("nan"), 0), (0, 1)])
    with pytest.raises(partfeed.InvalidPart, match=r"vertices\[1\]\[1\]"):
        partfeed.Part([(0, 0), (1, float("inf")), (0, 1)])
    with pytest.raises(partfeed.LimitExceeded, match=r"^vertices\[1\]\[0\]"):
        partfeed.Part([(0, 0), (10**5000, 0), (0, 1)])
    with pytest.raises(partfeed.LimitExceeded, match=r"^vertices\[1\]\[0\]"):
        partfeed.Part([(0, 0), ("1e5000", 0), (0, 1)])


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError, match=r"vertices\[1\]: expected a pair"):
        partfeed.Part([(0, 0), (1, 0, 0), (0, 1)])
    with pytest.raises(TypeError, match=r"vertices\[1\]\[0\]: expected a number, got a bool"):
        partfeed.Part([(0, 0), (True, 0), (0, 1)])
    with pytest.raises(TypeError, match=r"vertices\[2\]\[0\]"):
        partfeed.Part([(0, 0), (1, 0), (None, 1)])
    with pytest.raises(TypeError):
        partfeed.design_fences("data/parts/square.json")


def test_bad_geometry_from_python_outline():
    with pytest.raises(partfeed.InvalidPart):
        partfeed.Part([(0, 0), (1, 0)])
    with pytest.raises(partfeed.InvalidPart):
        partfeed.Part([(0, 0), (1, 0), (0, 1)], center_of_mass=(5, 5))


def test_bad_option_values_are_invalid_options():
    part = partfeed.Part.from_file(part_file("seed000_example.json"))
    with pytest.raises(partfeed.InvalidOption, match="minimum trap angle"):
        partfeed.design_guillotine_trap(part, min_trap_angle_degrees=95)
    with pytest.raises(partfeed.InvalidOption, match="orientation"):
        partfeed.design_guillotine_trap(part, orientation=9)
    with pytest.raises(partfeed.InvalidOption, match="orientation"):
        partfeed.design_guillotine_trap(part, orientation=0)
    with pytest.raises(partfeed.InvalidOption, match="maximum fence angle"):
        partfeed.design_fences(part, max_fence_angle_degrees=120)
    with pytest.raises(partfeed.InvalidOption, match="final edge 7 does not exist"):
        partfeed.design_fences(part, final_edge=7)
    with pytest.raises(partfeed.InvalidOption, match="max_fences"):
        partfeed.design_fences(part, max_fences=0)
    with pytest.raises(partfeed.InvalidOption, match="give both or neither"):
        partfeed.design_fences(part, noise_trials=10)
    # Beyond the C++ option types, and beyond any angle: named, not a crash.
    with pytest.raises(partfeed.InvalidOption, match="max_fences must be at most"):
        partfeed.design_fences(part, max_fences=2**70)
    with pytest.raises(partfeed.InvalidOption, match="orientation must be at most"):
        partfeed.design_guillotine_trap(part, orientation=2**40)
    with pytest.raises(partfeed.InvalidOption, match="noise"):
        partfeed.design_fences(part, noise_sigma_degrees=1e308, noise_trials=3)
    with pytest.raises(partfeed.InvalidOption, match="noise"):
        partfeed.design_fences(part, noise_sigma_degrees=float("inf"), noise_trials=3)
    with pytest.raises(partfeed.InvalidOption, match="symmetry_tolerance_degrees"):
        partfeed.Part.from_file(part_file("square.json"), symmetry_tolerance_degrees=2)
    with pytest.raises(partfeed.InvalidOption, match="belt"):
        partfeed.design_fences(part).svg(belt_width=1)


def test_search_limit_is_limit_exceeded():
    part = partfeed.Part.from_file(part_file("seed000_example.json"))
    with pytest.raises(partfeed.LimitExceeded):
        partfeed.design_fences(part, max_fences=2)


def test_unknown_keywords_are_type_errors():
    part = partfeed.Part.from_file(part_file("seed000_example.json"))
    with pytest.raises(TypeError, match="max_fence"):
        partfeed.design_fences(part, max_fence=3)
    with pytest.raises(TypeError, match="min_trap_angle"):
        partfeed.design_guillotine_trap(part, min_trap_angle=20)
    with pytest.raises(TypeError):
        partfeed.design_fences(part, 3)
