#!/usr/bin/env bash
# Checkpoint and resume on a case with air and a moving plate:
#  1. a run stopped by SIGTERM and resumed gives a timeseries.csv byte-identical to an
#     uninterrupted run;
#  2. after kill -9 the folder holds complete CSV rows, complete .vtp frames and .pvd, and the run
#     resumed from its last periodic checkpoint is again byte-identical;
#  3. a checkpoint is refused for a different case and when damaged.
set -u
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL $1"; failures=$((failures + 1)); }
common=(--set resolution.dp=0.02 --set time.settle=0.01 --set time.end=0.06 --set plate.drop_height=0.01
        --set physics.water_sound_speed=14 --set output.interval=2e-4 --set output.snapshot_interval=0.01
        --set output.checkpoint_interval=0.01 --quiet)

"$slamsph" run "$case_file" --out "$work/full" "${common[@]}" || fail "uninterrupted run"

wait_for_rows() { # folder rows
  for _ in $(seq 300); do
    [ -f "$1/timeseries.csv" ] && [ "$(wc -l < "$1/timeseries.csv")" -gt "$2" ] && return 0
    sleep 0.05
  done
  return 1
}

# 1. SIGTERM, then --resume
"$slamsph" run "$case_file" --out "$work/term" "${common[@]}" &
pid=$!
wait_for_rows "$work/term" 120
kill -TERM "$pid"; wait "$pid"; rc=$?
[ "$rc" -eq 143 ] || fail "SIGTERM exit $rc"
grep -q '"status": "interrupted"' "$work/term/summary.json" || fail "summary not interrupted"
"$slamsph" run --resume "$work/term" --quiet || fail "resume after SIGTERM"
if cmp -s "$work/full/timeseries.csv" "$work/term/timeseries.csv"; then
  echo "ok   SIGTERM + resume: timeseries byte-identical"
else fail "SIGTERM + resume: timeseries differs"; fi

# 2. kill -9 after the second periodic checkpoint
"$slamsph" run "$case_file" --out "$work/kill" "${common[@]}" &
pid=$!
wait_for_rows "$work/kill" 160
kill -KILL "$pid"; wait "$pid" 2>/dev/null
columns=$(head -1 "$work/kill/timeseries.csv" | awk -F, '{print NF}')
bad=$(awk -F, -v n="$columns" 'NF != n' "$work/kill/timeseries.csv" | wc -l)
[ "$bad" -eq 0 ] || fail "kill -9 left $bad incomplete CSV rows"
for f in "$work"/kill/frames/*.vtp "$work/kill/particles.pvd"; do
  tail -c 12 "$f" | grep -q '</VTKFile>' || fail "incomplete $f"
done
ls "$work"/kill/*.tmp "$work"/kill/frames/*.tmp >/dev/null 2>&1 && echo "note: a temporary file was left (never read)"
"$slamsph" run --resume "$work/kill" --quiet || fail "resume after kill -9"
if cmp -s "$work/full/timeseries.csv" "$work/kill/timeseries.csv"; then
  echo "ok   kill -9 + resume: files valid, timeseries byte-identical"
else fail "kill -9 + resume: timeseries differs"; fi

# 3. refusals
cp -r "$work/term" "$work/other"
sed -i 's/^alpha = .*/alpha = 0.25/' "$work/other/case.resolved.toml"
out=$("$slamsph" run --resume "$work/other" --quiet 2>&1); rc=$?
{ [ "$rc" -eq 2 ] && grep -q "different case" <<<"$out"; } || fail "different case accepted (rc $rc): $out"
cp -r "$work/term" "$work/damaged"
printf '\x55' | dd of="$work/damaged/checkpoint.bin" bs=1 seek=200 conv=notrunc status=none
out=$("$slamsph" run --resume "$work/damaged" --quiet 2>&1); rc=$?
{ [ "$rc" -eq 2 ] && grep -q "checksum" <<<"$out"; } || fail "damaged checkpoint accepted (rc $rc): $out"
out=$("$slamsph" run "$case_file" --out "$work/full" --quiet 2>&1); rc=$?
{ [ "$rc" -eq 2 ] && grep -q "holds another run" <<<"$out"; } || fail "overwrote a run folder (rc $rc)"
[ "$failures" -eq 0 ] && echo "ok   refusals: different case, damaged checkpoint, occupied folder"
echo "$((3 - failures < 0 ? 0 : 3 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
