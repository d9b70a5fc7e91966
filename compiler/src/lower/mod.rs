//! Stage `lower`: HIR to Cranelift IR with `cranelift-frontend` (`--emit=clif`), then the
//! CLIF verifier (a failure is an internal compiler error).
//!
//! Conventions the backend relies on (see also docs/kernel-language.md, "ABI and IR"):
//! * Pointers are `i32` **byte** addresses in the thread's local memory (stack and globals).
//!   `_Bool` is `i8` (0 or 1) in values and one byte in memory; `int`/`unsigned` are `i32`,
//!   `float` is `f32`.
//! * Global (DRAM) memory is **word**-addressed: `loadi/loadf(base, off)` become
//!   `load.<ty> notrap aligned readonly region0 base+off` where both the address value and the
//!   immediate offset count 32-bit words; `region0` is the alias region with user id
//!   [`GLOBAL_MEMORY_REGION`]. Every other memory access has no alias region and is in bytes.
//!   `can_move` (Cranelift may float the load anywhere its address is computed: above a guard,
//!   out of a loop that runs zero times) only where `opt::risk` proves it cannot trap.
//! * Calls: `UserExternalName` namespace [`NS_FUNCTION`] (index = function index in
//!   [`Module::functions`]), [`intrinsics::CLIF_NAMESPACE`] (index = `Intrinsic as u32`);
//!   global objects are `symbol_value` of namespace [`NS_DATA`] (index into [`Module::data`]).
//! * Struct parameters and results are flattened into their scalar leaves in member order
//!   (arrays element by element), so a function returning `struct V { float x, y, z; }`
//!   returns `f32, f32, f32`.
//! * Locals that are not address-taken are SSA variables (structs leaf by leaf); the others get
//!   one explicit stack slot each, sized and aligned in bytes.
//! * Loops are rotated: a guard, then a do-while body ending in the loop test, which is the
//!   shape Cranelift 0.135's LICM hoists out of.

pub mod calls;
mod expr;
mod func;
mod place;
mod stmt;
pub mod sites;
pub mod volatile;

use crate::ice;
use crate::sema::hir::{Program, Target};
use cranelift_codegen::ir::{self, ExternalName, Function};
use cranelift_codegen::settings::{self, Configurable};
use std::fmt;
use trax_isa::intrinsics::{self, Intrinsic};

pub use trax_isa::intrinsics::GLOBAL_MEMORY_REGION;

/// `UserExternalName` namespace of the kernel's own functions.
pub const NS_FUNCTION: u32 = 0;
/// `UserExternalName` namespace of global objects (`symbol_value`).
pub const NS_DATA: u32 = 2;
/// `UserExternalName` namespace of compiler builtins that are not intrinsics.
pub const NS_BUILTIN: u32 = 3;
/// `u3:0`: `printf(format: i32, args: i32|f32 ...)`, no results. The format is the local
/// address of a NUL-terminated string; `i32` arguments are printed by the integer
/// conversions, `f32` ones by `%f` (as doubles).
pub const BUILTIN_PRINTF: u32 = 0;
pub use volatile::{VolatileAccess, BUILTIN_VOLATILE_FIRST, BUILTIN_VOLATILE_LAST};

/// A lowered function.
pub struct FunctionDef {
    /// Its C name.
    pub name: String,
    /// `static`.
    pub is_static: bool,
    /// Declared `inline` (the optimiser inlines it at every call).
    pub is_inline: bool,
    /// Its verified IR.
    pub func: Function,
}

/// A global object: per-thread data in local memory.
#[derive(Clone, Debug)]
pub struct DataObject {
    /// Its name (`f.x` for a `static` local).
    pub name: String,
    /// Size in bytes.
    pub size: u32,
    /// Alignment in bytes.
    pub align: u32,
    /// Declared `const` (never written).
    pub readonly: bool,
    /// Initial contents (`size` bytes, little-endian).
    pub init: Vec<u8>,
    /// A `printf` format: `init` is text ending in its NUL (printed as `.asciz`).
    pub string: bool,
    /// Words of `init` that hold an address: the byte offset of the word and what it points
    /// at; the word itself holds the addend.
    pub relocs: Vec<(u32, DataRef)>,
}

/// What a relocated data word points at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DataRef {
    /// Function `n` of [`Module::functions`] (its instruction index).
    Func(u32),
    /// Data object `n` of [`Module::data`] (its local-store byte address).
    Data(u32),
}

/// The lowered program.
pub struct Module {
    /// Every defined function; `u0:i` is `functions[i]`.
    pub functions: Vec<FunctionDef>,
    /// Every global object; `u2:i` is `data[i]`.
    pub data: Vec<DataObject>,
    /// Index of `trax_main` in `functions`.
    pub entry: Option<usize>,
    /// Where inlined instructions came from (tagged source locations, `sites.rs`); empty
    /// until the inliner runs.
    pub inlined: sites::InlineSites,
}

/// The flags the verifier runs with (and a later optimiser will use).
pub fn flags() -> settings::Flags {
    let mut b = settings::builder();
    // Both settings exist in every Cranelift build; failing to set them is a build problem.
    if b.set("enable_verifier", "true").is_err() || b.set("opt_level", "speed").is_err() {
        ice!("lower", "cranelift settings rejected");
    }
    settings::Flags::new(b)
}

/// Lower a checked program. The program must have no errors (an invariant violation here is
/// an internal compiler error).
pub fn lower(prog: &Program) -> Module {
    let flags = flags();
    // Only functions that can run are emitted; `u0:i` numbers them in definition order.
    let live = prog.reachable_functions();
    let defined: Vec<usize> = (0..prog.funcs.len()).filter(|&i| live[i]).collect();
    let mut index_of = vec![u32::MAX; prog.funcs.len()];
    for (n, &i) in defined.iter().enumerate() {
        index_of[i] = n as u32;
    }
    let mut functions = vec![];
    for &i in &defined {
        let f = &prog.funcs[i];
        let func = func::lower_function(prog, f, &index_of);
        if let Err(errors) = cranelift_codegen::verify_function(&func, &flags) {
            ice!(
                "lower",
                "the CLIF verifier rejected `{}`:\n{}\n{}",
                f.name,
                errors,
                func.display()
            );
        }
        functions.push(FunctionDef {
            name: f.name.to_string(),
            is_static: f.is_static,
            is_inline: f.is_inline,
            func,
        });
    }
    let data = prog
        .globals
        .iter()
        .map(|g| DataObject {
            name: g.name.to_string(),
            size: prog.structs.size(&g.ty),
            align: prog.structs.align(&g.ty),
            readonly: g.konst,
            init: g.init.clone(),
            // A string literal without an inner NUL prints as `.asciz "..."`.
            string: g.name.starts_with(".str") && g.init.iter().position(|b| *b == 0) == Some(g.init.len() - 1),
            relocs: g
                .relocs
                .iter()
                .map(|r| {
                    let to = match r.target {
                        Target::Global(x) => DataRef::Data(x.0),
                        Target::Func(f) => match index_of.get(f.0 as usize) {
                            Some(&i) if i != u32::MAX => DataRef::Func(i),
                            _ => ice!("lower", "the address of `{}` is stored but the function is not emitted", prog.funcs[f.0 as usize].name),
                        },
                    };
                    (r.offset, to)
                })
                .collect(),
        })
        .chain(prog.strings.iter().enumerate().map(|(i, s)| DataObject {
            name: format!(".fmt{i}"),
            size: s.len() as u32,
            align: 1,
            readonly: true,
            init: s.clone(),
            string: true,
            relocs: vec![],
        }))
        .collect();
    let entry = prog.entry.and_then(|e| {
        let i = index_of.get(e.0 as usize).copied()?;
        (i != u32::MAX).then_some(i as usize)
    });
    Module {
        functions,
        data,
        entry,
        inlined: Default::default(),
    }
}

/// The intrinsics a function calls, by their external names.
fn called_intrinsics(f: &Function) -> Vec<Intrinsic> {
    let mut out = vec![];
    for (_, ext) in f.dfg.ext_funcs.iter() {
        if let ExternalName::User(r) = ext.name
            && f.params.user_named_funcs()[r].namespace == intrinsics::CLIF_NAMESPACE
            && let Some(i) = Intrinsic::from_index(f.params.user_named_funcs()[r].index)
        {
            out.push(i);
        }
    }
    out
}

impl fmt::Display for Module {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "; traxcc CLIF: u{NS_FUNCTION}:n = function n, u{}:n = intrinsic n, u{NS_DATA}:n = data object n",
            intrinsics::CLIF_NAMESPACE
        )?;
        writeln!(
            f,
            "; pointers are i32 local-memory byte addresses; region0 (user id {GLOBAL_MEMORY_REGION}) accesses are global-memory word addresses"
        )?;
        for (i, d) in self.data.iter().enumerate() {
            let init: String = if d.init.iter().all(|b| *b == 0) {
                "zero".into()
            } else {
                d.init.iter().map(|b| format!("{b:02x}")).collect()
            };
            let relocs: String = d
                .relocs
                .iter()
                .map(|(o, r)| match r {
                    DataRef::Func(n) => format!(" +{o}=u{NS_FUNCTION}:{n}"),
                    DataRef::Data(n) => format!(" +{o}=u{NS_DATA}:{n}"),
                })
                .collect();
            writeln!(
                f,
                "; data u{NS_DATA}:{i} {}: size {} align {}{} = {init}{relocs}",
                d.name,
                d.size,
                d.align,
                if d.readonly { " readonly" } else { "" }
            )?;
        }
        for (i, func) in self.functions.iter().enumerate() {
            writeln!(f)?;
            let entry = if self.entry == Some(i) {
                " (entry)"
            } else {
                ""
            };
            writeln!(
                f,
                "; function u{NS_FUNCTION}:{i} {}{entry}{}",
                func.name,
                if func.is_static { " static" } else { "" }
            )?;
            let mut used: Vec<Intrinsic> = called_intrinsics(&func.func);
            used.sort();
            used.dedup();
            for intr in used {
                writeln!(
                    f,
                    "; u{}:{} = {}",
                    intrinsics::CLIF_NAMESPACE,
                    intr.index(),
                    intr.info().c_prototype()
                )?;
            }
            // Symbols print as `userextnameR` (R indexes the function's name table), so say
            // which data object each one is.
            for (r, name) in func.func.params.user_named_funcs().iter() {
                if name.namespace == NS_DATA {
                    let obj = self
                        .data
                        .get(name.index as usize)
                        .map(|d| d.name.as_str())
                        .unwrap_or("?");
                    writeln!(
                        f,
                        "; userextname{} = u{NS_DATA}:{} {obj}",
                        r.as_u32(),
                        name.index
                    )?;
                }
            }
            // Source positions (`@xxxx` prefixes) are for the backend's `.loc` lines only; the
            // printed IR stays free of them.
            let mut plain = func.func.clone();
            plain.srclocs.clear();
            write!(f, "{}", plain.display())?;
        }
        Ok(())
    }
}

/// Convenience for callers that only need the CLIF types of a scalar.
pub(crate) fn clif_ty(s: crate::sema::types::Scalar) -> ir::Type {
    use crate::sema::types::Scalar;
    match s {
        Scalar::Bool => ir::types::I8,
        Scalar::I8 { .. } | Scalar::I16 { .. } | Scalar::I32 => ir::types::I32,
        Scalar::F32 => ir::types::F32,
    }
}
