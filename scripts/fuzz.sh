#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang in build-fuzz, replays
# every file in tests/data/fuzz_regressions/ through each harness, then fuzzes
# each harness for FUZZ_SECONDS (default 60) from a seed corpus made in a
# temporary directory from data/parts/ and tests/data/{io,bad,trap}/ (the
# trap data: near-degenerate parts, where fuzzing has found most). A crash,
# sanitizer report, timeout or out-of-memory input found while fuzzing is
# copied to tests/data/fuzz_regressions/<harness>-<hash> and the script exits
# non-zero. See fuzz/README.md.
#
#   scripts/fuzz.sh            build, replay regressions, fuzz (what CI runs)
#   scripts/fuzz.sh regress    build, replay regressions only
#   scripts/fuzz.sh fuzz       build, fuzz only
#
# Environment: FUZZ_SECONDS (per harness), FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_CC / FUZZ_CXX (default clang-14 / clang++-14), FUZZ_JOBS (build jobs, 2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-all}
case $mode in all|regress|fuzz) ;; *) echo "usage: $0 [all|regress|fuzz]" >&2; exit 2 ;; esac

build_dir=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
regression_dir=$root/tests/data/fuzz_regressions
harnesses=(fuzz_part_reader fuzz_fence_design fuzz_guillotine_trap)
# Per-harness libFuzzer flags: the designer harnesses ignore inputs over 4 KiB.
declare -A harness_flags=([fuzz_part_reader]="" [fuzz_fence_design]="-max_len=4096" [fuzz_guillotine_trap]="-max_len=4096")
common_flags=(-timeout=10 -rss_limit_mb=2048)
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

"$root/scripts/setup.sh"

export CC=${FUZZ_CC:-clang-14} CXX=${FUZZ_CXX:-clang++-14}
start=$SECONDS
# RelWithDebInfo without -DNDEBUG: CGAL's precondition and assertion checks
# stay on (their exceptions are findings).
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
  -DCMAKE_CXX_COMPILER="$CXX" \
  -DPARTFEED_FUZZ=ON -DPARTFEED_BUILD_TESTS=OFF -DPARTFEED_BUILD_APPS=OFF -DPARTFEED_BUILD_BENCH=OFF \
  -DPARTFEED_INSTALL=OFF >/dev/null
cmake --build "$build_dir" -j"${FUZZ_JOBS:-2}" --target "${harnesses[@]}"
echo "fuzz: built ${harnesses[*]} in $((SECONDS - start)) s"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/partfeed-fuzz.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
status=0

# --- Regressions: every saved finding, through every harness. ---------------
regressions=()
if [[ -d $regression_dir ]]; then
  while IFS= read -r -d '' file; do regressions+=("$file"); done \
    < <(find "$regression_dir" -maxdepth 1 -type f ! -name 'README*' ! -name '.*' -print0 | sort -z)
fi
if [[ $mode != fuzz ]]; then
  if ((${#regressions[@]} == 0)); then
    echo "fuzz: no regression inputs in tests/data/fuzz_regressions/"
  fi
  for harness in "${harnesses[@]}"; do
    ((${#regressions[@]})) || break
    log=$tmp/regress-$harness.log
    # shellcheck disable=SC2086
    if "$build_dir/fuzz/$harness" "${common_flags[@]}" ${harness_flags[$harness]} "${regressions[@]}" >"$log" 2>&1; then
      echo "fuzz: $harness passes all ${#regressions[@]} regression inputs"
    else
      echo "fuzz: FAILED: $harness fails on a regression input; its output:" >&2
      tail -n 80 "$log" >&2
      status=1
    fi
  done
fi

# --- Fuzzing: FUZZ_SECONDS per harness from the seed corpus. ------------------
if [[ $mode != regress ]]; then
  seeds=$tmp/seeds
  mkdir -p "$seeds"
  for dir in data/parts tests/data/io tests/data/bad tests/data/trap; do
    [[ -d $root/$dir ]] || continue
    for file in "$root/$dir"/*; do
      [[ -f $file ]] || continue
      [[ $dir == data/parts && $file != *.json ]] && continue
      cp "$file" "$seeds/${dir//\//_}_$(basename "$file")"
    done
  done
  for file in "${regressions[@]}"; do cp "$file" "$seeds/regression_$(basename "$file")"; done

  # Tokens of both formats (docs/FORMATS.md), so that mutations stay near
  # valid part files.
  dict=$tmp/part.dict
  cat >"$dict" <<'DICT'
"\"vertices\""
"\"center_of_mass\""
"\"name\""
"\"units\""
"\"mm\""
"POLYGON"
"polygon"
"POLYGON(("
"))"
"EMPTY"
"[["
"]]"
"], ["
"\"3/8\""
"/"
"e-"
"E+"
"1e400"
"null"
"true"
"\xef\xbb\xbf"
DICT

  for harness in "${harnesses[@]}"; do
    corpus=$tmp/corpus-$harness artifacts=$tmp/artifacts-$harness
    mkdir -p "$corpus" "$artifacts"
    log=$tmp/fuzz-$harness.log
    start=$SECONDS
    rc=0
    # shellcheck disable=SC2086
    "$build_dir/fuzz/$harness" "${common_flags[@]}" ${harness_flags[$harness]} -max_total_time="$seconds" \
      -dict="$dict" -artifact_prefix="$artifacts/" -print_final_stats=1 "$corpus" "$seeds" >"$log" 2>&1 || rc=$?
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
    echo "fuzz: $harness ran ${runs:-?} inputs in $((SECONDS - start)) s (exit $rc), corpus $(find "$corpus" -type f | wc -l) files"
    found=0
    for artifact in "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/leak-*; do
      [[ -f $artifact ]] || continue
      mkdir -p "$regression_dir"
      saved=$regression_dir/$harness-$(sha256sum "$artifact" | cut -c1-16)
      cp "$artifact" "$saved"
      echo "fuzz: FINDING: $harness: $(basename "$artifact" | cut -d- -f1) saved as ${saved#"$root"/}" >&2
      found=1
    done
    if ((rc != 0 || found)); then
      ((found)) || echo "fuzz: FAILED: $harness exited with $rc without leaving an input" >&2
      echo "fuzz: $harness output (last 80 lines):" >&2
      tail -n 80 "$log" >&2
      status=1
    fi
  done
fi

if ((status)); then
  echo "fuzz: FAILED; reproduce with: $build_dir/fuzz/<harness> tests/data/fuzz_regressions/<file>" >&2
fi
exit "$status"
