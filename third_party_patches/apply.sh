#!/bin/sh
# Apply the patches listed in `series`, in order, to a pristine Box2D 2.4.1 tree.
# Usage: apply.sh BOX2D_SOURCE_DIR   (the tree is modified in place)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
dir=$1
grep -q 'project(box2d VERSION 2.4.1)' "$dir/CMakeLists.txt" || {
  echo "apply.sh: $dir is not a Box2D 2.4.1 source tree (CMakeLists.txt has no 'project(box2d VERSION 2.4.1)')" >&2
  exit 1
}
grep -v -e '^#' -e '^[[:space:]]*$' "$here/series" | while read -r p; do
  case $p in
    *.sh) sh "$here/$p" "$dir" ;;
    *.diff) patch -d "$dir" -p1 --forward --quiet --fuzz=0 --no-backup-if-mismatch < "$here/$p" ;;
    *) echo "apply.sh: series entry '$p' is neither .sh nor .diff" >&2; exit 1 ;;
  esac
  echo "applied $p"
done
