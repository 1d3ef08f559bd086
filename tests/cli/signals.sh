#!/usr/bin/env bash
# SIGINT and SIGTERM stop a run after the current step: exit 130 / 143, summary.json says
# "interrupted", and timeseries.csv holds only complete rows.
set -u
slamsph=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0
for sig in INT TERM; do
  out="$work/$sig"
  "$slamsph" run "$case_file" --set resolution.dp=0.02 --out "$out" --quiet &
  pid=$!
  for _ in $(seq 100); do [ -s "$out/timeseries.csv" ] && break; sleep 0.1; done
  sleep 0.5
  kill -s "$sig" "$pid"
  wait "$pid"; rc=$?
  expected=$([ "$sig" = INT ] && echo 130 || echo 143)
  columns=$(head -1 "$out/timeseries.csv" | awk -F, '{print NF}')
  bad_rows=$(awk -F, -v n="$columns" 'NF != n' "$out/timeseries.csv" | wc -l)
  if [ "$rc" -ne "$expected" ] || ! grep -q '"status": "interrupted"' "$out/summary.json" ||
     [ "$bad_rows" -ne 0 ] || [ "$(tail -c 1 "$out/timeseries.csv" | od -An -c | tr -d ' ')" != '\n' ]; then
    echo "FAIL SIG$sig: exit $rc (expected $expected), incomplete rows $bad_rows"; failures=$((failures + 1))
  else
    echo "ok   SIG$sig: exit $rc, $(($(wc -l < "$out/timeseries.csv") - 1)) complete rows"
  fi
done
echo "$((2 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
