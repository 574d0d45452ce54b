#!/usr/bin/env bash
# A stand-in for Fast Downward's driver (fast-downward.py) for the adapter's tests: it
# parses the arguments as the driver does and then behaves as FAKE_FD_MODE says, or, when
# that is unset, as the problem's name says ("(problem fake-unsolvable)" → unsolvable).
#
# Modes:
#   solve        writes sas_plan with the optimal plan of resources/domains/examples/stack.pddl, exit 0
#   anytime      writes sas_plan.1 (cost 10) and sas_plan.2 (cost 8), exit 2 (plan found, out of time)
#   unsolvable   exit 11 (search unsolvable)
#   translate-unsolvable  exit 10
#   out-of-time  exit 23 (search out of time)
#   out-of-memory  exit 22 (search out of memory)
#   crash        error text on stderr, exit 32 (search critical error)
#   hang         spawns a sleeping child, writes its pid to the log, and sleeps forever
#   garbage      writes garbage to sas_plan, exit 0
#   no-plan      exit 0 without a plan file
# FAKE_FD_LOG, if set, names a file that receives "pid: PID", "cwd: ...", "args: ...", "child: PID".
#
# Exit codes as in Fast Downward's driver/returncodes.py. Bash only (no python).

set -u

alias_name=""
time_limit=""
memory_limit=""
plan_file="sas_plan"
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --alias) alias_name="${2-}"; shift 2 || exit 36 ;;
    --alias=*) alias_name="${1#--alias=}"; shift ;;
    --overall-time-limit) time_limit="${2-}"; shift 2 || exit 36 ;;
    --overall-time-limit=*) time_limit="${1#--overall-time-limit=}"; shift ;;
    --overall-memory-limit) memory_limit="${2-}"; shift 2 || exit 36 ;;
    --overall-memory-limit=*) memory_limit="${1#--overall-memory-limit=}"; shift ;;
    --plan-file) plan_file="${2-}"; shift 2 || exit 36 ;;
    --*) echo "fast-downward.py: error: unrecognized arguments: $1" >&2; exit 36 ;;
    *) files+=("$1"); shift ;;
  esac
done

log() {
  if [ -n "${FAKE_FD_LOG-}" ]; then echo "$1" >>"$FAKE_FD_LOG"; fi
}
log "pid: $$"
log "cwd: $PWD"
log "args: alias=$alias_name time-limit=$time_limit memory-limit=$memory_limit files=${files[*]-}"

if [ ${#files[@]} -ne 2 ]; then
  echo "fast-downward.py: error: expected a domain and a problem file" >&2
  exit 36
fi
domain="${files[0]}"
problem="${files[1]}"
if [ ! -r "$domain" ] || [ ! -r "$problem" ]; then
  echo "fast-downward.py: error: cannot read $domain or $problem" >&2
  exit 36
fi
case "$alias_name" in
  *fdss*)
    if [ -z "$time_limit" ]; then
      echo "Error: The portfolio $alias_name requires a time limit. Please pass --search-time-limit or --overall-time-limit to fast-downward.py." >&2
      exit 36
    fi
    ;;
esac

mode="${FAKE_FD_MODE-}"
if [ -z "$mode" ]; then
  name="$(tr -s ' \t\n' '   ' <"$problem" | grep -o -i '(problem [^)]*' | head -n 1 | sed 's/^(problem //')"
  case "$name" in
    fake-*) mode="${name#fake-}" ;;
    *) mode="solve" ;;
  esac
fi

statistics() {
  echo "[t=0.01s, 9000 KB] Expanded $1 state(s)."
  echo "[t=0.01s, 9000 KB] Reopened 0 state(s)."
  echo "[t=0.01s, 9000 KB] Evaluated $2 state(s)."
  echo "[t=0.01s, 9000 KB] Generated $3 state(s)."
  echo "[t=0.01s, 9000 KB] Search time: 0.01s"
}

stack_plan() {
  cat <<'PLAN'
(unstack blue red)
(putdown blue t1)
(unstack red green)
(putdown red t6)
(pickup green t2)
(stack green red)
(pickup blue t1)
(stack blue green)
; cost = 8 (unit cost)
PLAN
}

case "$mode" in
  solve)
    echo "INFO     Running translator."
    echo "INFO     Running search (release)."
    statistics 9 20 25
    stack_plan >"$plan_file"
    exit 0
    ;;
  anytime)
    statistics 30 60 90
    cat >"$plan_file.1" <<'PLAN'
(unstack blue red)
(putdown blue t1)
(pickup blue t1)
(putdown blue t3)
(unstack red green)
(putdown red t6)
(pickup green t2)
(stack green red)
(pickup blue t3)
(stack blue green)
; cost = 10 (unit cost)
PLAN
    stack_plan >"$plan_file.2"
    exit 2
    ;;
  unsolvable)
    statistics 40 40 120
    echo "Completely explored state space -- no solution!"
    exit 11
    ;;
  translate-unsolvable)
    echo "Goal violates a mutex! Generating unsolvable task..."
    exit 10
    ;;
  out-of-time)
    echo "Time limit reached. Abort search." >&2
    exit 23
    ;;
  out-of-memory)
    echo "Failed to allocate memory." >&2
    exit 22
    ;;
  crash)
    echo "Peak memory: 9000 KB"
    echo "search: critical error: something went wrong in the fake search" >&2
    exit 32
    ;;
  hang)
    sleep 100000 &
    log "child: $!"
    while true; do sleep 100000; done
    ;;
  garbage)
    printf 'this is not a plan\n\001\002\003 (unstack blue\n' >"$plan_file"
    exit 0
    ;;
  no-plan)
    exit 0
    ;;
  *)
    echo "fake-fast-downward: unknown mode $mode" >&2
    exit 35
    ;;
esac
