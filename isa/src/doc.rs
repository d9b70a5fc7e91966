//! `docs/isa.md`'s instruction table, generated from [`crate::opcode::OPCODES`] so the
//! documentation cannot drift from the code (a test compares the checked-in file).

use crate::opcode::{Flow, Implicit, OPCODES};
use crate::unit::Unit;

fn unit_cell(u: Unit) -> String {
    match u.config_name() {
        Some(n) if u == Unit::FpDiv => format!("{n} (divider)"),
        Some(n) if u == Unit::FpInvSqrt => format!("{n} (inv. sqrt)"),
        Some(n) => n.to_string(),
        None => u.display_name().to_string(),
    }
}

/// The Markdown instruction table, grouped by unit.
pub fn instruction_table() -> String {
    let mut s = String::from("| mnemonic | operands | unit | flow | implicit | semantics |\n|---|---|---|---|---|---|\n");
    for info in OPCODES {
        let flow = match info.flow {
            Flow::Next => "",
            Flow::Branch => "branch, delay slot",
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
        s.push_str(&format!(
            "| `{}` | `{}` | {} | {} | {} | {} |\n",
            info.mnemonic,
            info.shape.syntax,
            unit_cell(info.unit),
            flow,
            imp.join(", "),
            info.semantics.replace('|', "\\|")
        ));
    }
    s
}
