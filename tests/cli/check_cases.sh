#!/usr/bin/env bash
# Every shipped case file loads, validates and resolves.
set -eu
slamsph=$1 cases=$2
count=0
for f in "$cases"/*.toml "$cases"/validation/*.toml; do
  [ -e "$f" ] || continue
  "$slamsph" check "$f" > /dev/null
  count=$((count + 1))
done
echo "$count case files checked"
[ "$count" -ge 3 ]
