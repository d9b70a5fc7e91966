//! TRaX-aware finishing passes on physical code:
//!
//! 1. **Delay slots** (at -O1 and up): `delay.rs`.
//! 2. **Hazards** simtrax does not protect (simtrax-isa.md §8): `div` reads its divisor and the
//!    global-register instructions read their index without waiting for them. A forward
//!    dataflow over the blocks tracks, for every register, how many cycles its last write may
//!    still be in flight (one cycle per instruction is the fastest the thread can go, so this
//!    is a safe bound; a call or the function entry leaves every register unknown). Where an
//!    unprotected read could see a pending write, `move $at, rX` goes first: it waits for rX,
//!    so the dangerous instruction issues after rX is ready. This runs last, so no later pass
//!    moves the guard away.

use super::emit::{PBlock, PFunc, PInst, POp};
use super::latency::Latencies;
use std::collections::HashMap;
use trax_isa::opcode::{must_stay_ordered, Flow, Opcode};
use trax_isa::regs::{abi, Reg};
use trax_isa::syntax::Expr;

/// Run the finishing passes on one function.
pub fn finish(f: &mut PFunc, lat: &Latencies, optimize: bool) {
    if optimize {
        // Before filling: a loop's split back edge `move r, s; j` takes the instruction that
        // computes `s`, so the filler can make the branch over the jump carry it; after
        // filling: copies the filler moved into slots.
        super::copies::fold_copies(f);
        super::delay::fill_delay_slots(f);
        super::copies::fold_copies(f);
    }
    guard_hazards(f, lat);
}

fn local_slot(i: &PInst) -> Option<(Reg, i64, i64)> {
    i.ops.iter().find_map(|o| match o {
        POp::Mem { off: Expr::Num(n), base } => i.op.info().local_bytes().map(|size| (*base, *n, size as i64)),
        _ => None,
    })
}

/// Whether `a` and `b` (in this order, nothing between them considered) must keep their order.
pub fn depends(a: &PInst, b: &PInst) -> bool {
    let (ad, au, bd, bu) = (a.defs(), a.uses(), b.defs(), b.uses());
    if ad.iter().any(|r| bu.contains(r) || bd.contains(r)) || au.iter().any(|r| bd.contains(r)) {
        return true;
    }
    if a.op.flow() != Flow::Next || b.op.flow() != Flow::Next {
        return true;
    }
    // `$sp`-relative accesses at different offsets never overlap: `$sp` only changes in the
    // prologue and epilogue, which the register dependences already order.
    let disjoint = match (local_slot(a), local_slot(b)) {
        (Some((ba, oa, sa)), Some((bb, ob, sb))) if ba == bb && (ba == abi::SP || ba == abi::ZERO) => oa + sa <= ob || ob + sb <= oa,
        _ => false,
    };
    must_stay_ordered(a.op.info(), b.op.info(), disjoint)
}

pub(crate) fn is_control(i: &PInst) -> bool {
    i.op.flow() != Flow::Next
}

/// A call through a pointer: `jr r` with `r` other than `$ra` (emit.rs writes an indirect call
/// as `LOADIMM $ra, ret; jr r` with `ret` the next block, TRaX having no `jalr`; a return is
/// `jr $ra`). Like `jal`, it comes back to the instruction after its delay slot.
pub(crate) fn is_indirect_call(i: &PInst) -> bool {
    i.op == Opcode::Jr && !matches!(i.ops.first(), Some(POp::Reg(r)) if *r == abi::RA)
}

// ---- hazards ----------------------------------------------------------------------------------

/// Cycles every register may still be pending where nothing is known (function entry, after
/// a call): the longest latency of any unit.
fn unknown(lat: &Latencies) -> u32 {
    Opcode::all().map(|o| lat.of(o)).max().unwrap_or(16).max(16)
}

type Pending = HashMap<Reg, u32>;

fn join(into: &mut Pending, from: &Pending) -> bool {
    let mut changed = false;
    for (r, &c) in from {
        let e = into.entry(*r).or_insert(0);
        if c > *e {
            *e = c;
            changed = true;
        }
    }
    changed
}

/// Advance one cycle.
fn tick(p: &mut Pending) {
    p.retain(|_, c| {
        *c = c.saturating_sub(1);
        *c > 0
    });
}

fn all_pending(lat: &Latencies) -> Pending {
    // `$zero`, `$sp` and the thread ids are never written by a program (after the preamble).
    (0..trax_isa::regs::abi::CANONICAL_COUNT as Reg)
        .filter(|&r| r > trax_isa::regs::L2ID && r != abi::ZERO && r != abi::SP)
        .map(|r| (r, unknown(lat)))
        .collect()
}

/// Walk one block from `state`, inserting guards when `insert`; returns the state at its end.
fn walk(b: &mut PBlock, mut state: Pending, lat: &Latencies, insert: bool) -> Pending {
    let mut i = 0;
    while i < b.insts.len() {
        let op = b.insts[i].op;
        let margs = b.insts[i].margs();
        let risky: Vec<Reg> = op.unawaited_args().iter().map(|&a| margs[a] as Reg).filter(|r| state.contains_key(r)).collect();
        if !risky.is_empty() && insert {
            // Guard before the instruction, or before the branch whose delay slot it fills.
            let at = if i > 0 && is_control(&b.insts[i - 1]) { i - 1 } else { i };
            for r in &risky {
                b.insts.insert(at, PInst::new(Opcode::Move, vec![POp::Reg(abi::AT), POp::Reg(*r)], b.insts[i].loc));
                i += 1;
            }
            for r in &risky {
                state.remove(r);
            }
        }
        let inst = &b.insts[i];
        tick(&mut state);
        for r in inst.defs() {
            let l = lat.of(inst.op);
            if l > 1 {
                state.insert(r, l - 1);
            } else {
                state.remove(&r);
            }
        }
        if inst.op.flow() == Flow::Call || is_indirect_call(inst) {
            state = all_pending(lat);
        }
        i += 1;
    }
    state
}

/// Block index of every label.
pub(crate) fn label_map(f: &PFunc) -> HashMap<String, usize> {
    f.blocks.iter().enumerate().map(|(i, b)| (b.label.clone(), i)).collect()
}

/// The successors of block `k` (`labels` from [`label_map`]).
pub(crate) fn successors(f: &PFunc, k: usize, labels: &HashMap<String, usize>) -> Vec<usize> {
    let b = &f.blocks[k];
    let mut out = vec![];
    let mut falls = true;
    for (j, inst) in b.insts.iter().enumerate() {
        match inst.op.flow() {
            Flow::Branch | Flow::Jump => {
                if let Some(&t) = inst.target().and_then(|l| labels.get(l)) {
                    out.push(t);
                }
                // An unconditional jump (as the last control instruction) ends fall-through.
                if inst.op.flow() == Flow::Jump && j + 2 >= b.insts.len() {
                    falls = false;
                }
            }
            Flow::JumpReg if is_indirect_call(inst) => {}
            Flow::JumpReg | Flow::Halt => falls = false,
            _ => {}
        }
    }
    if falls && k + 1 < f.blocks.len() {
        out.push(k + 1);
    }
    out
}

fn guard_hazards(f: &mut PFunc, lat: &Latencies) {
    let n = f.blocks.len();
    let labels = label_map(f);
    let succs: Vec<Vec<usize>> = (0..n).map(|k| successors(f, k, &labels)).collect();
    let mut entry: Vec<Option<Pending>> = vec![None; n];
    entry[0] = Some(all_pending(lat));
    // Fixed point on block-entry states (values only shrink as cycles pass, so this ends).
    let mut work: Vec<usize> = vec![0];
    let mut rounds = 0;
    while let Some(k) = work.pop() {
        rounds += 1;
        if rounds > 100 * n + 100 {
            break;
        }
        let Some(s) = entry[k].clone() else { continue };
        let out = walk(&mut f.blocks[k], s, lat, false);
        for &t in &succs[k] {
            let changed = match &mut entry[t] {
                Some(e) => join(e, &out),
                None => {
                    entry[t] = Some(out.clone());
                    true
                }
            };
            if changed {
                work.push(t);
            }
        }
    }
    for (k, state) in entry.into_iter().enumerate() {
        // Unreachable blocks (only after a trap) need no guards.
        if let Some(s) = state {
            let mut b = std::mem::take(&mut f.blocks[k]);
            walk(&mut b, s, lat, true);
            f.blocks[k] = b;
        }
    }
}
