#!/usr/bin/env bash
# Every shipped case file loads, validates and resolves, with its own scheme and with
# physics.scheme = riemann; under riemann a key that means nothing there and is set in the file
# (plate_drop.toml sets physics.alpha) is named in a warning, and the run is not refused.
set -eu
slamsph=$1 cases=$2
count=0
for f in "$cases"/*.toml "$cases"/validation/*.toml; do
  [ -e "$f" ] || continue
  "$slamsph" check "$f" > /dev/null
  "$slamsph" check "$f" --set physics.scheme=riemann > /dev/null 2>&1
  count=$((count + 1))
done
echo "$count case files checked, with both schemes"
[ "$count" -ge 3 ]
warnings=$("$slamsph" check "$cases/plate_drop.toml" --set physics.scheme=riemann 2>&1 >/dev/null)
grep -q "warning: .*plate_drop.toml:[0-9]*:[0-9]*: physics.alpha is set but means nothing" <<<"$warnings"
# and none with the scheme the file was written for
[ -z "$("$slamsph" check "$cases/plate_drop.toml" 2>&1 >/dev/null)" ]
echo "the riemann scheme names the yan2017 keys it ignores"
