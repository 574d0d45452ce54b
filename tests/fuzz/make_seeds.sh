#!/usr/bin/env bash
# Builds the seed corpus for fuzz_pddl from the repository's own PDDL and plan files
# (nothing is copied into the repository). Each seed is the file with a one-byte mode
# prefix, as fuzz_pddl.cpp expects: "0" domain, "1" problem, "2" plan. Files whose header
# is neither a domain nor a problem (broken ones in tests/data/pddl/bad) are added in
# both modes 0 and 1. The hand-written seeds in tests/fuzz/seeds/ (already prefixed:
# action costs, functions, constants, either types, equality, broken plans) are added as
# they are.
#   tests/fuzz/make_seeds.sh [OUTDIR]        (default: build/fuzz/seeds)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$root/build/fuzz/seeds}"
rm -rf "$out"
mkdir -p "$out"

n=0
add() {  # add MODE FILE
  local mode="$1" file="$2" rel
  rel="${file#"$root"/}"
  { printf '%s' "$mode"; cat "$file"; } > "$out/$mode-${rel//\//_}"
  n=$((n + 1))
}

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

echo "make_seeds: $n seeds in $out"
