//! The kernel-language intrinsics (`loadf`, `atomicinc`, ...): their names, signatures and
//! the TRaX instructions they stand for. Shared by the compiler's lowering and instruction
//! selection (and by a simulator that wants to name them).
//!
//! Invariants:
//! * [`Intrinsic::ALL`] lists every intrinsic once, in discriminant order, so
//!   `ALL[i as usize] == i` and the discriminant is the stable CLIF index.
//! * The C spelling of each signature ([`IntrinsicInfo::c_prototype`]) is exactly the prototype
//!   `runtime/trax.h` declares; the compiler checks a declaration against it.
//!
//! How the compiler lowers an intrinsic is described by [`Lowering`]: side-effecting ones are
//! CLIF `call`s to an imported function named `UserExternalName { namespace:
//! CLIF_NAMESPACE, index: intrinsic as u32 }`; pure ones become ordinary CLIF so that
//! Cranelift's optimiser can merge and hoist them, and the backend pattern-matches them back.

/// The `UserExternalName` namespace of intrinsic calls in CLIF. The index is
/// `Intrinsic as u32`. (Namespace 0 is user functions, 2 is data objects; see the compiler.)
pub const CLIF_NAMESPACE: u32 = 1;

/// A scalar type in an intrinsic signature.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CType {
    /// `void` (only as a return type).
    Void,
    /// 32-bit `int`.
    Int,
    /// 32-bit IEEE `float`.
    Float,
}

impl CType {
    /// The C spelling.
    pub fn c_name(self) -> &'static str {
        match self {
            CType::Void => "void",
            CType::Int => "int",
            CType::Float => "float",
        }
    }
}

/// How the compiler expresses an intrinsic in Cranelift IR.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lowering {
    /// A `call` of the imported function `u1:<index>` with the C signature (int -> i32,
    /// float -> f32). Used for everything with a side effect or hidden state.
    Call,
    /// A global-memory (DRAM) load: `load.<ty> notrap aligned readonly can_move region0 addr+off`
    /// where the address is a **word** address and the offset a **word** offset, and region0 is
    /// the alias region with user id [`GLOBAL_MEMORY_REGION`]. Backend: `LOAD rt, rbase, imm`.
    GlobalLoad,
    /// `fdiv (f32const 1.0), (sqrt x)`. Backend: `FPINVSQRT`.
    InvSqrt,
    /// `sqrt x`. Backend: `FPSQRT`.
    Sqrt,
    /// `fabs x`. Backend: `abs_s`.
    Fabs,
    /// `select (fcmp lt a, b), a, b`. Backend: `FPMIN`.
    Min,
    /// `select (fcmp gt a, b), a, b`. Backend: `FPMAX`.
    Max,
}

/// User id of the CLIF alias region that marks global-memory (word-addressed DRAM) accesses.
/// Local-memory (byte-addressed) accesses carry no alias region.
pub const GLOBAL_MEMORY_REGION: u32 = 1;

/// Everything known about one intrinsic.
#[derive(Clone, Copy, Debug)]
pub struct IntrinsicInfo {
    /// The C name, as simtrax's kernels spell it.
    pub name: &'static str,
    /// Parameter types.
    pub params: &'static [CType],
    /// Parameter names, for the prototype and the documentation.
    pub param_names: &'static [&'static str],
    /// Return type.
    pub ret: CType,
    /// How it is expressed in CLIF.
    pub lowering: Lowering,
    /// The TRaX instruction(s) it becomes.
    pub trax: &'static str,
    /// Arguments that must be integer constant expressions (by position), with the allowed range.
    pub const_arg: Option<(usize, i32, i32)>,
    /// One line of meaning.
    pub doc: &'static str,
}

impl IntrinsicInfo {
    /// The C prototype, e.g. `float loadf(int base, int off);`.
    pub fn c_prototype(&self) -> String {
        let params = if self.params.is_empty() {
            "void".to_string()
        } else {
            self.params
                .iter()
                .zip(self.param_names)
                .map(|(t, n)| format!("{} {n}", t.c_name()))
                .collect::<Vec<_>>()
                .join(", ")
        };
        format!("{} {}({params});", self.ret.c_name(), self.name)
    }
}

macro_rules! intrinsics {
    ($( $variant:ident = $name:literal ( $( $pn:ident : $pt:ident ),* ) -> $ret:ident,
        $lowering:ident, $trax:literal, $const_arg:expr, $doc:literal; )*) => {
        /// One TRaX intrinsic. The discriminant is the CLIF `UserExternalName` index.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u32)]
        pub enum Intrinsic {
            $( #[doc = $doc] $variant, )*
        }

        impl Intrinsic {
            /// Every intrinsic, in discriminant order.
            pub const ALL: &'static [Intrinsic] = &[ $( Intrinsic::$variant, )* ];

            /// The static description.
            pub fn info(self) -> &'static IntrinsicInfo {
                match self {
                    $( Intrinsic::$variant => &IntrinsicInfo {
                        name: $name,
                        params: &[ $( CType::$pt, )* ],
                        param_names: &[ $( stringify!($pn), )* ],
                        ret: CType::$ret,
                        lowering: Lowering::$lowering,
                        trax: $trax,
                        const_arg: $const_arg,
                        doc: $doc,
                    }, )*
                }
            }
        }
    };
}

intrinsics! {
    Loadi = "loadi"(base: Int, off: Int) -> Int, GlobalLoad, "LOAD rt, rbase, imm", None,
        "Read the int at global-memory word address base + off.";
    Loadf = "loadf"(base: Int, off: Int) -> Float, GlobalLoad, "LOAD rt, rbase, imm", None,
        "Read the float at global-memory word address base + off.";
    Storei = "storei"(val: Int, base: Int, off: Int) -> Void, Call, "STORE rbase, rval, imm", None,
        "Write an int to global-memory word address base + off.";
    Storef = "storef"(val: Float, base: Int, off: Int) -> Void, Call, "STORE rbase, rval, imm", None,
        "Write a float to global-memory word address base + off.";
    AtomicInc = "atomicinc"(reg: Int) -> Int, Call, "ATOMIC_INC rd, ri", None,
        "Increment global register reg; return its old value.";
    AtomicDec = "atomicdec"(reg: Int) -> Int, Call, "ATOMIC_DEC rd, ri", None,
        "Decrement global register reg; return its old value.";
    Invsqrt = "invsqrt"(x: Float) -> Float, InvSqrt, "FPINVSQRT fd, fs", None,
        "1 / sqrt(x).";
    Min = "min"(a: Float, b: Float) -> Float, Min, "FPMIN fd, fs, ft", None,
        "a < b ? a : b.";
    Max = "max"(a: Float, b: Float) -> Float, Max, "FPMAX fd, fs, ft", None,
        "a > b ? a : b.";
    GetId = "trax_getid"(which: Int) -> Int, Call, "MOV rd, N", Some((0, 1, 3)),
        "1: thread index in its TM, 2: TM index, 3: L2 index (which must be a constant).";
    Rand = "trax_rand"() -> Float, Call, "RAND fd", None,
        "A uniform random float in [0, 1).";
    PrintI = "trax_printi"(x: Int) -> Void, Call, "PRINT r", None,
        "Print an int (simtrax prints the register as int, unsigned and float).";
    PrintF = "trax_printf"(x: Float) -> Void, Call, "PRINT r", None,
        "Print a float (same PRINT instruction as trax_printi).";
    Clock = "trax_clock"() -> Int, Call, "CLOCK rd", None,
        "The current cycle of this TM.";
    Barrier = "barrier"(reg: Int) -> Void, Call, "INC_RESET t, ri; BARRIER ri", None,
        "Wait until every thread of the chip has reached a barrier on global register reg.";
    Sqrtf = "sqrtf"(x: Float) -> Float, Sqrt, "FPSQRT fd, fs", None,
        "Square root.";
    Fabsf = "fabsf"(x: Float) -> Float, Fabs, "abs_s fd, fs", None,
        "Absolute value.";
}

impl Intrinsic {
    /// The intrinsic with this C name.
    pub fn from_name(name: &str) -> Option<Intrinsic> {
        Self::ALL.iter().copied().find(|i| i.info().name == name)
    }

    /// The intrinsic with this CLIF index (`Intrinsic as u32`).
    pub fn from_index(index: u32) -> Option<Intrinsic> {
        Self::ALL.get(index as usize).copied()
    }

    /// The CLIF `UserExternalName` index.
    pub fn index(self) -> u32 {
        self as u32
    }

    /// The C name.
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// True if it is a `call` in CLIF (has a side effect or hidden state).
    pub fn is_call(self) -> bool {
        self.info().lowering == Lowering::Call
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_is_in_discriminant_order_and_names_are_unique() {
        for (i, x) in Intrinsic::ALL.iter().enumerate() {
            assert_eq!(x.index() as usize, i);
            assert_eq!(Intrinsic::from_index(i as u32), Some(*x));
            assert_eq!(Intrinsic::from_name(x.name()), Some(*x));
            assert_eq!(x.info().params.len(), x.info().param_names.len());
        }
        assert_eq!(Intrinsic::from_index(Intrinsic::ALL.len() as u32), None);
        assert_eq!(Intrinsic::from_name("printf"), None);
    }

    #[test]
    fn prototypes_read_like_c() {
        assert_eq!(Intrinsic::Loadf.info().c_prototype(), "float loadf(int base, int off);");
        assert_eq!(Intrinsic::Rand.info().c_prototype(), "float trax_rand(void);");
        assert_eq!(
            Intrinsic::Storef.info().c_prototype(),
            "void storef(float val, int base, int off);"
        );
    }

    #[test]
    fn only_side_effecting_ones_are_calls() {
        assert!(!Intrinsic::Loadf.is_call());
        assert!(!Intrinsic::Min.is_call());
        assert!(Intrinsic::Storef.is_call());
        assert!(Intrinsic::AtomicInc.is_call());
    }
}
