#!/usr/bin/env bash
# Sets everything up, builds, and designs fences for seed 000's example part:
# first its analysis, then the shortest verified fence design.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
tool="${BUILD_DIR:-$root/build}/apps/fence_design/fence_design"
part="$root/data/parts/seed000_example.json"
"$tool" --analyze "$part"
echo
"$tool" "$part"
