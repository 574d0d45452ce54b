#!/usr/bin/env bash
# tools/screenshots.sh [BUILD_DIR]: the README's screenshots, from the real app.
#
# Runs the pipeline with `nesyplan run` (simulated LLM, simulated cell) to make sessions in
# the window's main states, then renders each with `nesyplan-operator --screenshot` (the
# window at 1600x1000, default layout) under the offscreen platform into docs/screenshots/.
# BUILD_DIR defaults to build/release; it is configured when new, and the two programs are
# brought up to date first. Deterministic: fixed scene, goal and seeds.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
out="$root/docs/screenshots"

cli="$build/app/nesyplan"
gui="$build/app/operator/nesyplan-operator"
# Up to date first (a no-op when they are): the pictures are of the sources as they are.
[ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNESY_BUILD_GUI=ON
cmake --build "$build" --target nesyplan nesyplan-operator

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export QT_QPA_PLATFORM=offscreen
export XDG_RUNTIME_DIR="$tmp/xdg"
mkdir -m 0700 "$XDG_RUNTIME_DIR"
# A fresh home: no remembered layout, settings or recovery file changes the pictures.
export HOME="$tmp/home" XDG_CONFIG_HOME="$tmp/home/.config" XDG_DATA_HOME="$tmp/home/.local/share"
mkdir -p "$HOME"
mkdir -p "$out"

scene="$root/resources/scenes/stack.scene.json"
goal="Stack the blocks in a new order at the right side of the table. Red at the bottom, green in the middle, and blue at the top."

# run NAME ARGS...: `nesyplan run` on the stacking cell, the session into $tmp/NAME.nesy,
# the printed attempts into $tmp/NAME.log. The exit status is the run's outcome (1: failure).
run() {
  local name=$1
  shift
  "$cli" run --scene "$scene" --goal "$goal" --session "$tmp/$name.nesy" "$@" >"$tmp/$name.log" 2>&1 || true
  [ -f "$tmp/$name.nesy" ] || {
    cat "$tmp/$name.log" >&2
    echo "screenshots: nesyplan run wrote no session for $name" >&2
    exit 1
  }
}

# expect NAME PATTERN: the run's printed attempts must show PATTERN (the state it is for).
expect() {
  grep -qE "$2" "$tmp/$1.log" || {
    cat "$tmp/$1.log" >&2
    echo "screenshots: the $1 run did not end as expected (no match for '$2')" >&2
    exit 1
  }
}

# shot NAME ARGS...: the window with ARGS, into docs/screenshots/NAME.png.
shot() {
  local name=$1
  shift
  # Its stderr is shown only on failure: the offscreen plugin's notices are noise here.
  "$gui" "$@" --screenshot "$out/$name.png" 2>"$tmp/$name.err" || {
    cat "$tmp/$name.err" >&2
    echo "screenshots: nesyplan-operator could not render $name" >&2
    exit 1
  }
  echo "  docs/screenshots/$name.png"
}

echo "screenshots: sessions"
# (b) A failed check: the first seed whose first problem has a syntax error; no replans, so
# the session ends on that check with the diagnostic in the editor and the attempts.
found=""
# 43 is the first such seed today; the others in case the simulator changes.
for seed in 43 $(seq 1 60); do
  run check-failed --seed "$seed" --sim-faults paper --max-replans 0 --execute none
  if grep -qE '^#[0-9]+ +check +problem\.syntax' "$tmp/check-failed.log"; then
    found=$seed
    break
  fi
done
[ -n "$found" ] || { echo "screenshots: no seed in 1..60 (or 43) gives a syntax error on the first check" >&2; exit 1; }
echo "  check-failed: seed $found"
# (c) A clean dry-run: plan, program and the timeline of both arms' motions.
run dry-run --sim-faults none --execute none
expect dry-run '^outcome: success'
# (d) Approved and executed on the simulated cell, goal reached.
run executed --sim-faults none --execute sim
expect executed '^goal reached: yes'

echo "screenshots: rendering"
shot scene-opened --lang en --scene "$scene"
# The compact layout a 1280x720 screen gets: every dock and the status bar on screen.
shot scene-opened-1280x720 --lang en --scene "$scene" --screenshot-size 1280x720
shot executed-1280x720 --lang en --session "$tmp/executed.nesy" --screenshot-size 1280x720
shot check-failed --lang en --session "$tmp/check-failed.nesy"
shot dry-run --lang en --session "$tmp/dry-run.nesy"
shot executed --lang en --session "$tmp/executed.nesy"
shot executed-ko --lang ko --session "$tmp/executed.nesy"
