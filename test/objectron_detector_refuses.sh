#!/usr/bin/env bash
# objectron_detector says clearly when it has no model (or no MediaPipe) and exits 1, naming the files it needs.
# Arg: the build directory.
set -eo pipefail
build=$(cd "$1" && pwd)
source "$(dirname "$0")/helpers/roscore.sh"
empty=$(mktemp -d)
status=0
out=$(timeout 30 /usr/bin/python3 "$(dirname "$0")/../scripts/objectron_detector" _model_dir:="$empty" 2>&1) || status=$?
rmdir "$empty"
if [ "$status" -eq 1 ] && grep -qF "no Objectron model found in $empty" <<<"$out" &&
   grep -qF "object_detection_3d_chair.tflite" <<<"$out"; then
  echo "ok   no model: exit 1, $(grep -F 'no Objectron model' <<<"$out" | head -1 | cut -c1-200)"
else
  echo "FAIL no model: exit $status:"; echo "$out"; exit 1
fi
