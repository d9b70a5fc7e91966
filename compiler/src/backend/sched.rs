//! List scheduling of each VCode block before register allocation.
//!
//! A TRaX thread issues in order, one instruction per cycle, and stalls until the registers
//! an instruction reads are ready; results take the latency of the unit that computes them
//! (`latency.rs`, from the config file). Reordering independent instructions so that a
//! result's consumers come `latency` instructions later hides the stall (e.g. the three
//! products of a dot product issue back to back, then the two sums).
//!
//! * Regions are the runs of instructions between calls (which stay where they are) and the
//!   block's terminator; the entry's `Args` stays first.
//! * Dependences: vreg def -> use (the producer's latency), the hidden registers HI, LO and the
//!   FP flag (true, anti and output dependences), and memory and effect order
//!   ([`trax_isa::opcode::must_stay_ordered`], from the instruction table, with disjointness
//!   for distinct stack slots, data objects or offsets from one base; a `div` that may trap
//!   stays on its side of output and global stores).
//! * Priority: the latency-weighted longest path to the end of the region; ties keep the
//!   original order, so the schedule is deterministic.
//! * When many values are live, instructions that end more live ranges than they start go
//!   first, so scheduling does not cause spills.

use super::inst::{Arg, Base, Imm, MInst};
use super::latency::Latencies;
use super::vcode::VCode;
use std::collections::HashMap;
use trax_isa::opcode::{must_stay_ordered, Implicit, MemClass, OpInfo, Opcode};
use trax_isa::regs::{self, abi};

/// Regions larger than this are left in their original order (quadratic dependence building).
const MAX_REGION: usize = 3000;
/// Live values above which the scheduler prefers instructions that end live ranges.
const PRESSURE: usize = 40;

/// Schedule every block of `v` in place.
pub fn schedule_vcode(v: &mut VCode, lat: &Latencies) {
    v.rewrite_blocks(|blocks| {
        for b in blocks {
            schedule_block(&mut b.insts, lat);
        }
    });
}

fn schedule_block(insts: &mut Vec<(MInst, u32)>, lat: &Latencies) {
    let mut out = Vec::with_capacity(insts.len());
    let mut region: Vec<(MInst, u32)> = vec![];
    for item in insts.drain(..) {
        let barrier = !matches!(item.0, MInst::Op { .. });
        if barrier {
            out.extend(schedule_region(std::mem::take(&mut region), lat));
            out.push(item);
        } else {
            region.push(item);
        }
    }
    out.extend(schedule_region(region, lat));
    *insts = out;
}

/// A memory access's address, for disjointness.
#[derive(Clone, Copy, PartialEq)]
struct Addr {
    base: Base,
    off: Imm,
    /// Bytes covered; `None` for a partial-word access (never proven disjoint).
    size: Option<i64>,
}

fn addr_of(m: &MInst) -> Option<Addr> {
    let MInst::Op { op, args } = m else { return None };
    args.iter().find_map(|a| match a {
        Arg::Mem { off, base } => Some(Addr { base: *base, off: *off, size: op.info().local_bytes().map(i64::from) }),
        _ => None,
    })
}

fn overlap(a: i64, sa: i64, b: i64, sb: i64) -> bool {
    a < b + sb && b < a + sa
}

/// Whether two local-store accesses provably touch different bytes.
fn disjoint(a: Option<Addr>, b: Option<Addr>) -> bool {
    let (Some(a), Some(b)) = (a, b) else { return false };
    let (Some(sa), Some(sb)) = (a.size, b.size) else { return false };
    use Imm::*;
    match (a.off, b.off) {
        (Slot(s, o), Slot(t, p)) => s != t || !overlap(o as i64, sa, p as i64, sb),
        (Sym(s, o), Sym(t, p)) => s != t || !overlap(o as i64, sa, p as i64, sb),
        (Incoming(o), Incoming(p)) => !overlap(o as i64, sa, p as i64, sb),
        // Stack slots, the outgoing area (`Num` off `$sp`) and the incoming area are distinct.
        (Slot(..), Incoming(_)) | (Incoming(_), Slot(..)) => true,
        // A `Num` offset from `$sp` itself is the outgoing area; from any other base it may
        // point anywhere, stack slots included.
        (Slot(..) | Incoming(_), Num(_)) => b.base == Base::P(abi::SP),
        (Num(_), Slot(..) | Incoming(_)) => a.base == Base::P(abi::SP),
        (Num(o), Num(p)) if a.base == b.base => !overlap(o as i64, sa, p as i64, sb),
        // A data object is never on the stack.
        (Sym(..), Slot(..) | Incoming(_)) | (Slot(..) | Incoming(_), Sym(..)) => true,
        _ => false,
    }
}

/// Hidden registers an instruction reads and writes: HI, LO and the FP flag.
fn hidden(op: Opcode) -> (Vec<u16>, Vec<u16>) {
    let (mut u, mut d) = (vec![], vec![]);
    for i in op.info().implicit {
        match i {
            Implicit::DefHiLo => d.extend([regs::HI, regs::LO]),
            Implicit::UseHi => u.push(regs::HI),
            Implicit::UseLo => u.push(regs::LO),
            Implicit::DefFcc => d.push(abi::FCC0),
            Implicit::UseFcc => u.push(abi::FCC0),
            Implicit::DefLink => d.push(abi::RA),
        }
    }
    (u, d)
}

fn schedule_region(region: Vec<(MInst, u32)>, lat: &Latencies) -> Vec<(MInst, u32)> {
    let n = region.len();
    if !(3..=MAX_REGION).contains(&n) {
        return region;
    }
    let op_of = |m: &MInst| match m {
        MInst::Op { op, .. } => *op,
        _ => Opcode::Nop,
    };
    // succs[i]: (j, min distance in cycles)
    let mut succs: Vec<Vec<(usize, u32)>> = vec![vec![]; n];
    let mut npred = vec![0usize; n];
    let add = |succs: &mut Vec<Vec<(usize, u32)>>, npred: &mut Vec<usize>, a: usize, b: usize, d: u32| {
        if let Some(e) = succs[a].iter_mut().find(|(x, _)| *x == b) {
            e.1 = e.1.max(d);
        } else {
            succs[a].push((b, d));
            npred[b] += 1;
        }
    };
    let mut def_at: HashMap<usize, usize> = HashMap::new();
    let mut last_hidden_def: HashMap<u16, usize> = HashMap::new();
    let mut hidden_uses_since: HashMap<u16, Vec<usize>> = HashMap::new();
    let mut mems: Vec<(usize, &'static OpInfo, Option<Addr>)> = vec![];
    let mut uses_of: Vec<Vec<usize>> = vec![vec![]; n];
    let mut producers: Vec<Vec<usize>> = vec![vec![]; n];
    for (j, (m, _)) in region.iter().enumerate() {
        let op = op_of(m);
        for (v, is_def) in m.vregs() {
            if is_def {
                def_at.insert(v.vreg(), j);
            } else if let Some(&i) = def_at.get(&v.vreg()) {
                let l = lat.of(op_of(&region[i].0));
                add(&mut succs, &mut npred, i, j, l);
                uses_of[i].push(j);
                producers[j].push(i);
            }
        }
        let (hu, hd) = hidden(op);
        for r in &hu {
            if let Some(&i) = last_hidden_def.get(r) {
                add(&mut succs, &mut npred, i, j, lat.of(op_of(&region[i].0)));
            }
            hidden_uses_since.entry(*r).or_default().push(j);
        }
        for r in &hd {
            if let Some(&i) = last_hidden_def.get(r) {
                add(&mut succs, &mut npred, i, j, 1);
            }
            for &u in hidden_uses_since.get(r).map(|v| v.as_slice()).unwrap_or(&[]) {
                if u != j {
                    add(&mut succs, &mut npred, u, j, 1);
                }
            }
            hidden_uses_since.insert(*r, vec![]);
            last_hidden_def.insert(*r, j);
        }
        let info = op.info();
        if info.mem_class() != MemClass::None || info.access.may_trap() {
            let a = addr_of(m);
            for &(i, k, b) in &mems {
                if must_stay_ordered(k, info, disjoint(b, a)) {
                    add(&mut succs, &mut npred, i, j, 1);
                }
            }
            mems.push((j, info, a));
        }
    }
    // Priority: longest path to the end.
    let mut prio = vec![0u32; n];
    for i in (0..n).rev() {
        let own = lat.of(op_of(&region[i].0));
        prio[i] = succs[i].iter().map(|&(j, d)| d + prio[j]).max().unwrap_or(own);
    }
    // Values each instruction defines that are used later in the region (pressure model).
    let mut remaining_uses: Vec<usize> = (0..n).map(|i| uses_of[i].len()).collect();
    let mut earliest = vec![0u32; n];
    let mut done = vec![false; n];
    let mut avail: Vec<usize> = (0..n).filter(|&i| npred[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    let mut live = 0usize;
    let mut cycle = 0u32;
    let defines: Vec<bool> = region.iter().map(|(m, _)| m.vregs().iter().any(|(_, d)| *d)).collect();
    while !avail.is_empty() {
        let ready: Vec<usize> = avail.iter().copied().filter(|&i| earliest[i] <= cycle).collect();
        let pool = if ready.is_empty() { &avail } else { &ready };
        let pick = if live > PRESSURE {
            // Prefer ending live ranges: count the operands whose last remaining use this is.
            *pool
                .iter()
                .max_by_key(|&&i| {
                    let frees = producers[i].iter().filter(|&&p| remaining_uses[p] == 1).count() as i64;
                    let opens = defines[i] as i64;
                    (frees - opens, prio[i], std::cmp::Reverse(i))
                })
                .unwrap_or(&avail[0])
        } else {
            *pool.iter().max_by_key(|&&i| (prio[i], std::cmp::Reverse(i))).unwrap_or(&avail[0])
        };
        if ready.is_empty() {
            cycle = earliest[pick];
        }
        avail.retain(|&x| x != pick);
        done[pick] = true;
        order.push(pick);
        cycle += 1;
        // Pressure bookkeeping.
        // A value defined here is live from now on (until its last in-region use, or to the
        // end of the region if it is only used later).
        if defines[pick] {
            live += 1;
        }
        for &d in &producers[pick] {
            if remaining_uses[d] > 0 {
                remaining_uses[d] -= 1;
                if remaining_uses[d] == 0 {
                    live = live.saturating_sub(1);
                }
            }
        }
        for &(j, d) in &succs[pick] {
            earliest[j] = earliest[j].max(cycle - 1 + d);
            npred[j] -= 1;
            if npred[j] == 0 {
                avail.push(j);
            }
        }
    }
    if order.len() != n {
        crate::ice!("schedule", "dependence cycle in a region of {n} instructions");
    }
    let mut slots: Vec<Option<(MInst, u32)>> = region.into_iter().map(Some).collect();
    order.into_iter().map(|i| slots[i].take().unwrap_or_else(|| crate::ice!("schedule", "instruction scheduled twice"))).collect()
}

