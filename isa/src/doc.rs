//! `docs/isa.md`'s instruction table, generated from [`crate::opcode::OPCODES`] so the
//! documentation cannot drift from the code (a test compares the checked-in file).

use crate::opcode::{Access, Flow, ImmRange, Implicit, Risk, OPCODES};
use crate::unit::Unit;

fn unit_cell(u: Unit) -> String {
    match u.config_name() {
        Some(n) if u == Unit::FpDiv => format!("{n} (divider)"),
        Some(n) if u == Unit::FpInvSqrt => format!("{n} (inv. sqrt)"),
        Some(n) => n.to_string(),
        None => u.display_name().to_string(),
    }
}

fn access_cell(a: Access) -> String {
    let what = match a {
        Access::Regs => return String::new(),
        Access::Divide => "registers; traps if the divisor is 0".to_string(),
        Access::Trap => "registers; traps on its condition".to_string(),
        Access::LocalLoad(n) => format!("local load, {n} B"),
        Access::LocalStore(n) => format!("local store, {n} B"),
        Access::LocalLoadPartial => "local load, part of a word".to_string(),
        Access::LocalStorePartial => "local store, part of a word".to_string(),
        Access::GlobalLoad => "global load".to_string(),
        Access::GlobalStore => "global store".to_string(),
        Access::GlobalRegs => "global registers".to_string(),
        Access::Effect => "effect".to_string(),
    };
    let risk = match a.risk() {
        Risk::None => "",
        Risk::DivideByZero => " (speculated only with a non-zero divisor)",
        Risk::LocalAddress | Risk::GlobalAddress => " (speculated only at a proven address)",
        Risk::Never => " (never speculated)",
    };
    format!("{what}{risk}")
}

fn imm_cell(r: ImmRange) -> String {
    match r.bounds() {
        None => String::new(),
        Some(_) if r == ImmRange::Word => "32-bit".to_string(),
        Some((lo, hi, _)) => format!("{lo}..={hi}"),
    }
}

/// The Markdown instruction table, grouped by unit.
pub fn instruction_table() -> String {
    let mut s = String::from("| mnemonic | operands | imm | unit | flow | implicit | access | semantics |\n|---|---|---|---|---|---|---|---|\n");
    for info in OPCODES {
        let flow = match info.flow {
            Flow::Next => "",
            Flow::Branch => "branch, delay slot, inverse ",
            Flow::Jump => "jump, delay slot",
            Flow::Call => "call, delay slot",
            Flow::JumpReg => "jump to register, delay slot",
            Flow::Halt => "halt",
        };
        let imp: Vec<&str> = info
            .implicit
            .iter()
            .map(|i| match i {
                Implicit::DefHiLo => "writes HI, LO",
                Implicit::UseHi => "reads HI",
                Implicit::UseLo => "reads LO",
                Implicit::DefFcc => "writes FP flag",
                Implicit::UseFcc => "reads FP flag",
                Implicit::DefLink => "writes $ra (38)",
            })
            .collect();
        let flow = match info.inverse {
            Some(inv) => format!("{flow}`{}`", inv.mnemonic()),
            None => flow.to_string(),
        };
        s.push_str(&format!(
            "| `{}` | `{}` | {} | {} | {} | {} | {} | {} |\n",
            info.mnemonic,
            info.shape.syntax,
            imm_cell(info.shape.imm),
            unit_cell(info.unit),
            flow,
            imp.join(", "),
            access_cell(info.access),
            info.semantics.replace('|', "\\|")
        ));
    }
    s
}
