#!/usr/bin/env bash
# Runs every `musb` subcommand over the default home and fails if one leaks or misuses memory.
#   tests/leaks/run-musb-leaks.sh [MUSB_BINARY]
# A binary built with AddressSanitizer (preset asan) is checked by LeakSanitizer at exit; any
# other binary runs under valgrind (definite and indirect leaks and memory errors count).
# Each step prints one line: the command, its exit code, and "clean" or what was found.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
musb=${1:-$source_dir/build-asan/app/musb/musb}
home=$source_dir/floorplans/default-home.json
scratch=$(mktemp -d "${TMPDIR:-/tmp}/musb-leaks.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR=$scratch
[ -x "$musb" ] || { echo "no musb binary at $musb" >&2; exit 2; }

if nm "$musb" 2>/dev/null | grep __asan_init >/dev/null; then # no -q: pipefail and SIGPIPE
  tool=lsan
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:exitcode=97"
  export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  wrap=()
else
  tool=valgrind
  command -v valgrind >/dev/null || { echo "valgrind is not installed" >&2; exit 2; }
  # --undef-value-errors=no: SQLite, inside Qt's plugin (unloaded before exit, so unnamed), scans
  # the SQL text of a QString past its end in word-sized reads; memcheck reports that as a
  # conditional jump on uninitialised bytes (seen on `db init`). The leak check is unaffected.
  wrap=(valgrind --quiet --leak-check=full --show-leak-kinds=definite,indirect --undef-value-errors=no
        --errors-for-leak-kinds=definite,indirect --error-exitcode=97
        --suppressions="$here/valgrind.supp" --num-callers=30)
fi
echo "leak check of $musb with $tool"

failures=0
# step NAME EXPECTED_EXIT_CODE ARGS…: runs musb ARGS under the tool.
step() {
  local name=$1 expected=$2; shift 2
  local log=$scratch/$name.log
  "${wrap[@]}" "$musb" "$@" >"$log" 2>&1
  local code=$?
  if [ "$code" -eq 97 ] || grep -q -E "ERROR: (LeakSanitizer|AddressSanitizer)|runtime error:|definitely lost: [1-9]" "$log"; then
    echo "LEAK/ERROR  $name (exit $code)"; grep -E -A12 "ERROR:|runtime error:|definitely lost|Invalid" "$log" | head -60
    failures=$((failures + 1))
  elif [ "$code" -ne "$expected" ]; then
    echo "FAILED      $name (exit $code, expected $expected)"; tail -n 20 "$log"
    failures=$((failures + 1))
  else
    echo "clean       $name (exit $code)"
  fi
}

query=(--find r01,r05,r09 --at 13:30 --deadline 14:00 --date 2024-03-04)
db=$scratch/musb.sqlite
step validate   0 validate "$home"
step plan       0 plan "$home" "${query[@]}" --seen r01@games@13:10 --json --png "$scratch/plan.png" --svg "$scratch/plan.svg"
step inspect    0 inspect "$home" --resident r05 --at 14:05 --component combined --date 2024-03-04
step priority   0 inspect "$home" --component priority --find r01,r05 --at 13:30 --deadline 14:00 --time 13:40 --date 2024-03-04
step bench      0 bench "$home" --k 1,3 --horizon 10
step simulate   0 simulate "$home" "${query[@]}" --strategy musb --seed 3 --png "$scratch/sim.png"
step experiment 0 experiment "$home" --runs 2 --n 2 --deadlines 10 --strategies musb,wiw,random --threads 2 --csv "$scratch/e.csv"
step db-init    0 db init --db "$db"
step db-import  0 db import --db "$db" "$home"
name=$(grep -m1 -o '"name": *"[^"]*"' "$home" | sed 's/.*: *"\(.*\)"/\1/') # the home's name
step db-list    0 db list --db "$db"
today=$(date +%F) # detections older than the retention (30 days) are not recorded
step detect     0 detect --db "$db" --home "$name" r01@games@00:10 r05@c01@00:20 --date "$today"
step learn      0 learn --db "$db" --home "$name" --date "$today"
step plan-db    0 plan --db "$db" --home "$name" "${query[@]}"
step db-export  0 db export --db "$db" --home "$name" --output "$scratch/exported.json"
step db-forget  0 db forget --db "$db" --home "$name" r05
step validate-bad 1 validate "$scratch/missing.json"

# robot-sim and dispatch against each other: the simulator on a free port, a dispatch that follows
# the search for a few simulated minutes, then SIGINT for the simulator (it quits cleanly).
port=""
for _ in $(seq 1 50); do
  candidate=$(( 20000 + RANDOM % 40000 ))
  if ! (exec 3<>"/dev/tcp/127.0.0.1/$candidate") 2>/dev/null; then port=$candidate; break; fi
done
"${wrap[@]}" "$musb" robot-sim "$home" --listen "127.0.0.1:$port" --speedup 120 --date 2024-03-04 \
  >"$scratch/robot-sim.log" 2>&1 &
sim=$!
for _ in $(seq 1 100); do
  (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && break
  sleep 0.2
done
step dispatch 0 dispatch "$home" --robot "ws://127.0.0.1:$port" --find r01,r05 --at 13:30 --deadline 13:40 \
  --date 2024-03-04 --follow
kill -INT "$sim"
wait "$sim"
code=$?
if [ "$code" -eq 97 ] || grep -q -E "ERROR: (LeakSanitizer|AddressSanitizer)|runtime error:|definitely lost: [1-9]" "$scratch/robot-sim.log"; then
  echo "LEAK/ERROR  robot-sim (exit $code)"; grep -E -A12 "ERROR:|runtime error:|definitely lost" "$scratch/robot-sim.log" | head -60
  failures=$((failures + 1))
elif [ "$code" -ne 0 ]; then
  echo "FAILED      robot-sim (exit $code)"; tail -n 20 "$scratch/robot-sim.log"
  failures=$((failures + 1))
else
  echo "clean       robot-sim (exit $code)"
fi

echo "$failures step(s) with findings"
[ "$failures" -eq 0 ]
