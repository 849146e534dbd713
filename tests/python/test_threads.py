"""Designs run with the GIL released: threads designing at once, on one part
or on several, get the results a single thread gets."""

from concurrent.futures import ThreadPoolExecutor

import partfeed
from conftest import PART_FILES


def both_designs(part):
    return partfeed.design_fences(part).to_json(), partfeed.design_guillotine_trap(part).to_json()


def test_threads_get_the_results_of_one_thread():
    parts = [partfeed.Part.from_file(path) for path in PART_FILES]
    expected = [both_designs(part) for part in parts]
    with ThreadPoolExecutor(max_workers=4) as pool:
        # Each part twice, so that two threads also share one part.
        results = list(pool.map(both_designs, parts + parts))
    assert results == expected + expected
