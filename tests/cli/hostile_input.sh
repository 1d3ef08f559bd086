#!/usr/bin/env bash
# Hostile case files: `slamsph check` must refuse each malformed one cleanly, with a message, and
# accept the ones that are valid by design.
#
# usage: hostile_input.sh SLAMSPH_BINARY HOSTILE_CASES_DIR
#
# The first line of each FILE.toml says what is expected:
#   "# ... expect: FRAGMENT"  malformed: exit 2, FRAGMENT (the rest of the line) appears in stderr
#   "# valid ..."             valid by design: exit 0
# A zero-byte file has no first line: it is the empty case (every key at its default), valid.
# Every file: no crash (exit >= 128) and no hang (timeout 20 s, exit 124).
set -u
slamsph=$1
dir=$2
passed=0 failed=0
err=$(mktemp)
trap 'rm -f "$err"' EXIT

for file in "$dir"/*.toml; do
  [ -e "$file" ] || continue
  name=$(basename "$file")
  first=$(head -n 1 "$file" | tr -d '\0')
  if [ ! -s "$file" ] || [[ $first == "# valid"* ]]; then
    expect=""
  elif [[ $first == *"expect: "* ]]; then
    expect=${first#*expect: }
  else
    echo "FAIL $name: first line says neither '# valid' nor 'expect: FRAGMENT'"
    failed=$((failed + 1))
    continue
  fi

  timeout 20 "$slamsph" check "$file" > /dev/null 2> "$err"
  rc=$?
  message=$(head -c 300 "$err" | tr -d '\0' | tr '\n' ' ')
  if [ "$rc" -eq 124 ]; then
    verdict="hung (timeout after 20 s)"
  elif [ "$rc" -ge 128 ]; then
    verdict="crashed (exit $rc, signal $((rc - 128)))"
  elif [ -z "$expect" ]; then
    [ "$rc" -eq 0 ] && verdict="" || verdict="valid file refused (exit $rc)"
  elif [ "$rc" -eq 0 ]; then
    verdict="accepted, expected refusal with '$expect'"
  elif [ "$rc" -ne 2 ]; then
    verdict="exit $rc, expected 2"
  elif ! grep -qF -- "$expect" "$err"; then
    verdict="stderr lacks '$expect'"
  else
    verdict=""
  fi

  if [ -z "$verdict" ]; then
    echo "ok   $name: exit $rc${message:+: $message}"
    passed=$((passed + 1))
  else
    echo "FAIL $name: $verdict${message:+; stderr: $message}"
    failed=$((failed + 1))
  fi
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
