//! The instruction table: one row per instruction, driving the assembler, the printer, the
//! simulator and the compiler.
//!
//! Each row gives the mnemonic exactly as simtrax spells it (case-sensitive), the operand
//! shape (what each written operand is: a register read, a register written, an immediate
//! with its range, a code target, a memory operand), the functional unit, the control-flow
//! class (every branch and jump has exactly one delay slot that always executes; a
//! conditional branch names its inverse), the implicit registers, the [`Access`] class (what
//! the instruction touches besides its registers and how it can fail: the memory class and
//! access size, whether it may trap, whether it has effects beyond its thread) and the
//! semantics in one line. Every column is required by the `opcodes!` macro, so a row cannot
//! leave one out; `docs/isa.md` is generated from this table.
//!
//! Facts derived from the columns live here too, so no reader keeps its own list:
//! [`OpInfo::mem_class`] and [`OpInfo::local_bytes`] (the compiler's memory ordering),
//! [`OpInfo::risk`] (what may run on a path that did not ask for it: delay slots, hoisting,
//! speculation), [`OpInfo::value_only`] (identical repeats are redundant), [`OpInfo::timing`]
//! (the cycle-level model's special cases), [`Shape::imm`] (the assembler's immediate ranges)
//! and [`OpInfo::inverse`] (branch inversion).
//!
//! Machine operands ("args") follow simtrax's numbering: each written operand is one arg,
//! except a memory operand `off(base)`, which is two (the offset, then the base register).

use crate::regs::{self, Reg};
use crate::unit::Unit;

/// What one written operand of an instruction is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A register the instruction writes.
    Def,
    /// A register the instruction reads (the scoreboard waits for it).
    Use,
    /// A register read and conditionally written (`movn`, `lwl`).
    UseDef,
    /// An immediate expression.
    Imm,
    /// An optional trailing immediate (the code of `teq`).
    OptImm,
    /// A code address (instruction index): a text label or an expression.
    Target,
    /// An immediate that names a register index, which is read (`MOV rd, 1`).
    RegIdx,
    /// The link register, written (`bal $ra, L`); must be register index 38.
    Link,
    /// The `$fcc0` placeholder naming the hidden FP condition flag.
    Fcc,
    /// A local-store memory operand `off(base)`: two args, offset then base register (read).
    Mem,
}

impl Kind {
    /// Number of machine args this operand occupies.
    pub fn arg_count(self) -> usize {
        if self == Kind::Mem { 2 } else { 1 }
    }
}

/// The range an instruction's immediate operand must lie in (the assembler checks it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImmRange {
    /// The shape has no immediate operand.
    None,
    /// A signed 16-bit value (`addiu`, `slti`, ...).
    Signed16,
    /// An unsigned 16-bit value (`andi`, `ori`, `xori`, `lui`).
    Unsigned16,
    /// A shift amount, 0 to 31.
    Shift,
    /// A profile id, 0 to 15 (`PROF`).
    ProfileId,
    /// Any 32-bit value, signed or unsigned (`LOADIMM`, global-memory word offsets, trap codes).
    Word,
}

impl ImmRange {
    /// The inclusive bounds and what to suggest for a value outside them.
    pub fn bounds(self) -> Option<(i64, i64, &'static str)> {
        const REG_FORM: &str = "use LOADIMM into a register and the register form";
        match self {
            ImmRange::None => None,
            ImmRange::Signed16 => Some((-32768, 32767, REG_FORM)),
            ImmRange::Unsigned16 => Some((0, 65535, REG_FORM)),
            ImmRange::Shift => Some((0, 31, "shift amounts are 0 to 31")),
            ImmRange::ProfileId => Some((0, 15, "profile ids are 0 to 15")),
            ImmRange::Word => Some((i32::MIN as i64, u32::MAX as i64, "a value must fit in 32 bits")),
        }
    }
    /// Whether `v` lies in the range (never for [`ImmRange::None`]).
    pub fn contains(self, v: i64) -> bool {
        self.bounds().is_some_and(|(lo, hi, _)| (lo..=hi).contains(&v))
    }
}

/// The range of the offset of a local-store memory operand `off(base)` ([`Kind::Mem`]).
pub const MEM_OFFSET: ImmRange = ImmRange::Signed16;

/// The operand list of an instruction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// A short name used in docs (`rd, rs, rt`).
    pub syntax: &'static str,
    /// The operands in written order.
    pub kinds: &'static [Kind],
    /// The range of the immediate operand ([`Kind::Imm`] or [`Kind::OptImm`]; a shape has at
    /// most one), [`ImmRange::None`] if there is none.
    pub imm: ImmRange,
}

#[allow(missing_docs)]
impl Shape {
    pub const RRR: Shape = Shape { syntax: "rd, rs, rt", kinds: &[Kind::Def, Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const SHV: Shape = Shape { syntax: "rd, rt, rs", kinds: &[Kind::Def, Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const RR: Shape = Shape { syntax: "rd, rs", kinds: &[Kind::Def, Kind::Use], imm: ImmRange::None };
    pub const MTC1: Shape = Shape { syntax: "rt, fs", kinds: &[Kind::Use, Kind::Def], imm: ImmRange::None };
    pub const RRI: Shape = Shape { syntax: "rt, rs, imm", kinds: &[Kind::Def, Kind::Use, Kind::Imm], imm: ImmRange::Signed16 };
    pub const RRIU: Shape = Shape { syntax: "rt, rs, imm", kinds: &[Kind::Def, Kind::Use, Kind::Imm], imm: ImmRange::Unsigned16 };
    pub const SHIFT: Shape = Shape { syntax: "rd, rt, sa", kinds: &[Kind::Def, Kind::Use, Kind::Imm], imm: ImmRange::Shift };
    pub const RIU: Shape = Shape { syntax: "rt, imm", kinds: &[Kind::Def, Kind::Imm], imm: ImmRange::Unsigned16 };
    pub const RIW: Shape = Shape { syntax: "rt, imm", kinds: &[Kind::Def, Kind::Imm], imm: ImmRange::Word };
    pub const MOV: Shape = Shape { syntax: "rd, N", kinds: &[Kind::Def, Kind::RegIdx], imm: ImmRange::None };
    pub const D: Shape = Shape { syntax: "rd", kinds: &[Kind::Def], imm: ImmRange::None };
    pub const U: Shape = Shape { syntax: "rs", kinds: &[Kind::Use], imm: ImmRange::None };
    pub const UU: Shape = Shape { syntax: "rs, rt", kinds: &[Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const DIV: Shape = Shape { syntax: "$zero, rs, rt", kinds: &[Kind::Use, Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const TEQ: Shape = Shape { syntax: "rs, rt[, code]", kinds: &[Kind::Use, Kind::Use, Kind::OptImm], imm: ImmRange::Word };
    pub const MOVC: Shape = Shape { syntax: "rd, rs, rt", kinds: &[Kind::UseDef, Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const MOVF: Shape = Shape { syntax: "rd, rs, $fcc0", kinds: &[Kind::UseDef, Kind::Use, Kind::Fcc], imm: ImmRange::None };
    pub const LOADL: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::Def, Kind::Mem], imm: ImmRange::None };
    pub const LOADLU: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::UseDef, Kind::Mem], imm: ImmRange::None };
    pub const STOREL: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::Use, Kind::Mem], imm: ImmRange::None };
    pub const GLOAD: Shape = Shape { syntax: "rt, rbase, imm", kinds: &[Kind::Def, Kind::Use, Kind::Imm], imm: ImmRange::Word };
    pub const GSTORE: Shape = Shape { syntax: "rbase, rval, imm", kinds: &[Kind::Use, Kind::Use, Kind::Imm], imm: ImmRange::Word };
    pub const BR2: Shape = Shape { syntax: "rs, rt, label", kinds: &[Kind::Use, Kind::Use, Kind::Target], imm: ImmRange::None };
    pub const BR1: Shape = Shape { syntax: "rs, label", kinds: &[Kind::Use, Kind::Target], imm: ImmRange::None };
    pub const J: Shape = Shape { syntax: "label", kinds: &[Kind::Target], imm: ImmRange::None };
    pub const BAL: Shape = Shape { syntax: "$ra, label", kinds: &[Kind::Link, Kind::Target], imm: ImmRange::None };
    pub const ATOM: Shape = Shape { syntax: "rd, ri", kinds: &[Kind::Def, Kind::Use], imm: ImmRange::None };
    pub const ATOMADD: Shape = Shape { syntax: "rd, ri, rv", kinds: &[Kind::Def, Kind::Use, Kind::Use], imm: ImmRange::None };
    pub const FTOD: Shape = Shape { syntax: "rlo, rhi, fs", kinds: &[Kind::Def, Kind::Def, Kind::Use], imm: ImmRange::None };
    pub const PROF: Shape = Shape { syntax: "n", kinds: &[Kind::Imm], imm: ImmRange::ProfileId };
    pub const NONE: Shape = Shape { syntax: "", kinds: &[], imm: ImmRange::None };

    /// Number of machine args.
    pub fn arg_count(&self) -> usize {
        self.kinds.iter().map(|k| k.arg_count()).sum()
    }
    /// Number of operands that must be written (optional ones excluded).
    pub fn required_operands(&self) -> usize {
        self.kinds.iter().filter(|k| **k != Kind::OptImm).count()
    }
}

/// Control-flow class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    /// Falls through to the next instruction.
    Next,
    /// Conditional branch to a target, one delay slot.
    Branch,
    /// Unconditional jump to a target, one delay slot.
    Jump,
    /// Jump and link (`$ra` = PC + 2), one delay slot.
    Call,
    /// Jump to the instruction index held in a register, one delay slot.
    JumpReg,
    /// Waits until every thread of the TM has reached a `HALT`, then the TM stops.
    Halt,
}

impl Flow {
    /// Whether the instruction is followed by a delay slot.
    pub fn has_delay_slot(self) -> bool {
        matches!(self, Flow::Branch | Flow::Jump | Flow::Call | Flow::JumpReg)
    }
}

/// Registers and flags an instruction reads or writes without naming them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Implicit {
    /// Writes HI (index 4) and LO (index 5).
    DefHiLo,
    /// Reads HI.
    UseHi,
    /// Reads LO.
    UseLo,
    /// Writes the hidden FP condition flag.
    DefFcc,
    /// Reads the hidden FP condition flag.
    UseFcc,
    /// Writes the link register (index 38).
    DefLink,
}

/// What an instruction touches besides its registers, and how it can fail: one column of the
/// table, from which the memory class ([`OpInfo::mem_class`]), the access size
/// ([`OpInfo::local_bytes`]) and the speculation risk ([`OpInfo::risk`]) are derived.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// Registers in, registers out; never traps.
    Regs,
    /// Registers only, but traps when the divisor register is zero (`div`).
    Divide,
    /// Registers only, but traps on a condition of its operands (`teq`; `addi` on overflow).
    Trap,
    /// Reads this many bytes of the local store at base + off; traps outside it.
    LocalLoad(u8),
    /// Writes this many bytes of the local store at base + off; traps outside it.
    LocalStore(u8),
    /// Reads part of the aligned local word holding base + off (`lwl`, `lwr`).
    LocalLoadPartial,
    /// Writes part of the aligned local word holding base + off (`swl`, `swr`).
    LocalStorePartial,
    /// Reads global memory; traps outside the memory image.
    GlobalLoad,
    /// Writes global memory (`STORE`, `ATOMIC_FPADD`): other threads see it.
    GlobalStore,
    /// Reads or writes the chip-wide global registers (atomics, barriers, semaphores): other
    /// threads see it, it may wait for them, and an index out of range traps.
    GlobalRegs,
    /// Output or thread state that depends on when it runs: `PRINT`, `PRINTF`, `CLOCK`,
    /// `RAND` (the thread's random stream), `PROF`, `HALT`.
    Effect,
}

/// The memory class of an instruction, for ordering (derived from [`Access`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MemClass {
    /// Registers only.
    None,
    /// Reads the local store.
    LocalLoad,
    /// Writes the local store.
    LocalStore,
    /// Reads global memory.
    GlobalLoad,
    /// Writes global memory.
    GlobalStore,
    /// Anything else observable: atomics, barriers, prints, the clock, traps, random numbers.
    Effect,
}

/// Whether an instruction may run on a path that did not ask for it (a delay slot filled from
/// a successor, code hoisted above a branch or out of a loop that may run zero times), derived
/// from [`Access`]. Nothing that may trap moves there unless the condition is proven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Risk {
    /// Never traps, no effect beyond its registers: may run on any path.
    None,
    /// Traps when its divisor is zero: speculable only with a divisor proven non-zero (a
    /// non-zero constant, or a register an earlier `div` on every path already divided by).
    DivideByZero,
    /// Traps outside the local store: speculable only at a proven address (a frame slot, a
    /// data object, or an address the same access already reached on every path).
    LocalAddress,
    /// Traps outside the memory image: speculable only at a proven address (the 42-word
    /// header every image has, or an address the same access already reached on every path).
    GlobalAddress,
    /// Never on another path: writes memory, has effects beyond its thread, depends on when it
    /// runs, or traps on a condition of its operands.
    Never,
}

/// Words of the header every global-memory image starts with (docs/memory-image.md): a
/// `LOAD` from a constant address below this never traps, so it may be speculated.
pub const GLOBAL_HEADER_WORDS: u32 = 42;

/// What the cycle-level model does with an instruction besides the common path (derived from
/// the unit, the flow and the [`Access`] class).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Timing {
    /// The common path: the unit's latency, the scoreboard.
    Common,
    /// `LOAD`: the L1 decides its latency.
    GlobalLoad,
    /// `STORE`, `ATOMIC_FPADD`: a write-through access.
    GlobalStore,
    /// `HALT`.
    Halt,
    /// `nop`, `NOP`, `PROF`: issue without a unit and do not count as issued.
    IssueOnly,
}

/// One row of the instruction table.
#[derive(Clone, Copy, Debug)]
pub struct OpInfo {
    /// The opcode.
    pub op: Opcode,
    /// Mnemonic, exactly as simtrax spells it.
    pub mnemonic: &'static str,
    /// Operand shape (with the immediate's range).
    pub shape: Shape,
    /// Executing unit.
    pub unit: Unit,
    /// Control flow.
    pub flow: Flow,
    /// For a conditional branch, the branch taken exactly when this one is not.
    pub inverse: Option<Opcode>,
    /// Implicit registers.
    pub implicit: &'static [Implicit],
    /// What it touches besides its registers and how it can fail.
    pub access: Access,
    /// Semantics in one line.
    pub semantics: &'static str,
}

macro_rules! opcodes {
    (@inverse) => { None };
    (@inverse $inv:ident) => { Some(Opcode::$inv) };
    ($( $var:ident = $mn:literal, $shape:ident, $unit:ident, $flow:ident $(($inv:ident))?, [$($imp:ident),*], $acc:ident $(($n:literal))?, $sem:literal; )*) => {
        /// Every instruction traxsim executes.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u16)]
        #[allow(non_camel_case_types, missing_docs)]
        pub enum Opcode { $($var),* }

        /// The instruction table, indexed by `Opcode as usize`.
        pub static OPCODES: &[OpInfo] = &[
            $( OpInfo { op: Opcode::$var, mnemonic: $mn, shape: Shape::$shape, unit: Unit::$unit,
                        flow: Flow::$flow, inverse: opcodes!(@inverse $($inv)?),
                        implicit: &[$(Implicit::$imp),*], access: Access::$acc $(($n))?, semantics: $sem } ),*
        ];
    };
}

opcodes! {
    // ---- integer add/subtract/compare (INTADD) ----
    Addu = "addu", RRR, IntAdd, Next, [], Regs, "rd = rs + rt (wrapping)";
    Subu = "subu", RRR, IntAdd, Next, [], Regs, "rd = rs - rt (wrapping)";
    Addiu = "addiu", RRI, IntAdd, Next, [], Regs, "rt = rs + imm, imm a signed 16-bit value (wrapping)";
    Addi = "addi", RRI, IntAdd, Next, [], Trap, "rt = rs + imm, imm a signed 16-bit value; traps on signed overflow";
    Negu = "negu", RR, IntAdd, Next, [], Regs, "rd = -rs (wrapping)";
    Slt = "slt", RRR, IntAdd, Next, [], Regs, "rd = 1 if rs < rt (signed) else 0";
    Sltu = "sltu", RRR, IntAdd, Next, [], Regs, "rd = 1 if rs < rt (unsigned) else 0";
    Slti = "slti", RRI, IntAdd, Next, [], Regs, "rt = 1 if rs < imm (signed) else 0, imm a signed 16-bit value";
    Sltiu = "sltiu", RRI, IntAdd, Next, [], Regs, "rt = 1 if rs < sext(imm) (unsigned) else 0";
    Teq = "teq", TEQ, IntAdd, Next, [], Trap, "trap (stop the run) if rs == rt";
    Add = "ADD", RRR, IntAdd, Next, [], Regs, "rd = rs + rt (legacy TRaX form of addu)";
    Sub = "SUB", RRR, IntAdd, Next, [], Regs, "rd = rs - rt (legacy TRaX form of subu)";
    // ---- logic and shifts (BITWISE) ----
    And = "and_m", RRR, Bitwise, Next, [], Regs, "rd = rs & rt";
    Or = "or_m", RRR, Bitwise, Next, [], Regs, "rd = rs | rt";
    Xor = "xor_m", RRR, Bitwise, Next, [], Regs, "rd = rs ^ rt";
    Nor = "nor", RRR, Bitwise, Next, [], Regs, "rd = ~(rs | rt) (simtrax computes ~rs and ignores rt)";
    Not = "not_m", RR, Bitwise, Next, [], Regs, "rd = ~rs";
    Andi = "andi", RRIU, Bitwise, Next, [], Regs, "rt = rs & imm, imm an unsigned 16-bit value";
    Ori = "ori", RRIU, Bitwise, Next, [], Regs, "rt = rs | imm, imm an unsigned 16-bit value";
    Xori = "xori", RRIU, Bitwise, Next, [], Regs, "rt = rs ^ imm, imm an unsigned 16-bit value";
    Sll = "sll", SHIFT, Bitwise, Next, [], Regs, "rd = rt << sa, 0 <= sa <= 31";
    SrlM = "srl_m", SHIFT, Bitwise, Next, [], Regs, "rd = rt >> sa (logical), 0 <= sa <= 31";
    SraM = "sra_m", SHIFT, Bitwise, Next, [], Regs, "rd = rt >> sa (arithmetic), 0 <= sa <= 31";
    Sllv = "sllv", SHV, Bitwise, Next, [], Regs, "rd = rt << (rs & 31)";
    Srlv = "srlv", SHV, Bitwise, Next, [], Regs, "rd = rt >> (rs & 31) (logical)";
    Srav = "srav", SHV, Bitwise, Next, [], Regs, "rd = rt >> (rs & 31) (arithmetic)";
    Srl = "srl", SHIFT, Bitwise, Next, [], Regs, "rd = rt >> sa (logical, the MIPS meaning; simtrax shifts by 1, use srl_m)";
    Sra = "sra", SHIFT, Bitwise, Next, [], Regs, "rd = rt >> sa (arithmetic, the MIPS meaning; simtrax shifts by 1, use sra_m)";
    BitAnd = "BITAND", RRR, Bitwise, Next, [], Regs, "rd = rs & rt (legacy TRaX form of and_m)";
    BitOr = "BITOR", RRR, Bitwise, Next, [], Regs, "rd = rs | rt (legacy TRaX form of or_m)";
    BitXor = "BITXOR", RRR, Bitwise, Next, [], Regs, "rd = rs ^ rt (legacy TRaX form of xor_m)";
    // ---- multiply and divide ----
    Mul = "mul", RRR, IntMul, Next, [], Regs, "rd = low 32 bits of rs * rt";
    Mult = "mult", UU, IntMul, Next, [DefHiLo], Regs, "HI:LO = rs * rt (signed 64-bit product)";
    Multu = "multu", UU, IntMul, Next, [DefHiLo], Regs, "HI:LO = rs * rt (unsigned 64-bit product)";
    MulLegacy = "MUL", RRR, IntMul, Next, [], Regs, "rd = low 32 bits of rs * rt (legacy TRaX form of mul)";
    Div = "div", DIV, FpDiv, Next, [DefHiLo], Divide, "LO = rs / rt, HI = rs % rt (signed, toward zero; the first operand is ignored); traps if rt == 0";
    // ---- moves and constants (register file) ----
    Mfhi = "mfhi", D, RegFile, Next, [UseHi], Regs, "rd = HI";
    Mflo = "mflo", D, RegFile, Next, [UseLo], Regs, "rd = LO";
    Move = "move", RR, RegFile, Next, [], Regs, "rd = rs";
    MovS = "mov_s", RR, RegFile, Next, [], Regs, "fd = fs";
    Mfc1 = "mfc1", RR, RegFile, Next, [], Regs, "rt = fs (bit copy)";
    Mtc1 = "mtc1", MTC1, RegFile, Next, [], Regs, "fs = rt (bit copy; the source comes first)";
    Lui = "lui", RIU, RegFile, Next, [], Regs, "rt = imm << 16, imm an unsigned 16-bit value";
    Loadimm = "LOADIMM", RIW, RegFile, Next, [], Regs, "rd = imm (any 32-bit value or symbol)";
    Mov = "MOV", MOV, RegFile, Next, [], Regs, "rd = register N (MOV rd, 1: thread id; 2: TM id; 3: L2 id)";
    Movn = "movn", MOVC, RegFile, Next, [], Regs, "if rt != 0 then rd = rs";
    Movz = "movz", MOVC, RegFile, Next, [], Regs, "if rt == 0 then rd = rs";
    MovnS = "movn_s", MOVC, RegFile, Next, [], Regs, "if rt != 0 then fd = fs";
    MovzS = "movz_s", MOVC, RegFile, Next, [], Regs, "if rt == 0 then fd = fs";
    Movt = "movt", MOVF, RegFile, Next, [UseFcc], Regs, "if the FP flag is set then rd = rs";
    Movf = "movf", MOVF, RegFile, Next, [UseFcc], Regs, "if the FP flag is clear then rd = rs";
    MovtS = "movt_s", MOVF, RegFile, Next, [UseFcc], Regs, "if the FP flag is set then fd = fs";
    MovfS = "movf_s", MOVF, RegFile, Next, [UseFcc], Regs, "if the FP flag is clear then fd = fs";
    // ---- FP arithmetic (IEEE single) ----
    AddS = "add_s", RRR, FpAdd, Next, [], Regs, "fd = fs + ft";
    SubS = "sub_s", RRR, FpAdd, Next, [], Regs, "fd = fs - ft";
    FpAddL = "FPADD", RRR, FpAdd, Next, [], Regs, "fd = fs + ft (legacy TRaX form of add_s)";
    FpSubL = "FPSUB", RRR, FpAdd, Next, [], Regs, "fd = fs - ft (legacy TRaX form of sub_s)";
    Rand = "RAND", D, FpAdd, Next, [], Effect, "fd = the next value in [0, 1) of the thread's drand48 stream";
    MulS = "mul_s", RRR, FpMul, Next, [], Regs, "fd = fs * ft";
    FpMulL = "FPMUL", RRR, FpMul, Next, [], Regs, "fd = fs * ft (legacy TRaX form of mul_s)";
    DivS = "div_s", RRR, FpDiv, Next, [], Regs, "fd = fs / ft";
    FpDivL = "FPDIV", RRR, FpDiv, Next, [], Regs, "fd = fs / ft (TRaX form of div_s)";
    FpInv = "FPINV", RR, FpDiv, Next, [], Regs, "fd = 1 / fs";
    FpInvSqrt = "FPINVSQRT", RR, FpInvSqrt, Next, [], Regs, "fd = 1 / sqrt(fs)";
    FpSqrt = "FPSQRT", RR, FpInvSqrt, Next, [], Regs, "fd = sqrt(fs)";
    FpMin = "FPMIN", RRR, FpMin, Next, [], Regs, "fd = fs < ft ? fs : ft";
    FpMax = "FPMAX", RRR, FpMin, Next, [], Regs, "fd = fs > ft ? fs : ft";
    NegS = "neg_s", RR, FpCmp, Next, [], Regs, "fd = -fs (sign flip)";
    // ---- FP compare (sets the hidden FP flag) ----
    CEqS = "c_eq_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs == ft (false if unordered)";
    CUeqS = "c_ueq_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs == ft or unordered";
    COltS = "c_olt_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs < ft (false if unordered)";
    CUltS = "c_ult_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs < ft or unordered";
    COleS = "c_ole_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs <= ft (false if unordered)";
    CUleS = "c_ule_s", UU, FpCmp, Next, [DefFcc], Regs, "flag = fs <= ft or unordered";
    // ---- conversions (CONV) ----
    CvtSW = "cvt_s_w", RR, Conv, Next, [], Regs, "fd = (float) the int bits of fs";
    TruncWS = "trunc_w_s", RR, Conv, Next, [], Regs, "fd = (int) fs toward zero; NaN or out of range gives INT_MIN";
    Ftod = "FTOD", FTOD, Conv, Next, [], Regs, "rlo, rhi = the low and high words of (double) fs";
    // ---- local store (byte-addressed, private to the thread) ----
    Lw = "lw", LOADL, LocalStore, Next, [], LocalLoad(4), "rt = the word at base + off";
    Lwc1 = "lwc1", LOADL, LocalStore, Next, [], LocalLoad(4), "ft = the word at base + off";
    Lb = "lb", LOADL, LocalStore, Next, [], LocalLoad(1), "rt = sext(the byte at base + off)";
    Lbu = "lbu", LOADL, LocalStore, Next, [], LocalLoad(1), "rt = zext(the byte at base + off)";
    Lh = "lh", LOADL, LocalStore, Next, [], LocalLoad(2), "rt = sext(the halfword at base + off)";
    Lhu = "lhu", LOADL, LocalStore, Next, [], LocalLoad(2), "rt = zext(the halfword at base + off)";
    Lwl = "lwl", LOADLU, LocalStore, Next, [], LocalLoadPartial, "merge the high bytes of the unaligned word at base + off into rt (MIPS, little-endian)";
    Lwr = "lwr", LOADLU, LocalStore, Next, [], LocalLoadPartial, "merge the low bytes of the unaligned word at base + off into rt (MIPS, little-endian)";
    Sw = "sw", STOREL, LocalStore, Next, [], LocalStore(4), "the word at base + off = rt";
    Swc1 = "swc1", STOREL, LocalStore, Next, [], LocalStore(4), "the word at base + off = ft";
    Sb = "sb", STOREL, LocalStore, Next, [], LocalStore(1), "the byte at base + off = low byte of rt";
    Sh = "sh", STOREL, LocalStore, Next, [], LocalStore(2), "the halfword at base + off = low half of rt";
    Swl = "swl", STOREL, LocalStore, Next, [], LocalStorePartial, "store the high bytes of rt to the unaligned word at base + off (MIPS, little-endian)";
    Swr = "swr", STOREL, LocalStore, Next, [], LocalStorePartial, "store the low bytes of rt to the unaligned word at base + off (MIPS, little-endian)";
    // ---- control flow (BLT), all with one delay slot ----
    Beq = "beq", BR2, Branch, Branch(Bne), [], Regs, "branch if rs == rt";
    Bne = "bne", BR2, Branch, Branch(Beq), [], Regs, "branch if rs != rt";
    Beqz = "beqz", BR1, Branch, Branch(Bnez), [], Regs, "branch if rs == 0";
    Bnez = "bnez", BR1, Branch, Branch(Beqz), [], Regs, "branch if rs != 0";
    Bgez = "bgez", BR1, Branch, Branch(Bltz), [], Regs, "branch if rs >= 0 (signed)";
    Bgtz = "bgtz", BR1, Branch, Branch(Blez), [], Regs, "branch if rs > 0 (signed)";
    Blez = "blez", BR1, Branch, Branch(Bgtz), [], Regs, "branch if rs <= 0 (signed)";
    Bltz = "bltz", BR1, Branch, Branch(Bgez), [], Regs, "branch if rs < 0 (signed)";
    Bc1t = "bc1t", J, Branch, Branch(Bc1f), [UseFcc], Regs, "branch if the FP flag is set";
    Bc1f = "bc1f", J, Branch, Branch(Bc1t), [UseFcc], Regs, "branch if the FP flag is clear";
    J = "j", J, Branch, Jump, [], Regs, "jump";
    Jal = "jal", J, Branch, Call, [DefLink], Regs, "$ra = PC + 2, then jump";
    Bal = "bal", BAL, Branch, Call, [DefLink], Regs, "$ra = PC + 2, then jump (the link register is written as the first operand)";
    Jr = "jr", U, Branch, JumpReg, [], Regs, "jump to the instruction index in rs";
    // ---- global memory (word-addressed, shared) ----
    Load = "LOAD", GLOAD, GlobalMem, Next, [], GlobalLoad, "rt = gmem[rbase + imm]";
    Store = "STORE", GSTORE, GlobalMem, Next, [], GlobalStore, "gmem[rbase + imm] = rval (the address register comes first)";
    AtomicFpAdd = "ATOMIC_FPADD", GSTORE, GlobalMem, Next, [], GlobalStore, "gmem[rbase + imm] += rval (float)";
    // ---- global registers (chip-wide) ----
    AtomicInc = "ATOMIC_INC", ATOM, GlobalRegs, Next, [], GlobalRegs, "rd = g[ri]; g[ri] += 1";
    AtomicDec = "ATOMIC_DEC", ATOM, GlobalRegs, Next, [], GlobalRegs, "rd = g[ri]; g[ri] -= 1";
    AtomicAdd = "ATOMIC_ADD", ATOMADD, GlobalRegs, Next, [], GlobalRegs, "g[ri] += rv; rd = the new value";
    IncReset = "INC_RESET", ATOM, GlobalRegs, Next, [], GlobalRegs, "rd = g[ri]; g[ri] = old == threads - 1 ? 0 : old + 1 (threads on the whole chip)";
    GlobalRead = "GLOBAL_READ", ATOM, GlobalRegs, Next, [], GlobalRegs, "rd = g[ri]";
    GlobalStore = "GLOBAL_STORE", UU, GlobalRegs, Next, [], GlobalRegs, "g[ri] = rv";
    Barrier = "BARRIER", U, GlobalRegs, Next, [], GlobalRegs, "wait until g[ri] == 0";
    SemAcq = "SEM_ACQ", U, GlobalRegs, Next, [], GlobalRegs, "wait until g[ri] == 0, then g[ri] = 1";
    SemRel = "SEM_REL", U, GlobalRegs, Next, [], GlobalRegs, "g[ri] = 0";
    // ---- debug ----
    Print = "PRINT", U, Debug, Next, [], Effect, "print register r as int, unsigned and float";
    Printf = "PRINTF", U, Debug, Next, [], Effect, "formatted print: [r] holds the format's address, arguments from r + 12";
    Clock = "CLOCK", D, Debug, Next, [], Effect, "rd = the current cycle of this TM";
    // ---- issue only ----
    Nop = "nop", NONE, None, Next, [], Regs, "no operation";
    NopL = "NOP", NONE, None, Next, [], Regs, "no operation (legacy spelling)";
    Prof = "PROF", PROF, None, Next, [], Effect, "toggle call counting for profile id n";
    Halt = "HALT", NONE, None, Halt, [], Effect, "wait until every thread of the TM has reached HALT, then the TM stops";
}

impl Opcode {
    /// This opcode's table row.
    pub fn info(self) -> &'static OpInfo {
        &OPCODES[self as usize]
    }
    /// Mnemonic as simtrax spells it.
    pub fn mnemonic(self) -> &'static str {
        self.info().mnemonic
    }
    /// Executing unit.
    pub fn unit(self) -> Unit {
        self.info().unit
    }
    /// Control-flow class.
    pub fn flow(self) -> Flow {
        self.info().flow
    }
    /// The conditional branch taken exactly when this one is not (`None` for anything else).
    pub fn inverse(self) -> Option<Opcode> {
        self.info().inverse
    }
    /// Look an opcode up by its exact (case-sensitive) mnemonic.
    pub fn from_mnemonic(s: &str) -> Option<Opcode> {
        // The table is small (about 120 rows) and lookups happen once per assembled line.
        OPCODES.iter().find(|i| i.mnemonic == s).map(|i| i.op)
    }
    /// Every opcode in table order.
    pub fn all() -> impl Iterator<Item = Opcode> {
        OPCODES.iter().map(|i| i.op)
    }
    /// Whether the instruction reads the hidden FP flag.
    pub fn uses_fcc(self) -> bool {
        self.info().implicit.contains(&Implicit::UseFcc)
    }
    /// Whether the instruction writes the hidden FP flag.
    pub fn defs_fcc(self) -> bool {
        self.info().implicit.contains(&Implicit::DefFcc)
    }
    /// Machine args (simtrax numbering) that simtrax's scoreboard reads *without* waiting for
    /// them to be ready (`simtrax-isa.md` §8): the divisor of `div` and the index/value
    /// registers of the global-register and atomic instructions. A compiler must make sure
    /// these registers were written at least one producer latency earlier. traxsim waits for
    /// them, so only simtrax shows the hazard.
    pub fn unawaited_args(self) -> &'static [usize] {
        match self {
            Opcode::Div => &[2],
            Opcode::AtomicInc | Opcode::AtomicDec | Opcode::IncReset | Opcode::GlobalRead => &[1],
            Opcode::AtomicAdd => &[1, 2],
            Opcode::Barrier => &[0],
            Opcode::AtomicFpAdd => &[0, 1],
            _ => &[],
        }
    }
}

impl Access {
    /// The memory class, for ordering.
    pub fn mem_class(self) -> MemClass {
        match self {
            Access::Regs | Access::Divide => MemClass::None,
            Access::LocalLoad(_) | Access::LocalLoadPartial => MemClass::LocalLoad,
            Access::LocalStore(_) | Access::LocalStorePartial => MemClass::LocalStore,
            Access::GlobalLoad => MemClass::GlobalLoad,
            Access::GlobalStore => MemClass::GlobalStore,
            Access::Trap | Access::GlobalRegs | Access::Effect => MemClass::Effect,
        }
    }
    /// What it takes to run the instruction on a path that did not ask for it.
    pub fn risk(self) -> Risk {
        match self {
            Access::Regs => Risk::None,
            Access::Divide => Risk::DivideByZero,
            Access::LocalLoad(_) | Access::LocalLoadPartial => Risk::LocalAddress,
            Access::GlobalLoad => Risk::GlobalAddress,
            Access::Trap | Access::LocalStore(_) | Access::LocalStorePartial | Access::GlobalStore | Access::GlobalRegs | Access::Effect => Risk::Never,
        }
    }
    /// Whether the instruction may stop the run with a fault on some operand values.
    pub fn may_trap(self) -> bool {
        !matches!(self, Access::Regs | Access::Effect)
    }
}

/// Whether two instructions, `a` before `b`, must keep their order because of what they
/// touch besides registers (register dependences are the caller's). `disjoint`: their
/// local-store accesses provably cover different bytes.
///
/// Local and global memory are ordered as usual (stores against loads and stores of the same
/// memory; global memory is never proven disjoint). An [`MemClass::Effect`] instruction keeps
/// its place against everything that touches memory or may trap, and an instruction that may
/// trap keeps its side of every global store: a fault must not hide an effect the program
/// had, nor show one it did not yet have.
pub fn must_stay_ordered(a: &OpInfo, b: &OpInfo, disjoint: bool) -> bool {
    use MemClass::*;
    let (ma, mb) = (a.mem_class(), b.mem_class());
    let visible = |m: MemClass| matches!(m, Effect | GlobalStore);
    if (a.access.may_trap() && visible(mb)) || (b.access.may_trap() && visible(ma)) {
        return true;
    }
    match (ma, mb) {
        (None, _) | (_, None) => false,
        (Effect, _) | (_, Effect) => true,
        (LocalStore, LocalLoad | LocalStore) | (LocalLoad, LocalStore) => !disjoint,
        (GlobalStore, GlobalLoad | GlobalStore) | (GlobalLoad, GlobalStore) => true,
        _ => false,
    }
}

impl OpInfo {
    /// The memory class, for ordering.
    pub fn mem_class(&self) -> MemClass {
        self.access.mem_class()
    }
    /// Bytes a local-store access covers from base + off; `None` for an instruction that is
    /// not one, or covers part of an aligned word (`lwl`, `swr`, ...), never proven disjoint.
    pub fn local_bytes(&self) -> Option<u8> {
        match self.access {
            Access::LocalLoad(n) | Access::LocalStore(n) => Some(n),
            _ => None,
        }
    }
    /// What it takes to run the instruction on a path that did not ask for it.
    pub fn risk(&self) -> Risk {
        self.access.risk()
    }
    /// Whether the results depend on the operands alone (registers, implicit ones included),
    /// so an identical repeat with nothing in between that writes its inputs is redundant; a
    /// `div` qualifies (a repeat traps only where the first already did).
    pub fn value_only(&self) -> bool {
        matches!(self.access, Access::Regs | Access::Divide) && self.flow == Flow::Next
    }
    /// The cycle-level model's class.
    pub fn timing(&self) -> Timing {
        match (self.access, self.flow, self.unit) {
            (_, Flow::Halt, _) => Timing::Halt,
            (Access::GlobalLoad, ..) => Timing::GlobalLoad,
            (Access::GlobalStore, ..) => Timing::GlobalStore,
            (_, _, Unit::None) => Timing::IssueOnly,
            _ => Timing::Common,
        }
    }
    /// For a global-memory access (`LOAD`, `STORE`, `ATOMIC_FPADD`): the machine args holding
    /// the base register (the first register read: `STORE` writes its address first) and the
    /// word offset.
    pub fn global_address_args(&self) -> Option<(usize, usize)> {
        if !matches!(self.access, Access::GlobalLoad | Access::GlobalStore) {
            return None;
        }
        let mut a = 0;
        let (mut base, mut imm) = (None, None);
        for k in self.shape.kinds {
            match k {
                Kind::Use => base = base.or(Some(a)),
                Kind::Imm => imm = Some(a),
                _ => {}
            }
            a += k.arg_count();
        }
        base.zip(imm)
    }
    /// Registers read, given the instruction's machine args (explicit and implicit).
    pub fn uses(&self, args: &[i32; 4]) -> RegList {
        let mut out = RegList::default();
        let mut a = 0;
        for k in self.shape.kinds {
            match k {
                Kind::Use | Kind::UseDef | Kind::RegIdx => out.push(args[a] as Reg),
                Kind::Mem => out.push(args[a + 1] as Reg),
                _ => {}
            }
            a += k.arg_count();
        }
        for i in self.implicit {
            match i {
                Implicit::UseHi => out.push(regs::HI),
                Implicit::UseLo => out.push(regs::LO),
                _ => {}
            }
        }
        out
    }
    /// Registers written, given the instruction's machine args (explicit and implicit).
    pub fn defs(&self, args: &[i32; 4]) -> RegList {
        let mut out = RegList::default();
        let mut a = 0;
        for k in self.shape.kinds {
            if matches!(k, Kind::Def | Kind::UseDef) {
                out.push(args[a] as Reg);
            }
            a += k.arg_count();
        }
        for i in self.implicit {
            match i {
                Implicit::DefHiLo => {
                    out.push(regs::HI);
                    out.push(regs::LO);
                }
                Implicit::DefLink => out.push(regs::LINK),
                _ => {}
            }
        }
        out.dedup();
        out
    }
    /// Index of the first machine arg holding a code target, if any.
    pub fn target_arg(&self) -> Option<usize> {
        let mut a = 0;
        for k in self.shape.kinds {
            if *k == Kind::Target {
                return Some(a);
            }
            a += k.arg_count();
        }
        None
    }
}

/// A small fixed-capacity register list (at most 4 entries), allocation-free.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RegList {
    regs: [Reg; 4],
    len: u8,
}

impl RegList {
    fn push(&mut self, r: Reg) {
        self.regs[self.len as usize] = r;
        self.len += 1;
    }
    fn dedup(&mut self) {
        let mut out = RegList::default();
        for &r in self.as_slice() {
            if !out.as_slice().contains(&r) {
                out.push(r);
            }
        }
        *self = out;
    }
    /// The registers.
    pub fn as_slice(&self) -> &[Reg] {
        &self.regs[..self.len as usize]
    }
}

/// Mnemonics simtrax's assembler accepts that traxsim does not execute, with the reason and,
/// where one exists, the instruction to use instead.
///
/// These are the legacy MicroBlaze and MIPS-MSA opnames of simtrax's opname list, the stream
/// and pipeline instructions that simtrax has no unit for, and the opnames simtrax itself
/// exits on. Their semantics are not documented well enough to implement faithfully, so
/// traxsim refuses them at load time rather than guessing.
pub fn unsupported_mnemonic(s: &str) -> Option<(&'static str, Option<&'static str>)> {
    const NOT_EXECUTED_BY_SIMTRAX: &[&str] = &[
        "STARTSW", "STREAMW", "ENDSW", "STARTSR", "STREAMR", "ENDSR", "STRSIZE", "STRSCHED",
        "SETSTRID", "GETSTRID", "BOXTEST", "TRITEST", "LOADPIPEGLB", "LOADPIPELOC",
        "SPHERE_TEST", "JMP", "JAL", "COS", "SIN", "ADDC", "RSUBC", "RSUBK", "RSUBKC", "MULH",
        "MULHU", "ADDIC", "ADDIK", "ADDIKC", "RSUBIC", "RSUBIK", "RSUBIKC", "ANDNI", "brki",
        "SLEEP", "SYNC",
    ];
    const LEGACY: &[(&str, Option<&str>)] = &[
        ("BITSLEFT", Some("sllv")), ("BITSRIGHT", Some("srlv or srav")), ("FPCMPLT", Some("c_olt_s")),
        ("INTCONV", Some("trunc_w_s")), ("FPCONV", Some("cvt_s_w")), ("SETBOXPIPE", None),
        ("SETTRIPIPE", None), ("FPEQ", Some("c_eq_s")), ("FPNE", Some("c_eq_s + bc1f")),
        ("FPLT", Some("c_olt_s")), ("FPLE", Some("c_ole_s")), ("FPGT", Some("c_olt_s with swapped operands")),
        ("FPGE", Some("c_ole_s with swapped operands")), ("FPUN", Some("c_eq_s x, x + bc1f")),
        ("EQ", Some("beq")), ("NE", Some("bne")), ("LT", Some("slt")), ("LE", Some("slt")),
        ("BNZ", Some("bnez")), ("LOADL1", Some("LOAD")), ("MOVINDRD", None), ("MOVINDWR", None),
        ("BLT", Some("slt + bne")), ("BET", Some("beq")), ("JMPREG", Some("jr")), ("ADDK", Some("addu")),
        ("ADDKC", Some("addu")), ("ANDN", Some("not_m + and_m")), ("CMP", Some("slt")), ("CMPU", Some("sltu")),
        ("RSUB", Some("subu")), ("sext8", None), ("ADDI", Some("addiu")), ("RSUBI", Some("subu")),
        ("ANDI", Some("andi")), ("ORI", Some("ori")), ("XORI", Some("xori")), ("MULI", Some("mul")),
        ("LW", Some("lw")), ("LWI", Some("lw")), ("lbui", Some("lbu")), ("lhui", Some("lhu")),
        ("SW", Some("sw")), ("SWI", Some("sw")), ("shi", Some("sh")), ("sbi", Some("sb")),
        ("beqd", Some("beq")), ("beqid", Some("beqz")), ("bged", None), ("bgeid", Some("bgez")),
        ("bgtd", None), ("bgtid", Some("bgtz")), ("bled", None), ("bleid", Some("blez")),
        ("bltd", None), ("bltid", Some("bltz")), ("bned", Some("bne")), ("bneid", Some("bnez")),
        ("brd", Some("jr")), ("brad", Some("jr")), ("brld", None), ("brald", None), ("brid", Some("j")),
        ("braid", Some("j")), ("brlid", Some("jal")), ("bralid", Some("jal")), ("brk", None),
        ("rtsd", Some("jr")), ("bslli", Some("sll")), ("bsll", Some("sllv")), ("bsrli", Some("srl_m")),
        ("bsrl", Some("srlv")), ("bsrai", Some("sra_m")), ("bsra", Some("srav")), ("FPRSUB", Some("sub_s")),
        ("FPNEG", Some("neg_s")), ("DIV", Some("div")), ("fill_w", None), ("lsa", None),
        ("splati_w", None), ("fmul_w", None), ("fadd_w", None), ("ld_w", None), ("st_w", None),
        ("ld_b", None), ("st_b", None), ("ldi_b", None), ("insve_w", None), ("move_v", None),
        ("insert_w", None), ("pcnt_w", None), ("copy_s_w", None), ("fclt_w", None), ("ldi_w", None),
        ("clt_s_w", None), ("and_v", None), ("ffint_s_w", None), ("frcp_w", None), ("mulv_w", None),
        ("slli_w", None), ("div_s_w", None), ("mod_s_w", None), ("subv_w", None), ("fmadd_w", None),
        ("fmsub_w", None), ("bmnz_v", None), ("addvi_w", None), ("ceq_w", None), ("fdiv_w", None),
        ("fsub_w", None), ("clti_s_w", None), ("addv_w", None), ("xor_v", None), ("or_v", None),
        ("cle_s_w", None), ("msubv_w", None), ("bseli_b", None),
    ];
    if NOT_EXECUTED_BY_SIMTRAX.contains(&s) {
        return Some(("simtrax accepts this opname but cannot execute it either", None));
    }
    LEGACY.iter().find(|(m, _)| *m == s).map(|(_, alt)| {
        ("a legacy MicroBlaze/MSA opname of simtrax whose semantics are not specified; traxsim does not execute it", *alt)
    })
}

/// MIPS spellings simtrax rejects, with the TRaX spelling to use (for error hints).
pub fn mips_spelling_hint(s: &str) -> Option<String> {
    let fixed = match s {
        "and" => "and_m",
        "or" => "or_m",
        "xor" => "xor_m",
        "not" => "not_m",
        "add" => "addu",
        "sub" => "subu",
        "li" => "addiu, ori or LOADIMM",
        "b" => "j",
        "jalr" => "LOADIMM $ra, <return label> followed by jr",
        "abs.s" | "abs_s" => "mfc1 + and_m with 2147483647 + mtc1",
        "sqrt.s" | "sqrt_s" => "FPSQRT",
        "cvt.w.s" | "cvt_w_s" => "trunc_w_s",
        "c.lt.s" | "c_lt_s" => "c_olt_s",
        "c.le.s" | "c_le_s" => "c_ole_s",
        "c.un.s" | "c_un_s" => "c_eq_s x, x followed by bc1f",
        "divu" => "a software unsigned division (TRaX has no divu)",
        _ => {
            let underscored = s.replace('.', "_");
            return (underscored != s && Opcode::from_mnemonic(&underscored).is_some()).then_some(underscored);
        }
    };
    Some(fixed.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_indexed_by_opcode() {
        for (i, info) in OPCODES.iter().enumerate() {
            assert_eq!(info.op as usize, i, "{}", info.mnemonic);
            assert_eq!(Opcode::from_mnemonic(info.mnemonic), Some(info.op));
            assert!(info.shape.arg_count() <= 4);
            assert!(unsupported_mnemonic(info.mnemonic).is_none(), "{} is both", info.mnemonic);
        }
    }

    #[test]
    fn delay_slots_and_targets() {
        for info in OPCODES {
            let has_target = info.target_arg().is_some();
            match info.flow {
                Flow::Branch | Flow::Jump | Flow::Call => assert!(has_target, "{}", info.mnemonic),
                _ => assert!(!has_target, "{}", info.mnemonic),
            }
            assert_eq!(info.unit == Unit::Branch, info.flow.has_delay_slot(), "{}", info.mnemonic);
        }
    }

    #[test]
    fn immediate_ranges() {
        for info in OPCODES {
            let has_imm = info.shape.kinds.iter().any(|k| matches!(k, Kind::Imm | Kind::OptImm));
            assert_eq!(has_imm, info.shape.imm != ImmRange::None, "{}: an immediate operand needs a range", info.mnemonic);
            assert!(info.shape.kinds.iter().filter(|k| matches!(k, Kind::Imm | Kind::OptImm)).count() <= 1, "{}", info.mnemonic);
        }
        assert!(Opcode::Addiu.info().shape.imm.contains(-32768) && !Opcode::Addiu.info().shape.imm.contains(32768));
        assert!(Opcode::Ori.info().shape.imm.contains(65535) && !Opcode::Ori.info().shape.imm.contains(-1));
        assert!(Opcode::Sll.info().shape.imm.contains(31) && !Opcode::Sll.info().shape.imm.contains(32));
        assert!(Opcode::Loadimm.info().shape.imm.contains(u32::MAX as i64) && Opcode::Loadimm.info().shape.imm.contains(i32::MIN as i64));
        assert!(!ImmRange::None.contains(0));
    }

    #[test]
    fn every_conditional_branch_has_its_inverse() {
        for info in OPCODES {
            match (info.flow, info.inverse) {
                (Flow::Branch, Some(inv)) => {
                    let i = inv.info();
                    assert_eq!(i.inverse, Some(info.op), "{}: the inverse of its inverse", info.mnemonic);
                    assert_eq!((i.flow, i.shape, i.unit), (info.flow, info.shape, info.unit), "{}", info.mnemonic);
                    assert_eq!(i.implicit, info.implicit, "{}", info.mnemonic);
                    assert_ne!(inv, info.op);
                }
                (Flow::Branch, None) => panic!("{}: a conditional branch without an inverse", info.mnemonic),
                (_, None) => {}
                (_, Some(_)) => panic!("{}: only conditional branches have an inverse", info.mnemonic),
            }
        }
    }

    /// The access column agrees with the operand shape and the unit, so a row cannot claim a
    /// memory instruction is a register operation (the root of a delay slot holding a `LOAD`).
    #[test]
    fn access_column_agrees_with_shape_and_unit() {
        for info in OPCODES {
            let m = info.mnemonic;
            let local = info.shape.kinds.contains(&Kind::Mem);
            assert_eq!(local, info.unit == Unit::LocalStore, "{m}");
            assert_eq!(local, matches!(info.mem_class(), MemClass::LocalLoad | MemClass::LocalStore), "{m}");
            let stores = info.shape.kinds.first() == Some(&Kind::Use);
            if local {
                assert_eq!(stores, info.mem_class() == MemClass::LocalStore, "{m}: a local store reads its first operand");
                assert!(info.risk() != Risk::None, "{m}: a local access may trap");
            }
            match info.unit {
                Unit::GlobalMem => {
                    assert!(matches!(info.access, Access::GlobalLoad | Access::GlobalStore), "{m}");
                    assert!(info.global_address_args().is_some(), "{m}");
                }
                Unit::GlobalRegs => assert_eq!(info.access, Access::GlobalRegs, "{m}"),
                Unit::Debug => assert_eq!(info.access, Access::Effect, "{m}: output and the clock are effects"),
                Unit::Branch => assert_eq!(info.access, Access::Regs, "{m}: control flow is the flow column's"),
                _ => {}
            }
            if matches!(info.access, Access::GlobalLoad | Access::GlobalStore) {
                assert_eq!(info.unit, Unit::GlobalMem, "{m}");
            }
            if info.flow == Flow::Halt {
                assert_eq!(info.risk(), Risk::Never, "{m}");
            }
            // A risk-free instruction touches nothing but registers.
            if info.risk() == Risk::None {
                assert_eq!(info.mem_class(), MemClass::None, "{m}");
            }
        }
    }

    /// The speculation column, instruction by instruction, for the ones the compiler meets.
    #[test]
    fn speculation_risks() {
        use Opcode::*;
        let risk = |o: Opcode| o.info().risk();
        assert_eq!(risk(Div), Risk::DivideByZero);
        assert_eq!(risk(Load), Risk::GlobalAddress);
        for o in [Lw, Lwc1, Lb, Lbu, Lh, Lhu, Lwl, Lwr] {
            assert_eq!(risk(o), Risk::LocalAddress, "{o:?}");
        }
        for o in [Sw, Swc1, Sb, Sh, Swl, Swr, Store, AtomicFpAdd, AtomicInc, AtomicDec, AtomicAdd, IncReset, GlobalRead, GlobalStore, Barrier, SemAcq, SemRel, Print, Printf, Clock, Rand, Prof, Halt, Teq, Addi] {
            assert_eq!(risk(o), Risk::Never, "{o:?}");
        }
        for o in [Addu, Addiu, Mul, Mult, Mflo, DivS, FpInv, FpInvSqrt, TruncWS, CvtSW, Loadimm, Mov, Movn, CEqS, Nop, Beq, J, Jal, Jr] {
            assert_eq!(risk(o), Risk::None, "{o:?}");
        }
        assert_eq!(Lb.info().local_bytes(), Some(1));
        assert_eq!(Sh.info().local_bytes(), Some(2));
        assert_eq!(Lwc1.info().local_bytes(), Some(4));
        assert_eq!(Lwl.info().local_bytes(), None);
        assert_eq!(Load.info().global_address_args(), Some((1, 2)));
        assert_eq!(Store.info().global_address_args(), Some((0, 2)));
    }

    #[test]
    fn ordering() {
        use Opcode::*;
        let o = |a: Opcode, b: Opcode, d: bool| must_stay_ordered(a.info(), b.info(), d);
        assert!(o(Sw, Lw, false) && !o(Sw, Lw, true) && !o(Lw, Lw, false));
        assert!(o(Store, Load, true) && !o(Load, Load, false) && !o(Sw, Load, false));
        assert!(o(Print, Lw, true) && o(Load, Barrier, true));
        // a division that may trap stays on its side of output and global stores
        assert!(o(Div, Print, false) && o(Printf, Div, false) && o(Store, Div, false));
        assert!(!o(Div, Lw, false) && !o(Addu, Print, false) && !o(Div, Mult, false));
    }

    #[test]
    fn derived_classes() {
        use Opcode::*;
        let t = |o: Opcode| o.info().timing();
        assert_eq!((t(Load), t(Store), t(AtomicFpAdd), t(Halt)), (Timing::GlobalLoad, Timing::GlobalStore, Timing::GlobalStore, Timing::Halt));
        for o in [Nop, NopL, Prof] {
            assert_eq!(t(o), Timing::IssueOnly);
        }
        let specials: Vec<Opcode> = Opcode::all().filter(|&o| t(o) != Timing::Common).collect();
        assert_eq!(specials, [Load, Store, AtomicFpAdd, Nop, NopL, Prof, Halt]);
        let hidden_pure: Vec<Opcode> = Opcode::all()
            .filter(|o| o.info().value_only() && o.info().implicit.iter().any(|i| matches!(i, Implicit::DefHiLo | Implicit::DefFcc)))
            .collect();
        assert_eq!(hidden_pure, [Mult, Multu, Div, CEqS, CUeqS, COltS, CUltS, COleS, CUleS]);
    }

    #[test]
    fn uses_and_defs() {
        let lw = Opcode::Lw.info();
        // lw $3, 8($sp): args = [rt, off, base]
        let args = [11, 8, 36, 0];
        assert_eq!(lw.uses(&args).as_slice(), &[36]);
        assert_eq!(lw.defs(&args).as_slice(), &[11]);
        let div = Opcode::Div.info();
        assert_eq!(div.defs(&[6, 9, 10, 0]).as_slice(), &[regs::HI, regs::LO]);
        assert_eq!(Opcode::Jal.info().defs(&[5, 0, 0, 0]).as_slice(), &[regs::LINK]);
        assert_eq!(Opcode::Mfhi.info().uses(&[9, 0, 0, 0]).as_slice(), &[regs::HI]);
        assert_eq!(Opcode::Mtc1.info().defs(&[9, 40, 0, 0]).as_slice(), &[40]);
    }
}
