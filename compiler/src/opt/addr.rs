//! Where local-memory addresses come from: the analysis the memory passes share (`sroa.rs`,
//! `localmem.rs`, `promote.rs`).
//!
//! A value is *derived* from stack slot `ss` when it is `stack_addr ss+k` or the sum of a
//! derived value and an integer: with a constant the offset from the slot's start is known
//! (`Derived::offset`), otherwise it is an index into the slot (an array subscript) and
//! unknown. A slot *escapes* when a derived value is used in any other way: passed to a call,
//! stored as data, compared, returned, passed as a block argument, used in other arithmetic.
//! The address of a slot that does not escape is known only to the accesses the analysis has
//! seen, so no other pointer can reach it: a store through a function parameter or a loaded
//! pointer cannot change it, and a call cannot read or write it.
//!
//! Accesses are the function's local-memory loads and stores: `load`/`store` without the
//! global-memory alias region. A *plain* access (`notrap aligned`, as the front end lowers
//! every C object access) may be forwarded, merged or removed; any other local access
//! (a `volatile` one, say) is treated as reading and writing all of local memory.

use cranelift_codegen::ir::{Function, Inst, InstructionData, MemFlagsData, Opcode, StackSlot, Type, Value, ValueDef};
use std::collections::{HashMap, HashSet};

/// A value derived from a stack slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Derived {
    /// The slot.
    pub slot: StackSlot,
    /// Bytes from the slot's start, if constant.
    pub offset: Option<i64>,
}

/// One local-memory load or store.
#[derive(Clone, Copy, Debug)]
pub struct Access {
    /// The instruction.
    pub inst: Inst,
    /// Its address operand.
    pub addr: Value,
    /// Its immediate offset.
    pub imm: i64,
    /// The type loaded or stored.
    pub ty: Type,
    /// A store (else a load).
    pub store: bool,
    /// A plain access (see the module comment).
    pub plain: bool,
}

/// The analysis of one function.
#[derive(Default)]
pub struct Analysis {
    /// Values derived from slots.
    pub derived: HashMap<Value, Derived>,
    /// Slots whose address escapes.
    pub escaped: HashSet<StackSlot>,
    /// Slots reached with an unknown offset (indexed).
    pub indexed: HashSet<StackSlot>,
    /// Every local-memory access, in layout order of the blocks in reverse post-order.
    pub accesses: Vec<Access>,
}

/// Whether `flags` are those of a plain C object access (forwardable, removable).
pub fn plain_flags(flags: MemFlagsData) -> bool {
    flags.notrap() && flags.aligned() && flags.alias_region().is_none()
}

/// The constant `v` is, if it is an `iconst`.
pub fn iconst(func: &Function, v: Value) -> Option<i64> {
    let v = func.dfg.resolve_aliases(v);
    let ValueDef::Result(i, _) = func.dfg.value_def(v) else { return None };
    match func.dfg.insts[i] {
        InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some(imm.bits()),
        _ => None,
    }
}

/// The global-memory alias region is the only one the front end uses.
fn is_global(func: &Function, flags: cranelift_codegen::ir::MemFlags) -> bool {
    func.dfg.mem_flags[flags].alias_region().is_some()
}

impl Analysis {
    /// Whether `v` is a `stack_addr` with offset 0.
    pub fn is_slot_addr(&self, func: &Function, v: Value) -> bool {
        let ValueDef::Result(i, _) = func.dfg.value_def(func.dfg.resolve_aliases(v)) else { return false };
        matches!(func.dfg.insts[i], InstructionData::StackAddr { offset, .. } if i64::from(offset) == 0)
    }

    /// The arithmetic instruction (not a `stack_addr`) defining derived value `v`.
    pub fn arith_inst(&self, func: &Function, v: Value) -> Option<Inst> {
        let ValueDef::Result(i, _) = func.dfg.value_def(v) else { return None };
        matches!(func.dfg.insts[i].opcode(), Opcode::Iadd | Opcode::Isub).then_some(i)
    }

    /// The slot and, if known, the offset an access reaches.
    pub fn target(&self, acc: &Access) -> Option<Derived> {
        let d = *self.derived.get(&acc.addr)?;
        Some(Derived { slot: d.slot, offset: d.offset.map(|o| o + acc.imm) })
    }
}

/// Analyse `func`.
pub fn analyze(func: &Function) -> Analysis {
    let mut a = Analysis::default();
    let Some(entry) = func.layout.entry_block() else { return a };
    // Reverse post-order: a value's definition is visited before its uses outside phis.
    let mut order = vec![];
    {
        let mut seen = HashSet::new();
        let mut stack = vec![(entry, false)];
        while let Some((b, done)) = stack.pop() {
            if done {
                order.push(b);
                continue;
            }
            if !seen.insert(b) {
                continue;
            }
            stack.push((b, true));
            if let Some(t) = func.layout.last_inst(b) {
                for bc in func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables).iter().rev() {
                    let s = bc.block(&func.dfg.value_lists);
                    if !seen.contains(&s) {
                        stack.push((s, false));
                    }
                }
            }
        }
        order.reverse();
    }
    let escape = |a: &mut Analysis, v: Value| {
        if let Some(d) = a.derived.get(&func.dfg.resolve_aliases(v)) {
            a.escaped.insert(d.slot);
        }
    };
    for &b in &order {
        for i in func.layout.block_insts(b) {
            let data = func.dfg.insts[i];
            match data {
                InstructionData::StackAddr { stack_slot, offset, .. } => {
                    let r = func.dfg.first_result(i);
                    a.derived.insert(r, Derived { slot: stack_slot, offset: Some(offset.into()) });
                    continue;
                }
                InstructionData::Binary { opcode: op @ (Opcode::Iadd | Opcode::Isub), args: [x, y] } => {
                    let (x, y) = (func.dfg.resolve_aliases(x), func.dfg.resolve_aliases(y));
                    let (dx, dy) = (a.derived.get(&x).copied(), a.derived.get(&y).copied());
                    let r = func.dfg.first_result(i);
                    match (dx, dy) {
                        (Some(d), None) => {
                            let off = iconst(func, y).and_then(|c| d.offset.map(|o| if op == Opcode::Iadd { o + c } else { o - c }));
                            a.derived.insert(r, Derived { slot: d.slot, offset: off });
                        }
                        (None, Some(d)) if op == Opcode::Iadd => {
                            let off = iconst(func, x).and_then(|c| d.offset.map(|o| o + c));
                            a.derived.insert(r, Derived { slot: d.slot, offset: off });
                        }
                        (None, None) => {}
                        _ => {
                            escape(&mut a, x);
                            escape(&mut a, y);
                        }
                    }
                    if let Some(d) = a.derived.get(&r)
                        && d.offset.is_none() {
                            a.indexed.insert(d.slot);
                        }
                    continue;
                }
                InstructionData::Load { opcode: Opcode::Load, arg, offset, flags } => {
                    let arg = func.dfg.resolve_aliases(arg);
                    if !is_global(func, flags) {
                        let r = func.dfg.first_result(i);
                        a.accesses.push(Access {
                            inst: i,
                            addr: arg,
                            imm: offset.into(),
                            ty: func.dfg.value_type(r),
                            store: false,
                            plain: plain_flags(func.dfg.mem_flags[flags]),
                        });
                    } else {
                        escape(&mut a, arg);
                    }
                    continue;
                }
                InstructionData::Store { opcode: Opcode::Store, args: [val, addr], offset, flags } => {
                    let addr = func.dfg.resolve_aliases(addr);
                    escape(&mut a, val);
                    if !is_global(func, flags) {
                        a.accesses.push(Access {
                            inst: i,
                            addr,
                            imm: offset.into(),
                            ty: func.dfg.value_type(val),
                            store: true,
                            plain: plain_flags(func.dfg.mem_flags[flags]),
                        });
                    } else {
                        escape(&mut a, addr);
                    }
                    continue;
                }
                _ => {}
            }
            for &v in func.dfg.inst_args(i) {
                escape(&mut a, v);
            }
            for bc in func.dfg.insts[i].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
                for arg in bc.args(&func.dfg.value_lists) {
                    if let cranelift_codegen::ir::BlockArg::Value(v) = arg {
                        escape(&mut a, v);
                    }
                }
            }
        }
    }
    // Accesses with a derived address but an offset SROA cannot name (negative or huge) make
    // their slot escape: nothing below reasons about them.
    for acc in &a.accesses {
        if let Some(d) = a.target(acc)
            && let Some(o) = d.offset
            && !(0..=i32::MAX as i64).contains(&o) {
                a.escaped.insert(d.slot);
            }
    }
    a
}
