//! Delay-slot filling (at -O1 and up).
//!
//! Every branch, jump, call and return has one delay slot that always executes. Emission leaves
//! a `nop` there; this pass tries, in order:
//!
//! 1. **From before**: the latest earlier instruction of the same block that the branch does
//!    not depend on and that can move past everything between it and the branch.
//! 2. **From the fall-through block** (conditional branches): its first instruction, if the
//!    fall-through block has no other way in (its label is not a target) and the instruction's
//!    results are dead where the branch goes, so executing it on the taken path changes
//!    nothing. It then runs on a path that did not ask for it, so the instruction table's
//!    risk column must allow it ([`super::speculate`]: no stores or effects; a `div`, a local
//!    load or a `LOAD` only where its divisor or address is proven safe).
//! 3. **From the target** (conditional branches and `j`): a copy of the target's first
//!    instruction, the branch then going to a new label just after it; for a conditional
//!    branch the copy's results must be dead on the fall-through path and the copy must be
//!    speculable as in 2. After a `j` the copy runs exactly when the original would have.
//!    This is what fills the back edge of a loop.
//!
//! Liveness (`liveness.rs`) is computed once, before filling.

use super::deps::{bits, depends, Regs};
use super::liveness::live_in;
use super::pcode::{invert, is_control, label_map, PBlock, PFunc, PInst, POp};
use super::speculate::may_speculate;
use std::collections::{HashMap, HashSet};
use trax_isa::opcode::{Flow, MemClass, Opcode};
use trax_isa::regs::abi;
use trax_isa::syntax::Expr;

/// How far back the filler looks for a candidate.
const FILL_WINDOW: usize = 24;

/// Whether running `i` on a path that does not need it costs only its issue slot: not an
/// instruction of a unit a TM has one of (FP multiply, the divider and square-root units,
/// integer multiply, conversions). On a chip whose instruction fetch keeps up (several
/// instruction caches and banks), kernels run at the FP multiplier's limit, and a multiply
/// wasted in a delay slot costs a cycle where a `nop` costs none. Only the side the static
/// guess calls unlikely asks for this (`strict`): on the likely side the slot does work.
fn cheap_to_waste(i: &PInst) -> bool {
    use trax_isa::unit::Unit;
    !matches!(i.op.unit(), Unit::FpMul | Unit::IntMul | Unit::FpDiv | Unit::FpInvSqrt | Unit::Conv)
}

/// How far into the fall-through block the filler looks for an instruction.
const FALL_WINDOW: usize = 6;

/// An instruction of the fall-through block `insts` that may run first, in the slot of a
/// branch preceded by `before`: one of the first [`FALL_WINDOW`], speculable there
/// ([`may_speculate`]: it also runs on the taken path), cheap to waste if `strict`, its
/// results dead where the branch goes (`t_live`), and independent of the instructions before
/// it. Never the block's last instruction (a control instruction).
fn fall_through_candidate(insts: &[PInst], t_live: Regs, strict: bool, before: &[PInst]) -> Option<usize> {
    for c in 0..insts.len().saturating_sub(1).min(FALL_WINDOW) {
        let x = &insts[c];
        if is_control(x) || (c > 0 && is_control(&insts[c - 1])) {
            return None;
        }
        if x.op != Opcode::Nop
            && may_speculate(x, before)
            && (!strict || cheap_to_waste(x))
            && bits(&x.defs()) & t_live == 0
            && insts[..c].iter().all(|j| !depends(j, x))
        {
            return Some(c);
        }
    }
    None
}

/// Every label some instruction branches to.
fn targets(f: &PFunc) -> HashSet<String> {
    f.blocks.iter().flat_map(|b| b.insts.iter().filter_map(|i| i.target().map(str::to_string))).collect()
}

/// Branches over a jump: `bcc A; nop` falling into `B: [X;] j C; nop` with `A` right after
/// `B` (and `B` reached only by falling through) is `b!cc C; X` falling into `A`, when `X`
/// may run on the way to `A` (its results are dead there). This is the shape of an early exit
/// that passes a value (`if (miss) return NO_HIT;` after inlining): the exit path loses a jump
/// and two delay slots.
fn branch_over_jump(f: &mut PFunc, live: &HashMap<String, Regs>) {
    let live_at = |l: &str| live.get(l).copied().unwrap_or(Regs::MAX);
    let referenced = targets(f);
    let mut k = 0;
    while k + 2 < f.blocks.len() {
        let n = f.blocks[k].insts.len();
        let ok = n >= 2 && f.blocks[k].insts[n - 1].op == Opcode::Nop && {
            let br = &f.blocks[k].insts[n - 2];
            br.op.flow() == Flow::Branch && br.op != Opcode::J && br.target() == Some(f.blocks[k + 2].label.as_str())
        };
        let b = &f.blocks[k + 1];
        let shape = match b.insts.as_slice() {
            [j, nop] if j.op == Opcode::J && nop.op == Opcode::Nop => Some(None),
            [x, j, nop] if j.op == Opcode::J && nop.op == Opcode::Nop && may_speculate(x, &f.blocks[k].insts[..n.saturating_sub(2)]) => {
                Some(Some(x.clone()))
            }
            _ => None,
        };
        if let (true, Some(x)) = (ok, shape) {
            let a_live = live_at(&f.blocks[k + 2].label);
            let dead = x.as_ref().is_none_or(|x| bits(&x.defs()) & a_live == 0);
            if dead && !referenced.contains(&f.blocks[k + 1].label) {
                let c = f.blocks[k + 1].insts[x.is_some() as usize].target().map(str::to_string);
                if let Some(c) = c {
                    let br = &mut f.blocks[k].insts[n - 2];
                    br.op = invert(br.op);
                    if let Some(POp::Expr(e)) = br.ops.iter_mut().rev().find(|o| matches!(o, POp::Expr(Expr::Sym(_)))) {
                        *e = Expr::Sym(c);
                    }
                    f.blocks[k].insts[n - 1] = x.unwrap_or_else(PInst::nop);
                    f.blocks.remove(k + 1);
                    continue;
                }
            }
        }
        k += 1;
    }
}

/// Fill every delay slot of `f` that can be filled.
pub fn fill_delay_slots(f: &mut PFunc) {
    let live: HashMap<String, Regs> = f.blocks.iter().map(|b| b.label.clone()).zip(live_in(f)).collect();
    branch_over_jump(f, &live);
    let live_of = |label: &str| -> Regs { live.get(label).copied().unwrap_or(Regs::MAX) };
    let mut referenced = targets(f);
    let index = label_map(f);
    // Targets whose first instruction was copied into a slot: split after it at the end (so
    // block indices stay put meanwhile), and keep that instruction where it is until then.
    let mut splits: HashMap<usize, String> = HashMap::new();
    for k in 0..f.blocks.len() {
        let mut i = 0;
        while i < f.blocks[k].insts.len() {
            let insts = &f.blocks[k].insts;
            let is_slot = i + 1 < insts.len() && is_control(&insts[i]) && insts[i + 1].op == Opcode::Nop;
            if !is_slot {
                i += 1;
                continue;
            }
            // 1. from before
            if let Some(c) = candidate(&f.blocks[k].insts, i, splits.contains_key(&k)) {
                let inst = f.blocks[k].insts.remove(c);
                f.blocks[k].insts[i] = inst;
                continue;
            }
            let op = f.blocks[k].insts[i].op;
            let conditional = op.flow() == Flow::Branch && op != Opcode::J;
            let last = i + 2 == f.blocks[k].insts.len();
            let target = f.blocks[k].insts[i].target().map(str::to_string);
            let t_index = target.as_deref().and_then(|l| index.get(l).copied());
            // A slot filled from one side helps that side only (the other runs a dead
            // instruction where it ran a nop), so the likelier side is tried first.
            let taken_first = conditional && t_index.is_some_and(|t| likely_taken(&f.blocks[k].insts, i, t <= k));
            for step in if taken_first { [3, 2] } else { [2, 3] } {
                if step == 2 {
                    // 2. from the fall-through block
                    if conditional && last && k + 1 < f.blocks.len() {
                        let next = &f.blocks[k + 1];
                        let t_live = target.as_deref().map(live_of).unwrap_or(Regs::MAX);
                        if !referenced.contains(&next.label)
                            && let Some(c) = fall_through_candidate(&next.insts, t_live, taken_first, &f.blocks[k].insts[..i])
                        {
                            let x = f.blocks[k + 1].insts.remove(c);
                            f.blocks[k].insts[i + 1] = x;
                            break;
                        }
                    }
                } else if let Some(t) = t_index {
                    // 3. from the target
                    let fall_live = if conditional {
                        match f.blocks.get(k + 1) {
                            Some(b) if last => live_of(&b.label),
                            _ => Regs::MAX,
                        }
                    } else {
                        0
                    };
                    if let Some(label) = fill_from_target(f, k, i, t, fall_live, conditional && !taken_first, &mut splits) {
                        referenced.insert(label);
                        break;
                    }
                }
            }
            i += 2;
        }
    }
    // Apply the splits, last block first so earlier indices stay valid.
    let mut splits: Vec<(usize, String)> = splits.into_iter().collect();
    splits.sort_by_key(|s| std::cmp::Reverse(s.0));
    for (t, label) in splits {
        let rest = f.blocks[t].insts.split_off(1);
        f.blocks.insert(t + 1, PBlock { label, insts: rest });
    }
}

/// Static guess (Ball and Larus's loop and opcode heuristics) that the conditional branch at
/// `insts[br]` is taken: loops branch back, and operands are seldom equal (so `bne`, and
/// `bc1f` after `c_eq_s`, usually branch; `beq` and `bc1t` after `c_eq_s` usually do not).
fn likely_taken(insts: &[PInst], br: usize, backward: bool) -> bool {
    if backward {
        return true;
    }
    let b = &insts[br];
    match b.op {
        Opcode::Bne => !b.uses().contains(&0),
        Opcode::Bc1f | Opcode::Bc1t => {
            let cmp = insts[..br].iter().rev().find(|i| i.op.defs_fcc());
            cmp.is_some_and(|c| matches!(c.op, Opcode::CEqS | Opcode::CUeqS)) == (b.op == Opcode::Bc1f)
        }
        _ => false,
    }
}

/// The latest instruction before the control instruction at `br` that may move into its slot.
fn candidate(insts: &[PInst], br: usize, first_pinned: bool) -> Option<usize> {
    let branch = &insts[br];
    let lo = br.saturating_sub(FILL_WINDOW).max(usize::from(first_pinned));
    let mut c = br;
    while c > lo {
        c -= 1;
        let cand = &insts[c];
        if is_control(cand) || (c > 0 && is_control(&insts[c - 1])) {
            // A branch, or an instruction already sitting in a delay slot: stop here.
            return None;
        }
        if cand.op == Opcode::Nop {
            continue;
        }
        let cd = cand.defs();
        let reads_branch = branch.uses().iter().any(|r| cd.contains(r));
        // Calls write $ra; what runs in their slot must not read or write it.
        let touches_link = branch.op.flow() == Flow::Call && (cd.contains(&abi::RA) || cand.uses().contains(&abi::RA));
        if !reads_branch && !touches_link && cand.op.info().mem_class() != MemClass::Effect && insts[c + 1..br].iter().all(|j| !depends(cand, j)) {
            return Some(c);
        }
    }
    None
}

/// Fill the slot of the branch at `blocks[k].insts[i]` with a copy of the first instruction of
/// its target block `t` (whose results must not be in `fall_live`, what is live on the
/// fall-through path of a conditional branch), and branch to the
/// instruction after it: the target is split there when all slots are filled (`splits`).
/// Returns the new label.
fn fill_from_target(f: &mut PFunc, k: usize, i: usize, t: usize, fall_live: Regs, strict: bool, splits: &mut HashMap<usize, String>) -> Option<String> {
    let first = f.blocks[t].insts.first()?.clone();
    // A conditional branch needs an instruction that may run on the other path too (whatever
    // is live there), and cheap to waste if that side is the likelier; after a `j` the copy
    // runs exactly when the original would have, so anything but an effect or a branch will do.
    let conditional = f.blocks[k].insts[i].op.flow() == Flow::Branch;
    let movable = if conditional {
        may_speculate(&first, &f.blocks[k].insts[..i]) && (!strict || cheap_to_waste(&first))
    } else {
        !is_control(&first) && first.op.info().mem_class() != MemClass::Effect
    };
    // A jump to its own block would split the block holding the jump.
    if t == k || !movable || first.op == Opcode::Nop || f.blocks[t].insts.len() < 2 || bits(&first.defs()) & fall_live != 0 {
        return None;
    }
    let new_label = splits.entry(t).or_insert_with(|| format!("{}.d", f.blocks[t].label)).clone();
    let ops = &mut f.blocks[k].insts[i].ops;
    if let Some(POp::Expr(e)) = ops.iter_mut().rev().find(|o| matches!(o, POp::Expr(Expr::Sym(_)))) {
        *e = Expr::Sym(new_label.clone());
    }
    f.blocks[k].insts[i + 1] = first;
    Some(new_label)
}

/// Each route, with an instruction that may trap (a `div`, a `LOAD`, an `lw`) and its proven
/// twin: the filler moves an instruction onto a path that did not ask for it only when the
/// risk column, with the proofs of `speculate.rs`, allows it.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::pcode::build::*;
    use trax_isa::regs::Reg;

    const T: Reg = 10; // the tested register
    const D: Reg = 11; // a divisor or base register of unknown value
    const X: Reg = 12; // a result, dead on the other path
    fn div(d: Reg) -> PInst {
        i(Opcode::Div, vec![r(abi::ZERO), r(T), r(d)])
    }
    fn load(base: Reg, k: i64) -> PInst {
        i(Opcode::Load, vec![r(X), r(base), n(k)])
    }
    fn lw(off: i64, base: Reg) -> PInst {
        i(Opcode::Lw, vec![r(X), POp::Mem { off: Expr::Num(off), base }])
    }
    /// The instruction in the delay slot of the first control instruction of block `b`.
    fn slot(f: &PFunc, b: usize) -> PInst {
        let k = f.blocks[b].insts.iter().position(is_control).expect("a branch");
        f.blocks[b].insts[k + 1].clone()
    }

    /// A proof that the branch depends on, so that route 1 cannot take it for the slot.
    fn divisor_set(k: i64) -> Vec<PInst> {
        vec![i(Opcode::Loadimm, vec![r(D), n(k)]), i(Opcode::Addu, vec![r(T), r(T), r(D)])]
    }

    /// Route 2: `beqz T, out` falls into a block that starts with `x`; `x` would run on the
    /// taken path too. Whether `x` went into the slot.
    fn fall_through(x: PInst, before: Vec<PInst>) -> bool {
        let mut head = before;
        head.extend([i(Opcode::Beqz, vec![r(T), l("out")]), PInst::nop()]);
        let mut body = vec![x.clone(), i(Opcode::Print, vec![r(X)])];
        body.extend(ret());
        let mut f = func(vec![block("head", head), block("body", body), block("out", ret())]);
        fill_delay_slots(&mut f);
        slot(&f, 0) == x
    }

    #[test]
    fn from_the_fall_through_block() {
        assert!(!fall_through(div(D), vec![]), "a guarded div stays behind its guard");
        assert!(!fall_through(div(D), divisor_set(0)));
        assert!(fall_through(div(D), divisor_set(7)), "a non-zero constant divisor may go");
        assert!(!fall_through(load(D, 5), vec![]), "a LOAD through an unknown base stays");
        assert!(fall_through(load(abi::ZERO, 5), vec![]), "a header word may be read early");
        assert!(fall_through(load(D, 5), vec![i(Opcode::Load, vec![r(T), r(D), n(5)])]), "the same access went first");
        assert!(!fall_through(lw(0, D), vec![]), "an lw through a pointer stays");
        assert!(fall_through(lw(8, abi::SP), vec![]), "a frame slot may be read early");
        assert!(fall_through(lw(0, D), vec![i(Opcode::Lw, vec![r(T), POp::Mem { off: Expr::Num(0), base: D }])]));
        assert!(fall_through(i(Opcode::Addu, vec![r(X), r(T), r(D)]), vec![]));
    }

    /// Route 3: the slot of a branch to `target` takes a copy of the target's first
    /// instruction `x`; for a conditional branch the copy also runs on the fall-through path.
    /// Whether the copy went into the slot.
    fn from_target(x: PInst, conditional: bool, before: Vec<PInst>) -> bool {
        let mut head = before;
        if conditional {
            head.extend([i(Opcode::Bnez, vec![r(T), l("target")]), PInst::nop()]);
        } else {
            head.extend([i(Opcode::J, vec![l("target")]), PInst::nop()]);
        }
        let mut target = vec![x.clone(), i(Opcode::Print, vec![r(X)])];
        target.extend(ret());
        // The fall-through path needs nothing `x` writes.
        let mut f = func(vec![block("head", head), block("other", ret()), block("target", target)]);
        fill_delay_slots(&mut f);
        slot(&f, 0) == x
    }

    #[test]
    fn from_the_target() {
        assert!(!from_target(div(D), true, vec![]), "a div stays off the fall-through path");
        // A div the proof makes safe still stays: the forward branch is guessed not taken, so
        // the copy would run, wasted, on the likelier path, and the divider is a unit a TM
        // has one of (`cheap_to_waste`; the safety proof itself is route 2's test above).
        assert!(!from_target(div(D), true, divisor_set(3)), "a wasted div costs the divider");
        assert!(from_target(i(Opcode::Addu, vec![r(X), r(T), r(D)]), true, vec![]), "a cheap speculable instruction goes");
        assert!(!from_target(load(D, 1), true, vec![]));
        assert!(from_target(load(abi::ZERO, 9), true, vec![]));
        assert!(!from_target(lw(4, D), true, vec![]));
        assert!(from_target(lw(4, D), true, vec![i(Opcode::Lw, vec![r(T), POp::Mem { off: Expr::Num(4), base: D }])]));
        // After `j` the copy runs exactly when the original would have.
        for x in [div(D), load(D, 1), lw(4, D)] {
            assert!(from_target(x.clone(), false, vec![]), "{:?} after j", x.op);
        }
        assert!(!from_target(i(Opcode::Print, vec![r(T)]), false, vec![]), "an effect is never copied");
    }

    /// Branch over a jump: `beqz T, a; nop` falling into `b: x; j c; nop` becomes
    /// `bnez T, c; x` falling into `a`, so `x` then runs on the way to `a` too.
    fn over_jump(x: PInst) -> PFunc {
        let head = vec![i(Opcode::Beqz, vec![r(T), l("a")]), PInst::nop()];
        let b = vec![x, i(Opcode::J, vec![l("c")]), PInst::nop()];
        let mut f = func(vec![block("head", head), block("b", b), block("a", ret()), block("c", ret())]);
        fill_delay_slots(&mut f);
        f
    }

    #[test]
    fn branch_over_jump() {
        let f = over_jump(i(Opcode::Addu, vec![r(X), r(T), r(T)]));
        assert_eq!((f.blocks.len(), f.blocks[0].insts[0].op, slot(&f, 0).op), (3, Opcode::Bnez, Opcode::Addu));
        for x in [div(D), load(D, 1), lw(4, D)] {
            let f = over_jump(x.clone());
            assert_eq!((f.blocks.len(), f.blocks[0].insts[0].op), (4, Opcode::Beqz), "{:?} stays off the way to `a`", x.op);
            assert!(f.blocks[1].insts.contains(&x));
        }
    }

    /// Route 1: an earlier instruction of the block moves into the slot; it ran on every path
    /// already, but a div must not cross output it came after.
    #[test]
    fn from_before() {
        let run = |before: Vec<PInst>| {
            let mut head = before;
            head.extend([i(Opcode::Beqz, vec![r(X), l("out")]), PInst::nop()]);
            let mut f = func(vec![block("head", head), block("more", ret()), block("out", ret())]);
            fill_delay_slots(&mut f);
            slot(&f, 0)
        };
        assert_eq!(run(vec![div(D)]).op, Opcode::Div, "a div the block runs anyway fills the slot");
        assert_eq!(run(vec![div(D), i(Opcode::Print, vec![r(T)])]), PInst::nop(), "but does not move past PRINT");
        assert_eq!(run(vec![load(D, 1), i(Opcode::Print, vec![r(T)])]), PInst::nop());
    }
}
