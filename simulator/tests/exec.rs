//! The semantics of every instruction, one small program each, run on one thread. A final
//! test checks that the cases together use every opcode in the table.

use std::collections::BTreeSet;
use traxsim::machine::{FaultKind, MachineConfig};
use traxsim::testing::{run_asm, with_preamble};
use trax_isa::opcode::{OPCODES, Opcode};
use trax_isa::{assemble, regs::abi};

enum Want {
    /// `$2` as a signed int.
    I(i32),
    /// `$2` as a float (bit-exact, NaN matched as NaN).
    F(f32),
    /// `$2` and `$3` as ints.
    II(i32, i32),
    /// The run faults with this kind.
    Fault(FaultKind),
}
use Want::*;

/// (name, body of main before `jr $ra; nop`, expected result)
fn cases() -> Vec<(&'static str, &'static str, Want)> {
    vec![
        ("addu wraps", "LOADIMM $8, 2147483647\naddiu $9, $zero, 1\naddu $2, $8, $9", I(i32::MIN)),
        ("subu", "addiu $8, $zero, 3\naddiu $9, $zero, 5\nsubu $2, $8, $9", I(-2)),
        ("addiu sign-extends", "addiu $2, $zero, -32768", I(-32768)),
        ("addi", "addiu $8, $zero, 7\naddi $2, $8, -9", I(-2)),
        ("addi overflow traps", "LOADIMM $8, 2147483647\naddi $2, $8, 1", Fault(FaultKind::Overflow)),
        ("ADD SUB", "addiu $8, $zero, 9\naddiu $9, $zero, 4\nADD $10, $8, $9\nSUB $2, $10, $9\nSUB $2, $2, $9", I(5)),
        ("negu", "addiu $8, $zero, 5\nnegu $2, $8", I(-5)),
        ("slt", "addiu $8, $zero, -1\nslt $2, $8, $zero", I(1)),
        ("sltu", "addiu $8, $zero, -1\nsltu $2, $8, $zero", I(0)),
        ("slti", "addiu $8, $zero, -5\nslti $2, $8, -4", I(1)),
        ("sltiu sign-extends then compares unsigned", "addiu $8, $zero, 5\nsltiu $2, $8, -1", I(1)),
        ("teq passes", "addiu $8, $zero, 1\nteq $8, $zero\naddiu $2, $zero, 3", I(3)),
        ("teq traps", "teq $zero, $zero, 7", Fault(FaultKind::Trap { code: 7 })),
        ("and or xor", "addiu $8, $zero, 12\naddiu $9, $zero, 10\nand_m $10, $8, $9\nor_m $11, $8, $9\nxor_m $12, $8, $9\naddu $2, $10, $11\naddu $2, $2, $12", I(8 + 14 + 6)),
        ("BITAND BITOR BITXOR", "addiu $8, $zero, 12\naddiu $9, $zero, 10\nBITAND $10, $8, $9\nBITOR $11, $8, $9\nBITXOR $12, $8, $9\naddu $2, $10, $11\naddu $2, $2, $12", I(28)),
        ("nor uses both operands (simtrax ignores rt)", "addiu $8, $zero, 12\naddiu $9, $zero, 10\nnor $2, $8, $9", I(-15)),
        ("not_m", "addiu $8, $zero, 12\nnot_m $2, $8", I(-13)),
        ("andi zero-extends", "addiu $8, $zero, -1\nandi $2, $8, 65535", I(65535)),
        ("ori", "ori $2, $zero, 40000", I(40000)),
        ("xori", "addiu $8, $zero, -1\nxori $2, $8, 65535", I(-65536)),
        ("sll", "addiu $8, $zero, 3\nsll $2, $8, 30", I(-1073741824)),
        ("srl_m", "addiu $8, $zero, -64\nsrl_m $2, $8, 4", I(0x0FFF_FFFC)),
        ("sra_m", "addiu $8, $zero, -64\nsra_m $2, $8, 4", I(-4)),
        ("srl is the MIPS shift (simtrax: by 1)", "addiu $8, $zero, -64\nsrl $2, $8, 4", I(0x0FFF_FFFC)),
        ("sra is the MIPS shift (simtrax: by 1)", "addiu $8, $zero, -64\nsra $2, $8, 4", I(-4)),
        ("sllv masks the amount", "addiu $8, $zero, 1\naddiu $9, $zero, 33\nsllv $2, $8, $9", I(2)),
        ("srlv", "addiu $8, $zero, -1\naddiu $9, $zero, 28\nsrlv $2, $8, $9", I(15)),
        ("srav", "addiu $8, $zero, -256\naddiu $9, $zero, 4\nsrav $2, $8, $9", I(-16)),
        ("mul low word", "LOADIMM $8, 65537\nLOADIMM $9, 65537\nmul $2, $8, $9", I(131073)),
        ("MUL", "addiu $8, $zero, -3\naddiu $9, $zero, 7\nMUL $2, $8, $9", I(-21)),
        ("mult signed", "addiu $8, $zero, -2\nLOADIMM $9, 1073741824\nmult $8, $9\nmfhi $2\nmflo $3", II(-1, i32::MIN)),
        ("multu unsigned", "addiu $8, $zero, -1\naddiu $9, $zero, 2\nmultu $8, $9\nmfhi $2\nmflo $3", II(1, -2)),
        ("div truncates toward zero", "addiu $8, $zero, -7\naddiu $9, $zero, 2\ndiv $zero, $8, $9\nmflo $2\nmfhi $3", II(-3, -1)),
        ("div INT_MIN by -1 wraps", "LOADIMM $8, -2147483648\naddiu $9, $zero, -1\ndiv $zero, $8, $9\nmflo $2\nmfhi $3", II(i32::MIN, 0)),
        ("div by zero faults", "addiu $8, $zero, 1\ndiv $zero, $8, $zero", Fault(FaultKind::DivideByZero)),
        ("move mov_s mfc1 mtc1", "addiu $8, $zero, 42\nmtc1 $8, $f1\nmov_s $f2, $f1\nmfc1 $9, $f2\nmove $2, $9", I(42)),
        ("lui", "lui $2, 16448", F(3.0)),
        ("LOADIMM", "LOADIMM $2, -123456789", I(-123456789)),
        ("MOV reads a register by index (15 is $8)", "addiu $8, $zero, 7\nMOV $2, 15", I(7)),
        ("movn movz", "addiu $8, $zero, 5\naddiu $9, $zero, 1\naddiu $2, $zero, 1\nmovn $2, $8, $9\nmovz $2, $9, $9", I(5)),
        ("movn_s movz_s", "lui $8, 16256\naddiu $2, $zero, 0\nmovz_s $2, $8, $zero\nmovn_s $2, $zero, $zero", F(1.0)),
        ("movt movf", "lui $8, 16256\nc_eq_s $8, $8\naddiu $2, $zero, 9\nmovt $2, $8, $fcc0\nmovf $2, $zero, $fcc0", F(1.0)),
        ("movt_s movf_s", "lui $8, 16256\nc_olt_s $8, $8\naddiu $2, $zero, 9\nmovt_s $2, $8, $fcc0\nmovf_s $2, $zero, $fcc0", I(0)),
        ("add_s sub_s", "lui $8, 16256\nlui $9, 16384\nadd_s $10, $8, $9\nsub_s $2, $10, $8\nsub_s $2, $2, $8", F(1.0)),
        ("FPADD FPSUB FPMUL FPDIV", "lui $8, 16384\nFPADD $9, $8, $8\nFPMUL $9, $9, $8\nFPSUB $9, $9, $8\nFPDIV $2, $9, $8", F(3.0)),
        ("mul_s div_s", "lui $8, 16448\nlui $9, 16384\nmul_s $10, $8, $9\ndiv_s $2, $10, $8", F(2.0)),
        ("FPINV", "lui $8, 16512\nFPINV $2, $8", F(0.25)),
        ("FPINVSQRT", "lui $8, 16512\nFPINVSQRT $2, $8", F(0.5)),
        ("FPSQRT", "lui $8, 16512\nFPSQRT $2, $8", F(2.0)),
        ("FPSQRT of -1 is NaN", "lui $8, 49024\nFPSQRT $2, $8", F(f32::NAN)),
        ("FPMIN FPMAX", "lui $8, 16256\nlui $9, 16384\nFPMIN $10, $8, $9\nFPMAX $11, $8, $9\nsub_s $2, $11, $10", F(1.0)),
        ("FPMIN follows the comparison with NaN", "LOADIMM $8, 2143289344\nlui $9, 16384\nFPMIN $2, $8, $9", F(2.0)),
        ("neg_s", "lui $8, 16256\nneg_s $2, $8", F(-1.0)),
        ("RAND gives drand48's first value", "RAND $2", F(3.907985046680551e-14)),
        ("c_eq_s bc1t", "lui $8, 16256\nc_eq_s $8, $8\naddiu $2, $zero, 0\nbc1t L1\nnop\naddiu $2, $zero, 5\nL1:\naddiu $2, $2, 1", I(1)),
        ("c_ueq_s true on NaN", "LOADIMM $8, 2143289344\nc_ueq_s $8, $8\naddiu $2, $zero, 0\nbc1f L1\nnop\naddiu $2, $zero, 5\nL1:", I(5)),
        ("c_olt_s false on NaN", "LOADIMM $8, 2143289344\nc_olt_s $8, $zero\naddiu $2, $zero, 0\nbc1f L1\nnop\naddiu $2, $zero, 5\nL1:", I(0)),
        ("c_ult_s true on NaN", "LOADIMM $8, 2143289344\nc_ult_s $8, $zero\naddiu $2, $zero, 0\nbc1t L1\nnop\naddiu $2, $zero, 5\nL1:", I(0)),
        ("c_ole_s equal", "lui $8, 16256\nc_ole_s $8, $8\naddiu $2, $zero, 0\nbc1t L1\nnop\naddiu $2, $zero, 5\nL1:", I(0)),
        ("c_ule_s", "lui $8, 16256\nc_ule_s $8, $zero\naddiu $2, $zero, 0\nbc1t L1\nnop\naddiu $2, $zero, 5\nL1:", I(5)),
        ("cvt_s_w", "addiu $8, $zero, -3\nmtc1 $8, $f1\ncvt_s_w $2, $f1", F(-3.0)),
        ("trunc_w_s toward zero", "LOADIMM $8, -1067030938\ntrunc_w_s $2, $8", I(-3)),
        ("trunc_w_s NaN gives INT_MIN", "LOADIMM $8, 2143289344\ntrunc_w_s $2, $8", I(i32::MIN)),
        ("trunc_w_s out of range gives INT_MIN", "LOADIMM $8, 1325400064\ntrunc_w_s $2, $8", I(i32::MIN)),
        ("FTOD", "lui $8, 16256\nFTOD $2, $3, $8", II(0, 0x3FF0_0000)),
        ("sw lw", "addiu $8, $zero, 77\nsw $8, -4($sp)\nlw $2, -4($sp)", I(77)),
        ("swc1 lwc1 unaligned", "lui $8, 16256\nswc1 $8, -7($sp)\nlwc1 $2, -7($sp)", F(1.0)),
        ("sb lb lbu", "addiu $8, $zero, 200\nsb $8, -1($sp)\nlb $9, -1($sp)\nlbu $10, -1($sp)\naddu $2, $9, $10", I(-56 + 200)),
        ("sh lh lhu", "LOADIMM $8, 40000\nsh $8, -2($sp)\nlh $9, -2($sp)\nlhu $10, -2($sp)\nsubu $2, $10, $9", I(65536)),
        ("sb merges into the word", "LOADIMM $8, 287454020\nsw $8, -4($sp)\naddiu $9, $zero, 255\nsb $9, -3($sp)\nlw $2, -4($sp)", I(0x1122_FF44)),
        ("lwl lwr load an unaligned word", "LOADIMM $8, 1144201745\nsw $8, -8($sp)\nLOADIMM $8, -2005440939\nsw $8, -4($sp)\nlwl $2, -3($sp)\nlwr $2, -6($sp)", I(0x6655_4433)),
        ("swl swr store an unaligned word", "sw $zero, -8($sp)\nsw $zero, -4($sp)\nLOADIMM $8, -1430532899\nswl $8, -3($sp)\nswr $8, -6($sp)\nlw $2, -8($sp)\nlw $3, -4($sp)", II(0xCCDD_0000u32 as i32, 0x0000_AABB)),
        ("local store bounds", "LOADIMM $8, 32766\nlw $2, 0($8)", Fault(FaultKind::LocalOutOfBounds { addr: 32766, size: 4 })),
        ("beq taken runs the delay slot", "addiu $2, $zero, 0\nbeq $zero, $zero, L1\naddiu $2, $2, 1\naddiu $2, $2, 10\nL1:\naddiu $2, $2, 100", I(101)),
        ("bne not taken runs the delay slot", "addiu $2, $zero, 0\nbne $zero, $zero, L1\naddiu $2, $2, 1\naddiu $2, $2, 10\nL1:\naddiu $2, $2, 100", I(111)),
        ("beqz bnez", "addiu $2, $zero, 0\naddiu $8, $zero, 1\nbeqz $8, L1\nnop\nbnez $8, L2\nnop\nL1:\naddiu $2, $zero, 5\nL2:\naddiu $2, $2, 1", I(1)),
        ("bgez bgtz blez bltz", "addiu $2, $zero, 0\naddiu $8, $zero, -1\nbgez $8, X\nnop\nbgtz $zero, X\nnop\nblez $8, A\nnop\nj X\nnop\nA:\nbltz $8, B\nnop\nX:\naddiu $2, $zero, 99\nB:\naddiu $2, $2, 7", I(7)),
        ("j jal jr and $ra", "move $20, $ra\njal F\nnop\naddiu $2, $2, 1\nj E\nnop\nF:\nmove $2, $ra\njr $ra\nsubu $2, $2, $2\nE:\nmove $ra, $20", I(1)),
        ("bal links", "move $20, $ra\nbal $ra, F\naddiu $2, $zero, 5\naddiu $2, $2, 1\nj E\nnop\nF:\njr $ra\naddiu $2, $2, 10\nE:\nmove $ra, $20", I(16)),
        ("LOAD STORE ATOMIC_FPADD", "addiu $8, $zero, 2\nlui $9, 16256\nSTORE $8, $9, 1\nATOMIC_FPADD $8, $9, 1\nLOAD $2, $8, 1", F(2.0)),
        ("global memory bounds", "addiu $8, $zero, 4\nLOAD $2, $8, 0", Fault(FaultKind::GlobalOutOfBounds { addr: 4, size: 4 })),
        ("ATOMIC_INC ATOMIC_DEC", "ATOMIC_INC $8, $zero\nATOMIC_INC $8, $zero\nATOMIC_DEC $9, $zero\nGLOBAL_READ $2, $zero\naddu $2, $2, $8", I(2)),
        ("ATOMIC_ADD returns the new value", "addiu $8, $zero, 1\naddiu $9, $zero, 5\nATOMIC_ADD $10, $8, $9\nATOMIC_ADD $2, $8, $9", I(10)),
        ("GLOBAL_STORE", "addiu $8, $zero, 3\naddiu $9, $zero, 44\nGLOBAL_STORE $8, $9\nGLOBAL_READ $2, $8", I(44)),
        // one thread: 5 -> 6 (returns 5); then 0 == threads - 1 wraps to 0 (returns 0); $2 = 5*100 + 6*10 + 0
        ("INC_RESET counts up, returns the old value and wraps at the thread count", "addiu $9, $zero, 5\nGLOBAL_STORE $zero, $9\nINC_RESET $8, $zero\nGLOBAL_READ $10, $zero\nGLOBAL_STORE $zero, $zero\nINC_RESET $11, $zero\nGLOBAL_READ $12, $zero\naddiu $13, $zero, 100\nmul $2, $8, $13\naddiu $13, $zero, 10\nmul $10, $10, $13\naddu $2, $2, $10\naddu $2, $2, $11\naddu $2, $2, $12", I(560)),
        ("BARRIER passes when zero", "BARRIER $zero\naddiu $2, $zero, 4", I(4)),
        ("SEM_ACQ SEM_REL", "SEM_ACQ $zero\nGLOBAL_READ $9, $zero\nSEM_REL $zero\nGLOBAL_READ $2, $zero\naddu $2, $2, $9", I(1)),
        ("global register bounds", "addiu $8, $zero, 8\nATOMIC_INC $2, $8", Fault(FaultKind::GlobalRegOutOfRange { index: 8, count: 8 })),
        ("CLOCK counts instructions in functional mode", "nop\nCLOCK $2", I(10)),
        ("nop NOP PROF", "nop\nNOP\nPROF 3\naddiu $2, $zero, 1", I(1)),
        ("PRINT", "addiu $8, $zero, -1\nPRINT $8\naddiu $2, $zero, 1", I(1)),
        ("PRINTF", "LOADIMM $8, FMT\nsw $8, -32($sp)\naddiu $8, $zero, -5\nsw $8, -20($sp)\naddiu $8, $sp, -32\nPRINTF $8\naddiu $2, $zero, 1\nj E\nnop\nFMT:\n.asciz \"v=%d\"\nE:", I(1)),
        ("stack overflow is caught", "addiu $sp, $sp, -8200", Fault(FaultKind::StackOverflow { sp: -8i32 as u32, limit: 0 })),
    ]
}

fn check(name: &str, body: &str, want: &Want) {
    // main: body; jr $ra; nop
    let src = with_preamble(&format!("{body}\n\tjr\t$ra\n\tnop"));
    let config = MachineConfig { max_thread_instructions: 100_000, ..Default::default() };
    let run = run_asm(&src, vec![0; 4], config);
    let regs = &run.machine.threads[0].regs;
    let (r2, r3) = (regs[abi::V0 as usize], regs[abi::V1 as usize]);
    match (want, &run.result) {
        (Fault(k), Err(f)) => assert_eq!(&f.kind, k, "{name}"),
        (Fault(k), Ok(_)) => panic!("{name}: expected fault {k:?}, run completed with $2 = {r2}"),
        (_, Err(f)) => panic!("{name}: unexpected fault {}", f.render("test.s")),
        (I(v), Ok(_)) => assert_eq!(r2 as i32, *v, "{name}"),
        (II(a, b), Ok(_)) => assert_eq!((r2 as i32, r3 as i32), (*a, *b), "{name}"),
        (F(v), Ok(_)) => {
            let got = f32::from_bits(r2);
            assert!(got.to_bits() == v.to_bits() || (got.is_nan() && v.is_nan()), "{name}: got {got}, want {v}");
        }
    }
}

#[test]
fn instruction_semantics() {
    for (name, body, want) in cases() {
        check(name, body, &want);
    }
}

#[test]
fn every_opcode_is_covered() {
    let mut used = BTreeSet::new();
    for (_, body, _) in cases() {
        let p = assemble("t.s", &with_preamble(body)).unwrap();
        used.extend(p.insts.iter().map(|i| i.op));
    }
    let missing: Vec<&str> = OPCODES.iter().filter(|i| !used.contains(&i.op)).map(|i| i.mnemonic).collect();
    assert!(missing.is_empty(), "opcodes without a semantics test: {missing:?}");
    assert!(used.contains(&Opcode::Halt));
}

#[test]
fn mov_and_inc_reset_tell_threads_apart() {
    // 2 TMs x 2 threads: MOV 1/2/3 give each thread its own ids, and INC_RESET hands out
    // 0, 1, 2, 3 in the order the threads run it, wrapping the register back to 0
    let src = with_preamble("INC_RESET $2, $zero\nMOV $3, 1\nMOV $8, 2\nMOV $9, 3\njr $ra\nnop");
    let config = MachineConfig { num_tms: 2, threads_per_tm: 2, max_thread_instructions: 100_000, ..Default::default() };
    let run = run_asm(&src, vec![0; 4], config);
    run.result.as_ref().unwrap_or_else(|f| panic!("{}", f.render("t.s")));
    let got: Vec<[u32; 4]> = run
        .machine
        .threads
        .iter()
        .map(|t| [abi::V0, abi::V1, abi::gpr(8), abi::gpr(9)].map(|r| t.regs[r as usize]))
        .collect();
    // [INC_RESET's result, thread in TM, TM, L2]
    assert_eq!(got, vec![[0, 0, 0, 0], [1, 1, 0, 0], [2, 0, 1, 0], [3, 1, 1, 0]]);
    assert_eq!(run.machine.shared.globals[0], 0, "the fourth INC_RESET wraps to 0");
}

#[test]
fn printf_prints_c_bytes_and_signed_zero_as_c_does() {
    // `%c` of 200 is the single byte 200 (not the two UTF-8 bytes of U+00C8), and `%+f` of -0.0
    // is "-0.000000" (the sign bit is the value's own), as glibc prints them; `% f` of the zero
    // slot after it is " 0.000000"
    let src = with_preamble(
        "LOADIMM $8, FMT\nsw $8, -64($sp)\naddiu $8, $zero, 200\nsw $8, -52($sp)\n\
         lui $9, 32768\nFTOD $10, $11, $9\nsw $10, -48($sp)\nsw $11, -44($sp)\n\
         addiu $8, $sp, -64\nPRINTF $8\njr $ra\nnop\nFMT:\n.asciz \"c=%c|%+f|% f\"",
    );
    let run = run_asm(&src, vec![0; 4], MachineConfig::default());
    run.result.as_ref().unwrap_or_else(|f| panic!("{}", f.render("t.s")));
    // the output is read as UTF-8 with replacement: one lone byte 200 is one U+FFFD
    assert_eq!(run.output, "<Thread: 0> c=\u{FFFD}|-0.000000| 0.000000\n");
}

#[test]
fn print_and_printf_output() {
    let src = with_preamble(
        "addiu $8, $zero, -1\nPRINT $8\nlui $9, 16448\nPRINT $9\nPRINT $TAB\n\
         LOADIMM $8, FMT\nsw $8, -64($sp)\naddiu $8, $zero, -5\nsw $8, -52($sp)\naddiu $8, $zero, 65\nsw $8, -48($sp)\n\
         FTOD $10, $11, $9\nsw $10, -40($sp)\nsw $11, -36($sp)\naddiu $8, $zero, 255\nsw $8, -32($sp)\n\
         addiu $8, $sp, -64\nPRINTF $8\njr $ra\nnop\nFMT:\n.asciz \"d=%d c=%c f=%.2f x=%04x %% done\"",
    );
    let run = run_asm(&src, vec![0; 4], MachineConfig::default());
    run.result.as_ref().unwrap_or_else(|f| panic!("{}", f.render("t.s")));
    assert_eq!(
        run.output,
        "<Thread: 0> Register 15 (\"$8\") has value -1, 4294967295, -nan\n\
         <Thread: 0> Register 16 (\"$9\") has value 1077936128, 1077936128, 3.000000\n\
         \n\
         <Thread: 0> d=-5 c=A f=3.00 x=00ff % done\n"
    );
}

/// `ATOMIC_FPADD` of two NaNs gives the same bits in both models: the first operand's (the
/// memory word's), quieted, as exec::fp_add pins it; the cycle-level model applies the add in
/// its phase B and must not let the host's operand order choose the NaN.
#[test]
fn atomic_fp_add_of_two_nans_agrees_between_the_models() {
    let body = "addiu $8, $zero, 2\nLOADIMM $9, 2143289345\nLOADIMM $10, 2143289346\nSTORE $8, $9, 1\nATOMIC_FPADD $8, $10, 1\nLOAD $2, $8, 1";
    let src = with_preamble(&format!("{body}\n\tjr\t$ra\n\tnop"));
    let config = MachineConfig { max_thread_instructions: 100_000, ..Default::default() };
    let functional = run_asm(&src, vec![0; 4], config.clone());
    functional.result.as_ref().unwrap_or_else(|f| panic!("{}", f.render("test.s")));
    let (timed, r, _) = traxsim::testing::run_timed(&src, vec![0; 4], config, None, false);
    r.unwrap_or_else(|f| panic!("{}", f.render("test.s")));
    let word = |m: &traxsim::machine::Machine| m.shared.gmem[3];
    assert_eq!(word(&functional.machine), 0x7fc0_0001, "the memory word's NaN");
    assert_eq!(word(&timed), word(&functional.machine));
}
