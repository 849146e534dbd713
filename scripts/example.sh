#!/usr/bin/env bash
# Sets everything up, builds, and designs for seed 000's example part: first
# its analysis, then the shortest verified fence design, then a verified
# guillotine trap.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
apps="${BUILD_DIR:-$root/build}/apps"
part="$root/data/parts/seed000_example.json"
"$apps/fence_design/fence_design" --analyze "$part"
echo
"$apps/fence_design/fence_design" "$part"
echo
"$apps/guillotine_trap/guillotine_trap" "$part"
