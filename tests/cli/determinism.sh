#!/usr/bin/env bash
# The same case for a few hundred steps with 1 and 2 threads gives byte-identical timeseries.csv,
# with the pair sum in double and in float (physics.pair_precision, docs/method.md C25), gathered
# and symmetric (physics.pair_sum, C26); and so do the pair sum's AVX2 and baseline builds
# (SLAMSPH_PAIR_BUILD=avx2, baseline) against the best build the machine has (AVX-512 where it
# has it, whose gather is code of its own), also with the viscosity switch and approaching-only
# viscosity.
set -eu
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set resolution.dp=0.02 --set time.settle=0.004 --set time.end=0.012
        --set plate.drop_height=0.005 --set physics.water_sound_speed=14 --set output.interval=1e-4 --set output.snapshot_interval=0 --quiet)
for pair_sum in gather symmetric; do
  for precision in double float; do
    mode=$precision-$pair_sum
    for threads in 1 2; do
      "$slamsph" run "$case_file" --threads $threads --out "$work/$mode-t$threads" "${common[@]}" \
        --set physics.pair_precision=$precision --set physics.pair_sum=$pair_sum
    done
    steps=$(grep -o '"steps": [0-9]*' "$work/$mode-t1/summary.json")
    rows=$(($(wc -l < "$work/$mode-t1/timeseries.csv") - 1))
    echo "$mode: $steps, $rows rows"
    [ "$rows" -gt 100 ]
    cmp "$work/$mode-t1/timeseries.csv" "$work/$mode-t2/timeseries.csv"
    echo "$mode: byte-identical with 1 and 2 threads"
    for build in avx2 baseline; do
      SLAMSPH_PAIR_BUILD=$build "$slamsph" run "$case_file" --threads 2 --out "$work/$mode-$build" \
        "${common[@]}" --set physics.pair_precision=$precision --set physics.pair_sum=$pair_sum
      cmp "$work/$mode-t1/timeseries.csv" "$work/$mode-$build/timeseries.csv"
      echo "$mode: byte-identical with the pair sum's $build build"
    done
  done
done
# the gather's other variants (nu per particle with the viscosity switch, viscosity on approaching
# pairs only), in both precisions, against the AVX2 and baseline builds
for precision in double float; do
  mode=$precision-switch-approaching
  variant=(--set physics.pair_precision=$precision --set physics.viscosity_switch=morris_monaghan
           --set physics.viscosity=approaching)
  "$slamsph" run "$case_file" --threads 2 --out "$work/$mode" "${common[@]}" "${variant[@]}"
  for build in avx2 baseline; do
    SLAMSPH_PAIR_BUILD=$build "$slamsph" run "$case_file" --threads 2 --out "$work/$mode-$build" \
      "${common[@]}" "${variant[@]}"
    cmp "$work/$mode/timeseries.csv" "$work/$mode-$build/timeseries.csv"
    echo "$mode: byte-identical with the pair sum's $build build"
  done
done
# different computations: identical files would mean an option is ignored
for pair in "double-gather float-gather" "double-gather double-symmetric" "float-gather float-symmetric" \
  "double-gather double-switch-approaching"; do
  set -- $pair
  if cmp -s "$work/$1-t1/timeseries.csv" "$work/$2-t1/timeseries.csv"; then
    echo "$1 and $2 gave the same bits"; exit 1
  fi
done
