//! VCode instructions: TRaX machine instructions on virtual registers, plus the few pseudo
//! instructions that need the register allocator's help (entry, calls, returns, branches).
//!
//! * [`MInst::Op`] is any TRaX instruction. Its `args` follow the instruction's written
//!   operands as the ISA table (`isa/src/opcode.rs`) describes them: a `Def` operand holds
//!   [`Arg::Def`], a `Use` operand [`Arg::Use`] or [`Arg::Phys`], a `UseDef` operand (`movn`,
//!   `movt`) [`Arg::Tied`], an immediate [`Arg::Imm`], a memory operand [`Arg::Mem`]. So one
//!   variant covers the whole instruction set and the table stays the only description of it.
//! * The operand list handed to regalloc2 ([`MInst::operands`]) is derived from the args in
//!   order, and the allocations come back in the same order ([`MInst::map_regs`]).
//! * Immediates that are only known after frame layout (stack-slot offsets, incoming
//!   stack arguments) are symbolic ([`Imm`]) until emission.

use regalloc2::{Operand, PReg, VReg};
use std::fmt;
use trax_isa::opcode::{Kind, Opcode};
use trax_isa::regs::Reg;

/// An immediate operand.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Imm {
    /// A number.
    Num(i32),
    /// The local-store address of data object `n` plus a byte offset.
    Sym(u32, i32),
    /// Byte offset from `$sp` of explicit stack slot `n` plus a byte offset.
    Slot(u32, i32),
    /// Byte offset from `$sp` of a word in the caller's outgoing area (stack arguments and
    /// stack results): the frame size plus this offset.
    Incoming(u32),
    /// The code address (instruction index) of function `n` of the module.
    Func(u32),
}

/// What a call calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Callee {
    /// Function `n` of the module (`jal`).
    Func(u32),
    /// The code address in a register (`LOADIMM $ra, return; jr r`: TRaX has no `jalr`).
    Reg(VReg),
}

/// A memory operand's base register.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// A virtual register.
    V(VReg),
    /// A fixed register (`$sp`, `$zero`).
    P(Reg),
}

/// One written operand of an [`MInst::Op`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arg {
    /// A register the instruction writes.
    Def(VReg),
    /// A register the instruction reads.
    Use(VReg),
    /// A register read and conditionally rewritten (`movn rd, rs, rt`): `def` gets the register
    /// of `src`, whose value it keeps when the condition fails.
    Tied {
        /// The new value.
        def: VReg,
        /// The value kept when the move does not happen.
        src: VReg,
    },
    /// A fixed, non-allocatable register read by the instruction (`$zero`, `$sp`, `$fcc0`,
    /// or the register index of `MOV rd, N`).
    Phys(Reg),
    /// An immediate.
    Imm(Imm),
    /// `off(base)`.
    Mem {
        /// Byte offset.
        off: Imm,
        /// Base register.
        base: Base,
    },
}

/// A branch condition.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cond {
    /// An integer branch: `op` is one of `beq bne` (two registers) or `beqz bnez bgez bgtz blez
    /// bltz` (one register).
    Int {
        /// The branch instruction.
        op: Opcode,
        /// First register.
        a: Base,
        /// Second register (`beq`/`bne` only).
        b: Option<Base>,
    },
    /// `cmp a, b` (an FP compare setting the hidden flag), then `bc1t` when `on` else `bc1f`.
    Fp {
        /// The compare instruction.
        cmp: Opcode,
        /// First operand.
        a: Base,
        /// Second operand.
        b: Base,
        /// Branch when the flag has this value.
        on: bool,
    },
}

/// A block of the VCode (index into `VCode::blocks`).
pub type BlockId = u32;

/// One VCode instruction.
#[derive(Clone, Debug, PartialEq)]
pub enum MInst {
    /// A TRaX instruction.
    Op {
        /// The opcode.
        op: Opcode,
        /// Its written operands.
        args: Vec<Arg>,
    },
    /// The function's incoming register arguments (first instruction of the entry block).
    Args {
        /// Each argument's vreg and the register it arrives in.
        defs: Vec<(VReg, PReg)>,
    },
    /// A call (`jal`, or `jr` to a register), arguments and results in fixed registers.
    Call {
        /// What is called.
        callee: Callee,
        /// Register arguments.
        uses: Vec<(VReg, PReg)>,
        /// Register results.
        defs: Vec<(VReg, PReg)>,
    },
    /// Return (`jr $ra` after the epilogue); results in fixed registers.
    Ret {
        /// Register results.
        uses: Vec<(VReg, PReg)>,
    },
    /// `j target`, passing block arguments.
    Jump {
        /// Target block.
        target: BlockId,
        /// Block arguments.
        args: Vec<VReg>,
    },
    /// A conditional branch to `taken`, else to `not_taken`. Neither target takes arguments
    /// (critical edges are split, so arguments travel on the split block's jump).
    Branch {
        /// The condition.
        cond: Cond,
        /// Target when the condition holds.
        taken: BlockId,
        /// Target otherwise.
        not_taken: BlockId,
    },
    /// Stop the thread with a trap (`teq $zero, $zero`): CLIF `trap`, unreachable code.
    Trap,
}

fn base_operand(b: &Base, out: &mut Vec<Operand>) {
    if let Base::V(v) = b {
        out.push(Operand::reg_use(*v));
    }
}

impl MInst {
    /// A TRaX instruction.
    pub fn op(op: Opcode, args: Vec<Arg>) -> MInst {
        debug_assert_eq!(op.info().shape.kinds.iter().filter(|k| **k != Kind::OptImm).count(), args.len(), "{op:?}");
        MInst::Op { op, args }
    }

    /// Whether it ends a block.
    pub fn is_terminator(&self) -> bool {
        matches!(self, MInst::Ret { .. } | MInst::Jump { .. } | MInst::Branch { .. } | MInst::Trap)
    }

    /// The regalloc2 operands, in the order [`MInst::map_regs`] consumes allocations.
    pub fn operands(&self, out: &mut Vec<Operand>) {
        // `reg_reuse_def` names its input by index among this instruction's operands.
        let start = out.len();
        match self {
            MInst::Op { args, .. } => {
                for a in args {
                    match a {
                        Arg::Def(v) => out.push(Operand::reg_def(*v)),
                        Arg::Use(v) => out.push(Operand::reg_use(*v)),
                        Arg::Tied { def, src } => {
                            out.push(Operand::reg_use(*src));
                            let idx = out.len() - 1 - start;
                            out.push(Operand::reg_reuse_def(*def, idx));
                        }
                        Arg::Mem { base, .. } => base_operand(base, out),
                        Arg::Phys(_) | Arg::Imm(_) => {}
                    }
                }
            }
            MInst::Args { defs } => out.extend(defs.iter().map(|(v, p)| Operand::reg_fixed_def(*v, *p))),
            MInst::Call { callee, uses, defs } => {
                out.extend(uses.iter().map(|(v, p)| Operand::reg_fixed_use(*v, *p)));
                if let Callee::Reg(t) = callee {
                    out.push(Operand::reg_use(*t));
                }
                out.extend(defs.iter().map(|(v, p)| Operand::reg_fixed_def(*v, *p)));
            }
            MInst::Ret { uses } => out.extend(uses.iter().map(|(v, p)| Operand::reg_fixed_use(*v, *p))),
            MInst::Jump { .. } | MInst::Trap => {}
            MInst::Branch { cond, .. } => match cond {
                Cond::Int { a, b, .. } => {
                    base_operand(a, out);
                    if let Some(b) = b {
                        base_operand(b, out);
                    }
                }
                Cond::Fp { a, b, .. } => {
                    base_operand(a, out);
                    base_operand(b, out);
                }
            },
        }
    }

    /// Every vreg the instruction reads and writes (for scheduling and liveness), as
    /// `(vreg, is_def)`.
    pub fn vregs(&self) -> Vec<(VReg, bool)> {
        let mut ops = vec![];
        self.operands(&mut ops);
        ops.iter().map(|o| (o.vreg(), o.kind() == regalloc2::OperandKind::Def)).collect()
    }

    /// Rewrite every virtual register through `f`, in operand order (`f` is called once per
    /// operand [`MInst::operands`] lists, in that order).
    pub fn map_regs(&mut self, f: &mut impl FnMut(VReg) -> VReg) {
        let mb = |b: &mut Base, f: &mut dyn FnMut(VReg) -> VReg| {
            if let Base::V(v) = b {
                *v = f(*v);
            }
        };
        match self {
            MInst::Op { args, .. } => {
                for a in args {
                    match a {
                        Arg::Def(v) | Arg::Use(v) => *v = f(*v),
                        Arg::Tied { def, src } => {
                            *src = f(*src);
                            *def = f(*def);
                        }
                        Arg::Mem { base, .. } => mb(base, f),
                        Arg::Phys(_) | Arg::Imm(_) => {}
                    }
                }
            }
            MInst::Args { defs } => defs.iter_mut().for_each(|(v, _)| *v = f(*v)),
            MInst::Call { callee, uses, defs } => {
                uses.iter_mut().for_each(|(v, _)| *v = f(*v));
                if let Callee::Reg(t) = callee {
                    *t = f(*t);
                }
                defs.iter_mut().for_each(|(v, _)| *v = f(*v));
            }
            MInst::Ret { uses } => uses.iter_mut().for_each(|(v, _)| *v = f(*v)),
            MInst::Jump { .. } | MInst::Trap => {}
            MInst::Branch { cond, .. } => match cond {
                Cond::Int { a, b, .. } => {
                    mb(a, f);
                    if let Some(b) = b {
                        mb(b, f);
                    }
                }
                Cond::Fp { a, b, .. } => {
                    mb(a, f);
                    mb(b, f);
                }
            },
        }
    }
}

impl fmt::Display for Imm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Imm::Num(n) => write!(f, "{n}"),
            Imm::Sym(d, 0) => write!(f, "data{d}"),
            Imm::Sym(d, o) => write!(f, "data{d}{o:+}"),
            Imm::Slot(s, 0) => write!(f, "ss{s}"),
            Imm::Slot(s, o) => write!(f, "ss{s}{o:+}"),
            Imm::Incoming(o) => write!(f, "incoming+{o}"),
            Imm::Func(n) => write!(f, "fn{n}"),
        }
    }
}

impl fmt::Display for Base {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Base::V(v) => write!(f, "v{}", v.vreg()),
            Base::P(r) => f.write_str(&super::regs::name(*r)),
        }
    }
}

impl fmt::Display for Arg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Arg::Def(v) | Arg::Use(v) => write!(f, "v{}", v.vreg()),
            Arg::Tied { def, src } => write!(f, "v{}<-v{}", def.vreg(), src.vreg()),
            Arg::Phys(r) => f.write_str(&super::regs::name(*r)),
            Arg::Imm(i) => write!(f, "{i}"),
            Arg::Mem { off, base } => write!(f, "{off}({base})"),
        }
    }
}

fn fixed(list: &[(VReg, PReg)]) -> String {
    list.iter()
        .map(|(v, p)| format!("v{}={}", v.vreg(), super::regs::name(super::regs::trax_reg(*p))))
        .collect::<Vec<_>>()
        .join(", ")
}

fn vlist(list: &[VReg]) -> String {
    list.iter().map(|v| format!("v{}", v.vreg())).collect::<Vec<_>>().join(", ")
}

impl fmt::Display for MInst {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MInst::Op { op, args } => {
                write!(f, "{}", op.mnemonic())?;
                for (i, a) in args.iter().enumerate() {
                    write!(f, "{}{a}", if i == 0 { " " } else { ", " })?;
                }
                Ok(())
            }
            MInst::Args { defs } => write!(f, "args {}", fixed(defs)),
            MInst::Call { callee: Callee::Func(n), uses, defs } => write!(f, "call fn{n}({}) -> ({})", fixed(uses), fixed(defs)),
            MInst::Call { callee: Callee::Reg(t), uses, defs } => {
                write!(f, "call v{}({}) -> ({})", t.vreg(), fixed(uses), fixed(defs))
            }
            MInst::Ret { uses } => write!(f, "ret {}", fixed(uses)),
            MInst::Jump { target, args } => write!(f, "j block{target}({})", vlist(args)),
            MInst::Branch { cond, taken, not_taken } => {
                match cond {
                    Cond::Int { op, a, b: Some(b) } => write!(f, "{} {a}, {b}", op.mnemonic())?,
                    Cond::Int { op, a, b: None } => write!(f, "{} {a}", op.mnemonic())?,
                    Cond::Fp { cmp, a, b, on } => write!(f, "{} {a}, {b}; {}", cmp.mnemonic(), if *on { "bc1t" } else { "bc1f" })?,
                }
                write!(f, " -> block{taken}, else block{not_taken}")
            }
            MInst::Trap => f.write_str("trap"),
        }
    }
}
