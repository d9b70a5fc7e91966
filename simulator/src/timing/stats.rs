//! Counters the cycle-level model keeps per TM.

use trax_isa::Unit;
use trax_isa::opcode::OPCODES;

/// Why a thread did not issue in a cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(usize)]
pub enum Stall {
    /// An operand produced by a non-memory instruction was not ready.
    Operand = 0,
    /// An operand produced by a global-memory load was not ready.
    Memory = 1,
    /// The unit (or the L1 bank, or the TM's global-register port) was taken.
    Unit = 2,
    /// No instruction-cache port was free.
    ICache = 3,
    /// Waiting at a `BARRIER` or `SEM_ACQ`.
    Sync = 4,
    /// At `HALT`, waiting for the TM's other threads.
    Halted = 5,
}

/// Number of stall kinds.
pub const STALL_KINDS: usize = 6;

impl Stall {
    /// Every kind, in index order.
    pub const ALL: [Stall; STALL_KINDS] = [Stall::Operand, Stall::Memory, Stall::Unit, Stall::ICache, Stall::Sync, Stall::Halted];
    /// Report name.
    pub fn name(self) -> &'static str {
        match self {
            Stall::Operand => "operand not ready",
            Stall::Memory => "memory",
            Stall::Unit => "unit busy",
            Stall::ICache => "icache",
            Stall::Sync => "barrier",
            Stall::Halted => "halted",
        }
    }
}

/// Per-instruction counters of the TMs one host thread simulates (one set per part, not per
/// TM, so the arrays stay few and hot in the host's caches).
#[derive(Clone, Debug)]
pub struct PcStats {
    /// Issues per instruction.
    pub pc_exec: Vec<u64>,
    /// Stall thread-cycles per kind and instruction.
    pub pc_stall: [Vec<u64>; STALL_KINDS],
    /// Operand stall thread-cycles by the producing opcode.
    pub data_by_producer: Vec<u64>,
}

impl PcStats {
    /// Zeroed counters for a program of `code_len` instructions.
    pub fn new(code_len: usize) -> PcStats {
        PcStats {
            pc_exec: vec![0; code_len],
            pc_stall: std::array::from_fn(|_| vec![0; code_len]),
            data_by_producer: vec![0; OPCODES.len()],
        }
    }
    /// Charge stall cycles to an instruction.
    #[inline]
    pub fn stall(&mut self, kind: Stall, pc: u32, cycles: u64) {
        if cycles > 0 {
            self.pc_stall[kind as usize][pc as usize] += cycles;
        }
    }
    /// [`PcStats::stall`] without the bounds check, for the issue path.
    ///
    /// # Safety
    /// `pc` is below the program length the counters were made for.
    #[inline]
    pub unsafe fn stall_at(&mut self, kind: Stall, pc: u32, cycles: u64) {
        if cycles > 0 {
            let row = &mut self.pc_stall[kind as usize];
            debug_assert!((pc as usize) < row.len());
            // SAFETY: the caller guarantees pc < the program length, the length of every row
            unsafe { *row.get_unchecked_mut(pc as usize) += cycles };
        }
    }
    /// Charge operand-stall cycles, split into memory and other operands by the producer.
    #[inline]
    pub fn data_stall(&mut self, pc: u32, prod: u16, cycles: u64) {
        if cycles > 0 {
            let kind = if prod == trax_isa::Opcode::Load as u16 { Stall::Memory } else { Stall::Operand };
            self.stall(kind, pc, cycles);
            self.data_by_producer[prod as usize] += cycles;
        }
    }
}

/// One TM's counters.
#[derive(Clone, Debug)]
pub struct TmStats {
    /// Instructions issued, not counting nops.
    pub issued: u64,
    /// `nop`s issued.
    pub nops: u64,
    /// Issues per opcode.
    pub per_opcode: Vec<u64>,
    /// Issues per instruction.
    pub pc_exec: Vec<u64>,
    /// Stall thread-cycles per kind and instruction (charged to the instruction waiting).
    /// One array per kind: the issue loop adds to one kind at a time, mostly the same few
    /// instructions, so each array stays small and hot.
    pub pc_stall: [Vec<u64>; STALL_KINDS],
    /// Stall thread-cycles per kind.
    pub stall: [u64; STALL_KINDS],
    /// Operand stall thread-cycles by the opcode that produced the awaited operand.
    pub data_by_producer: Vec<u64>,
    /// Unit-busy stall thread-cycles by the opcode of the waiting instruction.
    pub conflict_by_opcode: Vec<u64>,
    /// Issues per unit.
    pub unit_issued: Vec<u64>,
    /// Threads of this TM.
    pub threads: usize,
}

impl TmStats {
    /// Zeroed counters for a program of `code_len` instructions.
    pub fn new(code_len: usize, threads: usize) -> TmStats {
        TmStats {
            issued: 0,
            nops: 0,
            per_opcode: vec![0; OPCODES.len()],
            pc_exec: vec![0; code_len],
            pc_stall: std::array::from_fn(|_| vec![0; code_len]),
            stall: [0; STALL_KINDS],
            data_by_producer: vec![0; OPCODES.len()],
            conflict_by_opcode: vec![0; OPCODES.len()],
            unit_issued: vec![0; Unit::COUNT],
            threads,
        }
    }
    /// Derive the totals from the per-instruction counts (the issue loop only keeps those).
    pub fn finish(&mut self, pcinfo: &[super::decode::PcInfo]) {
        self.per_opcode.iter_mut().for_each(|x| *x = 0);
        self.unit_issued.iter_mut().for_each(|x| *x = 0);
        self.conflict_by_opcode.iter_mut().for_each(|x| *x = 0);
        let halted = self.stall[Stall::Halted as usize];
        self.stall = [0; STALL_KINDS];
        self.stall[Stall::Halted as usize] = halted;
        self.issued = 0;
        self.nops = 0;
        for (pc, pi) in pcinfo.iter().enumerate() {
            let n = self.pc_exec[pc];
            self.per_opcode[pi.inst.op as usize] += n;
            self.unit_issued[pi.unit as usize] += n;
            if pi.special == super::decode::Special::Nop { self.nops += n } else { self.issued += n }
            self.conflict_by_opcode[pi.inst.op as usize] += self.pc_stall[Stall::Unit as usize][pc];
            for k in 0..STALL_KINDS {
                self.stall[k] += self.pc_stall[k][pc];
            }
        }
    }
    /// Add another TM's counters.
    pub fn add(&mut self, o: &TmStats) {
        self.issued += o.issued;
        self.nops += o.nops;
        let add = |a: &mut Vec<u64>, b: &Vec<u64>| a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
        add(&mut self.per_opcode, &o.per_opcode);
        add(&mut self.pc_exec, &o.pc_exec);
        add(&mut self.data_by_producer, &o.data_by_producer);
        add(&mut self.conflict_by_opcode, &o.conflict_by_opcode);
        add(&mut self.unit_issued, &o.unit_issued);
        for (a, b) in self.pc_stall.iter_mut().zip(&o.pc_stall) {
            add(a, b);
        }
        for k in 0..STALL_KINDS {
            self.stall[k] += o.stall[k];
        }
        self.threads += o.threads;
    }
}
