#!/usr/bin/env bash
# Sets everything up, builds, and analyses seed 000's example part.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
"${BUILD_DIR:-$root/build}/apps/fence_design/fence_design" --analyze "$root/data/parts/seed000_example.json"
