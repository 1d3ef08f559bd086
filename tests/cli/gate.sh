#!/usr/bin/env bash
# The dam-break gate (water.gate, docs/method.md C19) on a small dam break (dp = 0.01):
#  1. while settling, the gate holds the column: its front moves less than 1 dp;
#  2. at release the gate's particles are removed (the frames before and after differ in size)
#     and the column runs out: by t = 0.05 s (T = t sqrt(2g/a) = 0.44) its front has advanced by
#     more than half of Martin & Moyce's Z - 1 = 0.11 at T = 0.41 (a = 0.25 m);
#  3. a run stopped after release and resumed is byte-identical to an uninterrupted one (the
#     checkpoint carries the opened gate);
#  4. a gate without settling, or as wide as the tank, is refused (exit 2).
set -u
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL $1"; failures=$((failures + 1)); }
common=(--set resolution.dp=0.01 --set water.gate=true --set time.settle=0.05
        --set time.damping_time=0.03 --set time.end=0.5 --set output.interval=1e-3
        --set output.snapshot_interval=0.04 --set output.water_front=true
        --set output.checkpoint_interval=0.01 --quiet --threads 1)

"$slamsph" run "$case_file" --out "$work/full" "${common[@]}" || fail "uninterrupted run"

/usr/bin/python3 - "$work/full" <<'PY' || fail "gate holds, then opens"
import csv, re, sys
run = sys.argv[1]
rows = list(csv.reader(open(f"{run}/timeseries.csv")))
header = [h.split(" ")[0] for h in rows[0]]
data = {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(header)}
dp = 0.01
settling = [x for t, x in zip(data["t"], data["water_front"]) if t < 0]
moved = max(settling) - min(settling)
assert moved < dp, f"the front moved {moved} m while the gate was closed"
print(f"ok   gate closed: the front moved {moved / dp:.3f} dp while settling")
front0 = settling[-1]
after = [x for t, x in zip(data["t"], data["water_front"]) if 0.049 <= t <= 0.051]
advance = after[0] - front0
assert advance > 0.5 * 0.11 * 0.25, f"the front advanced only {advance} m by t = 0.05 s"
print(f"ok   gate open: the front advanced {advance / dp:.1f} dp by t = 0.05 s")
pvd = open(f"{run}/particles.pvd").read()
frames = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)
def solid_count(name):
    text = open(f"{run}/{name}", "rb").read()
    return [int(n) for n in re.findall(rb'NumberOfPoints="(\d+)"', text)]
before = [solid_count(f) for t, f in frames if float(t) < 0][-1]
later = [solid_count(f) for t, f in frames if float(t) > 0][0]
assert before != later, "the frames before and after release hold the same particles"
print(f"ok   points per frame before / after release: {before} / {later}")
PY

"$slamsph" run "$case_file" --out "$work/term" "${common[@]}" &
pid=$!
for _ in $(seq 600); do
  [ -f "$work/term/timeseries.csv" ] && [ "$(wc -l < "$work/term/timeseries.csv")" -gt 90 ] && break
  sleep 0.02
done
kill -TERM "$pid"; wait "$pid"; rc=$?
[ "$rc" -eq 143 ] || fail "SIGTERM exit $rc (the run should still be going)"
"$slamsph" run --resume "$work/term" --quiet --threads 1 || fail "resume after release"
if cmp -s "$work/full/timeseries.csv" "$work/term/timeseries.csv"; then
  echo "ok   stopped after release and resumed: timeseries byte-identical"
else fail "resume after release: timeseries differs"; fi

"$slamsph" check "$case_file" --set water.gate=true --set time.settle=0 > /dev/null 2>&1
[ $? -eq 2 ] || fail "a gate without settling was not refused"
"$slamsph" check "$case_file" --set water.gate=true --set water.width=1.61 > /dev/null 2>&1
[ $? -eq 2 ] || fail "a gate as wide as the tank was not refused"

[ "$failures" -eq 0 ] && echo "gate: all checks passed"
exit "$failures"
