//! The module's call graph: which functions each function calls or takes the address of, and
//! which functions can run at all. The inliner walks it (`opt/inline.rs`); the optimiser and
//! the back end compile only the live functions.

use super::{DataRef, Module, NS_FUNCTION};
use cranelift_codegen::ir::{self, ExternalName, Function, InstructionData};

/// The module function `r` names, if it names one.
pub fn callee_index(f: &Function, r: ir::FuncRef) -> Option<usize> {
    let ExternalName::User(n) = f.dfg.ext_funcs[r].name else { return None };
    let u = &f.params.user_named_funcs()[n];
    (u.namespace == NS_FUNCTION).then_some(u.index as usize)
}

/// The module functions each function calls (with repetition: one entry per call site).
pub fn call_sites(f: &Function) -> Vec<usize> {
    let mut v = vec![];
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            if let InstructionData::Call { func_ref, .. } = f.dfg.insts[i]
                && let Some(c) = callee_index(f, func_ref) {
                    v.push(c);
                }
        }
    }
    v
}

/// The module functions whose address `f` takes (`func_addr`): they can be called through a
/// pointer, so they stay compiled even where every call was inlined.
pub fn address_refs(f: &Function) -> Vec<usize> {
    let mut v = vec![];
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            if let InstructionData::FuncAddr { func_ref, .. } = f.dfg.insts[i]
                && let Some(c) = callee_index(f, func_ref)
            {
                v.push(c);
            }
        }
    }
    v
}

impl Module {
    /// Functions reachable from the entry through calls and taken addresses, and those whose
    /// address a data object holds (all of them without an entry).
    pub fn live_functions(&self) -> Vec<bool> {
        let n = self.functions.len();
        let Some(e) = self.entry else { return vec![true; n] };
        let mut live = vec![false; n];
        let mut stack = vec![e];
        for d in &self.data {
            for (_, r) in &d.relocs {
                if let DataRef::Func(f) = r {
                    stack.push(*f as usize);
                }
            }
        }
        while let Some(f) = stack.pop() {
            if f >= n || live[f] {
                continue;
            }
            live[f] = true;
            stack.extend(call_sites(&self.functions[f].func));
            stack.extend(address_refs(&self.functions[f].func));
        }
        live
    }
}
