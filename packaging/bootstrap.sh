#!/usr/bin/env bash
# The README's two commands. Each does every step itself on a fresh Debian 12 machine:
# installs the packages, configures, builds (Release), then
#   run   starts the operator window, or the headless CLI demo when there is no display
#   test  runs the whole ctest suite with QT_QPA_PLATFORM=offscreen (non-zero on failure)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-}
case "$mode" in
  run | test) shift ;;
  *)
    echo "usage: packaging/bootstrap.sh run [operator options...] | test [ctest options...]" >&2
    exit 2
    ;;
esac

"$root/packaging/install-deps.sh"

cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release
cmake --build --preset release -j "$jobs"

if [ "$mode" = test ]; then
  export QT_QPA_PLATFORM=offscreen
  export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
  chmod 0700 "$XDG_RUNTIME_DIR"
  exec ctest --preset release -j "$jobs" "$@"
fi

bin="$root/build/release/app"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  # Without options: the stacking cell with the simulated LLM, ready for Describe.
  if [ "$#" -eq 0 ]; then set -- --scene "$root/resources/scenes/stack.scene.json"; fi
  exec "$bin/operator/nesyplan-operator" "$@"
fi

echo "No display (DISPLAY and WAYLAND_DISPLAY are unset): running the headless CLI demo instead."
echo "(On a desktop, packaging/bootstrap.sh run opens the operator window.)"
echo
domain="$root/resources/domains/blocksworld.pddl"
for task in pickplace stack rearrange; do
  problem="$root/resources/domains/examples/$task.pddl"
  echo "== $task: check the problem, then validate its plan"
  "$bin/nesyplan" check "$domain" "$problem"
  "$bin/nesyplan" validate "$domain" "$problem" "$root/resources/domains/examples/$task.plan"
  echo
done
echo "== a broken problem, as an LLM might write it"
"$bin/nesyplan" check "$domain" "$root/tests/data/pddl/bad/06-space-in-name.pddl" || true
echo
echo "== the whole pipeline on the stacking cell (simulated LLM, simulated cell)"
"$bin/nesyplan" run --scene "$root/resources/scenes/stack.scene.json" --execute sim \
  --goal "Stack the blocks in a new order at the right side of the table. Red at the bottom, green in the middle, and blue at the top."
echo
echo "== parse + check speed"
"$bin/nesyplan" bench parse --runs 3
