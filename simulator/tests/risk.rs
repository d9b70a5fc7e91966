//! The instruction table's access column (isa/src/opcode.rs) against the semantics
//! (machine/exec.rs): an instruction the table lets run on any path (risk `None`) never faults,
//! whatever its operands, and one the table says may trap does trap on the operands it names
//! (a zero divisor, an address outside the local store or the memory image, a global register
//! that does not exist, its own condition). The compiler moves code onto other paths on the
//! table's word (docs/kernel-language.md, "What runs"), so the two must agree.

use traxsim::machine::{FaultKind, MachineConfig};
use traxsim::testing::{run_asm, with_preamble};
use trax_isa::opcode::{Access, Flow, ImmRange, Kind, OpInfo, Risk, OPCODES};

/// The written operands of `info` with registers `regs` for what it reads (in order) and `imm`
/// for an immediate.
fn operands(info: &OpInfo, regs: &[&str], imm: i64, mem_base: &str) -> String {
    let mut reads = regs.iter();
    let mut next_read = || *reads.next().unwrap_or(&"$8");
    let mut defs = ["$2", "$3"].into_iter();
    let ops: Vec<String> = info
        .shape
        .kinds
        .iter()
        .filter(|k| **k != Kind::OptImm)
        .map(|k| match k {
            Kind::Def | Kind::UseDef => defs.next().unwrap_or("$3").to_string(),
            Kind::Use => next_read().to_string(),
            Kind::Imm => imm.to_string(),
            Kind::RegIdx => "1".to_string(),
            Kind::Fcc => "$fcc0".to_string(),
            Kind::Link => "$ra".to_string(),
            Kind::Mem => format!("0({mem_base})"),
            Kind::Target | Kind::OptImm => unreachable!("only straight-line instructions are run"),
        })
        .collect();
    ops.join(", ")
}

/// Run `body` (setting `$8`..`$10` first); the fault, if any.
fn run(set: &[(&str, i64)], body: &str) -> Option<FaultKind> {
    let mut text: String = set.iter().map(|(r, v)| format!("LOADIMM {r}, {v}\n")).collect();
    text.push_str(body);
    let src = with_preamble(&format!("{text}\n\tjr\t$ra\n\tnop"));
    let config = MachineConfig { max_thread_instructions: 10_000, ..Default::default() };
    run_asm(&src, vec![0; 64], config).result.err().map(|f| f.kind)
}

fn straight_line(info: &OpInfo) -> bool {
    info.flow == Flow::Next
}

#[test]
fn risk_free_instructions_never_fault() {
    let values: [i64; 8] = [0, 1, -1, i32::MIN as i64, i32::MAX as i64, 0x7fc0_0000, 0x7f80_0000, 40000];
    let mut tried = 0;
    for info in OPCODES.iter().filter(|i| straight_line(i) && i.risk() == Risk::None) {
        let imms: Vec<i64> = match info.shape.imm.bounds() {
            Some((lo, hi, _)) => vec![lo, hi, 0],
            None => vec![0],
        };
        for (n, &a) in values.iter().enumerate() {
            let (b, c) = (values[(n + 3) % values.len()], values[(n + 5) % values.len()]);
            for &imm in &imms {
                let line = format!("{} {}", info.mnemonic, operands(info, &["$8", "$9", "$10"], imm, "$sp"));
                let fault = run(&[("$8", a), ("$9", b), ("$10", c)], &line);
                assert_eq!(fault, None, "`{line}` with $8 = {a}, $9 = {b}, $10 = {c}: the table says it cannot trap");
                tried += 1;
            }
        }
    }
    assert!(tried > 500, "{tried} runs");
}

#[test]
fn instructions_that_may_trap_do() {
    for info in OPCODES.iter().filter(|i| straight_line(i)) {
        let m = info.mnemonic;
        // (registers to set, the instruction, the fault it must give)
        let (set, line, want): (Vec<(&str, i64)>, String, fn(&FaultKind) -> bool) = match info.access {
            Access::Regs | Access::Effect => continue,
            Access::Divide => (vec![("$8", 7), ("$9", 0)], format!("{m} $zero, $8, $9"), |k| *k == FaultKind::DivideByZero),
            Access::Trap if m == "teq" => (vec![("$8", 3)], format!("{m} $8, $8"), |k| matches!(k, FaultKind::Trap { .. })),
            Access::Trap => (vec![("$8", i32::MAX as i64)], format!("{m} $2, $8, 1"), |k| *k == FaultKind::Overflow),
            Access::LocalLoad(_) | Access::LocalStore(_) | Access::LocalLoadPartial | Access::LocalStorePartial => {
                (vec![("$8", 40000), ("$9", 1)], format!("{m} {}", operands(info, &["$9"], 0, "$8")), |k| matches!(k, FaultKind::LocalOutOfBounds { .. }))
            }
            Access::GlobalLoad | Access::GlobalStore => {
                let (b, _) = info.global_address_args().expect("a global access names its base");
                let regs: &[&str] = if b == 0 { &["$8", "$9"] } else { &["$8"] };
                (vec![("$8", 1 << 20), ("$9", 1)], format!("{m} {}", operands(info, regs, 0, "")), |k| matches!(k, FaultKind::GlobalOutOfBounds { .. }))
            }
            Access::GlobalRegs => (vec![("$8", 100), ("$9", 1)], format!("{m} {}", operands(info, &["$8", "$9"], 0, "")), |k| matches!(k, FaultKind::GlobalRegOutOfRange { .. })),
        };
        assert_ne!(info.risk(), Risk::None, "{m}");
        let fault = run(&set, &line);
        assert!(fault.as_ref().is_some_and(want), "`{line}` with {set:?} should trap ({:?}), got {fault:?}", info.access);
    }
    // and the same instructions with good operands do not
    assert_eq!(run(&[("$8", 7), ("$9", 2)], "div $zero, $8, $9"), None);
    assert_eq!(run(&[("$8", 8)], "LOAD $2, $8, 0"), None);
    assert!(ImmRange::Word.contains(-1));
}
