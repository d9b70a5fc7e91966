//! print(parse(x)) == x for every instruction shape and every statement kind, and
//! parse(print(s)) == s for the parsed structures.

use trax_isa::opcode::{Kind, OPCODES};
use trax_isa::syntax::{Stmt, parse_line};

/// A canonical line for an instruction, with an operand of the right kind in each position.
fn canonical_line(mnemonic: &str, kinds: &[Kind]) -> String {
    let mut ops = Vec::new();
    for (i, k) in kinds.iter().enumerate() {
        ops.push(match k {
            Kind::Def => "$2".to_string(),
            Kind::Use => format!("${}", 3 + i),
            Kind::UseDef => "$f4".to_string(),
            Kind::Imm | Kind::OptImm => match i {
                0 => "7".to_string(),
                _ => "-5".to_string(),
            },
            Kind::Target => "$BB0_3".to_string(),
            Kind::RegIdx => "1".to_string(),
            Kind::Link => "$ra".to_string(),
            Kind::Fcc => "$fcc0".to_string(),
            Kind::Mem => "-8($sp)".to_string(),
        });
    }
    if ops.is_empty() { format!("\t{mnemonic}") } else { format!("\t{mnemonic}\t{}", ops.join(", ")) }
}

#[test]
fn every_instruction_round_trips() {
    for info in OPCODES {
        let line = canonical_line(info.mnemonic, info.shape.kinds);
        let parsed = parse_line(&line).unwrap_or_else(|e| panic!("{line:?}: {e:?}")).unwrap();
        assert!(parsed.warnings.is_empty(), "{line:?}: {:?}", parsed.warnings);
        assert!(matches!(&parsed.stmt, Stmt::Inst(i) if i.op == info.op), "{line:?}");
        assert_eq!(parsed.stmt.to_string(), line);
        let again = parse_line(&parsed.stmt.to_string()).unwrap().unwrap();
        assert_eq!(again.stmt, parsed.stmt);
    }
}

#[test]
fn optional_operand_may_be_omitted() {
    let p = parse_line("\tteq\t$3, $zero").unwrap().unwrap();
    assert_eq!(p.stmt.to_string(), "\tteq\t$3, $zero");
}

#[test]
fn statements_round_trip() {
    for line in [
        "\tREG\t$f31",
        ".TRaX_INIT:",
        "$BB0_1:",
        "\t.byte\t1, -2, 255",
        "\t.2byte\t-32768, 65535",
        "\t.4byte\t1078530011, (TBL)+8, $BB0_3",
        "\t.space\t12",
        "\t.ascii\t\"a\\tb\\n\\\"q\\\"\\\\\"",
        "\t.asciz\t\"fact=%d pi=%f\\n\\001\"",
        "\t.text",
        "\t.section\t.ctors",
        "\t.loc\t1 42 7",
        "\t.file\t1 \"kernel.c\"",
        "N = (TBL)+4",
        "\tlwc1\t$f7, %lo(PI)($1)",
        "\tlui\t$1, %hi(PI)",
        "\taddiu\t$3, $zero, (TBL)+4",
        "\tlw\t$2, (TBL)-4($zero)",
        "\tLOADIMM\t$25, %gp_rel(X)",
    ] {
        let p = parse_line(line).unwrap_or_else(|e| panic!("{line:?}: {e:?}")).unwrap();
        assert_eq!(p.stmt.to_string(), line);
        assert_eq!(parse_line(&p.stmt.to_string()).unwrap().unwrap().stmt, p.stmt);
    }
}

#[test]
fn accepted_spellings_normalise() {
    // blanks instead of commas, hex, comments, `(reg)` without offset
    for (input, canonical) in [
        ("STORE $3 $2 0", "\tSTORE\t$3, $2, 0"),
        ("  STORE $3 $2 -1  # c", "\tSTORE\t$3, $2, -1"),
        ("addiu $2,$zero,0x10", "\taddiu\t$2, $zero, 16"),
        ("lw $2, ($sp)", "\tlw\t$2, 0($sp)"),
        ("\t.asciz \"a#b\" # real comment", "\t.asciz\t\"a#b\""),
        ("REG $x", "\tREG\t$x"),
        ("\t.loc 2 10 3 prologue_end", "\t.loc\t2 10 3"),
    ] {
        let p = parse_line(input).unwrap_or_else(|e| panic!("{input:?}: {e:?}")).unwrap();
        assert_eq!(p.stmt.to_string(), canonical, "{input:?}");
    }
}

#[test]
fn portable_forms_warn() {
    for (input, canonical) in [
        ("bc1t $fcc0, L", "\tbc1t\tL"),
        ("bal L", "\tbal\t$ra, L"),
        ("div $8, $9", "\tdiv\t$zero, $8, $9"),
    ] {
        let p = parse_line(input).unwrap().unwrap();
        assert_eq!(p.stmt.to_string(), canonical);
        assert_eq!(p.warnings.len(), 1, "{input}");
    }
}

#[test]
fn bad_lines_are_errors_with_columns() {
    for (input, col, needle) in [
        ("main: addiu $2,$zero,5", 7, "alone on its line"),
        ("\tadd\t$2, $3, $4", 2, "unknown instruction `add`"),
        ("\tadd.s\t$f2, $f3, $f4", 2, "unknown instruction"),
        ("\taddu\t$2, $3", 13, "takes 3 operands"),
        ("\taddu\t$2, $3, $4, $5", 19, "too many operands"),
        ("\t.align\t2", 2, "not allowed"),
        ("\t.word\t2", 2, "unknown directive `.word`"),
        ("\t.ascii\t\"abc", 9, "unterminated string"),
        ("\taddiu\t$2, $3, 99999999999", 16, "does not fit in 32 bits"),
        ("\tlw\t$2, 8", 10, "expected `(base)`"),
        ("\tADDK\t$2, $3, $4", 2, "not supported"),
        ("\tj\t@x", 4, "unexpected character"),
        ("\tLOAD\t$2, $3, %xx(L)", 15, "unknown operator"),
    ] {
        let e = parse_line(input).expect_err(input);
        assert!(e.message.contains(needle), "{input:?}: {}", e.message);
        assert_eq!(e.col, col, "{input:?}: {}", e.message);
    }
}

#[test]
fn hints_for_mips_spellings() {
    let e = parse_line("\tand\t$2, $3, $4").unwrap_err();
    assert_eq!(e.help.as_deref(), Some("TRaX spells it `and_m`"));
    let e = parse_line("\tmul.s\t$f2, $f3, $f4").unwrap_err();
    assert_eq!(e.help.as_deref(), Some("TRaX spells it `mul_s`"));
}
