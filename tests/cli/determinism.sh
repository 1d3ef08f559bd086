#!/usr/bin/env bash
# The same case for a few hundred steps with 1 and 2 threads gives byte-identical timeseries.csv.
set -eu
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set resolution.dp=0.02 --set time.settle=0.004 --set time.end=0.012
        --set plate.drop_height=0.005 --set physics.water_sound_speed=14 --set output.interval=1e-4 --set output.snapshot_interval=0 --quiet)
"$slamsph" run "$case_file" --threads 1 --out "$work/t1" "${common[@]}"
"$slamsph" run "$case_file" --threads 2 --out "$work/t2" "${common[@]}"
steps=$(grep -o '"steps": [0-9]*' "$work/t1/summary.json")
rows=$(($(wc -l < "$work/t1/timeseries.csv") - 1))
echo "$steps, $rows rows"
[ "$rows" -gt 100 ]
cmp "$work/t1/timeseries.csv" "$work/t2/timeseries.csv"
echo "byte-identical with 1 and 2 threads"
