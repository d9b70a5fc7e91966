//! The assembler: labels, data, symbols, line info, the start-up stub, and every error.

use trax_isa::diag::Severity;
use trax_isa::opcode::Opcode;
use trax_isa::program::SymbolKind;
use trax_isa::{assemble, preamble, regs};

fn program(body: &str) -> String {
    format!("{}{body}\n{}\n", preamble::preamble(), preamble::INIT_LABEL)
}

#[test]
fn labels_data_and_stub() {
    let src = program(
        "main:\n\tlui\t$1, %hi(PI)\n\tlwc1\t$f7, %lo(PI)($1)\n\taddiu\t$3, $zero, (TBL)+4\n\tjr\t$ra\n\tnop\n\
         PI:\n\t.4byte\t1078530011\nTBL:\n\t.byte\t1, 2, 255\n\t.2byte\t-2\n\t.space\t3\nS:\n\t.asciz\t\"hi\\n\"\n\t.4byte\tmain, (S)+1",
    );
    let p = assemble("t.s", &src).unwrap();
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    assert_eq!(p.reg_names.len(), regs::abi::CANONICAL_COUNT);
    let sym = |n: &str| p.symbols[n];
    // preamble: 3 + bal + nop = 5 instructions, then .start: bal, nop, HALT
    assert_eq!(sym(".start").value, 5);
    assert_eq!(sym("main").value, 8);
    assert_eq!(sym("main").kind, SymbolKind::Text);
    assert_eq!(sym("PI").value, 0);
    assert_eq!(sym("PI").kind, SymbolKind::Data);
    assert_eq!(sym("TBL").value, 4);
    assert_eq!(sym("S").value, 4 + 3 + 2 + 3);
    assert_eq!(sym(".TRaX_INIT").value, 13);
    assert_eq!(p.stub_start, 13);
    assert_eq!(p.insts.len(), 15);
    assert_eq!(p.insts[13].op, Opcode::J);
    assert_eq!(p.insts[13].args[0], 5);
    assert_eq!(p.insts[14].op, Opcode::Nop);
    let mut data = 1078530011u32.to_le_bytes().to_vec();
    data.extend([1, 2, 255, 0xFE, 0xFF, 0, 0, 0, b'h', b'i', b'\n', 0]);
    data.extend(8u32.to_le_bytes());
    data.extend(13u32.to_le_bytes());
    assert_eq!(p.data, data);
    // lwc1 $f7, %lo(PI)($1): args = [rt, off, base]
    assert_eq!(p.insts[9].args[..3], [regs::abi::fpr(7) as i32, 0, regs::abi::gpr(1) as i32]);
    assert_eq!(p.insts[10].args[2], 8);
    assert_eq!(p.inst_text(10), "addiu\t$3, $zero, (TBL)+4");
    assert_eq!(p.disassemble(11), "jr\t$ra");
}

#[test]
fn line_info_and_variables() {
    let src = program("\t.file\t1 \"k.c\"\nN = 40\nM = N+2\nmain:\n\t.loc\t1 7 3\n\taddiu\t$2, $zero, M\n\t.loc\t1 8 0\n\tjr\t$ra\n\tnop");
    let p = assemble("t.s", &src).unwrap();
    assert_eq!(p.symbols["M"].value, 42);
    assert_eq!(p.symbols["M"].kind, SymbolKind::Var);
    let main = p.symbols["main"].value as usize;
    assert_eq!(p.insts[main].args[2], 42);
    assert_eq!(p.source_position(main).as_deref(), Some("k.c:7:3"));
    assert_eq!(p.source_position(main + 1).as_deref(), Some("k.c:8"));
    assert_eq!(p.source_position(0), None);
}

#[test]
fn constructors_run_from_the_stub() {
    let src = program("main:\n\tjr\t$ra\n\tnop\ninit:\n\tjr\t$ra\n\tnop\n\t.section\t.ctors\n\t.4byte\tinit\n\t.text");
    let p = assemble("t.s", &src).unwrap();
    let init = p.symbols["init"].value as i32;
    let s = p.stub_start as usize;
    assert_eq!((p.insts[s].op, p.insts[s].args[0]), (Opcode::Jal, init));
    assert_eq!(p.insts[s + 2].op, Opcode::J);
    assert!(p.data.is_empty());
}

fn errors(src: &str) -> Vec<(u32, u32, String)> {
    let e = assemble("bad.s", src).unwrap_err();
    e.diags.iter().filter(|d| d.severity == Severity::Error).map(|d| (d.line, d.col, d.message.clone())).collect()
}

#[test]
fn every_error_is_reported_with_its_position() {
    let pre_lines = preamble::preamble().lines().count() as u32;
    let src = program(
        "main:\n\taddu\t$2, $28, $3\n\taddiu\t$2, $zero, 40000\n\tj\tnowhere\nmain:\n\tnop\n\t.4byte\t1\nD:\n\t.byte\t300\n\tjr\tD",
    );
    let errs = errors(&src);
    let l = |n: u32| pre_lines + n;
    assert_eq!(errs, vec![
        (l(2), 11, "undeclared register `$28`".to_string()),
        (l(3), 19, "immediate 40000 is out of range for `addiu` (-32768..=32767)".to_string()),
        (l(4), 4, "use of undefined symbol `nowhere`".to_string()),
        (l(5), 1, "`main` is defined twice".to_string()),
        (l(7), 2, "data after code needs its own label".to_string()),
        (l(9), 8, "value 300 does not fit in 1 byte".to_string()),
        (l(10), 5, "`D` is a label or variable, not a register".to_string()),
    ]);
    let text = assemble("bad.s", &src).unwrap_err().to_string();
    assert!(text.contains(&format!("--> bad.s:{}:11", l(2))), "{text}");
    assert!(text.contains("help: write `$gp`"), "{text}");
    assert!(text.contains("could not assemble `bad.s` (7 errors)"), "{text}");
}

#[test]
fn missing_start_and_oversized_data() {
    assert_eq!(errors("main:\n\tnop\n")[0].2, "the program defines no `.start` label");
    let big = program("D:\n\t.space\t30000\nE:\n\t.space\t3000");
    assert!(errors(&big)[0].2.contains("larger than the 32768-byte local store"));
}

#[test]
fn rendering_shows_the_line_and_a_caret() {
    let e = assemble("k.s", ".start:\n\tjr\t$nope\n").unwrap_err();
    let r = e.diags[0].render("k.s");
    assert_eq!(r, "error: undeclared register `$nope`\n --> k.s:2:5\n  |\n2 |         jr      $nope\n  |                 ^^^^^\n  = help: declare it with a `REG` line before its first use\n");
}

#[test]
fn warnings_are_kept() {
    let p = assemble("w.s", &program("main:\n\tbc1t\t$fcc0, main\n\tnop")).unwrap();
    assert_eq!(p.warnings.len(), 1);
    assert!(p.warnings[0].message.contains("crashes simtrax"));
}

/// `#@inline` and `#@in` (docs/assembler.md, "Inlined calls"): comments to simtrax, inline
/// call sites to traxsim, which turns them into a backtrace down to the kernel's own line.
#[test]
fn inline_sites_give_backtraces() {
    let src = program(
        "\t.file\t1 \"k.c\"\n\t.file\t2 \"h.h\"\n\t#@inline\t1 mid 1 20 9 0\n\t#@inline\t2 leaf 2 7 12 1\n\
         main:\n\t.loc\t1 19 3\n\taddiu\t$2, $zero, 1\n\t.loc\t2 3 5\t#@in 2\n\tLOAD\t$3, $2, 0\n\t.loc\t2 8 1\t#@in 1\n\tjal\thelper\n\tnop\n\
         \tjr\t$ra\n\tnop\nhelper:\n\t.loc\t2 30 2\n\tjr\t$ra\n\tnop",
    );
    let p = assemble("t.s", &src).unwrap();
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let main = p.symbols["main"].value as usize;
    let names = |fs: &[trax_isa::program::Frame]| fs.iter().map(|f| format!("{} {} {}", f.function, f.position, f.inlined)).collect::<Vec<_>>();
    assert_eq!(names(&p.inline_frames(main)), ["main k.c:19:3 false"]);
    assert_eq!(names(&p.inline_frames(main + 1)), ["leaf h.h:3:5 true", "mid h.h:7:12 true", "main k.c:20:9 false"]);
    // a real call from inlined code: the callee's frame, then the call's chain
    let helper = p.symbols["helper"].value as usize;
    assert_eq!(names(&p.backtrace(helper, &[main as u32 + 2])), ["helper h.h:30:2 false", "mid h.h:8:1 true", "main k.c:20:9 false"]);
    // the records round-trip through the printer
    let printed: String = src.lines().filter(|l| l.contains("#@")).map(|l| {
        let s = trax_isa::syntax::parse_line(l).unwrap().unwrap().stmt;
        format!("{s}\n")
    }).collect();
    assert_eq!(printed, "\t#@inline\t1 mid 1 20 9 0\n\t#@inline\t2 leaf 2 7 12 1\n\t.loc\t2 3 5\t#@in 2\n\t.loc\t2 8 1\t#@in 1\n");
    // mistakes in them are errors with their position
    let pre = preamble::preamble().lines().count() as u32;
    let errs = errors(&program("\t#@inline\t1 f 1 2\n\t#@inline\t1 f 1 2 3 1\nmain:\n\t.loc\t1 2 3\t#@in 4\n\tjr\t$ra\n\t.loc\t1 2 3\t#@in x\n\tnop"));
    assert_eq!(errs, vec![
        (pre + 1, 2, "expected `#@inline ID CALLEE FILE LINE COL PARENT` (numbers, and the inlined function's name)".to_string()),
        (pre + 2, 11, "inline site 1 must be numbered from 1, after its parent site 1".to_string()),
        (pre + 4, 2, "`#@in 4` names an inline site no `#@inline` line declared before it".to_string()),
        (pre + 6, 13, "expected `#@in ID` (the inline site of this `.loc`)".to_string()),
    ]);
}
