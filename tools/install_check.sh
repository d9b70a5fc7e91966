#!/bin/bash
# Installs traxcc and traxsim with `cargo install --path` from a copy of the checkout into a
# scratch root, deletes the copy (so no source tree is left for the tools to find), then
# compiles and renders a kernel with the installed tools from an empty directory.
# Usage: tools/install_check.sh [TARGET_DIR]   (TARGET_DIR: reuse a build directory, e.g. target)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
target=${1:-$scratch/target}
git -C "$repo" archive HEAD --prefix=src/ | tar -x -C "$scratch"
for crate in compiler simulator; do
    cargo install --locked --offline --quiet --path "$scratch/src/$crate" --root "$scratch/root" --target-dir "$target"
done
cp "$scratch/src/kernels/bvh.c" "$scratch/bvh.c"
rm -rf "$scratch/src"
mkdir "$scratch/work" && cd "$scratch/work"
"$scratch/root/bin/traxcc" ../bvh.c -o bvh.s
"$scratch/root/bin/traxsim" bvh.s --width 32 --height 32 --num-TMs 2 --num-thread-procs 8 -o bvh.png --no-cpi
test -s bvh.png
grep -q '<traxcc runtime>/trax.h' bvh.s
echo "install check: traxcc and traxsim installed with cargo install work with no source tree"
