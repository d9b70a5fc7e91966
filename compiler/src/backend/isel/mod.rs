//! Instruction selection: optimised CLIF to [`VCode`] on virtual registers.
//!
//! How it walks the function:
//! * Blocks are visited in post-order and each block's instructions backwards, so every use
//!   of a value is selected before its definition (a use is dominated by its definition, and
//!   a dominated block comes earlier in post-order). A pure instruction is therefore selected
//!   only if something already selected asked for its register ([`Isel::reg`]): that is the
//!   dead-code pass for what the egraph leaves behind, and it is what lets a rule absorb an
//!   operand's defining instruction (a compare into a branch, `iadd x, k` into a load offset,
//!   `sqrt` into `FPINVSQRT`) without emitting it separately.
//! * Constants are never selected where CLIF defines them: a rule either folds them into an
//!   immediate, reads `$zero` for 0, or asks [`Isel::reg`], which materialises the constant once
//!   per block at the top of the block (`LOADIMM`, a register-file operation that uses no
//!   shared unit).
//! * Critical edges are split here: a `brif` target with more than one predecessor gets its
//!   own block, laid out right after the branching block, holding the jump with the block
//!   arguments (regalloc2 requires this, dependencies.md §5).
//! * The rules live in one file per opcode family (`int.rs`, `float.rs`, `mem.rs`,
//!   `control.rs`, `call.rs`); each is a `match` ordered most specific first.
//!
//! Every unsupported construct is an internal error naming the function and the pass.

mod call;
mod control;
mod float;
mod int;
mod mem;

use super::inst::{Arg, Base, BlockId, MInst};
use super::vcode::{VBlock, VCode};
use crate::ice;
use cranelift_codegen::entity::{EntitySet, SecondaryMap};
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::{types, Block, Function, Inst, InstructionData, Opcode as Op, Type, Value, ValueDef};
use regalloc2::{RegClass, VReg};
use std::collections::HashMap;
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi;

/// Select one function. Calls take their ABI from the callee's signature as the call site
/// imports it, so nothing else about the module is needed.
pub fn select(f: &Function, name: &str) -> VCode {
    let mut s = Isel::new(f, name);
    s.run();
    VCode::new(name.to_string(), s.blocks, s.next_vreg as usize)
}

const NO_VREG: u32 = u32::MAX;

pub(crate) struct Isel<'a> {
    pub f: &'a Function,
    pub name: &'a str,
    vreg_of: SecondaryMap<Value, u32>,
    next_vreg: u32,
    /// Value aliases introduced by selection (`uextend` of a bool, `bitcast`): the value is the
    /// same register as its target.
    alias: HashMap<Value, Value>,
    requested: EntitySet<Inst>,
    /// Values some already-selected instruction reads.
    read: EntitySet<Value>,
    blocks: Vec<VBlock>,
    block_id: SecondaryMap<Block, u32>,
    /// Split-edge block of a `brif`'s successor (0 = then, 1 = else).
    split: HashMap<(Inst, usize), BlockId>,
    consts: Vec<HashMap<u32, VReg>>,
    const_insts: Vec<Vec<(MInst, u32)>>,
    cur: BlockId,
    /// The VCode entry block (where loop constants are materialised).
    entry_block: BlockId,
    buf: Vec<(MInst, u32)>,
    loc: u32,
    cfg: ControlFlowGraph,
}

/// Whether a CLIF instruction may be dropped when its results are unused. Loads may: TRaX
/// loads have no side effects. Divisions may: dividing by zero is undefined in C.
fn is_pure(op: Op) -> bool {
    !(op.is_branch()
        || op.is_terminator()
        || op.is_call()
        || op.can_store()
        || op.other_side_effects()
        || matches!(op, Op::Trap | Op::Trapz | Op::Trapnz | Op::Debugtrap))
}

/// Values that are the same register as another value: `uextend` of an `i8` or `i16` to `i32`
/// (they are kept zero-extended in their register) and `bitcast` between `i32` and `f32` (one
/// register file).
fn register_aliases(f: &Function) -> HashMap<Value, Value> {
    let mut m = HashMap::new();
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            // `bitcast` has the `LoadNoOffset` format (it carries memory flags for its byte order).
            let unary = match f.dfg.insts[i] {
                InstructionData::Unary { opcode, arg } => Some((opcode, arg)),
                InstructionData::LoadNoOffset { opcode: Op::Bitcast, arg, .. } => Some((Op::Bitcast, arg)),
                _ => None,
            };
            if let Some((opcode, arg)) = unary {
                let from = f.dfg.value_type(arg);
                let r = f.dfg.first_result(i);
                let to = f.dfg.value_type(r);
                let same = match opcode {
                    Op::Uextend => matches!(from, types::I8 | types::I16) && to == types::I32,
                    Op::Bitcast => from.bits() == 32 && to.bits() == 32,
                    _ => false,
                };
                if same {
                    m.insert(r, f.dfg.resolve_aliases(arg));
                }
            }
        }
    }
    m
}

impl<'a> Isel<'a> {
    fn new(f: &'a Function, name: &'a str) -> Self {
        let mut cfg = ControlFlowGraph::new();
        cfg.compute(f);
        Isel {
            f,
            name,
            vreg_of: SecondaryMap::with_default(NO_VREG),
            next_vreg: 0,
            alias: register_aliases(f),
            requested: EntitySet::new(),
            read: EntitySet::new(),
            blocks: vec![],
            block_id: SecondaryMap::with_default(u32::MAX),
            split: HashMap::new(),
            consts: vec![],
            const_insts: vec![],
            cur: 0,
            entry_block: 0,
            buf: vec![],
            loc: 0,
            cfg,
        }
    }

    pub fn ice(&self, msg: impl std::fmt::Display) -> ! {
        ice!("isel", "in function `{}`: {msg}", self.name)
    }

    // ---- blocks ------------------------------------------------------------------------------

    /// Blocks reachable from the entry, in layout order, and their post-order.
    fn reachable(&self) -> (Vec<Block>, Vec<Block>) {
        let Some(entry) = self.f.layout.entry_block() else { self.ice("no entry block") };
        let mut seen = EntitySet::new();
        let mut post = vec![];
        let mut stack = vec![(entry, false)];
        while let Some((b, done)) = stack.pop() {
            if done {
                post.push(b);
                continue;
            }
            if seen.contains(b) {
                continue;
            }
            seen.insert(b);
            stack.push((b, true));
            let succs: Vec<Block> = self.cfg.succ_iter(b).collect();
            for s in succs.into_iter().rev() {
                if !seen.contains(s) {
                    stack.push((s, false));
                }
            }
        }
        let layout = self.f.layout.blocks().filter(|b| seen.contains(*b)).collect();
        (layout, post)
    }

    fn new_block(&mut self) -> BlockId {
        self.blocks.push(VBlock::default());
        self.consts.push(HashMap::new());
        self.const_insts.push(vec![]);
        (self.blocks.len() - 1) as BlockId
    }

    /// Edges into `b` from reachable blocks (a `brif` to the same block twice counts twice).
    fn in_edges(&self, b: Block) -> usize {
        self.cfg
            .pred_iter(b)
            .map(|p| {
                let t = &self.f.dfg.insts[p.inst];
                t.branch_destination(&self.f.dfg.jump_tables, &self.f.dfg.exception_tables)
                    .iter()
                    .filter(|bc| bc.block(&self.f.dfg.value_lists) == b)
                    .count()
            })
            .sum()
    }

    fn run(&mut self) {
        let (layout, post) = self.reachable();
        let entry = layout[0];
        let depth = self.loop_depths(&layout);
        // Block ids in layout order; split blocks right after their branch's block.
        let needs_own_entry = self.in_edges(entry) > 0;
        if needs_own_entry {
            self.new_block();
        }
        for &b in &layout {
            let id = self.new_block();
            self.block_id[b] = id;
            self.blocks[id as usize].depth = depth[b];
            if let Some(t) = self.f.layout.last_inst(b)
                && let InstructionData::Brif { blocks, .. } = self.f.dfg.insts[t] {
                    let same = blocks[0].block(&self.f.dfg.value_lists) == blocks[1].block(&self.f.dfg.value_lists);
                    for (k, bc) in blocks.iter().enumerate() {
                        let target = bc.block(&self.f.dfg.value_lists);
                        // Split critical edges, and edges with arguments (a branch with
                        // operands cannot carry block arguments in regalloc2).
                        let has_args = bc.args(&self.f.dfg.value_lists).next().is_some();
                        if same || has_args || self.in_edges(target) > 1 {
                            let s = self.new_block();
                            self.blocks[s as usize].depth = depth[b].min(depth[target]);
                            self.split.insert((t, k), s);
                        }
                    }
                }
        }
        // Block parameters.
        self.entry_block = if needs_own_entry { 0 } else { self.block_id[entry] };
        // Block parameters (the entry's are defined by its `Args` instead: regalloc2's entry
        // block has none).
        for &b in &layout {
            let params: Vec<VReg> = self.f.dfg.block_params(b).iter().map(|&v| self.vreg(v)).collect();
            if b != entry || needs_own_entry {
                let id = self.block_id[b] as usize;
                self.blocks[id].params = params;
            }
        }
        // Select, uses before definitions.
        for &b in &post {
            self.cur = self.block_id[b];
            let mut rev: Vec<Vec<(MInst, u32)>> = vec![];
            let insts: Vec<Inst> = self.f.layout.block_insts(b).collect();
            for &i in insts.iter().rev() {
                let op = self.f.dfg.insts[i].opcode();
                if matches!(op, Op::Iconst | Op::F32const | Op::Nop) {
                    continue;
                }
                if is_pure(op) && !self.requested.contains(i) {
                    continue;
                }
                self.loc = self.f.srcloc(i).bits();
                if self.loc == u32::MAX {
                    self.loc = 0;
                }
                self.select_inst(i);
                rev.push(std::mem::take(&mut self.buf));
            }
            let id = self.cur as usize;
            let mut body: Vec<(MInst, u32)> = vec![];
            if b == entry && !needs_own_entry {
                body.extend(self.entry_args(b));
            }
            body.extend(std::mem::take(&mut self.const_insts[id]));
            for chunk in rev.into_iter().rev() {
                body.extend(chunk);
            }
            // Constants materialised for a split block's jump went to that block's own list.
            self.blocks[id].insts = body;
        }
        for (&(_, _), &s) in self.split.clone().iter() {
            let id = s as usize;
            let mut consts = std::mem::take(&mut self.const_insts[id]);
            consts.append(&mut self.blocks[id].insts);
            self.blocks[id].insts = consts;
        }
        if needs_own_entry {
            // The CLIF entry block is a loop header: a fresh entry defines the arguments and
            // jumps to it.
            let mut fake: Vec<(MInst, u32)> = self.entry_args_fresh(entry);
            let jump = fake.pop();
            fake.append(&mut self.const_insts[0]);
            fake.extend(jump);
            self.blocks[0].insts = fake;
        }
        for (id, b) in self.blocks.iter().enumerate() {
            if !b.insts.last().is_some_and(|(i, _)| i.is_terminator()) {
                self.ice(format!("block{id} does not end in a terminator"));
            }
        }
    }

    fn loop_depths(&self, layout: &[Block]) -> SecondaryMap<Block, u32> {
        let mut domtree = cranelift_codegen::dominator_tree::DominatorTree::new();
        domtree.compute(self.f, &self.cfg);
        let mut la = cranelift_codegen::loop_analysis::LoopAnalysis::new();
        la.compute(self.f, &self.cfg, &domtree);
        let mut d = SecondaryMap::new();
        for &b in layout {
            d[b] = la.loop_level(b).level() as u32;
        }
        d
    }

    // ---- values ------------------------------------------------------------------------------

    pub fn resolve(&self, v: Value) -> Value {
        let mut v = self.f.dfg.resolve_aliases(v);
        while let Some(&a) = self.alias.get(&v) {
            v = a;
        }
        v
    }

    /// Whether `v` is a register alias of another value ([`register_aliases`]).
    pub fn is_alias(&self, v: Value) -> bool {
        self.alias.contains_key(&v)
    }

    /// A fresh vreg.
    pub fn temp(&mut self) -> VReg {
        let v = VReg::new(self.next_vreg as usize, RegClass::Int);
        self.next_vreg += 1;
        v
    }

    /// The vreg holding `v` (created on first use), without requesting its definition.
    fn vreg(&mut self, v: Value) -> VReg {
        let v = self.resolve(v);
        if self.vreg_of[v] == NO_VREG {
            self.vreg_of[v] = self.next_vreg;
            self.next_vreg += 1;
        }
        VReg::new(self.vreg_of[v] as usize, RegClass::Int)
    }

    /// The vreg a result is written to.
    pub fn def(&mut self, v: Value) -> VReg {
        self.vreg(v)
    }

    /// The register holding `v`; selects `v`'s definition (or materialises a constant).
    pub fn reg(&mut self, v: Value) -> VReg {
        let v = self.resolve(v);
        self.read.insert(v);
        if let Some(bits) = self.const_bits(v) {
            return self.const_reg(bits);
        }
        if let ValueDef::Result(i, _) = self.f.dfg.value_def(v) {
            self.requested.insert(i);
        }
        self.vreg(v)
    }

    /// `v` as a register operand: `$zero` for the constant 0, else [`Isel::reg`].
    pub fn src(&mut self, v: Value) -> Base {
        match self.const_bits(self.resolve(v)) {
            Some(0) => Base::P(abi::ZERO),
            _ => Base::V(self.reg(v)),
        }
    }

    /// [`Isel::src`] as an instruction operand.
    pub fn use_arg(&mut self, v: Value) -> Arg {
        match self.src(v) {
            Base::P(r) => Arg::Phys(r),
            Base::V(r) => Arg::Use(r),
        }
    }

    /// A register holding the 32-bit pattern `bits`, materialised once per block.
    ///
    /// In a loop the constant is materialised once in the entry block instead, so an
    /// iteration does not spend an issue slot on it (the egraph copies constants into every
    /// block that uses them, even inside loops).
    pub fn const_reg(&mut self, bits: u32) -> VReg {
        let b = if self.blocks[self.cur as usize].depth > 0 { self.entry_block as usize } else { self.cur as usize };
        if let Some(&r) = self.consts[b].get(&bits) {
            return r;
        }
        let r = self.temp();
        let inst = MInst::op(Opcode::Loadimm, vec![Arg::Def(r), Arg::Imm(super::inst::Imm::Num(bits as i32))]);
        self.const_insts[b].push((inst, self.loc));
        self.consts[b].insert(bits, r);
        r
    }

    /// The 32-bit pattern of a constant value (`iconst` zero-extended to its width, `f32const`).
    pub fn const_bits(&self, v: Value) -> Option<u32> {
        let v = self.resolve(v);
        let ValueDef::Result(i, _) = self.f.dfg.value_def(v) else { return None };
        match self.f.dfg.insts[i] {
            InstructionData::UnaryImm { opcode: Op::Iconst, imm } => {
                let bits = imm.bits();
                Some(match self.f.dfg.value_type(v) {
                    types::I8 => (bits as u32) & 0xff,
                    types::I16 => (bits as u32) & 0xffff,
                    _ => bits as u32,
                })
            }
            InstructionData::UnaryIeee32 { opcode: Op::F32const, imm } => Some(imm.bits()),
            _ => None,
        }
    }

    /// A constant as a signed 32-bit number.
    pub fn iconst(&self, v: Value) -> Option<i32> {
        self.const_bits(v).map(|b| b as i32)
    }

    /// The instruction defining `v`, if `v` is an instruction result.
    pub fn producer(&self, v: Value) -> Option<(Inst, InstructionData)> {
        match self.f.dfg.value_def(self.resolve(v)) {
            ValueDef::Result(i, _) => Some((i, self.f.dfg.insts[i])),
            _ => None,
        }
    }

    /// Whether an instruction after the current one (or in a block it dominates) reads `v`:
    /// selection runs backwards in post-order, so every such reader was selected already.
    /// Constants count as live (their registers are shared).
    pub fn live_after(&self, v: Value) -> bool {
        let v = self.resolve(v);
        self.const_bits(v).is_some() || self.read.contains(v)
    }

    pub fn ty(&self, v: Value) -> Type {
        self.f.dfg.value_type(v)
    }

    pub fn emit(&mut self, i: MInst) {
        self.buf.push((i, self.loc));
    }

    /// Emit a TRaX instruction.
    pub fn op(&mut self, op: Opcode, args: Vec<Arg>) {
        self.emit(MInst::op(op, args));
    }

    pub fn block_of(&self, b: Block) -> BlockId {
        self.block_id[b]
    }

    pub fn split_block(&self, branch: Inst, succ: usize) -> Option<BlockId> {
        self.split.get(&(branch, succ)).copied()
    }

    /// Run `f` with emission redirected to block `b` (for the jump of a split block).
    pub fn in_block<R>(&mut self, b: BlockId, f: impl FnOnce(&mut Self) -> R) -> R {
        let saved_cur = self.cur;
        let saved_buf = std::mem::take(&mut self.buf);
        self.cur = b;
        let r = f(self);
        let out = std::mem::replace(&mut self.buf, saved_buf);
        self.blocks[b as usize].insts.extend(out);
        self.cur = saved_cur;
        r
    }

    // ---- dispatch ----------------------------------------------------------------------------

    fn select_inst(&mut self, i: Inst) {
        let data = self.f.dfg.insts[i];
        let op = data.opcode();
        let results: Vec<Value> = self.f.dfg.inst_results(i).to_vec();
        for &r in &results {
            let t = self.ty(r);
            if !matches!(t, types::I8 | types::I16 | types::I32 | types::F32) {
                self.ice(format!("value {r} of type {t} in `{}`", self.f.dfg.display_inst(i)));
            }
        }
        match op {
            Op::Jump | Op::Brif | Op::Return | Op::Trap | Op::Trapz | Op::Trapnz | Op::BrTable => self.select_control(i, data),
            Op::Select => self.select_select(i, data),
            Op::Icmp | Op::Fcmp => self.select_compare_value(i, data),
            Op::Call | Op::CallIndirect => self.select_call(i, data),
            Op::Load | Op::Uload8 | Op::Sload8 | Op::Uload16 | Op::Sload16 | Op::Store | Op::Istore8 | Op::Istore16 | Op::StackAddr | Op::SymbolValue | Op::FuncAddr => {
                self.select_mem(i, data)
            }
            Op::Fadd | Op::Fsub | Op::Fmul | Op::Fdiv | Op::Fneg | Op::Fabs | Op::Sqrt | Op::FcvtFromSint | Op::FcvtFromUint | Op::FcvtToSint
            | Op::FcvtToSintSat | Op::FcvtToUint | Op::FcvtToUintSat | Op::Bitcast | Op::Fcopysign => self.select_float(i, data),
            _ => self.select_int(i, data),
        }
    }

    /// The entry block's `Args` and stack-argument loads for CLIF block `b`'s parameters.
    fn entry_args(&mut self, b: Block) -> Vec<(MInst, u32)> {
        let params: Vec<Value> = self.f.dfg.block_params(b).to_vec();
        let regs: Vec<VReg> = params.iter().map(|&v| self.vreg(v)).collect();
        self.args_into(&regs)
    }

    fn entry_args_fresh(&mut self, entry: Block) -> Vec<(MInst, u32)> {
        let n = self.f.dfg.block_params(entry).len();
        let regs: Vec<VReg> = (0..n).map(|_| self.temp()).collect();
        let mut v = self.args_into(&regs);
        v.push((MInst::Jump { target: self.block_id[entry], args: regs }, 0));
        v
    }

    fn args_into(&mut self, regs: &[VReg]) -> Vec<(MInst, u32)> {
        let sig = super::abi::compute(&self.f.signature);
        let mut defs = vec![];
        let mut loads = vec![];
        for (r, loc) in regs.iter().zip(&sig.params) {
            match loc {
                super::abi::Loc::Reg(p) => defs.push((*r, super::regs::preg(*p))),
                super::abi::Loc::Stack(off) => loads.push((
                    MInst::op(
                        Opcode::Lw,
                        vec![Arg::Def(*r), Arg::Mem { off: super::inst::Imm::Incoming(*off), base: Base::P(abi::SP) }],
                    ),
                    0,
                )),
            }
        }
        let mut out = vec![(MInst::Args { defs }, 0)];
        out.extend(loads);
        out
    }
}

/// Whether `k` fits the immediate operand of `op` (the instruction table's range).
pub fn fits(op: Opcode, k: i64) -> bool {
    op.info().shape.imm.contains(k)
}

/// Whether `k` fits the offset of a local-store `off(base)` operand.
pub fn fits_mem_offset(k: i64) -> bool {
    trax_isa::opcode::MEM_OFFSET.contains(k)
}

/// Whether `k` fits the word offset traxcc gives `LOAD`/`STORE`: the 16 bits a TRaX
/// instruction word encodes, narrower than the table's range (the assembler, as simtrax's,
/// accepts any 32-bit value), so traxcc's output never depends on the wider form.
pub fn fits_global_offset(k: i64) -> bool {
    trax_isa::opcode::ImmRange::Signed16.contains(k)
}

