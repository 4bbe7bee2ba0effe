#!/bin/sh
# Apply every porebox patch, in order, to a pristine Box2D 2.4.1 source tree.
# Usage: apply.sh BOX2D_SOURCE_DIR   (the tree is modified in place)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
dir=$1
grep -q 'project(box2d VERSION 2.4.1)' "$dir/CMakeLists.txt" || {
  echo "apply.sh: $dir is not a Box2D 2.4.1 source tree (CMakeLists.txt has no 'project(box2d VERSION 2.4.1)')" >&2
  exit 1
}
for p in "$here"/[0-9][0-9]-*; do
  case $p in
    *.sh) sh "$p" "$dir" ;;
    *.diff) patch -d "$dir" -p1 --forward --quiet < "$p" ;;
  esac
  echo "applied $(basename "$p")"
done
