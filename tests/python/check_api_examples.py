"""Keeps docs/API.md true (ctest python.api_examples_in_docs): its C++ and C
programs are the files in examples/ that the tests build, and every output
it shows is what the programs print now, the Python example included.

    check_api_examples.py API_MD PROJECT_ROOT CPP_EXAMPLE C_EXAMPLE
"""

import os
import re
import subprocess
import sys
import tempfile

api_md, root, cpp_example, c_example = sys.argv[1:5]
with open(api_md, encoding="utf-8") as f:
    blocks = re.findall(r"^```(\w*)\n(.*?)^```$", f.read(), flags=re.M | re.S)

failures = []


def expect_equal(what, shown, actual):
    if shown != actual:
        failures.append(f"{what} differs from docs/API.md:\n--- docs\n{shown}--- now\n{actual}")


def read(path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        return f.read()


def shown_run(command):
    """The output shown after the line "$ COMMAND" in a block, or None."""
    for _, text in blocks:
        lines = text.splitlines(keepends=True)
        for i, line in enumerate(lines):
            if line.rstrip("\n") == "$ " + command:
                return "".join(lines[i + 1:])
    return None


def output_of(arguments, **options):
    run = subprocess.run(arguments, capture_output=True, text=True, **options)
    if run.returncode != 0:
        failures.append(f"{arguments[0]} exited with status {run.returncode}:\n{run.stderr}")
    return run.stdout


languages = [language for language, _ in blocks]
expect_equal("the C++ program", dict(blocks)["cpp"], read("examples/cpp/design_part.cpp"))
expect_equal("the C program", dict(blocks)["c"], read("examples/c/design_part.c"))

part = "data/parts/seed000_example.json"
for command, program in (("build/design_part " + part, cpp_example), ("design_part " + part, c_example)):
    shown = shown_run(command)
    if shown is None:
        failures.append(f"docs/API.md shows no run of {command}")
    else:
        expect_equal(f"the output of {command}", shown, output_of([program, part], cwd=root))

python_index = languages.index("python")
python_program = blocks[python_index][1]
shown = blocks[python_index + 1][1]  # the block after "prints"
with tempfile.TemporaryDirectory() as scratch:  # the example writes SVG files
    expect_equal("the Python example's output", shown, output_of([sys.executable, "-c", python_program], cwd=scratch))

if failures:
    sys.exit("\n\n".join(failures))
print("docs/API.md: programs and outputs agree with examples/ and with what they print")
