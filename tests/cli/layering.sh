#!/usr/bin/env bash
# The folders of src/slamsph form layers: a file may include headers of its own folder and of the
# folders before it in this list, never of one after it (so that no include cycle can form).
#   core case particles neighbors physics bodies scene solver observe io pipeline tools app
# scene sits after bodies: a Scene holds the ParticleSet and the RigidBody list it builds. tools/
# counts as one folder with its subfolders (render/, study/).
# Usage: layering.sh SOURCE_ROOT (the folder holding src/slamsph)
set -euo pipefail
root=${1:?usage: layering.sh SOURCE_ROOT}
layers=(core case particles neighbors physics bodies scene solver observe io pipeline tools app)

declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

cd "$root/src/slamsph"
failures=0
files=0
while IFS= read -r file; do
  files=$((files + 1))
  folder=${file%%/*}
  if [[ -z ${rank[$folder]+set} ]]; then
    echo "layering: $file: folder '$folder' is not in the list of layers" >&2
    failures=$((failures + 1))
    continue
  fi
  while IFS= read -r hit; do
    line=${hit%%:*}
    dependency=$(sed -E 's|.*#include "slamsph/([^/"]+)/.*|\1|' <<<"${hit#*:}")
    if [[ -z ${rank[$dependency]+set} ]]; then
      echo "layering: $file:$line includes unknown folder '$dependency'" >&2
      failures=$((failures + 1))
    elif ((rank[$dependency] > rank[$folder])); then
      echo "layering: $file:$line: $folder/ includes $dependency/, a later layer" >&2
      failures=$((failures + 1))
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"slamsph/' "$file" || true)
done < <(find . -type f \( -name '*.hpp' -o -name '*.cpp' \) | sed 's|^\./||' | sort)

if ((files == 0)); then
  echo "layering: no source files under $root/src/slamsph" >&2
  exit 1
fi
if ((failures > 0)); then
  echo "layering: $failures include(s) against the layer order ${layers[*]}" >&2
  exit 1
fi
echo "layering: $files files, every include follows ${layers[*]}"
