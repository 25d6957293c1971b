#!/bin/sh
# ctest driver: stock roslibjs VERSION against `musb robot-sim`. Exit 77 (ctest: skipped, never
# passed) when node or npm is missing or the package cannot be installed from the npm registry.
# usage: run-roslibjs.sh VERSION PREFIX MUSB HOME SCRIPT
set -u
version=$1 prefix=$2 musb=$3 home=$4 script=$5
command -v node >/dev/null 2>&1 || { echo "skipped: no node"; exit 77; }
command -v npm >/dev/null 2>&1 || { echo "skipped: no npm"; exit 77; }
if [ ! -f "$prefix/node_modules/roslib/package.json" ] || \
   ! grep -q "\"version\": *\"$version" "$prefix/node_modules/roslib/package.json"; then
    mkdir -p "$prefix"
    timeout 300 npm install --prefix "$prefix" --no-audit --no-fund --no-save "roslib@$version" >"$prefix/npm.log" 2>&1 || {
        echo "skipped: npm could not install roslib@$version (see $prefix/npm.log)"; exit 77; }
fi
# In-floor points for the goal: the first few distinct waypoints of a plan from the Games Room.
points=$("$musb" plan "$home" --find r13 --at 14:00 --deadline +20 --date 2024-03-12 --json | node -e '
let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => {
  const w = JSON.parse(s).waypoints.map((p) => [p.x, p.y]);
  const out = [];
  for (const p of w) if (!out.length || Math.hypot(p[0] - out.at(-1)[0], p[1] - out.at(-1)[1]) > 0.5) out.push(p);
  console.log(JSON.stringify(out.slice(0, 4)));
});') || { echo "musb plan failed"; exit 1; }
out=$(mktemp) err=$(mktemp)
"$musb" robot-sim "$home" --listen 127.0.0.1:0 --speedup 50 --date 2024-03-12 >"$out" 2>"$err" &
sim=$!
trap 'kill $sim 2>/dev/null; wait $sim 2>/dev/null; rm -f "$out" "$err"' EXIT
i=0
until grep -q "listening on" "$out"; do
    i=$((i + 1)); [ $i -gt 600 ] && { echo "robot-sim did not start"; cat "$err"; exit 1; }
    sleep 0.1
done
url=$(sed -n 's/.*listening on \(ws:\/\/[^ ]*\).*/\1/p' "$out")
timeout 120 node "$script" "$prefix" "$url" "$points"
status=$?
[ $status -ne 0 ] && tail -20 "$err"
exit $status
