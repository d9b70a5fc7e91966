//! The instruction table: one row per instruction, driving the assembler, the printer, the
//! simulator and the compiler's emitter.
//!
//! Each row gives the mnemonic exactly as simtrax spells it (case-sensitive), the operand
//! shape (what each written operand is: a register read, a register written, an immediate, a
//! code target, a memory operand), the functional unit, the control-flow class (every branch
//! and jump has exactly one delay slot that always executes), the implicit registers, and the
//! semantics in one line. `docs/isa.md` is generated from this table.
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

/// The operand list of an instruction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// A short name used in docs (`rd, rs, rt`).
    pub syntax: &'static str,
    /// The operands in written order.
    pub kinds: &'static [Kind],
}

#[allow(missing_docs)]
impl Shape {
    pub const RRR: Shape = Shape { syntax: "rd, rs, rt", kinds: &[Kind::Def, Kind::Use, Kind::Use] };
    pub const SHV: Shape = Shape { syntax: "rd, rt, rs", kinds: &[Kind::Def, Kind::Use, Kind::Use] };
    pub const RR: Shape = Shape { syntax: "rd, rs", kinds: &[Kind::Def, Kind::Use] };
    pub const MTC1: Shape = Shape { syntax: "rt, fs", kinds: &[Kind::Use, Kind::Def] };
    pub const RRI: Shape = Shape { syntax: "rt, rs, imm", kinds: &[Kind::Def, Kind::Use, Kind::Imm] };
    pub const RI: Shape = Shape { syntax: "rt, imm", kinds: &[Kind::Def, Kind::Imm] };
    pub const MOV: Shape = Shape { syntax: "rd, N", kinds: &[Kind::Def, Kind::RegIdx] };
    pub const D: Shape = Shape { syntax: "rd", kinds: &[Kind::Def] };
    pub const U: Shape = Shape { syntax: "rs", kinds: &[Kind::Use] };
    pub const UU: Shape = Shape { syntax: "rs, rt", kinds: &[Kind::Use, Kind::Use] };
    pub const DIV: Shape = Shape { syntax: "$zero, rs, rt", kinds: &[Kind::Use, Kind::Use, Kind::Use] };
    pub const TEQ: Shape = Shape { syntax: "rs, rt[, code]", kinds: &[Kind::Use, Kind::Use, Kind::OptImm] };
    pub const MOVC: Shape = Shape { syntax: "rd, rs, rt", kinds: &[Kind::UseDef, Kind::Use, Kind::Use] };
    pub const MOVF: Shape = Shape { syntax: "rd, rs, $fcc0", kinds: &[Kind::UseDef, Kind::Use, Kind::Fcc] };
    pub const LOADL: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::Def, Kind::Mem] };
    pub const LOADLU: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::UseDef, Kind::Mem] };
    pub const STOREL: Shape = Shape { syntax: "rt, off(base)", kinds: &[Kind::Use, Kind::Mem] };
    pub const GLOAD: Shape = Shape { syntax: "rt, rbase, imm", kinds: &[Kind::Def, Kind::Use, Kind::Imm] };
    pub const GSTORE: Shape = Shape { syntax: "rbase, rval, imm", kinds: &[Kind::Use, Kind::Use, Kind::Imm] };
    pub const BR2: Shape = Shape { syntax: "rs, rt, label", kinds: &[Kind::Use, Kind::Use, Kind::Target] };
    pub const BR1: Shape = Shape { syntax: "rs, label", kinds: &[Kind::Use, Kind::Target] };
    pub const J: Shape = Shape { syntax: "label", kinds: &[Kind::Target] };
    pub const BAL: Shape = Shape { syntax: "$ra, label", kinds: &[Kind::Link, Kind::Target] };
    pub const ATOM: Shape = Shape { syntax: "rd, ri", kinds: &[Kind::Def, Kind::Use] };
    pub const ATOMADD: Shape = Shape { syntax: "rd, ri, rv", kinds: &[Kind::Def, Kind::Use, Kind::Use] };
    pub const FTOD: Shape = Shape { syntax: "rlo, rhi, fs", kinds: &[Kind::Def, Kind::Def, Kind::Use] };
    pub const PROF: Shape = Shape { syntax: "n", kinds: &[Kind::Imm] };
    pub const NONE: Shape = Shape { syntax: "", kinds: &[] };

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

/// One row of the instruction table.
#[derive(Clone, Copy, Debug)]
pub struct OpInfo {
    /// The opcode.
    pub op: Opcode,
    /// Mnemonic, exactly as simtrax spells it.
    pub mnemonic: &'static str,
    /// Operand shape.
    pub shape: Shape,
    /// Executing unit.
    pub unit: Unit,
    /// Control flow.
    pub flow: Flow,
    /// Implicit registers.
    pub implicit: &'static [Implicit],
    /// Semantics in one line.
    pub semantics: &'static str,
}

macro_rules! opcodes {
    ($( $var:ident = $mn:literal, $shape:ident, $unit:ident, $flow:ident, [$($imp:ident),*], $sem:literal; )*) => {
        /// Every instruction traxsim executes.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u16)]
        #[allow(non_camel_case_types, missing_docs)]
        pub enum Opcode { $($var),* }

        /// The instruction table, indexed by `Opcode as usize`.
        pub static OPCODES: &[OpInfo] = &[
            $( OpInfo { op: Opcode::$var, mnemonic: $mn, shape: Shape::$shape, unit: Unit::$unit,
                        flow: Flow::$flow, implicit: &[$(Implicit::$imp),*], semantics: $sem } ),*
        ];
    };
}

opcodes! {
    // ---- integer add/subtract/compare (INTADD) ----
    Addu = "addu", RRR, IntAdd, Next, [], "rd = rs + rt (wrapping)";
    Subu = "subu", RRR, IntAdd, Next, [], "rd = rs - rt (wrapping)";
    Addiu = "addiu", RRI, IntAdd, Next, [], "rt = rs + imm, imm a signed 16-bit value (wrapping)";
    Addi = "addi", RRI, IntAdd, Next, [], "rt = rs + imm, imm a signed 16-bit value; traps on signed overflow";
    Negu = "negu", RR, IntAdd, Next, [], "rd = -rs (wrapping)";
    Slt = "slt", RRR, IntAdd, Next, [], "rd = 1 if rs < rt (signed) else 0";
    Sltu = "sltu", RRR, IntAdd, Next, [], "rd = 1 if rs < rt (unsigned) else 0";
    Slti = "slti", RRI, IntAdd, Next, [], "rt = 1 if rs < imm (signed) else 0, imm a signed 16-bit value";
    Sltiu = "sltiu", RRI, IntAdd, Next, [], "rt = 1 if rs < sext(imm) (unsigned) else 0";
    Teq = "teq", TEQ, IntAdd, Next, [], "trap (stop the run) if rs == rt";
    Add = "ADD", RRR, IntAdd, Next, [], "rd = rs + rt (legacy TRaX form of addu)";
    Sub = "SUB", RRR, IntAdd, Next, [], "rd = rs - rt (legacy TRaX form of subu)";
    // ---- logic and shifts (BITWISE) ----
    And = "and_m", RRR, Bitwise, Next, [], "rd = rs & rt";
    Or = "or_m", RRR, Bitwise, Next, [], "rd = rs | rt";
    Xor = "xor_m", RRR, Bitwise, Next, [], "rd = rs ^ rt";
    Nor = "nor", RRR, Bitwise, Next, [], "rd = ~(rs | rt) (simtrax computes ~rs and ignores rt)";
    Not = "not_m", RR, Bitwise, Next, [], "rd = ~rs";
    Andi = "andi", RRI, Bitwise, Next, [], "rt = rs & imm, imm an unsigned 16-bit value";
    Ori = "ori", RRI, Bitwise, Next, [], "rt = rs | imm, imm an unsigned 16-bit value";
    Xori = "xori", RRI, Bitwise, Next, [], "rt = rs ^ imm, imm an unsigned 16-bit value";
    Sll = "sll", RRI, Bitwise, Next, [], "rd = rt << sa, 0 <= sa <= 31";
    SrlM = "srl_m", RRI, Bitwise, Next, [], "rd = rt >> sa (logical), 0 <= sa <= 31";
    SraM = "sra_m", RRI, Bitwise, Next, [], "rd = rt >> sa (arithmetic), 0 <= sa <= 31";
    Sllv = "sllv", SHV, Bitwise, Next, [], "rd = rt << (rs & 31)";
    Srlv = "srlv", SHV, Bitwise, Next, [], "rd = rt >> (rs & 31) (logical)";
    Srav = "srav", SHV, Bitwise, Next, [], "rd = rt >> (rs & 31) (arithmetic)";
    Srl = "srl", RRI, Bitwise, Next, [], "rd = rt >> sa (logical, the MIPS meaning; simtrax shifts by 1, use srl_m)";
    Sra = "sra", RRI, Bitwise, Next, [], "rd = rt >> sa (arithmetic, the MIPS meaning; simtrax shifts by 1, use sra_m)";
    BitAnd = "BITAND", RRR, Bitwise, Next, [], "rd = rs & rt (legacy TRaX form of and_m)";
    BitOr = "BITOR", RRR, Bitwise, Next, [], "rd = rs | rt (legacy TRaX form of or_m)";
    BitXor = "BITXOR", RRR, Bitwise, Next, [], "rd = rs ^ rt (legacy TRaX form of xor_m)";
    // ---- multiply and divide ----
    Mul = "mul", RRR, IntMul, Next, [], "rd = low 32 bits of rs * rt";
    Mult = "mult", UU, IntMul, Next, [DefHiLo], "HI:LO = rs * rt (signed 64-bit product)";
    Multu = "multu", UU, IntMul, Next, [DefHiLo], "HI:LO = rs * rt (unsigned 64-bit product)";
    MulLegacy = "MUL", RRR, IntMul, Next, [], "rd = low 32 bits of rs * rt (legacy TRaX form of mul)";
    Div = "div", DIV, FpDiv, Next, [DefHiLo], "LO = rs / rt, HI = rs % rt (signed, toward zero; the first operand is ignored); traps if rt == 0";
    // ---- moves and constants (register file) ----
    Mfhi = "mfhi", D, RegFile, Next, [UseHi], "rd = HI";
    Mflo = "mflo", D, RegFile, Next, [UseLo], "rd = LO";
    Move = "move", RR, RegFile, Next, [], "rd = rs";
    MovS = "mov_s", RR, RegFile, Next, [], "fd = fs";
    Mfc1 = "mfc1", RR, RegFile, Next, [], "rt = fs (bit copy)";
    Mtc1 = "mtc1", MTC1, RegFile, Next, [], "fs = rt (bit copy; the source comes first)";
    Lui = "lui", RI, RegFile, Next, [], "rt = imm << 16, imm an unsigned 16-bit value";
    Loadimm = "LOADIMM", RI, RegFile, Next, [], "rd = imm (any 32-bit value or symbol)";
    Mov = "MOV", MOV, RegFile, Next, [], "rd = register N (MOV rd, 1: thread id; 2: TM id; 3: L2 id)";
    Movn = "movn", MOVC, RegFile, Next, [], "if rt != 0 then rd = rs";
    Movz = "movz", MOVC, RegFile, Next, [], "if rt == 0 then rd = rs";
    MovnS = "movn_s", MOVC, RegFile, Next, [], "if rt != 0 then fd = fs";
    MovzS = "movz_s", MOVC, RegFile, Next, [], "if rt == 0 then fd = fs";
    Movt = "movt", MOVF, RegFile, Next, [UseFcc], "if the FP flag is set then rd = rs";
    Movf = "movf", MOVF, RegFile, Next, [UseFcc], "if the FP flag is clear then rd = rs";
    MovtS = "movt_s", MOVF, RegFile, Next, [UseFcc], "if the FP flag is set then fd = fs";
    MovfS = "movf_s", MOVF, RegFile, Next, [UseFcc], "if the FP flag is clear then fd = fs";
    // ---- FP arithmetic (IEEE single) ----
    AddS = "add_s", RRR, FpAdd, Next, [], "fd = fs + ft";
    SubS = "sub_s", RRR, FpAdd, Next, [], "fd = fs - ft";
    FpAddL = "FPADD", RRR, FpAdd, Next, [], "fd = fs + ft (legacy TRaX form of add_s)";
    FpSubL = "FPSUB", RRR, FpAdd, Next, [], "fd = fs - ft (legacy TRaX form of sub_s)";
    Rand = "RAND", D, FpAdd, Next, [], "fd = the next value in [0, 1) of the thread's drand48 stream";
    MulS = "mul_s", RRR, FpMul, Next, [], "fd = fs * ft";
    FpMulL = "FPMUL", RRR, FpMul, Next, [], "fd = fs * ft (legacy TRaX form of mul_s)";
    DivS = "div_s", RRR, FpDiv, Next, [], "fd = fs / ft";
    FpDivL = "FPDIV", RRR, FpDiv, Next, [], "fd = fs / ft (TRaX form of div_s)";
    FpInv = "FPINV", RR, FpDiv, Next, [], "fd = 1 / fs";
    FpInvSqrt = "FPINVSQRT", RR, FpInvSqrt, Next, [], "fd = 1 / sqrt(fs)";
    FpSqrt = "FPSQRT", RR, FpInvSqrt, Next, [], "fd = sqrt(fs)";
    FpMin = "FPMIN", RRR, FpMin, Next, [], "fd = fs < ft ? fs : ft";
    FpMax = "FPMAX", RRR, FpMin, Next, [], "fd = fs > ft ? fs : ft";
    NegS = "neg_s", RR, FpCmp, Next, [], "fd = -fs (sign flip)";
    // ---- FP compare (sets the hidden FP flag) ----
    CEqS = "c_eq_s", UU, FpCmp, Next, [DefFcc], "flag = fs == ft (false if unordered)";
    CUeqS = "c_ueq_s", UU, FpCmp, Next, [DefFcc], "flag = fs == ft or unordered";
    COltS = "c_olt_s", UU, FpCmp, Next, [DefFcc], "flag = fs < ft (false if unordered)";
    CUltS = "c_ult_s", UU, FpCmp, Next, [DefFcc], "flag = fs < ft or unordered";
    COleS = "c_ole_s", UU, FpCmp, Next, [DefFcc], "flag = fs <= ft (false if unordered)";
    CUleS = "c_ule_s", UU, FpCmp, Next, [DefFcc], "flag = fs <= ft or unordered";
    // ---- conversions (CONV) ----
    CvtSW = "cvt_s_w", RR, Conv, Next, [], "fd = (float) the int bits of fs";
    TruncWS = "trunc_w_s", RR, Conv, Next, [], "fd = (int) fs toward zero; NaN or out of range gives INT_MIN";
    Ftod = "FTOD", FTOD, Conv, Next, [], "rlo, rhi = the low and high words of (double) fs";
    // ---- local store (byte-addressed, private to the thread) ----
    Lw = "lw", LOADL, LocalStore, Next, [], "rt = the word at base + off";
    Lwc1 = "lwc1", LOADL, LocalStore, Next, [], "ft = the word at base + off";
    Lb = "lb", LOADL, LocalStore, Next, [], "rt = sext(the byte at base + off)";
    Lbu = "lbu", LOADL, LocalStore, Next, [], "rt = zext(the byte at base + off)";
    Lh = "lh", LOADL, LocalStore, Next, [], "rt = sext(the halfword at base + off)";
    Lhu = "lhu", LOADL, LocalStore, Next, [], "rt = zext(the halfword at base + off)";
    Lwl = "lwl", LOADLU, LocalStore, Next, [], "merge the high bytes of the unaligned word at base + off into rt (MIPS, little-endian)";
    Lwr = "lwr", LOADLU, LocalStore, Next, [], "merge the low bytes of the unaligned word at base + off into rt (MIPS, little-endian)";
    Sw = "sw", STOREL, LocalStore, Next, [], "the word at base + off = rt";
    Swc1 = "swc1", STOREL, LocalStore, Next, [], "the word at base + off = ft";
    Sb = "sb", STOREL, LocalStore, Next, [], "the byte at base + off = low byte of rt";
    Sh = "sh", STOREL, LocalStore, Next, [], "the halfword at base + off = low half of rt";
    Swl = "swl", STOREL, LocalStore, Next, [], "store the high bytes of rt to the unaligned word at base + off (MIPS, little-endian)";
    Swr = "swr", STOREL, LocalStore, Next, [], "store the low bytes of rt to the unaligned word at base + off (MIPS, little-endian)";
    // ---- control flow (BLT), all with one delay slot ----
    Beq = "beq", BR2, Branch, Branch, [], "branch if rs == rt";
    Bne = "bne", BR2, Branch, Branch, [], "branch if rs != rt";
    Beqz = "beqz", BR1, Branch, Branch, [], "branch if rs == 0";
    Bnez = "bnez", BR1, Branch, Branch, [], "branch if rs != 0";
    Bgez = "bgez", BR1, Branch, Branch, [], "branch if rs >= 0 (signed)";
    Bgtz = "bgtz", BR1, Branch, Branch, [], "branch if rs > 0 (signed)";
    Blez = "blez", BR1, Branch, Branch, [], "branch if rs <= 0 (signed)";
    Bltz = "bltz", BR1, Branch, Branch, [], "branch if rs < 0 (signed)";
    Bc1t = "bc1t", J, Branch, Branch, [UseFcc], "branch if the FP flag is set";
    Bc1f = "bc1f", J, Branch, Branch, [UseFcc], "branch if the FP flag is clear";
    J = "j", J, Branch, Jump, [], "jump";
    Jal = "jal", J, Branch, Call, [DefLink], "$ra = PC + 2, then jump";
    Bal = "bal", BAL, Branch, Call, [DefLink], "$ra = PC + 2, then jump (the link register is written as the first operand)";
    Jr = "jr", U, Branch, JumpReg, [], "jump to the instruction index in rs";
    // ---- global memory (word-addressed, shared) ----
    Load = "LOAD", GLOAD, GlobalMem, Next, [], "rt = gmem[rbase + imm]";
    Store = "STORE", GSTORE, GlobalMem, Next, [], "gmem[rbase + imm] = rval (the address register comes first)";
    AtomicFpAdd = "ATOMIC_FPADD", GSTORE, GlobalMem, Next, [], "gmem[rbase + imm] += rval (float)";
    // ---- global registers (chip-wide) ----
    AtomicInc = "ATOMIC_INC", ATOM, GlobalRegs, Next, [], "rd = g[ri]; g[ri] += 1";
    AtomicDec = "ATOMIC_DEC", ATOM, GlobalRegs, Next, [], "rd = g[ri]; g[ri] -= 1";
    AtomicAdd = "ATOMIC_ADD", ATOMADD, GlobalRegs, Next, [], "g[ri] += rv; rd = the new value";
    IncReset = "INC_RESET", ATOM, GlobalRegs, Next, [], "rd = g[ri]; g[ri] = old == threads - 1 ? 0 : old + 1 (threads on the whole chip)";
    GlobalRead = "GLOBAL_READ", ATOM, GlobalRegs, Next, [], "rd = g[ri]";
    GlobalStore = "GLOBAL_STORE", UU, GlobalRegs, Next, [], "g[ri] = rv";
    Barrier = "BARRIER", U, GlobalRegs, Next, [], "wait until g[ri] == 0";
    SemAcq = "SEM_ACQ", U, GlobalRegs, Next, [], "wait until g[ri] == 0, then g[ri] = 1";
    SemRel = "SEM_REL", U, GlobalRegs, Next, [], "g[ri] = 0";
    // ---- debug ----
    Print = "PRINT", U, Debug, Next, [], "print register r as int, unsigned and float";
    Printf = "PRINTF", U, Debug, Next, [], "formatted print: [r] holds the format's address, arguments from r + 12";
    Clock = "CLOCK", D, Debug, Next, [], "rd = the current cycle of this TM";
    // ---- issue only ----
    Nop = "nop", NONE, None, Next, [], "no operation";
    NopL = "NOP", NONE, None, Next, [], "no operation (legacy spelling)";
    Prof = "PROF", PROF, None, Next, [], "toggle call counting for profile id n";
    Halt = "HALT", NONE, None, Halt, [], "wait until every thread of the TM has reached HALT, then the TM stops";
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

impl OpInfo {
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
