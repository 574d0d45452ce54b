#!/usr/bin/env bash
# Runs fuzz_pddl for SECONDS (default 600) in one process, seeded with the repository's
# PDDL and plan files, and leaves the log, the grown corpus and any crash artifacts under
# build/fuzz/. Extra arguments go to libFuzzer. See docs/testing.md, "Fuzzing".
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_pddl
#   tests/fuzz/run_fuzz.sh 600
# NESY_FUZZ_BIN overrides the binary (default build/fuzz/tests/fuzz/fuzz_pddl).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
seconds="${1:-600}"
shift || true
bin="${NESY_FUZZ_BIN:-$root/build/fuzz/tests/fuzz/fuzz_pddl}"
work="$root/build/fuzz"
[[ -x "$bin" ]] || { echo "run_fuzz: no $bin; build it with: cmake --build --preset fuzz --target fuzz_pddl" >&2; exit 2; }

"$root/tests/fuzz/make_seeds.sh" "$work/seeds"
mkdir -p "$work/corpus" "$work/artifacts"

# Leak detection is on by default with ASan; UBSan findings abort (-fno-sanitize-recover).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
set -x
"$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -dict="$root/tests/fuzz/pddl.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$@" "$work/corpus" "$work/seeds" 2>&1 | tee "$work/fuzz.log"
