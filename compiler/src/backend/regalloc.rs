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
