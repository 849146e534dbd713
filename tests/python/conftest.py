"""Shared fixtures of the Python module's tests. ctest (tests/python/
CMakeLists.txt) sets PYTHONPATH to the build tree's package and passes the
data folders, the command-line tools and the project version by environment
variables; run by hand, set them the same way."""

import os
import subprocess
from pathlib import Path

import pytest

DATA_DIR = Path(os.environ.get("PARTFEED_DATA_DIR", Path(__file__).resolve().parents[2] / "data"))
TEST_DATA_DIR = Path(os.environ.get("PARTFEED_TEST_DATA_DIR", Path(__file__).resolve().parents[1] / "data"))
PART_FILES = sorted((DATA_DIR / "parts").glob("*.json"))


def part_file(name):
    return DATA_DIR / "parts" / name


def bad_file(name):
    return TEST_DATA_DIR / "bad" / name


def tool(variable):
    """The command-line tool whose path the environment variable gives; the
    test is skipped when the tools were not built."""
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"{variable} is not set (the command-line tools are not built)")
    return path


def run_tool(variable, *arguments):
    """Runs the tool; returns (exit status, stdout, stderr)."""
    result = subprocess.run([tool(variable), *map(str, arguments)], capture_output=True, text=True, timeout=300)
    return result.returncode, result.stdout, result.stderr


@pytest.fixture
def run_fence_design():
    return lambda *arguments: run_tool("FENCE_DESIGN_BINARY", *arguments)


@pytest.fixture
def run_guillotine_trap():
    return lambda *arguments: run_tool("GUILLOTINE_TRAP_BINARY", *arguments)


def assert_fields_match(record, value, path="result"):
    """Every key of the JSON value is an attribute (and an item) of the record
    with the same value, recursively: objects are Records, lists tuples."""
    import partfeed

    if isinstance(value, dict):
        assert isinstance(record, partfeed.Record), path
        assert list(record) == list(value), path
        for key, item in value.items():
            assert_fields_match(getattr(record, key), item, f"{path}.{key}")
            assert_fields_match(record[key], item, f"{path}[{key!r}]")
    elif isinstance(value, list):
        assert isinstance(record, tuple), path
        assert len(record) == len(value), path
        for i, (a, b) in enumerate(zip(record, value)):
            assert_fields_match(a, b, f"{path}[{i}]")
    else:
        assert type(record) is type(value) and record == value, f"{path}: {record!r} != {value!r}"
