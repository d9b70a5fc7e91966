//! The VCode of one function: blocks of [`MInst`]s on virtual registers, the input to
//! regalloc2 (`--emit=vcode` prints it).
//!
//! Invariants (checked by regalloc2 with `validate_ssa` in debug builds):
//! * block 0 is the entry and starts with [`MInst::Args`]; it has no block parameters;
//! * every block ends in exactly one terminator and has no other;
//! * no critical edges: a block with two successors only targets blocks with one predecessor;
//! * every vreg is defined once (SSA); vregs are numbered densely from 0.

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
    pub blocks: Vec<VBlock>,
    /// All instructions, block after block.
    pub insts: Vec<MInst>,
    /// Source location of each instruction.
    pub locs: Vec<u32>,
    /// First instruction of each block (plus one entry past the end).
    pub block_start: Vec<u32>,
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
