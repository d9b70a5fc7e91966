//! The TRaX instruction set, defined once.
//!
//! * [`opcode`]: the instruction table (mnemonic, operand shape, unit, control flow, implicit
//!   registers, semantics). The assembler, the simulator and the compiler's emitter all read it.
//! * [`unit`]: functional-unit classes and their simtrax config-file names.
//! * [`config`]: simtrax config files (units, caches, memory) and the built-in default, parsed
//!   once for both tools.
//! * [`regs`]: the register file, the predeclared and hard-wired indices, the canonical
//!   register declarations and the o32 ABI roles.
//! * [`syntax`] and [`print`]: one line of assembly text to a [`syntax::Stmt`] and back.
//! * [`assemble`]: the two-pass assembler producing a [`program::Program`].
//! * [`preamble`]: the canonical register declarations and start-up code.
//! * [`approx`]: the error model of approximate FPINV units (`--approx-rcp-rsqrt`), shared by
//!   the simulator's units and the accuracy toolkit's host emulation.
#![warn(missing_docs)]

pub mod approx;
pub mod assemble;
pub mod config;
pub mod diag;
pub mod doc;
pub mod intrinsics;
pub mod opcode;
pub mod preamble;
pub mod print;
pub mod program;
pub mod regs;
pub mod syntax;
pub mod unit;

pub use assemble::assemble;
pub use opcode::{Flow, Kind, OpInfo, Opcode, Shape};
pub use program::{MachInst, Program};
pub use unit::Unit;
