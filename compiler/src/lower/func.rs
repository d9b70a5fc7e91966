//! One function: signature, storage of locals, entry and exit, block bookkeeping.
//!
//! Block discipline (cranelift-frontend needs every block filled and sealed):
//! * after a terminator the builder moves to a fresh block with no predecessors (sealed at
//!   once); code after `return`/`break` lands there and is dead. If nothing is emitted into
//!   it, it never enters the layout.
//! * every block is sealed where its last predecessor has been emitted; each `seal_block`
//!   call says why that point is the last. `seal_all_blocks` at the end is only a safety net.

use super::{NS_DATA, NS_FUNCTION, clif_ty};
use crate::ice;
use crate::sema::hir::{Func, FuncId, GlobalId, Program, Stmt};
use crate::sema::types::{Scalar, Ty};
use cranelift_codegen::ir::{
    self, AbiParam, AliasRegion, AliasRegionData, Block, ExtFuncData, ExternalName, Function,
    GlobalValue, GlobalValueData, InstBuilder, Signature, StackSlot, StackSlotData, StackSlotKind,
    UserExternalName, UserFuncName, Value, types,
};
use cranelift_codegen::isa::{CallConv, TargetFrontendConfig};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext, Variable};
use std::collections::HashMap;
use target_lexicon::PointerWidth;
use trax_isa::intrinsics::{self, Intrinsic};

/// The calling convention written into every signature; the TRaX backend defines the real one.
pub(super) const CALL_CONV: CallConv = CallConv::SystemV;

/// Where a local lives.
pub(super) enum Storage {
    /// One variable per scalar leaf.
    Vars(Vec<Variable>),
    /// An explicit stack slot (byte-addressed).
    Slot(StackSlot),
}

/// A callee, for caching function references.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum Callee {
    Func(FuncId),
    Intrinsic(Intrinsic),
}

/// An enclosing loop or switch.
pub(super) struct Jumps {
    pub brk: Block,
    pub cont: Option<Block>,
}

/// The state of lowering one function.
pub(super) struct FnLower<'a> {
    pub prog: &'a Program,
    pub f: &'a Func,
    pub b: FunctionBuilder<'a>,
    pub storage: Vec<Storage>,
    pub jumps: Vec<Jumps>,
    /// Case blocks and default block of each enclosing switch.
    pub switches: Vec<(Vec<Block>, Option<Block>)>,
    /// The current block already ends in a terminator.
    pub terminated: bool,
    /// The entry block (reachable even while it is still empty).
    entry: Option<Block>,
    index_of: &'a [u32],
    fn_refs: HashMap<Callee, ir::FuncRef>,
    /// Builtin references (`printf`, the volatile accesses) by index and signature.
    builtin_refs: HashMap<(u32, Vec<ir::Type>, Vec<ir::Type>), ir::FuncRef>,
    sigs: HashMap<Signature, ir::SigRef>,
    globals: HashMap<GlobalId, GlobalValue>,
    region: Option<AliasRegion>,
    /// The source location of the expression being lowered (restored when a sub-expression
    /// is done, so an instruction emitted after its operands carries its own expression's
    /// position, not its last operand's).
    pub loc: ir::SourceLoc,
}

/// The CLIF value types of a C type's leaves.
pub(super) fn leaf_types(prog: &Program, t: &Ty) -> Vec<ir::Type> {
    prog.structs
        .leaves(t)
        .into_iter()
        .map(|(_, s)| clif_ty(s))
        .collect()
}

pub(super) fn signature(prog: &Program, params: &[Ty], ret: &Ty) -> Signature {
    let mut sig = Signature::new(CALL_CONV);
    for p in params {
        sig.params
            .extend(leaf_types(prog, p).into_iter().map(AbiParam::new));
    }
    sig.returns
        .extend(leaf_types(prog, ret).into_iter().map(AbiParam::new));
    sig
}

pub(super) fn lower_function(prog: &Program, f: &Func, index_of: &[u32]) -> Function {
    let sig = signature(prog, &f.param_tys, &f.ret);
    let mut func = Function::with_name_signature(UserFuncName::testcase(&*f.name), sig);
    let mut ctx = FunctionBuilderContext::new();
    let b = FunctionBuilder::new(&mut func, &mut ctx);
    let l = FnLower {
        prog,
        f,
        b,
        storage: vec![],
        jumps: vec![],
        switches: vec![],
        terminated: false,
        entry: None,
        index_of,
        fn_refs: HashMap::new(),
        builtin_refs: HashMap::new(),
        sigs: HashMap::new(),
        globals: HashMap::new(),
        region: None,
        loc: ir::SourceLoc::default(),
    };
    l.run();
    func
}

impl FnLower<'_> {
    fn run(mut self) {
        let entry = self.b.create_block();
        self.entry = Some(entry);
        self.b.append_block_params_for_function_params(entry);
        self.b.switch_to_block(entry);
        // The entry block has no predecessors.
        self.b.seal_block(entry);
        for l in &self.f.locals {
            let st = if l.addr_taken {
                let size = self.prog.structs.size(&l.ty).max(1);
                let align = self.prog.structs.align(&l.ty).max(1);
                let data = StackSlotData::new(
                    StackSlotKind::ExplicitSlot,
                    size,
                    align.trailing_zeros() as u8,
                );
                Storage::Slot(self.b.create_sized_stack_slot(data))
            } else {
                let vars = leaf_types(self.prog, &l.ty)
                    .into_iter()
                    .map(|t| self.b.declare_var(t))
                    .collect();
                Storage::Vars(vars)
            };
            self.storage.push(st);
        }
        let params: Vec<Value> = self.b.block_params(entry).to_vec();
        let mut next = 0;
        for &pid in &self.f.params {
            let n = leaf_types(self.prog, &self.f.locals[pid.0 as usize].ty).len();
            let vals = params
                .get(next..next + n)
                .unwrap_or_else(|| ice!("lower", "parameter count of `{}`", self.f.name))
                .to_vec();
            next += n;
            let place = crate::sema::hir::Place {
                kind: crate::sema::hir::PlaceKind::Local(pid),
                ty: self.f.locals[pid.0 as usize].ty.clone(),
                konst: false,
                volatile: self.f.locals[pid.0 as usize].volatile,
                span: self.f.span,
            };
            let loc = self.place(&place);
            self.store(&loc, &place.ty, &vals);
        }
        let body = self
            .f
            .body
            .as_ref()
            .unwrap_or_else(|| ice!("lower", "`{}` has no body", self.f.name));
        self.stmt(body);
        if self.is_open() {
            // Falling off the end: `void` returns; otherwise C leaves the value unspecified and
            // traxcc returns zeros (sema warned with W0004).
            let zeros: Vec<Value> = self
                .prog
                .structs
                .leaves(&self.f.ret)
                .into_iter()
                .map(|(_, s)| self.zero(s))
                .collect();
            self.b.ins().return_(&zeros);
            self.terminated = true;
        }
        // Every block was sealed where its last predecessor was emitted; this only makes sure.
        self.b.seal_all_blocks();
        let cfg = TargetFrontendConfig {
            default_call_conv: CALL_CONV,
            pointer_width: PointerWidth::U32,
            page_size_align_log2: 12,
        };
        self.b.finalize(cfg);
    }

    /// The zero of a scalar kind.
    pub fn zero(&mut self, s: Scalar) -> Value {
        match s {
            Scalar::Bool => self.b.ins().iconst(types::I8, 0),
            Scalar::I8 { .. } | Scalar::I16 { .. } | Scalar::I32 => self.b.ins().iconst(types::I32, 0),
            Scalar::F32 => self.b.ins().f32const(0.0),
        }
    }

    /// Can code be emitted here and reach anything? False right after a terminator and in a
    /// dead block that is still empty.
    pub fn is_open(&self) -> bool {
        if self.terminated {
            return false;
        }
        match self.b.current_block() {
            // The entry block is not in the layout until its first instruction, so the
            // builder cannot tell it from a dead block yet.
            Some(cur) if Some(cur) == self.entry => true,
            Some(cur) => !self.b.is_unreachable() || self.b.func.layout.is_block_inserted(cur),
            None => false,
        }
    }

    /// Record that a terminator was just emitted and continue in a fresh, dead block.
    pub fn after_terminator(&mut self) {
        let dead = self.b.create_block();
        self.b.switch_to_block(dead);
        // A fresh block after a terminator has no predecessors.
        self.b.seal_block(dead);
        self.terminated = false;
    }

    /// Jump to `target` unless control cannot get here.
    pub fn goto(&mut self, target: Block) {
        if self.is_open() {
            self.b.ins().jump(target, &[]);
        }
        self.terminated = true;
    }

    /// Start emitting into `block` (after terminating the current one).
    pub fn enter(&mut self, block: Block) {
        if !self.terminated
            && self
                .b
                .current_block()
                .is_some_and(|c| self.b.func.layout.is_block_inserted(c))
        {
            // The current block is live and unterminated: it must fall through somewhere.
            ice!(
                "lower",
                "switching blocks without a terminator in `{}`",
                self.f.name
            );
        }
        self.b.switch_to_block(block);
        self.terminated = false;
    }

    /// Emit `return` with the leaves of the returned value.
    pub fn ret(&mut self, vals: &[Value]) {
        self.b.ins().return_(vals);
        self.terminated = true;
        self.after_terminator();
    }

    pub fn func_ref(&mut self, c: Callee) -> ir::FuncRef {
        if let Some(r) = self.fn_refs.get(&c) {
            return *r;
        }
        let (name, sig) = match c {
            Callee::Func(id) => {
                let f = &self.prog.funcs[id.0 as usize];
                let idx = self
                    .index_of
                    .get(id.0 as usize)
                    .copied()
                    .unwrap_or(u32::MAX);
                if idx == u32::MAX {
                    ice!("lower", "call of undefined function `{}`", f.name);
                }
                (
                    UserExternalName::new(NS_FUNCTION, idx),
                    signature(self.prog, &f.param_tys, &f.ret),
                )
            }
            Callee::Intrinsic(i) => {
                let info = i.info();
                let t = |c: intrinsics::CType| match c {
                    intrinsics::CType::Int => Some(types::I32),
                    intrinsics::CType::Float => Some(types::F32),
                    intrinsics::CType::Void => None,
                };
                let mut sig = Signature::new(CALL_CONV);
                sig.params
                    .extend(info.params.iter().filter_map(|p| t(*p)).map(AbiParam::new));
                sig.returns.extend(t(info.ret).map(AbiParam::new));
                (
                    UserExternalName::new(intrinsics::CLIF_NAMESPACE, i.index()),
                    sig,
                )
            }
        };
        let r = self.import(name, sig);
        self.fn_refs.insert(c, r);
        r
    }

    /// The builtin `printf` taking these parameters (the format's address first):
    /// `u3:0` (see [`super::NS_BUILTIN`]).
    pub fn printf_ref(&mut self, params: Vec<ir::Type>) -> ir::FuncRef {
        self.builtin_ref(super::BUILTIN_PRINTF, params, vec![])
    }

    /// Compiler builtin `u3:index` with this signature.
    pub fn builtin_ref(&mut self, index: u32, params: Vec<ir::Type>, rets: Vec<ir::Type>) -> ir::FuncRef {
        let key = (index, params, rets);
        if let Some(r) = self.builtin_refs.get(&key) {
            return *r;
        }
        let mut sig = Signature::new(CALL_CONV);
        sig.params.extend(key.1.iter().map(|t| AbiParam::new(*t)));
        sig.returns.extend(key.2.iter().map(|t| AbiParam::new(*t)));
        let r = self.import(UserExternalName::new(super::NS_BUILTIN, index), sig);
        self.builtin_refs.insert(key, r);
        r
    }

    /// The signature reference of a call through a pointer to a function of this type.
    pub fn indirect_sig(&mut self, params: &[Ty], ret: &Ty) -> ir::SigRef {
        let sig = signature(self.prog, params, ret);
        match self.sigs.get(&sig) {
            Some(s) => *s,
            None => {
                let r = self.b.import_signature(sig.clone());
                self.sigs.insert(sig, r);
                r
            }
        }
    }

    fn import(&mut self, name: UserExternalName, sig: Signature) -> ir::FuncRef {
        // One `sigN` per distinct signature keeps the printed IR short.
        let sig = match self.sigs.get(&sig) {
            Some(s) => *s,
            None => {
                let r = self.b.import_signature(sig.clone());
                self.sigs.insert(sig, r);
                r
            }
        };
        let name = self.b.func.declare_imported_user_function(name);
        self.b.import_function(ExtFuncData {
            name: ExternalName::User(name),
            signature: sig,
            colocated: true,
            patchable: false,
        })
    }

    /// The address of `printf` format `s` (a data object after the globals).
    pub fn string_addr(&mut self, s: u32) -> Value {
        self.global_addr(GlobalId(self.prog.globals.len() as u32 + s))
    }

    /// The address of a global object.
    pub fn global_addr(&mut self, g: GlobalId) -> Value {
        let gv = match self.globals.get(&g) {
            Some(gv) => *gv,
            None => {
                let name = self
                    .b
                    .func
                    .declare_imported_user_function(UserExternalName::new(NS_DATA, g.0));
                let gv = self.b.create_global_value(GlobalValueData::Symbol {
                    name: ExternalName::User(name),
                    offset: ir::immediates::Imm64::new(0),
                    colocated: true,
                    tls: false,
                });
                self.globals.insert(g, gv);
                gv
            }
        };
        self.b.ins().symbol_value(types::I32, gv)
    }

    /// Whether `bytes` bytes at `addr + at` lie inside a global, `addr` being its address.
    pub fn inside_global(&self, addr: Value, at: i32, bytes: u32) -> bool {
        use cranelift_codegen::ir::{InstructionData, ValueDef};
        let ValueDef::Result(d, _) = self.b.func.dfg.value_def(addr) else { return false };
        let InstructionData::UnaryGlobalValue { global_value, .. } = self.b.func.dfg.insts[d] else { return false };
        let Some((g, _)) = self.globals.iter().find(|(_, gv)| **gv == global_value) else { return false };
        let size = self.prog.globals[g.0 as usize].init.len() as i64;
        at >= 0 && i64::from(at) + i64::from(bytes) <= size
    }

    /// The alias region of global-memory accesses.
    pub fn global_region(&mut self) -> AliasRegion {
        if let Some(r) = self.region {
            return r;
        }
        let r = self.b.func.dfg.alias_regions.insert(AliasRegionData {
            user_id: intrinsics::GLOBAL_MEMORY_REGION,
            description: "global memory".into(),
        });
        self.region = Some(r);
        r
    }

    pub fn stmts(&mut self, s: &[Stmt]) {
        for st in s {
            self.stmt(st);
        }
    }
}
