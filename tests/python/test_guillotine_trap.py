"""partfeed.design_guillotine_trap: the same result as guillotine_trap,
field for field and byte for byte, no trap as a result, and the drawing."""

import json

import pytest

import partfeed
from conftest import PART_FILES, assert_fields_match, part_file


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.name)
def test_json_is_what_the_tool_prints(path, run_guillotine_trap):
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(path))
    status, out, _ = run_guillotine_trap(path, "--format", "json")
    assert status == (0 if trap.status == "designed" else 1)
    assert out == trap.to_json() + "\n"
    assert_fields_match(trap, json.loads(out))


@pytest.mark.parametrize("options, arguments", [
    (dict(orientation=1), ["--orientation", "1"]),
    (dict(gap_only=True), ["--gap"]),
    (dict(min_trap_angle_degrees=0), ["--min-trap-angle", "0"]),
    (dict(min_trap_angle_degrees=30, orientation=3), ["--min-trap-angle", "30", "--orientation", "3"]),
], ids=["orientation", "gap", "any_angle", "angle_orientation"])
def test_options_give_what_the_tool_gives(options, arguments, run_guillotine_trap):
    path = part_file("seed000_example.json")
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(path), **options)
    _, out, _ = run_guillotine_trap(path, "--format", "json", *arguments)
    assert out == trap.to_json() + "\n"
    _, text, _ = run_guillotine_trap(path, *arguments)
    assert text == trap.to_text()


def test_the_seed_part_trap():
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(part_file("seed000_example.json")))
    assert trap.status == "designed" and trap.verified
    assert trap.preferred == 3
    passing = [o.index for o in trap.stable_orientations if o.passes]
    assert passing == [3]
    lo, hi = trap.trap.phi_range_deg
    assert lo <= trap.trap.phi_deg <= hi
    lo, hi = trap.trap.width_range
    assert lo < trap.trap.width <= hi


def test_parallel_stable_edges_is_a_result(run_guillotine_trap):
    path = part_file("rectangle_2x1.json")
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(path))
    status, out, _ = run_guillotine_trap(path, "--format", "json")
    assert status == 1 and out == trap.to_json() + "\n"
    assert trap.status == "no_trap" and trap.reason == "parallel_stable_edges"
    assert (trap.preferred, trap.parallel_to) == (2, 4)
    assert trap.trap is None and not trap.verified
    assert all(o.passes is None for o in trap.stable_orientations)
    with pytest.raises(partfeed.InvalidOption):
        trap.svg()


def test_single_orientation_is_a_result():
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(part_file("single_stable.json")))
    assert trap.status == "no_trap" and trap.reason == "single_orientation"


def test_svg_and_write_svg(tmp_path, run_guillotine_trap):
    path = part_file("seed000_example.json")
    trap = partfeed.design_guillotine_trap(partfeed.Part.from_file(path))
    svg = trap.svg()
    assert "<svg" in svg and svg.rstrip().endswith("</svg>")
    assert 'id="cut"' in svg and 'id="orientation-3"' in svg
    assert trap.write_svg(tmp_path / "trap.svg").read_text(encoding="utf-8") == svg
    run_guillotine_trap(path, "--svg", tmp_path / "tool.svg")
    assert (tmp_path / "tool.svg").read_text(encoding="utf-8") == svg
