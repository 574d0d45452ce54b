#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS (default 600) in one process, seeded by
# make_seeds.sh, and leaves its log, grown corpus and any crash artifacts under build/fuzz/.
# Extra arguments go to libFuzzer. See docs/testing.md, "Fuzzing".
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_scene fuzz_seed_session fuzz_seed_rtde
#   tests/fuzz/run_fuzz.sh NAME [SECONDS] [libFuzzer args]   NAME: pddl script scene session reply rtde
#   tests/fuzz/run_fuzz.sh [SECONDS] [libFuzzer args]        fuzz_pddl, as before
# Files: build/fuzz/seeds/NAME, build/fuzz/corpus/NAME (new inputs), build/fuzz/artifacts/NAME/
# (crash-, leak-, timeout- inputs), build/fuzz/NAME.log.
# NESY_FUZZ_BIN overrides the binary (default build/fuzz/tests/fuzz/fuzz_NAME).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
case "${1:-}" in
  pddl | script | scene | session | reply | rtde)
    name="$1"
    shift
    ;;
  *) name=pddl ;;
esac
seconds="${1:-600}"
shift || true
work="$root/build/fuzz"
bin="${NESY_FUZZ_BIN:-$work/tests/fuzz/fuzz_$name}"
[[ -x "$bin" ]] || { echo "run_fuzz: no $bin; build it with: cmake --build --preset fuzz --target fuzz_$name" >&2; exit 2; }

"$root/tests/fuzz/make_seeds.sh" "$name" "$work/seeds/$name" "$work/tests/fuzz"
mkdir -p "$work/corpus/$name" "$work/artifacts/$name"
dict=()
case "$name" in
  pddl) dict=(-dict="$root/tests/fuzz/pddl.dict") ;;
  scene | session) dict=(-dict="$root/tests/fuzz/json.dict") ;;
  reply) dict=(-dict="$root/tests/fuzz/reply.dict") ;;
esac
max_len=65536
[[ "$name" == script ]] && max_len=8192  # long programs only spend the step budget
regressions=()
[[ -d "$root/tests/fuzz/regressions/$name" ]] && regressions=("$root/tests/fuzz/regressions/$name")

# Leak detection is on by default with ASan; UBSan findings abort (-fno-sanitize-recover).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
set -x
"$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
  "${dict[@]}" -artifact_prefix="$work/artifacts/$name/" -print_final_stats=1 \
  "$@" "$work/corpus/$name" "$work/seeds/$name" "${regressions[@]}" 2>&1 | tee "$work/$name.log"
