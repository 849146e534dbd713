"""partfeed.design_fences: the same result as fence_design, field for field
and byte for byte, no design as a result, and the drawing."""

import json

import pytest

import partfeed
from conftest import PART_FILES, assert_fields_match, part_file


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.name)
def test_json_is_what_the_tool_prints(path, run_fence_design):
    design = partfeed.design_fences(partfeed.Part.from_file(path))
    status, out, _ = run_fence_design(path, "--format", "json")
    assert status == (0 if design.status == "designed" else 1)
    assert out == design.to_json() + "\n"
    assert_fields_match(design, json.loads(out))
    assert design.to_dict() == json.loads(out)


def test_text_is_what_the_tool_prints(run_fence_design):
    path = part_file("seed000_example.json")
    design = partfeed.design_fences(partfeed.Part.from_file(path))
    _, out, _ = run_fence_design(path)
    assert out == design.to_text() == str(design)


@pytest.mark.parametrize("options, arguments", [
    (dict(min_fence_angle_degrees=10, max_fence_angle_degrees=80), ["--min-fence-angle", "10", "--max-fence-angle", "80"]),
    (dict(final_edge=2), ["--final-edge", "2"]),
    (dict(unconstrained=True), ["--unconstrained"]),
    (dict(fence_friction=0.2, tail_lag_degrees=2), ["--fence-friction", "0.2", "--tail-lag", "2"]),
    (dict(min_tolerance_degrees=5, max_fences=12), ["--min-tolerance", "5", "--max-fences", "12"]),
    (dict(noise_sigma_degrees=1, noise_trials=200, noise_seed=7), ["--noise-deg", "1", "--trials", "200", "--seed", "7"]),
], ids=["angles", "final_edge", "unconstrained", "friction_lag", "tolerance_depth", "noise"])
def test_options_give_what_the_tool_gives(options, arguments, run_fence_design):
    path = part_file("seed000_example.json")
    design = partfeed.design_fences(partfeed.Part.from_file(path), **options)
    _, out, _ = run_fence_design(path, "--format", "json", *arguments)
    assert out == design.to_json() + "\n"


def test_the_seed_design():
    design = partfeed.design_fences(partfeed.Part.from_file(part_file("seed000_example.json")))
    assert design.status == "designed" and design.verified
    assert len(design.fences) == 4
    assert design.fences[0].wall == "right"
    assert design.fences[0].fence_angle_deg == -45.0
    assert design.fences[0].push_direction_exact == ("-1", "-1")
    assert design.final.orientation == 3
    assert design["final"]["orientation"] == 3


def test_no_design_is_a_result(run_fence_design):
    path = part_file("triangle.json")
    design = partfeed.design_fences(partfeed.Part.from_file(path), max_fence_angle_degrees=5)
    assert design.status == "no_design"
    assert design.fences == () and design.final is None and not design.verified
    assert "no sequence of fences" in design.reason
    status, out, _ = run_fence_design(path, "--format", "json", "--max-fence-angle", "5")
    assert status == 1 and out == design.to_json() + "\n"
    with pytest.raises(partfeed.InvalidOption):
        design.svg()


def test_svg_and_write_svg(tmp_path, run_fence_design):
    path = part_file("seed000_example.json")
    design = partfeed.design_fences(partfeed.Part.from_file(path))
    svg = design.svg()
    assert svg.lstrip().startswith(("<?xml", "<svg")) and "<svg" in svg and svg.rstrip().endswith("</svg>")
    assert 'id="fence-4"' in svg
    written = design.write_svg(tmp_path / "fences.svg")
    assert written == tmp_path / "fences.svg"
    assert written.read_text(encoding="utf-8") == svg
    assert [p.name for p in tmp_path.iterdir()] == ["fences.svg"]
    run_fence_design(path, "--svg", tmp_path / "tool.svg")
    assert (tmp_path / "tool.svg").read_text(encoding="utf-8") == svg
    assert design.svg(belt_width=9000) != svg


def test_a_push_plan_has_no_belt_drawing():
    design = partfeed.design_fences(partfeed.Part.from_file(part_file("triangle.json")), unconstrained=True)
    assert design.status == "designed"
    assert all(f.wall == "none" and f.tail_margin_deg is None for f in design.fences)
    with pytest.raises(partfeed.InvalidOption):
        design.svg()


def test_results_are_read_only():
    design = partfeed.design_fences(partfeed.Part.from_file(part_file("square.json")))
    with pytest.raises(AttributeError):
        design.status = "no_design"
    with pytest.raises(AttributeError):
        design.fences[0].wall = "left"
    with pytest.raises(TypeError):
        design.fences[0]["wall"] = "left"
    with pytest.raises(AttributeError, match="no field 'fence'"):
        design.fence
    copy = design.to_dict()
    assert design == copy and design.fences[0] == copy["fences"][0]
    copy["status"] = "changed"
    assert design.status == "designed" and design != copy
