//! Loop-carried copies folded into the instruction that feeds them (after delay-slot filling).
//!
//! Register allocation cannot give a loop variable and its next value one register when both
//! are live at once, which they are whenever the loop's branch reads the old value:
//!
//! ```text
//!     addiu  $8, $fp, 11          # p' = p + 11
//!     bne    $fp, $20, .loop      # reads p
//!     move   $fp, $8              # delay slot: the phi copy p = p'
//! ```
//!
//! The delay slot runs after the branch has read its operands, so the instruction computing
//! `p'` can move into the slot and write `p` directly: `bne $fp, $20, .loop; addiu $fp, $fp, 11`,
//! one instruction less per iteration. In general, `move r, s` (in a delay slot, or just before
//! a block's control instruction) whose `s` comes from an earlier instruction `X` of the same
//! block becomes `X` writing `r`, and `X` goes, when:
//!
//! * `X` is a one-cycle register instruction (integer add, logic, register file: its result is
//!   ready for the loop's next iteration as the copy's was) with one result;
//! * nothing between `X` and the copy reads or writes `s`, or writes `r` or an operand of `X`
//!   (reads of `r` see its old value either way, the branch's included), and no call lies
//!   between them (a call writes every caller-saved register without naming them: `X`'s copy
//!   in a callee-saved register is what keeps its value across the call);
//! * `s` is dead after the copy, on every path.

use super::deps::{bits, Regs};
use super::liveness::live_in;
use super::pcode::{is_call, is_control, label_map, PFunc, PInst, POp};
use std::collections::HashMap;
use trax_isa::opcode::{Flow, MemClass, Opcode};
use trax_isa::unit::Unit;

/// Registers live after each instruction of block `k` (conservative: all registers where a
/// control instruction's destination is not a known label).
fn live_after(f: &PFunc, k: usize, live: &[Regs], labels: &HashMap<String, usize>) -> Vec<Regs> {
    let b = &f.blocks[k];
    let n = b.insts.len();
    let falls = !b.insts.iter().enumerate().any(|(j, i)| {
        (matches!(i.op.flow(), Flow::Jump | Flow::JumpReg | Flow::Halt)) && j + 2 >= n
    });
    let mut l: Regs = if falls { live.get(k + 1).copied().unwrap_or(Regs::MAX) } else { 0 };
    let mut after = vec![0 as Regs; n];
    let mut j = n;
    while j > 0 {
        j -= 1;
        let slot_of = (j >= 1 && is_control(&b.insts[j - 1])).then(|| &b.insts[j - 1]);
        if let Some(c) = slot_of {
            let target = c.target().and_then(|t| labels.get(t)).map(|&t| live[t]);
            let past: Regs = match (c.op.flow(), target) {
                (Flow::Branch, Some(t)) => l | t,
                (Flow::Jump, Some(t)) => t,
                _ => Regs::MAX,
            };
            after[j] = past;
            let s = &b.insts[j];
            let l1 = (past & !bits(&s.defs())) | bits(&s.uses());
            after[j - 1] = l1;
            l = (l1 & !bits(&c.defs())) | bits(&c.uses());
            j -= 1;
        } else {
            after[j] = l;
            let i = &b.insts[j];
            l = (l & !bits(&i.defs())) | bits(&i.uses());
        }
    }
    after
}

/// `move r, s`: `(r, s)`.
fn copy_regs(i: &PInst) -> Option<(u16, u16)> {
    match (i.op, i.ops.as_slice()) {
        (Opcode::Move, [POp::Reg(r), POp::Reg(s)]) if r != s => Some((*r, *s)),
        _ => None,
    }
}

/// Whether `x` may take over a copy's destination: a one-cycle register instruction with one
/// result, written as its first operand, that does not also read it (`movt rd, rs` keeps `rd`
/// when the flag is clear: renaming `rd` would change what it keeps).
fn foldable(x: &PInst) -> bool {
    let info = x.op.info();
    x.op.flow() == Flow::Next
        && x.op != Opcode::Nop
        && info.mem_class() == MemClass::None
        && matches!(x.op.unit(), Unit::IntAdd | Unit::Bitwise | Unit::RegFile)
        && x.defs().len() == 1
        && matches!(x.ops.first(), Some(POp::Reg(d)) if x.defs() == [*d] && !x.uses().contains(d))
}

/// Fold the copies of `f` that can be folded.
pub fn fold_copies(f: &mut PFunc) {
    let labels = label_map(f);
    // Liveness at block entries does not change with a fold within a block (the copy's source
    // is dead afterwards, and the folded instruction reads what the original read, with
    // nothing writing it in between), so it is computed once; within a block it is
    // recomputed after each fold. A fold across blocks changes the second block's live-in:
    // everything is recomputed after one.
    let mut live = live_in(f);
    for k in 1..f.blocks.len() {
        if fold_from_predecessor(f, k, &live, &labels) {
            live = live_in(f);
        }
    }
    for k in 0..f.blocks.len() {
        let mut after = live_after(f, k, &live, &labels);
        let mut m = 0;
        while m < f.blocks[k].insts.len() {
            if let Some(x) = fold_at(&f.blocks[k].insts, m, after[m]) {
                let r = copy_regs(&f.blocks[k].insts[m]).map(|(r, _)| r).unwrap_or_default();
                let mut moved = f.blocks[k].insts.remove(x);
                moved.ops[0] = POp::Reg(r);
                f.blocks[k].insts[m - 1] = moved;
                after = live_after(f, k, &live, &labels);
                continue;
            }
            m += 1;
        }
    }
}

/// A copy opening block `k` (`B: move r, s; j C`, the split back edge of a loop whose test
/// reads `r`), reached only by falling through from block `k - 1`, whose `X` computing `s` is in
/// block `k - 1`: `X` moves down into `B`, writing `r`. On the other way out of `k - 1` `s` must
/// be dead (`X` no longer runs there) and `r` is unchanged either way. Delay-slot filling then
/// turns `beq r, n, exit; X` into `bne r, n, loop; X'` (a branch over the jump).
fn fold_from_predecessor(f: &mut PFunc, k: usize, live: &[Regs], labels: &HashMap<String, usize>) -> bool {
    let referenced = f.blocks.iter().any(|b| b.insts.iter().any(|i| i.target() == Some(f.blocks[k].label.as_str())));
    let b = &f.blocks[k];
    if referenced || b.insts.len() < 2 || !is_control(&b.insts[1]) {
        return false;
    }
    let Some((r, s)) = copy_regs(&b.insts[0]) else { return false };
    let after = live_after(f, k, live, labels);
    if after[0] & bits(&[s]) != 0 {
        return false;
    }
    let p = &f.blocks[k - 1].insts;
    let n = p.len();
    // `k - 1` ends with a conditional branch and its slot, and falls into `k`.
    if n < 2 || p[n - 2].op.flow() != Flow::Branch {
        return false;
    }
    let Some(other) = p[n - 2].target().and_then(|t| labels.get(t)) else { return false };
    if live[*other] & bits(&[s]) != 0 {
        return false;
    }
    let mut x = None;
    for c in (0..n).rev() {
        if p[c].defs().contains(&s) {
            x = Some(c);
            break;
        }
        if p[c].uses().contains(&s) || p[c].defs().contains(&r) {
            return false;
        }
    }
    let Some(x) = x else { return false };
    let operands = bits(&p[x].uses());
    let blocked = p[x + 1..].iter().any(|i| is_call(i) || bits(&i.defs()) & operands != 0 || i.defs().contains(&r) || i.uses().contains(&s) || i.defs().contains(&s));
    let in_slot = x >= 1 && is_control(&p[x - 1]);
    if !foldable(&p[x]) || blocked || in_slot {
        return false;
    }
    let mut moved = f.blocks[k - 1].insts.remove(x);
    moved.ops[0] = POp::Reg(r);
    f.blocks[k].insts[0] = moved;
    true
}

/// The instruction the copy at `insts[m]` can be folded into, if any (`live` is what is live
/// after the copy).
fn fold_at(insts: &[PInst], m: usize, live: Regs) -> Option<usize> {
    let n = insts.len();
    let at_end = (m >= 1 && is_control(&insts[m - 1])) || (m + 1 < n && is_control(&insts[m + 1]));
    let (r, s) = copy_regs(&insts[m]).filter(|_| at_end)?;
    if live & bits(&[s]) != 0 {
        return None;
    }
    // The latest definition of `s` before the copy, with nothing reading `s` or writing `r`
    // in between.
    let mut x = None;
    for c in (0..m).rev() {
        let i = &insts[c];
        if i.defs().contains(&s) {
            x = Some(c);
            break;
        }
        if i.uses().contains(&s) || i.defs().contains(&r) {
            return None;
        }
    }
    let x = x?;
    let xi = &insts[x];
    let operands = bits(&xi.uses());
    let blocked = insts[x + 1..m].iter().any(|i| is_call(i) || bits(&i.defs()) & operands != 0 || i.defs().contains(&r) || i.uses().contains(&s) || i.defs().contains(&s));
    // An instruction in the slot of an earlier control instruction stays there.
    let in_slot = x >= 1 && is_control(&insts[x - 1]);
    (foldable(xi) && !blocked && !in_slot).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::pcode::build::*;
    use trax_isa::regs::abi;
    use trax_isa::syntax::Expr;

    /// `X: move $21, $2` saves a call's result in a callee-saved register across a second
    /// call, and `move $8, $21` before a branch reads it back: folding the two would make the
    /// branch read the second call's `$2` (random program 1 at -O1).
    #[test]
    fn a_copy_is_not_folded_across_a_call() {
        let (v0, s, t) = (abi::V0, abi::gpr(21), abi::gpr(8));
        let jal = || i(Opcode::Jal, vec![POp::Expr(Expr::Sym("g".into()))]);
        let body = vec![
            jal(),
            PInst::nop(),
            i(Opcode::Move, vec![r(s), r(v0)]),
            jal(),
            PInst::nop(),
            i(Opcode::Move, vec![r(t), r(s)]),
            i(Opcode::Beqz, vec![r(t), POp::Expr(Expr::Sym("out".into()))]),
            PInst::nop(),
        ];
        let mut f = kernel(vec![block("f", body.clone()), block("next", ret()), block("out", ret())]);
        fold_copies(&mut f);
        assert_eq!(f.blocks[0].insts, body, "nothing may fold across the second call");
        // Without the call in between the copy does fold.
        let mut plain = body.clone();
        plain.drain(3..5);
        let mut f = kernel(vec![block("f", plain), block("next", ret()), block("out", ret())]);
        fold_copies(&mut f);
        assert_eq!(f.blocks[0].insts[2], i(Opcode::Move, vec![r(t), r(v0)]));
    }
}
