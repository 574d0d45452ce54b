#!/usr/bin/env bash
# Builds the seed corpus of one fuzz target from the repository's own files (nothing is
# copied into the repository), plus the small hand-written seeds of tests/fuzz/seeds/.
#   tests/fuzz/make_seeds.sh NAME [OUTDIR [TOOLDIR]]   NAME: pddl script scene session reply rtde
#   tests/fuzz/make_seeds.sh [OUTDIR]                  the pddl seeds, as before
# OUTDIR defaults to build/fuzz/seeds/NAME. TOOLDIR holds the seed tools fuzz_seed_session
# and fuzz_seed_rtde, which write seeds with the project's own writer and RTDE encoder
# (default build/fuzz/tests/fuzz; only the session and rtde seeds need them).
#
#  pddl     every .pddl under tests/data/benchmarks, resources/domains and tests/data/pddl/bad,
#           every .plan under resources/domains and tests/data, each with its mode byte as
#           fuzz_pddl.cpp expects: "0" domain, "1" problem, "2" plan (files whose header is
#           neither: in modes 0 and 1); and tests/fuzz/seeds/*.pddl|*.plan (already prefixed:
#           action costs, functions, constants, either types, equality, broken plans).
#  script   every robot program of tests/data/script.
#  scene    the scenes of resources/scenes and tests/data, tests/fuzz/seeds/scene/.
#  session  the sessions of tests/data (a version 1 file, for the migrations), those
#           fuzz_seed_session writes (full, small, empty), tests/fuzz/seeds/session/.
#  reply    tests/fuzz/seeds/reply/ (chatty replies: fences, prose, CRLF, a BOM, cut off),
#           the example problems of resources/domains/examples and the
#           ok_*.py programs of tests/data/script as bare replies.
#  rtde     the streams fuzz_seed_rtde writes (both sides of a session, every value type,
#           refusals, broken sizes), tests/fuzz/seeds/rtde/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
case "${1:-}" in
  pddl | script | scene | session | reply | rtde)
    name="$1"
    shift
    ;;
  *) name=pddl ;;
esac
out="${1:-$root/build/fuzz/seeds/$name}"
tools="${2:-$root/build/fuzz/tests/fuzz}"
rm -rf "$out"
mkdir -p "$out"

n=0
add() {  # add PREFIX FILE: FILE with PREFIX before its text, named after its path
  local prefix="$1" file="$2" rel
  rel="${file#"$root"/}"
  { printf '%s' "$prefix"; cat "$file"; } > "$out/${prefix:+$prefix-}${rel//\//_}"
  n=$((n + 1))
}
add_all() {  # add_all DIR...: every file of these folders, as it is
  local f
  for f in "$@"; do
    [[ -d "$f" ]] || continue
    while IFS= read -r -d '' g; do add "" "$g"; done < <(find "$f" -maxdepth 1 -type f -print0 | sort -z)
  done
}
run_tool() {  # run_tool TOOL: the seed tool writes into $out
  [[ -x "$tools/$1" ]] || { echo "make_seeds: no $tools/$1; build the target $1" >&2; exit 2; }
  "$tools/$1" "$out"
  n=$(find "$out" -maxdepth 1 -type f | wc -l)
}

case "$name" in
  pddl)
    dirs=("$root/tests/data/benchmarks" "$root/resources/domains")
    [[ -d "$root/tests/data/pddl/bad" ]] && dirs+=("$root/tests/data/pddl/bad")
    while IFS= read -r -d '' f; do
      if grep -qiE '\(define[[:space:]]*\([[:space:]]*problem' "$f"; then
        add 1 "$f"
      elif grep -qiE '\(define[[:space:]]*\([[:space:]]*domain' "$f"; then
        add 0 "$f"
      else
        add 0 "$f"
        add 1 "$f"
      fi
    done < <(find "${dirs[@]}" -type f -name '*.pddl' -print0 | sort -z)
    while IFS= read -r -d '' f; do
      add 2 "$f"
    done < <(find "$root/resources/domains" "$root/tests/data" -type f -name '*.plan' -print0 | sort -z)
    for f in "$root"/tests/fuzz/seeds/*; do
      [[ -f "$f" ]] || continue
      cp "$f" "$out/hand-$(basename "$f")"
      n=$((n + 1))
    done
    ;;
  script)
    while IFS= read -r -d '' f; do add "" "$f"; done < <(find "$root/tests/data/script" -name '*.py' -print0 | sort -z)
    ;;
  scene)
    while IFS= read -r -d '' f; do
      add "" "$f"
    done < <(find "$root/resources/scenes" "$root/tests/data" -name '*.scene.json' -print0 | sort -z)
    add_all "$root/tests/fuzz/seeds/scene"
    ;;
  session)
    run_tool fuzz_seed_session
    while IFS= read -r -d '' f; do add "" "$f"; done < <(find "$root/tests/data" -name '*.nesy' -print0 | sort -z)
    add_all "$root/tests/fuzz/seeds/session"
    ;;
  reply)
    add_all "$root/tests/fuzz/seeds/reply"
    while IFS= read -r -d '' f; do add "" "$f"; done < <(find "$root/resources/domains/examples" -name '*.pddl' -print0 | sort -z)
    while IFS= read -r -d '' f; do
      add "" "$f"
    done < <(find "$root/tests/data/script" -name 'ok_*.py' -print0 | sort -z)
    ;;
  rtde)
    run_tool fuzz_seed_rtde
    add_all "$root/tests/fuzz/seeds/rtde"
    ;;
esac

echo "make_seeds: $n $name seeds in $out"
