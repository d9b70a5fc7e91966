#!/bin/sh
# bench.sh: the traxcc-vs-LLVM tables of docs/PERFORMANCE.md.
#
# Both kernel corpora (the runtime's value-style kernels in kernels/, the textbook-style ones in
# kernels/textbook/) are compiled with traxcc -O2 and with the LLVM route (run.sh); both
# builds run on traxsim with the same scene, image size and configuration, on two chips:
#   default  1 TM, default.config, one instruction cache with one bank (simtrax's default)
#   4x16     the same with --num-icaches 4 --num-icache-banks 16 (fetch no longer the limit)
# The first table gives cycles, their ratio and whether the two images are byte-identical.
# The second gives each kernel's static size (instructions in the .s, preamble included, the
# same for both) and compile times: traxcc -O2 and the whole LLVM route, best of $RUNS runs.
#
# Usage: tools/llvm/bench.sh [traxcc] [traxsim]   (defaults: target/release/...)
#        RUNS=5 (compile-time runs), QUICK=1 (Cornell rows only)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
traxcc=${1:-$root/target/release/traxcc}
traxsim=${2:-$root/target/release/traxsim}
runs=${RUNS:-5}
scenes=/work/shared/scenes
tmp=${TMPDIR:-/tmp}/trax-bench.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
kernels="triangles bvh pathtracer textbook/raycast textbook/bvh textbook/pathtracer"
name() { echo "$1" | tr / -; }
for k in $kernels; do
    n=$(name "$k")
    "$traxcc" "$root/kernels/$k.c" -O2 -o "$tmp/$n.traxcc.s"
    "$root/tools/llvm/run.sh" "$root/kernels/$k.c" "$tmp/$n.llvm.s"
done

run() { # kernel compiler scene threads size chip extra...
    k=$1 c=$2 sc=$3 th=$4 sz=$5 chip=$6
    shift 6
    s=""
    [ "$sc" != cornell-builtin ] && s="--model $scenes/$sc/$sc.obj --view-file $scenes/$sc/$sc.view --light-file $scenes/$sc/$sc.light"
    ch=""
    [ "$chip" = 4x16 ] && ch="--num-icaches 4 --num-icache-banks 16"
    # shellcheck disable=SC2086
    "$traxsim" "$tmp/$k.$c.s" $s $ch "$@" --width "$sz" --height "$sz" --num-thread-procs "$th" \
        --output "$tmp/$k.$c.$chip.ppm" 2>/dev/null | sed -n 's/^cycles: *//p'
}

rows="triangles:cornell-builtin:1:64 triangles:cornell-builtin:8:128 triangles:teapot:8:32
bvh:cornell-builtin:1:64 bvh:cornell-builtin:8:128 bvh:bunny:1:128 bvh:bunny:8:128 bvh:dragon-11k:8:128
pathtracer:cornell-builtin:8:32:--num-samples=4:--ray-depth=3
textbook/raycast:cornell-builtin:8:32 textbook/raycast:cornell-builtin:8:64 textbook/raycast:teapot:8:32
textbook/bvh:cornell-builtin:8:32 textbook/bvh:cornell-builtin:8:128 textbook/bvh:bunny:8:128 textbook/bvh:dragon-11k:8:128
textbook/pathtracer:cornell-builtin:8:32:--num-samples=4:--ray-depth=3"
[ -n "$QUICK" ] && rows=$(echo "$rows" | tr ' ' '\n' | grep cornell)

printf "| kernel | scene | threads | size | chip | traxcc -O2 | LLVM -O3 | ratio | image |\n"
printf "|---|---|---|---|---|---|---|---|---|\n"
for row in $rows; do
    k=$(echo "$row" | cut -d: -f1)
    sc=$(echo "$row" | cut -d: -f2)
    th=$(echo "$row" | cut -d: -f3)
    sz=$(echo "$row" | cut -d: -f4)
    extra=$(echo "$row" | cut -d: -f5- | tr : ' ' | sed 's/=/ /g')
    n=$(name "$k")
    for chip in default 4x16; do
        # shellcheck disable=SC2086
        a=$(run "$n" traxcc "$sc" "$th" "$sz" "$chip" $extra)
        # shellcheck disable=SC2086
        b=$(run "$n" llvm "$sc" "$th" "$sz" "$chip" $extra)
        same=$(cmp -s "$tmp/$n.traxcc.$chip.ppm" "$tmp/$n.llvm.$chip.ppm" && echo same || echo DIFFERENT)
        desc="$sc"
        [ -n "$extra" ] && desc="$sc ($(echo "$extra" | sed 's/--num-samples /spp /; s/--ray-depth /depth /'))"
        printf "| %s | %s | %s | %s | %s | %s | %s | %.3f | %s |\n" "$k" "$desc" "$th" "$sz" "$chip" "$a" "$b" "$(echo "$a / $b" | bc -l)" "$same"
    done
done

# wall-clock milliseconds of the best of $runs runs of a command
best_ms() {
    best=""
    i=0
    while [ "$i" -lt "$runs" ]; do
        t0=$(date +%s%N)
        "$@" >/dev/null 2>&1
        t1=$(date +%s%N)
        ms=$(( (t1 - t0) / 1000000 ))
        if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
        i=$((i + 1))
    done
    echo "$best"
}
size() { grep -E '^	[A-Za-z_]' "$1" | grep -vc '^	REG' | tr -d ' '; }

echo
printf "| kernel | static size traxcc | static size LLVM | traxcc -O2 compile | LLVM route compile |\n"
printf "|---|---|---|---|---|\n"
for k in $kernels; do
    n=$(name "$k")
    tc=$(best_ms "$traxcc" "$root/kernels/$k.c" -O2 -o "$tmp/x.s")
    lc=$(best_ms "$root/tools/llvm/run.sh" "$root/kernels/$k.c" "$tmp/y.s")
    printf "| %s | %s | %s | %s ms | %s ms |\n" "$k" "$(size "$tmp/$n.traxcc.s")" "$(size "$tmp/$n.llvm.s")" "$tc" "$lc"
done
echo
echo "machine: $(nproc) CPUs, $(uptime | sed 's/.*load average/load average/')"
