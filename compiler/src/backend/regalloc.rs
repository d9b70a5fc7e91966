//! Register allocation with regalloc2 (Ion). In debug builds (and so in every test) the input
//! is validated as SSA and regalloc2's checker verifies the allocation symbolically; a failure
//! is an internal compiler error that prints the VCode.

use super::regs;
use super::vcode::VCode;
use crate::ice;
use regalloc2::{Algorithm, Output, RegallocOptions};

/// Allocate `v`'s registers.
pub fn allocate(v: &VCode) -> Output {
    let env = regs::machine_env();
    let opts = RegallocOptions { verbose_log: false, validate_ssa: cfg!(debug_assertions), algorithm: Algorithm::Ion };
    let out = match regalloc2::run(v, &env, &opts) {
        Ok(o) => o,
        Err(e) => ice!("regalloc", "in function `{}`: regalloc2 failed: {e:?}\n{v}", v.name),
    };
    if cfg!(debug_assertions) {
        check(v, &env, &out);
    }
    out
}

/// Run regalloc2's checker on an allocation.
pub fn check(v: &VCode, env: &regalloc2::MachineEnv, out: &Output) {
    let mut chk = regalloc2::checker::Checker::new(v, env);
    chk.prepare(out);
    if let Err(e) = chk.run() {
        ice!("regalloc", "in function `{}`: the regalloc2 checker rejected the allocation: {e:?}\n{v}", v.name);
    }
}

/// The VCode with its allocation: each instruction with the registers (or spill slots) of its
/// operands, in operand order, and the allocator's moves where they go.
pub fn display(v: &VCode, out: &Output) -> String {
    use regalloc2::{Allocation, Edit, Function as _, InstOrEdit};
    let place = |a: &Allocation| match (a.as_reg(), a.as_stack()) {
        (Some(p), _) => regs::name(regs::trax_reg(p)),
        (None, Some(s)) => format!("spill{}", s.index()),
        _ => "none".to_string(),
    };
    let mut s = format!("allocated {} {{\n", v.name);
    for b in 0..v.num_blocks() {
        s.push_str(&format!("block{b}:\n"));
        for item in out.block_insts_and_edits(v, regalloc2::Block::new(b)) {
            match item {
                InstOrEdit::Edit(Edit::Move { from, to }) => s.push_str(&format!("    move {} <- {}\n", place(to), place(from))),
                InstOrEdit::Inst(i) => {
                    let allocs: Vec<String> = out.inst_allocs(i).iter().map(place).collect();
                    let allocs = if allocs.is_empty() { String::new() } else { format!("  ; {}", allocs.join(", ")) };
                    s.push_str(&format!("    {}{allocs}\n", v.inst(i.index())));
                }
            }
        }
    }
    s.push_str("}\n");
    s
}
