//! From allocated VCode to physical TRaX instructions: apply regalloc2's allocations and moves,
//! lay out the stack frame, write the prologue and epilogues, and turn pseudo instructions
//! into branches, calls and returns with (for now empty) delay slots.
//!
//! Frame layout, from `$sp` up (the stack grows down; `$sp` stays fixed inside the body):
//!
//! ```text
//!   caller's sp ->  [caller's outgoing area: home area, stack args, stack results]
//!                   saved $ra, saved callee-saved registers
//!                   explicit stack slots (address-taken locals), aligned
//!                   spill slots (4 bytes each)
//!   sp ->           outgoing area for this function's calls (16-byte home area + stack args)
//!                   and `printf` argument blocks (`abi::printf_block`), 8-aligned
//! ```
//! The frame size is a multiple of 8 (o32). A leaf function with nothing to save has no frame.

use super::inst::{Arg, Base, BlockId, Callee, Cond, Imm, MInst};
use super::pcode::{invert, PBlock, PFunc, PInst, POp};
use super::regs;
use super::vcode::VCode;
use crate::ice;
use regalloc2::{Allocation, Edit, Function as _, InstOrEdit, Output};
use trax_isa::opcode::{Kind, Opcode};
use trax_isa::regs::{abi, Reg};
use trax_isa::syntax::Expr;

/// What emission needs besides the VCode.
pub struct EmitCtx<'a> {
    /// Label of each function of the module.
    pub func_labels: &'a [String],
    /// Label of each data object.
    pub data_labels: &'a [String],
    /// Byte size and alignment of each explicit stack slot of the function.
    pub slots: Vec<(u32, u32)>,
    /// Bytes of outgoing area the function's calls need (0 if it calls nothing).
    pub out_area: u32,
    /// Bytes the `printf` argument blocks need at `0($sp)` (they share the outgoing area).
    pub print_area: u32,
    /// Whether this is the kernel entry (returns to the preamble's HALT: nothing to preserve
    /// but `$ra`).
    pub is_entry: bool,
    /// The function's label (block labels derive from it).
    pub label: String,
}

struct Frame {
    size: u32,
    slot_off: Vec<u32>,
    spill_base: u32,
    saves: Vec<(Reg, u32)>,
}

fn sym(label: &str, off: i32) -> Expr {
    let s = Expr::Sym(label.to_string());
    if off == 0 { s } else { Expr::Add(Box::new(s), Box::new(Expr::Num(off as i64))) }
}

fn num(n: i64) -> POp {
    POp::Expr(Expr::Num(n))
}

struct Emitter<'a> {
    v: &'a VCode,
    cx: &'a EmitCtx<'a>,
    frame: Frame,
}

impl Emitter<'_> {
    fn alloc_reg(&self, a: Allocation) -> Reg {
        match a.as_reg() {
            Some(p) => regs::trax_reg(p),
            None => ice!("emit", "in function `{}`: operand allocated to {a} instead of a register", self.v.name),
        }
    }

    fn imm(&self, i: Imm) -> Expr {
        match i {
            Imm::Num(n) => Expr::Num(n as i64),
            Imm::Sym(d, o) => sym(&self.cx.data_labels[d as usize], o),
            Imm::Slot(s, o) => Expr::Num(self.frame.slot_off[s as usize] as i64 + o as i64),
            Imm::Incoming(o) => Expr::Num(self.frame.size as i64 + o as i64),
            Imm::Func(n) => Expr::Sym(self.cx.func_labels[n as usize].clone()),
        }
    }

    fn spill_off(&self, slot: usize) -> i64 {
        (self.frame.spill_base + 4 * slot as u32) as i64
    }

    fn block_label(&self, b: BlockId) -> String {
        format!(".{}.{}", self.cx.label, b)
    }

    /// A TRaX instruction with its allocations.
    fn op(&self, op: Opcode, args: &[Arg], allocs: &[Allocation], loc: u32) -> PInst {
        let mut k = 0;
        let mut next = |me: &Self| {
            let r = me.alloc_reg(allocs[k]);
            k += 1;
            r
        };
        let kinds: Vec<Kind> = op.info().shape.kinds.iter().copied().filter(|k| *k != Kind::OptImm).collect();
        let mut ops = vec![];
        for (a, kind) in args.iter().zip(kinds) {
            ops.push(match a {
                Arg::Def(_) | Arg::Use(_) => POp::Reg(next(self)),
                Arg::Tied { .. } => {
                    let src = next(self);
                    let def = next(self);
                    if src != def {
                        ice!("emit", "in function `{}`: tied operands got {} and {}", self.v.name, src, def);
                    }
                    POp::Reg(def)
                }
                Arg::Phys(r) if kind == Kind::RegIdx => num(*r as i64),
                Arg::Phys(r) => POp::Reg(*r),
                Arg::Imm(i) => POp::Expr(self.imm(*i)),
                Arg::Mem { off, base } => {
                    let b = match base {
                        Base::V(_) => next(self),
                        Base::P(p) => *p,
                    };
                    POp::Mem { off: self.imm(*off), base: b }
                }
            });
        }
        PInst::new(op, ops, loc)
    }

    fn base(&self, b: &Base, allocs: &[Allocation], k: &mut usize) -> Reg {
        match b {
            Base::V(_) => {
                let r = self.alloc_reg(allocs[*k]);
                *k += 1;
                r
            }
            Base::P(p) => *p,
        }
    }

    fn edit(&self, e: &Edit) -> PInst {
        let Edit::Move { from, to } = e;
        let sp = abi::SP;
        match (from.as_reg(), to.as_reg(), from.as_stack(), to.as_stack()) {
            (Some(f), Some(t), _, _) => PInst::new(Opcode::Move, vec![POp::Reg(regs::trax_reg(t)), POp::Reg(regs::trax_reg(f))], 0),
            (Some(f), None, _, Some(s)) => {
                PInst::new(Opcode::Sw, vec![POp::Reg(regs::trax_reg(f)), POp::Mem { off: Expr::Num(self.spill_off(s.index())), base: sp }], 0)
            }
            (None, Some(t), Some(s), _) => {
                PInst::new(Opcode::Lw, vec![POp::Reg(regs::trax_reg(t)), POp::Mem { off: Expr::Num(self.spill_off(s.index())), base: sp }], 0)
            }
            _ => ice!("emit", "in function `{}`: unsupported move {from} -> {to}", self.v.name),
        }
    }

    fn prologue(&self) -> Vec<PInst> {
        let mut v = vec![];
        if self.frame.size > 0 {
            v.push(PInst::new(Opcode::Addiu, vec![POp::Reg(abi::SP), POp::Reg(abi::SP), num(-(self.frame.size as i64))], 0));
        }
        for (r, off) in &self.frame.saves {
            v.push(PInst::new(Opcode::Sw, vec![POp::Reg(*r), POp::Mem { off: Expr::Num(*off as i64), base: abi::SP }], 0));
        }
        v
    }

    /// Restores, `jr $ra`, and the `$sp` adjustment in its delay slot.
    fn epilogue(&self, loc: u32) -> Vec<PInst> {
        let mut v = vec![];
        for (r, off) in &self.frame.saves {
            v.push(PInst::new(Opcode::Lw, vec![POp::Reg(*r), POp::Mem { off: Expr::Num(*off as i64), base: abi::SP }], loc));
        }
        v.push(PInst::new(Opcode::Jr, vec![POp::Reg(abi::RA)], loc));
        if self.frame.size > 0 {
            v.push(PInst::new(Opcode::Addiu, vec![POp::Reg(abi::SP), POp::Reg(abi::SP), num(self.frame.size as i64)], loc));
        } else {
            v.push(PInst::nop());
        }
        v
    }
}

fn align(x: u32, a: u32) -> u32 {
    x.div_ceil(a.max(1)) * a.max(1)
}

/// Callee-saved registers the allocation writes.
fn used_callee_saved(v: &VCode, out: &Output) -> Vec<Reg> {
    let mut used = std::collections::BTreeSet::new();
    for a in &out.allocs {
        if let Some(p) = a.as_reg() {
            used.insert(regs::trax_reg(p));
        }
    }
    for (_, Edit::Move { to, .. }) in &out.edits {
        if let Some(p) = to.as_reg() {
            used.insert(regs::trax_reg(p));
        }
    }
    let _ = v;
    used.into_iter().filter(|r| regs::is_callee_saved(*r)).collect()
}

/// Emit one allocated function.
pub fn emit(v: &VCode, out: &Output, cx: &EmitCtx) -> PFunc {
    // ---- frame ----
    let out_area = if v.has_calls { cx.out_area.max(16) } else { 0 }.max(cx.print_area);
    let spill_base = out_area;
    let mut off = spill_base + 4 * out.num_spillslots as u32;
    let mut slot_off = vec![];
    for &(size, al) in &cx.slots {
        off = align(off, al.clamp(1, 8));
        slot_off.push(off);
        off += size;
    }
    let mut save_regs: Vec<Reg> = if cx.is_entry { vec![] } else { used_callee_saved(v, out) };
    if v.has_calls {
        save_regs.insert(0, abi::RA);
    }
    off = align(off, 4);
    let mut saves = vec![];
    for r in save_regs {
        saves.push((r, off));
        off += 4;
    }
    let size = align(off, 8);
    if size > 30000 {
        ice!("emit", "function `{}` needs a {size}-byte stack frame; the local store is 32 KiB", v.name);
    }
    let e = Emitter { v, cx, frame: Frame { size, slot_off, spill_base, saves } };

    // ---- bodies and terminators ----
    let n = v.blocks().len();
    let mut bodies: Vec<Vec<PInst>> = vec![vec![]; n];
    let mut terms: Vec<Option<(MInst, Vec<Allocation>, u32)>> = vec![None; n];
    // Where a block's body continues under a label of its own: after an indirect call, whose
    // return address is that label.
    let mut resumes: Vec<Vec<(usize, String)>> = vec![vec![]; n];
    let mut calls = 0;
    for b in 0..n {
        let mut body = if b == 0 { e.prologue() } else { vec![] };
        for item in out.block_insts_and_edits(v, regalloc2::Block::new(b)) {
            match item {
                InstOrEdit::Edit(ed) => body.push(e.edit(ed)),
                InstOrEdit::Inst(i) => {
                    let inst = v.inst(i.index());
                    let allocs = out.inst_allocs(i).to_vec();
                    let loc = v.loc(i.index());
                    match inst {
                        MInst::Op { op, args } => body.push(e.op(*op, args, &allocs, loc)),
                        MInst::Args { .. } => {}
                        MInst::Call { callee: Callee::Func(f), .. } => {
                            let label = &cx.func_labels[*f as usize];
                            body.push(PInst::new(Opcode::Jal, vec![POp::Expr(Expr::Sym(label.clone()))], loc));
                            body.push(PInst::nop());
                        }
                        MInst::Call { callee: Callee::Reg(_), uses, .. } => {
                            // TRaX has no `jalr`: set the link register to the return label,
                            // then jump to the address (simtrax-isa.md §4.9). The target is the
                            // operand after the fixed uses.
                            let target = e.alloc_reg(allocs[uses.len()]);
                            let ret = format!(".{}.r{calls}", cx.label);
                            calls += 1;
                            body.push(PInst::new(Opcode::Loadimm, vec![POp::Reg(abi::RA), POp::Expr(Expr::Sym(ret.clone()))], loc));
                            body.push(PInst::new(Opcode::Jr, vec![POp::Reg(target)], loc));
                            body.push(PInst::nop());
                            resumes[b].push((body.len(), ret));
                        }
                        t => terms[b] = Some((t.clone(), allocs, loc)),
                    }
                }
            }
        }
        bodies[b] = body;
    }

    // ---- jump threading: a block that is only `j target` is skipped ----
    // Each block forwards to a block that does not forward (a fixed point), so no chain can
    // become a cycle (an empty infinite loop keeps one block).
    let mut forward: Vec<BlockId> = (0..n as BlockId).collect();
    fn fixed(forward: &[BlockId], mut b: BlockId) -> BlockId {
        while forward[b as usize] != b {
            b = forward[b as usize];
        }
        b
    }
    for b in 1..n {
        if let (true, Some((MInst::Jump { target, .. }, _, _))) = (bodies[b].is_empty(), &terms[b]) {
            let t = fixed(&forward, *target);
            if t != b as BlockId {
                forward[b] = t;
            }
        }
    }
    let resolve = |b: BlockId| fixed(&forward, b);
    let emitted: Vec<usize> = (0..n).filter(|&b| b == 0 || resolve(b as BlockId) == b as BlockId).collect();

    let mut blocks = vec![];
    for (k, &b) in emitted.iter().enumerate() {
        let next = emitted.get(k + 1).map(|&x| x as BlockId);
        let mut insts = std::mem::take(&mut bodies[b]);
        let label_of = |t: BlockId| POp::Expr(Expr::Sym(e.block_label(resolve(t))));
        match &terms[b] {
            Some((MInst::Jump { target, .. }, _, loc)) => {
                let t = resolve(*target);
                if Some(t) != next {
                    insts.push(PInst::new(Opcode::J, vec![label_of(t)], *loc));
                    insts.push(PInst::nop());
                }
            }
            Some((MInst::Branch { cond, taken, not_taken }, allocs, loc)) => {
                let (t, f) = (resolve(*taken), resolve(*not_taken));
                let mut k = 0;
                let (bop, mut ops) = match cond {
                    Cond::Int { op, a, b: rb } => {
                        let mut ops = vec![POp::Reg(e.base(a, allocs, &mut k))];
                        if let Some(rb) = rb {
                            ops.push(POp::Reg(e.base(rb, allocs, &mut k)));
                        }
                        (*op, ops)
                    }
                    Cond::Fp { cmp, a, b: rb, on } => {
                        let (x, y) = (e.base(a, allocs, &mut k), e.base(rb, allocs, &mut k));
                        insts.push(PInst::new(*cmp, vec![POp::Reg(x), POp::Reg(y)], *loc));
                        (if *on { Opcode::Bc1t } else { Opcode::Bc1f }, vec![])
                    }
                };
                if t == f {
                    if Some(t) != next {
                        insts.push(PInst::new(Opcode::J, vec![label_of(t)], *loc));
                        insts.push(PInst::nop());
                    }
                } else if Some(f) == next {
                    ops.push(label_of(t));
                    insts.push(PInst::new(bop, ops, *loc));
                    insts.push(PInst::nop());
                } else if Some(t) == next {
                    ops.push(label_of(f));
                    insts.push(PInst::new(invert(bop), ops, *loc));
                    insts.push(PInst::nop());
                } else {
                    ops.push(label_of(t));
                    insts.push(PInst::new(bop, ops, *loc));
                    insts.push(PInst::nop());
                    insts.push(PInst::new(Opcode::J, vec![label_of(f)], *loc));
                    insts.push(PInst::nop());
                }
            }
            Some((MInst::Ret { .. }, _, loc)) => insts.extend(e.epilogue(*loc)),
            Some((MInst::Trap, _, loc)) => {
                insts.push(PInst::new(Opcode::Teq, vec![POp::Reg(abi::ZERO), POp::Reg(abi::ZERO)], *loc));
                // Never reached; keeps the block from falling into the next one.
                insts.push(PInst::new(Opcode::J, vec![POp::Expr(Expr::Sym(e.block_label(b as BlockId)))], *loc));
                insts.push(PInst::nop());
            }
            _ => ice!("emit", "in function `{}`: block{b} has no terminator", v.name),
        }
        // Split off the code after each indirect call under its return label.
        let mut label = e.block_label(b as BlockId);
        let mut cut = 0;
        for (at, ret) in std::mem::take(&mut resumes[b]) {
            let rest = insts.split_off(at - cut);
            blocks.push(PBlock { label: std::mem::replace(&mut label, ret), insts: std::mem::replace(&mut insts, rest) });
            cut = at;
        }
        blocks.push(PBlock { label, insts });
    }
    let mut entry_labels = vec![];
    if cx.is_entry {
        entry_labels.push("main".to_string());
    }
    entry_labels.push(cx.label.clone());
    let _ = v.num_blocks();
    PFunc { entry_labels, blocks, frame: size, spills: out.num_spillslots as u32 }
}
