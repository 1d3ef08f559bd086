#!/usr/bin/env bash
# The same case for a few hundred steps with 1 and 2 threads gives byte-identical timeseries.csv;
# and so do the pair engine's AVX2 and baseline builds (SLAMSPH_PAIR_BUILD=avx2, baseline) against
# the best build the machine has (AVX-512 where it has it, whose gather runs the pair terms on a
# vector type of its own), also with the viscosity switch and approaching-only viscosity, and with
# the riemann scheme (physics.scheme = riemann).
set -eu
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set resolution.dp=0.02 --set time.settle=0.004 --set time.end=0.012
        --set plate.drop_height=0.005 --set physics.water_sound_speed=14 --set output.interval=1e-4
        --set output.snapshot_interval=0 --quiet)
for mode in default switch-approaching riemann; do
  variant=()
  if [ $mode = switch-approaching ]; then
    variant=(--set physics.viscosity_switch=morris_monaghan --set physics.viscosity=approaching)
  elif [ $mode = riemann ]; then
    variant=(--set physics.scheme=riemann)
  fi
  for threads in 1 2; do
    "$slamsph" run "$case_file" --threads $threads --out "$work/$mode-t$threads" "${common[@]}" \
      ${variant[@]+"${variant[@]}"}
  done
  steps=$(grep -o '"steps": [0-9]*' "$work/$mode-t1/summary.json")
  rows=$(($(wc -l < "$work/$mode-t1/timeseries.csv") - 1))
  echo "$mode: $steps, $rows rows"
  [ "$rows" -gt 100 ]
  cmp "$work/$mode-t1/timeseries.csv" "$work/$mode-t2/timeseries.csv"
  echo "$mode: byte-identical with 1 and 2 threads"
  for build in avx2 baseline; do
    SLAMSPH_PAIR_BUILD=$build "$slamsph" run "$case_file" --threads 2 --out "$work/$mode-$build" \
      "${common[@]}" ${variant[@]+"${variant[@]}"}
    cmp "$work/$mode-t1/timeseries.csv" "$work/$mode-$build/timeseries.csv"
    echo "$mode: byte-identical with the pair engine's $build build"
  done
done
# different computations: identical files would mean an option is ignored
for other in switch-approaching riemann; do
  if cmp -s "$work/default-t1/timeseries.csv" "$work/$other-t1/timeseries.csv"; then
    echo "default and $other gave the same bits"; exit 1
  fi
done
