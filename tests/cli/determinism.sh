#!/usr/bin/env bash
# The same case for a few hundred steps with 1 and 2 threads gives byte-identical timeseries.csv,
# with the pair sum in double and in float (physics.pair_precision, docs/method.md C25).
set -eu
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set resolution.dp=0.02 --set time.settle=0.004 --set time.end=0.012
        --set plate.drop_height=0.005 --set physics.water_sound_speed=14 --set output.interval=1e-4 --set output.snapshot_interval=0 --quiet)
for precision in double float; do
  for threads in 1 2; do
    "$slamsph" run "$case_file" --threads $threads --out "$work/$precision-t$threads" "${common[@]}" \
      --set physics.pair_precision=$precision
  done
  steps=$(grep -o '"steps": [0-9]*' "$work/$precision-t1/summary.json")
  rows=$(($(wc -l < "$work/$precision-t1/timeseries.csv") - 1))
  echo "$precision: $steps, $rows rows"
  [ "$rows" -gt 100 ]
  cmp "$work/$precision-t1/timeseries.csv" "$work/$precision-t2/timeseries.csv"
  echo "$precision: byte-identical with 1 and 2 threads"
done
# the two precisions are different computations: identical files would mean the option is ignored
if cmp -s "$work/double-t1/timeseries.csv" "$work/float-t1/timeseries.csv"; then
  echo "the float pair sum gave the same bits as the double one"; exit 1
fi
