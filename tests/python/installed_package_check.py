"""Run by ctest (python.installed_package) with PYTHONPATH at an installed
copy's site directory: the installed package imports from there and designs
both devices, so `cmake --install` gives a working module on its own."""

import os
import sys

import partfeed

prefix = os.path.realpath(sys.argv[1])
part_file = sys.argv[2]

location = os.path.realpath(partfeed.__file__)
if not location.startswith(prefix + os.sep):
    sys.exit(f"partfeed was imported from {location}, not from the installed copy in {prefix}")

part = partfeed.Part.from_file(part_file)
fences = partfeed.design_fences(part)
trap = partfeed.design_guillotine_trap(part)
if not (fences.status == "designed" and fences.verified and trap.status == "designed" and trap.verified):
    sys.exit(f"unexpected designs: fences {fences.status}, trap {trap.status}")
print(f"installed partfeed {partfeed.__version__} from {location}: fences and trap designed and verified")
