//! The VCode of one function: blocks of [`MInst`]s on virtual registers, the input to
//! regalloc2 (`--emit=vcode` prints it).
//!
//! The blocks are the truth; the flat arrays regalloc2 reads are made from them by
//! [`VCode::new`], and a pass changes instructions only through [`VCode::rewrite_blocks`],
//! which flattens again, so what a pass did always reaches the allocator (whichever passes
//! run before it).
//!
//! Invariants ([`VCode::verify`] after every back-end pass in debug builds and tests;
//! regalloc2's `validate_ssa` and checker besides):
//! * block 0 is the entry and starts with [`MInst::Args`]; it has no block parameters;
//! * every block ends in exactly one terminator and has no other;
//! * no critical edges: a block with two successors only targets blocks with one predecessor;
//! * every vreg is defined once (SSA) and is below `num_vregs`;
//! * the flat arrays are the blocks' instructions, in order.

use super::inst::{BlockId, MInst};
use regalloc2::{Block, Inst, InstRange, Operand, PRegSet, RegClass, VReg};
use std::fmt;

/// One block while it is being built.
#[derive(Clone, Debug, Default)]
pub struct VBlock {
    /// Parameters (values of the CLIF block parameters).
    pub params: Vec<VReg>,
    /// Instructions with their source locations (CLIF `SourceLoc` bits, 0 = none).
    pub insts: Vec<(MInst, u32)>,
    /// Estimated execution frequency weight (loop depth), for spill placement hints.
    pub depth: u32,
}

/// A function's VCode, flattened for regalloc2.
pub struct VCode {
    /// The function's name (for messages).
    pub name: String,
    /// The blocks in layout order.
    blocks: Vec<VBlock>,
    /// All instructions, block after block.
    insts: Vec<MInst>,
    /// Source location of each instruction.
    locs: Vec<u32>,
    /// First instruction of each block (plus one entry past the end).
    block_start: Vec<u32>,
    succs: Vec<Vec<Block>>,
    preds: Vec<Vec<Block>>,
    operands: Vec<Operand>,
    operand_start: Vec<u32>,
    /// Number of vregs.
    pub num_vregs: usize,
    clobbers: PRegSet,
    /// Block arguments of each branch instruction, per successor.
    branch_args: Vec<Vec<Vec<VReg>>>,
    /// Whether the function calls anything (it then needs `$ra` saved and a home area).
    pub has_calls: bool,
}

/// The successors of a terminator.
pub fn successors(t: &MInst) -> Vec<BlockId> {
    match t {
        MInst::Jump { target, .. } => vec![*target],
        MInst::Branch { taken, not_taken, .. } => vec![*taken, *not_taken],
        _ => vec![],
    }
}

impl VCode {
    /// Flatten built blocks. `num_vregs` is one past the largest vreg used.
    pub fn new(name: String, blocks: Vec<VBlock>, num_vregs: usize) -> VCode {
        let n = blocks.len();
        let mut insts = vec![];
        let mut locs = vec![];
        let mut block_start = vec![];
        let mut succs = vec![vec![]; n];
        let mut preds = vec![vec![]; n];
        let mut branch_args = vec![];
        let mut has_calls = false;
        for (b, blk) in blocks.iter().enumerate() {
            block_start.push(insts.len() as u32);
            for (i, loc) in &blk.insts {
                has_calls |= matches!(i, MInst::Call { .. });
                insts.push(i.clone());
                locs.push(*loc);
            }
            if let Some((t, _)) = blk.insts.last() {
                for s in successors(t) {
                    succs[b].push(Block::new(s as usize));
                    preds[s as usize].push(Block::new(b));
                }
            }
        }
        block_start.push(insts.len() as u32);
        let mut operands = vec![];
        let mut operand_start = vec![];
        for i in &insts {
            operand_start.push(operands.len() as u32);
            i.operands(&mut operands);
            branch_args.push(match i {
                MInst::Jump { args, .. } => vec![args.clone()],
                MInst::Branch { .. } => vec![vec![], vec![]],
                _ => vec![],
            });
        }
        operand_start.push(operands.len() as u32);
        VCode {
            name,
            blocks,
            insts,
            locs,
            block_start,
            succs,
            preds,
            operands,
            operand_start,
            num_vregs,
            clobbers: super::regs::call_clobbers(),
            branch_args,
            has_calls,
        }
    }

    /// Change the blocks with `edit`, then flatten them again for the allocator.
    pub fn rewrite_blocks(&mut self, edit: impl FnOnce(&mut Vec<VBlock>)) {
        let mut blocks = std::mem::take(&mut self.blocks);
        edit(&mut blocks);
        *self = VCode::new(std::mem::take(&mut self.name), blocks, self.num_vregs);
    }

    /// The blocks in layout order.
    pub fn blocks(&self) -> &[VBlock] {
        &self.blocks
    }

    /// Instruction `i` of the flat order.
    pub fn inst(&self, i: usize) -> &MInst {
        &self.insts[i]
    }

    /// The source location of instruction `i` of the flat order.
    pub fn loc(&self, i: usize) -> u32 {
        self.locs[i]
    }

    /// Check the invariants of the module documentation; the first broken one, in words.
    pub fn verify(&self) -> Result<(), String> {
        let n = self.blocks.len();
        let Some(entry) = self.blocks.first() else { return Err("no blocks".to_string()) };
        if !matches!(entry.insts.first(), Some((MInst::Args { .. }, _))) || !entry.params.is_empty() {
            return Err("block0 must start with `args` and have no parameters".to_string());
        }
        let mut defined = vec![false; self.num_vregs];
        let mut define = |v: regalloc2::VReg, b: usize| -> Result<(), String> {
            match defined.get_mut(v.vreg()) {
                Some(d) if !*d => {
                    *d = true;
                    Ok(())
                }
                Some(_) => Err(format!("block{b}: v{} is defined twice", v.vreg())),
                None => Err(format!("block{b}: v{} is not below num_vregs = {}", v.vreg(), self.num_vregs)),
            }
        };
        let mut preds = vec![0usize; n];
        for blk in &self.blocks {
            if let Some((t, _)) = blk.insts.last() {
                for s in successors(t) {
                    if let Some(p) = preds.get_mut(s as usize) {
                        *p += 1;
                    }
                }
            }
        }
        for (b, blk) in self.blocks.iter().enumerate() {
            for p in &blk.params {
                define(*p, b)?;
            }
            let last = blk.insts.len().checked_sub(1);
            for (k, (i, _)) in blk.insts.iter().enumerate() {
                if i.is_terminator() != (Some(k) == last) {
                    return Err(format!("block{b}: `{i}` at {k}: a block ends in exactly one terminator"));
                }
                for (v, is_def) in i.vregs() {
                    if is_def {
                        define(v, b)?;
                    }
                }
            }
            let Some((t, _)) = blk.insts.last() else { return Err(format!("block{b} is empty")) };
            let succs = successors(t);
            for &s in &succs {
                let Some(target) = self.blocks.get(s as usize) else { return Err(format!("block{b} branches to block{s}, which does not exist")) };
                if succs.len() > 1 && preds[s as usize] > 1 {
                    return Err(format!("block{b} -> block{s} is a critical edge"));
                }
                if let MInst::Jump { args, .. } = t
                    && args.len() != target.params.len()
                {
                    return Err(format!("block{b} passes {} arguments to block{s}, which has {} parameters", args.len(), target.params.len()));
                }
            }
        }
        let flat: Vec<&MInst> = self.blocks.iter().flat_map(|b| b.insts.iter().map(|(i, _)| i)).collect();
        let starts = self.blocks.iter().scan(0u32, |at, b| {
            let s = *at;
            *at += b.insts.len() as u32;
            Some(s)
        });
        if flat.len() != self.insts.len() || flat.iter().zip(&self.insts).any(|(a, b)| *a != b) || !starts.eq(self.block_start[..n].iter().copied()) {
            return Err("the flat instructions the allocator reads are not the blocks' (an edit bypassed `rewrite_blocks`)".to_string());
        }
        Ok(())
    }

    /// The instruction indices of block `b`.
    pub fn block_range(&self, b: usize) -> std::ops::Range<usize> {
        self.block_start[b] as usize..self.block_start[b + 1] as usize
    }

    /// Predecessor count of each block.
    pub fn pred_count(&self, b: usize) -> usize {
        self.preds[b].len()
    }
}

impl regalloc2::Function for VCode {
    fn num_insts(&self) -> usize {
        self.insts.len()
    }
    fn num_blocks(&self) -> usize {
        self.blocks.len()
    }
    fn entry_block(&self) -> Block {
        Block::new(0)
    }
    fn block_insns(&self, block: Block) -> InstRange {
        let r = self.block_range(block.index());
        InstRange::new(Inst::new(r.start), Inst::new(r.end))
    }
    fn block_succs(&self, block: Block) -> &[Block] {
        &self.succs[block.index()]
    }
    fn block_preds(&self, block: Block) -> &[Block] {
        &self.preds[block.index()]
    }
    fn block_params(&self, block: Block) -> &[VReg] {
        &self.blocks[block.index()].params
    }
    fn is_ret(&self, insn: Inst) -> bool {
        matches!(self.insts[insn.index()], MInst::Ret { .. } | MInst::Trap)
    }
    fn is_branch(&self, insn: Inst) -> bool {
        matches!(self.insts[insn.index()], MInst::Jump { .. } | MInst::Branch { .. })
    }
    fn branch_blockparams(&self, _block: Block, insn: Inst, succ_idx: usize) -> &[VReg] {
        &self.branch_args[insn.index()][succ_idx]
    }
    fn inst_operands(&self, insn: Inst) -> &[Operand] {
        let i = insn.index();
        &self.operands[self.operand_start[i] as usize..self.operand_start[i + 1] as usize]
    }
    fn inst_clobbers(&self, insn: Inst) -> PRegSet {
        match &self.insts[insn.index()] {
            MInst::Call { defs, .. } => {
                // A clobber must not also be a fixed def (regalloc2's rule).
                let mut c = self.clobbers;
                for (_, p) in defs {
                    c.remove(*p);
                }
                c
            }
            _ => PRegSet::empty(),
        }
    }
    fn num_vregs(&self) -> usize {
        self.num_vregs
    }
    fn spillslot_size(&self, _regclass: RegClass) -> usize {
        // Every value is one 32-bit word.
        1
    }
    fn is_block_cold(&self, block: Block) -> bool {
        // Blocks outside every loop are cold compared with loop bodies: spill code goes there.
        self.blocks[block.index()].depth == 0 && self.blocks.iter().any(|b| b.depth > 0)
    }
}

impl fmt::Display for VCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "vcode {} {{", self.name)?;
        for (b, blk) in self.blocks.iter().enumerate() {
            let params: Vec<String> = blk.params.iter().map(|v| format!("v{}", v.vreg())).collect();
            let depth = if blk.depth > 0 { format!("  ; loop depth {}", blk.depth) } else { String::new() };
            writeln!(f, "block{b}({}):{depth}", params.join(", "))?;
            for i in self.block_range(b) {
                writeln!(f, "    {}", self.insts[i])?;
            }
        }
        writeln!(f, "}}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::inst::Arg;
    use regalloc2::RegClass;
    use trax_isa::opcode::Opcode;

    fn v(n: usize) -> VReg {
        VReg::new(n, RegClass::Int)
    }

    /// `args; LOADIMM v0, 1; ret`.
    fn tiny() -> VCode {
        let insts = vec![
            (MInst::Args { defs: vec![] }, 0),
            (MInst::op(Opcode::Loadimm, vec![Arg::Def(v(0)), Arg::Imm(crate::backend::inst::Imm::Num(1))]), 0),
            (MInst::Ret { uses: vec![] }, 0),
        ];
        VCode::new("f".into(), vec![VBlock { params: vec![], insts, depth: 0 }], 1)
    }

    #[test]
    fn the_verifier_finds_each_broken_invariant() {
        assert_eq!(tiny().verify(), Ok(()));
        let mut bypass = tiny();
        bypass.blocks[0].insts.remove(1);
        assert!(bypass.verify().unwrap_err().contains("rewrite_blocks"), "an edit of the blocks alone");
        let mut rewritten = tiny();
        rewritten.rewrite_blocks(|b| {
            b[0].insts.remove(1);
        });
        assert_eq!(rewritten.verify(), Ok(()), "the same edit through rewrite_blocks");
        let mut twice = tiny();
        twice.rewrite_blocks(|b| {
            let def = b[0].insts[1].clone();
            b[0].insts.insert(1, def);
        });
        assert!(twice.verify().unwrap_err().contains("defined twice"));
        let mut no_term = tiny();
        no_term.rewrite_blocks(|b| {
            b[0].insts.pop();
        });
        assert!(no_term.verify().unwrap_err().contains("terminator"));
        let mut too_many = tiny();
        too_many.num_vregs = 0;
        assert!(too_many.verify().unwrap_err().contains("num_vregs"));
    }
}
