#!/bin/sh
# run.sh KERNEL.c OUT.s: the LLVM route of docs/PERFORMANCE.md ("traxcc vs LLVM").
# clang -O3 for MIPS32 (o32, hard single float), opt -O3 with an unbounded inline threshold,
# llc -O3, then llvm2trax.py to the TRaX dialect. Needs Debian's clang and llvm (14).
set -e
here=$(dirname "$0")
root="$here/../.."
tmp=${TMPDIR:-/tmp}/llvm2trax.$$
mkdir -p "$tmp"
clang -S -emit-llvm -O3 --target=mipsel-unknown-linux-gnu -march=mips32 -mhard-float -msingle-float \
    -fno-pic -mno-abicalls -ffp-contract=off -fno-math-errno -std=gnu99 -nostdlibinc \
    -isystem "$here/include" -I "$root/runtime" -include "$here/trax_llvm.h" "$1" -o "$tmp/k.ll"
opt -O3 -inline-threshold=1000000 "$tmp/k.ll" -S -o "$tmp/k.opt.ll"
llc -O3 -march=mipsel -mcpu=mips32 -mattr=+single-float -float-abi=hard -relocation-model=static \
    -no-integrated-as "$tmp/k.opt.ll" -o "$tmp/k.mips.s"
python3 "$here/llvm2trax.py" "$tmp/k.mips.s" > "$2"
rm -rf "$tmp"
