#!/usr/bin/env python3
"""llvm2trax.py: rewrite LLVM's MIPS32 (o32, single float) assembly into simtrax's TRaX dialect.

Used only for the traxcc-vs-LLVM comparison in docs/PERFORMANCE.md (see tools/llvm/run.sh).
The rules follow simtrax-isa.md (Appendix C and sections 2, 4 and 8):

* the canonical register declarations and start-up code go first; `main:` names trax_main;
  data sections are collected and placed after all code; `.TRaX_INIT:` ends the file;
* every directive other than data items is dropped (`.set`, `.cfi_*`, `.frame`, `.p2align` ...);
  `.word`/`.half`/`.zero`/`.comm` become `.4byte`/`.2byte`/`.space`; `.p2align` in data pads;
* dotted mnemonics take underscores, `and or xor not sra srl` take `_m`, `sqrt.s` is FPSQRT,
  `abs.s` clears the sign bit with two shifts, `li` is LOADIMM, `b` is `j`, `nor` with a real
  second operand is `or_m` + `not_m` (simtrax's `nor` ignores it);
* `bc1t $fcc0, L` loses the `$fcc0`; `%hi(x)` is 0 and `%lo(x)` is `(x)` (the local store is
  below 32 KiB); hexadecimal numbers become decimal;
* the hazards simtrax does not protect: `teq rt, $zero` before `div $zero, rs, rt`, and
  `move $at, ri` before an atomic whose index register is not `$zero` (LLVM never uses `$at`,
  index 7, which is not its `$1`);
* anything TRaX cannot execute (`divu`, `jalr`, `c.un.s`, `madd`, MIPS32r2 bit ops) is an error.
"""
import re
import sys

REGS = ["$HI", "$LO", "$zero", "$at"] + ["$%d" % i for i in range(1, 28)] + ["$gp", "$sp", "$fp", "$ra"] + \
       ["$f%d" % i for i in range(32)] + ["$fcc0"]

STARTUP = """.TRaX_START_PREAMBLE:
\txor_m\t$zero, $zero, $zero
\txor_m\t$gp, $gp, $gp
\tLOADIMM\t$sp, 8192
\tbal\t$ra, .TRaX_INIT
\tnop
.start:
\tbal\t$ra, main
\tnop
\tHALT
"""

RENAME = {
    "and": "and_m", "or": "or_m", "xor": "xor_m", "not": "not_m", "sra": "sra_m", "srl": "srl_m",
    "sqrt.s": "FPSQRT", "li": "LOADIMM", "b": "j", "add": "addu", "sub": "subu",
}
UNSUPPORTED = {"divu", "jalr", "c.un.s", "c.lt.s", "c.le.s", "madd", "msub", "madd.s", "msub.s", "ext", "ins",
               "seb", "seh", "rotr", "rotrv", "wsbh", "clz", "clo", "mthi", "mtlo", "ldc1", "sdc1", "bgezal", "bltzal"}
ATOMICS = {"ATOMIC_INC", "ATOMIC_DEC", "INC_RESET", "GLOBAL_READ", "BARRIER"}
DATA_DIRS = {".byte", ".2byte", ".4byte", ".space", ".ascii", ".asciz"}


def fail(msg):
    sys.stderr.write("llvm2trax: error: %s\n" % msg)
    sys.exit(1)


def strip_comment(line):
    out, in_str, i = [], False, 0
    while i < len(line):
        c = line[i]
        if c == '\\' and in_str and i + 1 < len(line):
            out.append(line[i:i + 2])
            i += 2
            continue
        if c == '"':
            in_str = not in_str
        elif c == '#' and not in_str:
            break
        out.append(c)
        i += 1
    return "".join(out).rstrip()


def to_dec(tok):
    def repl(m):
        v = int(m.group(0), 16)
        if v >= 1 << 31:
            v -= 1 << 32
        return str(v)
    return re.sub(r"-?0x[0-9a-fA-F]+", repl, tok)


def fix_operand(op):
    op = op.strip()
    op = re.sub(r"%hi\(([^)]*)\)", "0", op)
    op = re.sub(r"%(?:lo|gp_rel)\(([^)+]*)([+-]\d+)\)", r"(\1)\2", op)
    op = re.sub(r"%(?:lo|gp_rel)\(([^)]*)\)", r"\1", op)
    op = to_dec(op)
    # `sym+N` as simtrax parses it: `(sym)+N`.
    m = re.fullmatch(r"([.$A-Za-z_][.$A-Za-z_0-9]*)([+-]\d+)(\(.*\))?", op)
    if m and m.group(1) not in REGS:
        op = "(%s)%s%s" % (m.group(1), m.group(2), m.group(3) or "")
    return op


def split_operands(rest):
    ops, depth, cur = [], 0, []
    for c in rest:
        if c == '(':
            depth += 1
        elif c == ')':
            depth -= 1
        if c == ',' and depth == 0:
            ops.append("".join(cur))
            cur = []
        else:
            cur.append(c)
    if "".join(cur).strip():
        ops.append("".join(cur))
    return [o.strip() for o in ops]


def rewrite_inst(mn, ops, out):
    if mn in UNSUPPORTED:
        fail("`%s` has no TRaX equivalent" % mn)
    if mn in ("bc1t", "bc1f") and ops and ops[0] == "$fcc0":
        ops = ops[1:]
    if mn == "abs.s":
        out.append("\tsll\t%s, %s, 1" % (ops[0], ops[1]))
        out.append("\tsrl_m\t%s, %s, 1" % (ops[0], ops[0]))
        return
    if mn == "nor":
        if len(ops) == 3 and ops[2] != "$zero":
            out.append("\tor_m\t%s, %s, %s" % tuple(ops))
            out.append("\tnot_m\t%s, %s" % (ops[0], ops[0]))
        else:
            out.append("\tnot_m\t%s, %s" % (ops[0], ops[1]))
        return
    if mn == "div":
        if len(ops) != 3:
            fail("two-operand div")
        out.append("\tteq\t%s, $zero" % ops[2])
    if mn in ATOMICS:
        ri = ops[0] if mn == "BARRIER" else ops[1]
        if ri != "$zero":
            out.append("\tmove\t$at, %s" % ri)
    mn = RENAME.get(mn, mn.replace(".", "_"))
    ops = [fix_operand(o) for o in ops]
    out.append("\t%s\t%s" % (mn, ", ".join(ops)) if ops else "\t" + mn)


def main():
    src = open(sys.argv[1]).read().splitlines()
    text, data = [], []
    section = "text"
    data_off = 0
    for raw in src:
        line = strip_comment(raw)
        s = line.strip()
        if not s:
            continue
        # Labels (possibly followed by something on the same line).
        m = re.match(r"^([.$A-Za-z_][.$A-Za-z_0-9]*):(.*)$", s)
        if m:
            name, rest = m.group(1), m.group(2).strip()
            if not re.match(r"^(\.Lfunc_end|\$func_end|\.Ltmp|\$tmp)", name):
                target = text if section == "text" else data
                if name == "trax_main" and section == "text":
                    target.append("main:")
                target.append(name + ":")
            if not rest:
                continue
            s = rest
        parts = s.split(None, 1)
        mn, rest = parts[0], parts[1] if len(parts) > 1 else ""
        if mn.startswith("."):
            if mn in (".text",):
                section = "text"
            elif mn in (".data", ".bss", ".rodata", ".sdata", ".sbss"):
                section = "data"
            elif mn == ".section":
                name = rest.split(",")[0].strip()
                section = "text" if name.startswith(".text") else ("skip" if name.startswith((".debug", ".note", ".MIPS", ".pdr", ".comment", ".gnu", ".reginfo")) else "data")
            elif section == "data":
                if mn in (".word", ".4byte"):
                    vals = [fix_operand(v) for v in split_operands(rest)]
                    data.append("\t.4byte\t" + ", ".join(vals))
                    data_off += 4 * len(vals)
                elif mn in (".half", ".2byte", ".short"):
                    vals = [fix_operand(v) for v in split_operands(rest)]
                    data.append("\t.2byte\t" + ", ".join(vals))
                    data_off += 2 * len(vals)
                elif mn == ".byte":
                    vals = [fix_operand(v) for v in split_operands(rest)]
                    data.append("\t.byte\t" + ", ".join(vals))
                    data_off += len(vals)
                elif mn in (".space", ".zero", ".skip"):
                    n = int(to_dec(split_operands(rest)[0]))
                    data.append("\t.space\t%d" % n)
                    data_off += n
                elif mn in (".ascii", ".asciz"):
                    data.append("\t%s\t%s" % (mn, rest))
                    data_off += len(rest) + (1 if mn == ".asciz" else 0)
                elif mn in (".p2align", ".align"):
                    a = 1 << int(split_operands(rest)[0])
                    pad = (-data_off) % a
                    if pad:
                        data.append("\t.space\t%d" % pad)
                        data_off += pad
            if mn == ".comm" or mn == ".lcomm":
                ops = split_operands(rest)
                data.append(ops[0] + ":")
                data.append("\t.space\t%s" % to_dec(ops[1]))
                data_off += int(to_dec(ops[1]))
            continue
        if section != "text":
            fail("instruction outside the text section: " + s)
        rewrite_inst(mn, split_operands(rest), text)
    out = ["\tREG\t%s" % r for r in REGS] + [STARTUP.rstrip("\n")] + text + data + [".TRaX_INIT:"]
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
