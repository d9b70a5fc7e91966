#!/bin/sh
# bench.sh: the traxcc-vs-LLVM table of docs/PERFORMANCE.md. Compiles kernels/triangles.c and
# kernels/bvh.c with traxcc -O2 and with the LLVM route (run.sh), runs both on traxsim with the
# same scene and configuration, and prints cycles, their ratio and whether the images match.
# Usage: tools/llvm/bench.sh [traxcc] [traxsim]   (defaults: target/debug/...)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
traxcc=${1:-$root/target/debug/traxcc}
traxsim=${2:-$root/target/debug/traxsim}
scenes=/work/shared/scenes
tmp=${TMPDIR:-/tmp}/trax-bench.$$
mkdir -p "$tmp"
for k in triangles bvh; do
    "$traxcc" "$root/kernels/$k.c" -O2 -o "$tmp/$k.traxcc.s"
    "$root/tools/llvm/run.sh" "$root/kernels/$k.c" "$tmp/$k.llvm.s"
done
run() { # kernel compiler scene threads size
    s=""
    [ "$3" != cornell-builtin ] && s="--model $scenes/$3/$3.obj --view-file $scenes/$3/$3.view --light-file $scenes/$3/$3.light"
    "$traxsim" "$tmp/$1.$2.s" $s --width "$5" --height "$5" --num-thread-procs "$4" --output "$tmp/$1.$2.ppm" 2>/dev/null \
        | sed -n 's/^cycles: *//p'
}
printf "%-10s %-16s %7s %5s %12s %12s %6s %s\n" kernel scene threads size traxcc llvm ratio image
for cfg in "triangles cornell-builtin 1 64" "triangles cornell-builtin 8 128" "triangles teapot 8 32" \
           "bvh cornell-builtin 1 64" "bvh cornell-builtin 8 128" "bvh bunny 1 128" "bvh bunny 8 128" "bvh dragon-11k 8 128"; do
    set -- $cfg
    a=$(run "$1" traxcc "$2" "$3" "$4")
    b=$(run "$1" llvm "$2" "$3" "$4")
    same=$(cmp -s "$tmp/$1.traxcc.ppm" "$tmp/$1.llvm.ppm" && echo same || echo DIFFERENT)
    printf "%-10s %-16s %7s %5s %12s %12s %6.3f %s\n" "$1" "$2" "$3" "$4" "$a" "$b" "$(echo "$a / $b" | bc -l)" "$same"
done
rm -rf "$tmp"
