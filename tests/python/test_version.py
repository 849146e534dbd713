"""The module reports the version of the library it links."""

import os
import re

import pytest

import partfeed


def test_version_is_the_projects():
    assert partfeed.__version__ == partfeed.version()
    assert re.fullmatch(r"\d+\.\d+\.\d+", partfeed.version())
    expected = os.environ.get("PARTFEED_VERSION")
    if not expected:
        pytest.skip("PARTFEED_VERSION is not set")
    assert partfeed.version() == expected
