//! Hazards simtrax does not protect (simtrax-isa.md §8), the last pass: `div` reads its
//! divisor and the global-register instructions read their index without waiting for them. A
//! forward dataflow over the blocks tracks, for every register, how many cycles its last write
//! may still be in flight (one cycle per instruction is the fastest the thread can go, so this
//! is a safe bound; a call or the function entry leaves every register unknown). Where an
//! unprotected read could see a pending write, `move $at, rX` goes first: it waits for rX, so
//! the dangerous instruction issues after rX is ready. This runs last (at every level), so no
//! later pass moves the guard away.

use super::latency::Latencies;
use super::pcode::{is_control, is_indirect_call, label_map, successors, PBlock, PFunc, PInst, POp};
use std::collections::HashMap;
use trax_isa::opcode::{Flow, Opcode};
use trax_isa::regs::{abi, Reg};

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

/// Guard every unprotected read of `f` that could see a pending write.
pub fn guard_hazards(f: &mut PFunc, lat: &Latencies) {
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
