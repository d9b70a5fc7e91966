#!/bin/sh
# run.sh KERNEL.c OUT.s: the LLVM route of docs/PERFORMANCE.md ("traxcc vs LLVM").
# clang -O3 for MIPS32 (o32, hard single float), opt -O3 with an unbounded inline threshold,
# llc -O3, then llvm2trax.py to the TRaX dialect. Needs Debian's clang and llvm (14): `clang`,
# `opt` and `llc` on the PATH, or their `-14` names (clang-14, opt-14, llc-14), or CLANG, OPT, LLC.
set -e
find_tool() { # NAME: NAME, else NAME-14, else /usr/lib/llvm-14/bin/NAME
    for t in "$1" "$1-14" "/usr/lib/llvm-14/bin/$1"; do
        command -v "$t" >/dev/null 2>&1 && { command -v "$t"; return; }
    done
    echo "run.sh: $1 (LLVM 14) not found; apt-get install clang-14 llvm-14" >&2
    exit 1
}
CLANG=${CLANG:-$(find_tool clang)}
OPT=${OPT:-$(find_tool opt)}
LLC=${LLC:-$(find_tool llc)}
here=$(dirname "$0")
root="$here/../.."
tmp=${TMPDIR:-/tmp}/llvm2trax.$$
mkdir -p "$tmp"
"$CLANG" -S -emit-llvm -O3 --target=mipsel-unknown-linux-gnu -march=mips32 -mhard-float -msingle-float \
    -fno-pic -mno-abicalls -ffp-contract=off -fno-math-errno -std=gnu99 -nostdlibinc \
    -isystem "$here/include" -I "$root/runtime" -include "$here/trax_llvm.h" "$1" -o "$tmp/k.ll"
"$OPT" -O3 -inline-threshold=1000000 "$tmp/k.ll" -S -o "$tmp/k.opt.ll"
"$LLC" -O3 -march=mipsel -mcpu=mips32 -mattr=+single-float -float-abi=hard -relocation-model=static \
    -no-integrated-as "$tmp/k.opt.ll" -o "$tmp/k.mips.s"
python3 "$here/llvm2trax.py" "$tmp/k.mips.s" > "$2"
rm -rf "$tmp"
