//! Every option simtrax parses is accepted (simtrax-options.md: 68 names, their value counts),
//! a repeated option's last value wins, a bare `--profile` is simtrax's flag, and simtrax's
//! sample-script command line runs verbatim.

use std::path::Path;
use std::process::{Command, Output};

/// (option, values) for every option simtrax's main.cc parses, with values this test makes
/// files for. The value counts are simtrax's.
const OPTIONS: &[(&str, &[&str])] = &[
    ("--atominc-report", &["0"]),
    ("--background", &["1", "1", "1"]),
    ("--cache-snoop", &[]),
    ("--config-file", &["default.config"]),
    ("--custom-mem-loader", &["0"]),
    ("--dcacheparams", &["d.txt"]),
    ("--debug", &[]),
    ("--disable-usimm", &[]),
    ("--epsilon", &["0.0001"]),
    ("--far-value", &["1000000"]),
    ("--first-keyframe", &["CornellBox.obj"]),
    ("--height", &["16"]),
    ("--icacheparams", &["i.txt"]),
    ("--ignore-dcache-area", &[]),
    ("--incremental-output", &["0"]),
    ("--issue-verbosity", &["0"]),
    ("--l1-off", &[]),
    ("--l1-read-copy", &[]),
    ("--l2-off", &[]),
    ("--light-file", &["cornell.light"]),
    ("--load-assembly", &["rt-llvm.s"]),
    ("--load-mem-file", &[]),
    ("--mem-file", &["memory.mem"]),
    ("--memory-trace", &[]),
    ("--model", &["CornellBox.obj"]),
    ("--no-cpi", &[]),
    ("--no-png", &[]),
    ("--no-scene", &[]),
    ("--num-TMs", &["2"]),
    ("--num-cores", &["2"]),
    ("--num-frames", &["1"]),
    ("--num-globals", &["8"]),
    ("--num-icache-banks", &["2"]),
    ("--num-icaches", &["2"]),
    ("--num-l2s", &["1"]),
    ("--num-regs", &["128"]),
    ("--num-samples", &["1"]),
    ("--num-thread-procs", &["4"]),
    ("--output-prefix", &["out"]),
    ("--pack-split-axis", &[]),
    ("--pack-stream-boundaries", &[]),
    ("--print-instructions", &[]),
    ("--print-symbols", &[]),
    ("--proc-register-trace", &["0"]),
    ("--profile", &[]),
    ("--ray-depth", &["1"]),
    ("--rebuild-every", &["0"]),
    ("--scheduling", &["simple"]),
    ("--serial-execution", &[]),
    ("--simd-width", &["1"]),
    ("--simulation-threads", &["1"]),
    ("--stop-cycle", &["100000000"]),
    ("--store-parent-pointers", &[]),
    ("--subtree-size", &["0"]),
    ("--threads-per-proc", &["4"]),
    ("--tile-height", &["16"]),
    ("--tile-width", &["16"]),
    ("--triangles-store-edges", &[]),
    ("--use-png-ext", &[]),
    ("--usegrid", &["0"]),
    ("--usimm-config", &["gddr5_8ch.cfg"]),
    ("--verbose", &[]),
    ("--vi-file", &["1Gb_x16_amd2GHz.vi"]),
    ("--view-file", &["cornell.view"]),
    ("--wait-usimm", &[]),
    ("--width", &["16"]),
    ("--with-per-cycle", &[]),
    ("--write-dot", &["2"]),
];

/// A kernel in 8 registers: thread g = 32 CID + TID sets pixel g's red channel to 1.
const SMALL: &str = "\tREG\t$HI\n\tREG\t$LO\n\tREG\t$zero\n\tREG\t$at\n\tREG\t$4\n\tREG\t$5\n\tREG\t$6\n\tREG\t$7\n\
.TRaX_START_PREAMBLE:\n\txor_m\t$zero, $zero, $zero\n.start:\n\
\tsll\t$5, $CID, 5\n\taddu\t$5, $5, $TID\n\tsll\t$6, $5, 1\n\taddu\t$6, $6, $5\n\taddiu\t$4, $6, 42\n\
\tlui\t$7, 16256\n\tSTORE\t$4, $7, 0\n\tHALT\n.TRaX_INIT:\n";

const OBJ: &str = "mtllib ./CornellBox.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl white\nf 1 2 3 4\n# end\n";
const MTL: &str = "newmtl white\nKd 0.8 0.8 0.8\n";

fn scratch(name: &str) -> traxsim::testing::Scratch {
    let d = traxsim::testing::Scratch::new(&format!("opts-{name}"));
    let gradient = std::fs::read_to_string(format!("{}/../kernels/handwritten/gradient.s", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for (f, text) in [
        ("CornellBox.obj", OBJ),
        ("CornellBox.mtl", MTL),
        ("cornell.view", "0 -3 1  0 1 -0.3  0 0 1  0  -1 1 -1 1  2\n"),
        ("cornell.light", "0 -2 3\n"),
        ("default.config", traxsim::config::DEFAULT_CONFIG),
        ("d.txt", "32768 4 64 0.391508 0.165190\n524288 8 64 4.575878 0.559878\n"),
        ("i.txt", "4096 2 4 0.110345 0.013451\n"),
        ("gddr5_8ch.cfg", "NUM_CHANNELS 16\n"),
        ("1Gb_x16_amd2GHz.vi", "VDD 1.5\n"),
        ("rt-llvm.s", &gradient),
    ] {
        std::fs::write(d.join(f), text).unwrap();
    }
    d
}

fn traxsim(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(dir).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn every_simtrax_option_is_accepted() {
    assert_eq!(OPTIONS.len(), 68, "simtrax-options.md lists 68 options");
    let d = scratch("all");
    // a memory file for --load-mem-file
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--width", "16", "--height", "16", "--write-mem-file", "--mem-file", "memory.mem"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (opt, values) in OPTIONS {
        let mut args = vec!["--load-assembly", "rt-llvm.s", "--width", "8", "--height", "8", "--num-thread-procs", "2"];
        if !["--output-prefix", "--use-png-ext"].contains(opt) {
            args.push("--no-png");
        }
        if ["--model", "--view-file", "--light-file", "--first-keyframe", "--write-dot"].contains(opt) {
            args.extend(["--model", "CornellBox.obj"]);
        } else {
            args.push("--no-scene");
        }
        args.push(opt);
        args.extend_from_slice(values);
        let o = traxsim(&d, &args);
        let err = stderr(&o);
        assert!(o.status.success(), "{opt}: {err}");
        // anything on stderr is a one-line warning saying why the option has no effect
        for line in err.lines() {
            assert!(line.starts_with("warning: "), "{opt}: {line}");
        }
    }
}

#[test]
fn options_without_effect_say_why_in_one_line() {
    let d = scratch("warn");
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--no-png", "--threads-per-proc", "4", "--l1-off", "--triangles-store-edges", "--usegrid", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 4, "{err}");
    assert!(lines[0].starts_with("warning: --threads-per-proc has no effect: traxsim models one thread context"), "{err}");
    assert!(err.contains("warning: --l1-off has no effect:"), "{err}");
    // simtrax's defaults are silent (its sample script passes them)
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--no-png", "--threads-per-proc", "1", "--simd-width", "1", "--scheduling", "simple"]);
    assert!(o.status.success() && stderr(&o).is_empty(), "{}", stderr(&o));
}

#[test]
fn a_repeated_option_takes_the_last_value() {
    let d = scratch("repeat");
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--width", "4", "--height", "4", "--width", "8", "--num-cores", "1", "--num-TMs", "2", "--stats-json", "s.json", "-o", "g.png"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(d.join("s.json")).unwrap()).unwrap();
    assert_eq!(j["tms_per_l2"], 2);
    let png = std::fs::read(d.join("g.png")).unwrap();
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 8, "the image is 8 wide");
    let o = traxsim(&d, &["rt-llvm.s", "--model", "CornellBox.obj", "--background", "0", "0", "0", "--background", "1", "0.5", "0", "--write-mem-file", "--mem-file", "m.mem"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = std::fs::read(d.join("m.mem")).unwrap();
    let word = |i: usize| u32::from_le_bytes(m[4 * i..4 * i + 4].try_into().unwrap());
    let bg = word(11) as usize;
    assert_eq!([0, 1, 2].map(|k| f32::from_bits(word(bg + k))), [1.0, 0.5, 0.0], "the last --background wins");
}

#[test]
fn bare_profile_prints_the_profile_and_a_file_gets_it() {
    let d = scratch("profile");
    let o = traxsim(&d, &["--load-assembly", "rt-llvm.s", "--no-scene", "--no-png", "--profile", "--width", "4", "--height", "4"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let report_at = out.find("cycles:").unwrap();
    let prof_at = out.find("# traxsim profile").unwrap();
    assert!(prof_at > report_at, "the profile follows the report: {out}");
    // `--profile KERNEL.s`: the kernel, profiled (simtrax's flag, then the kernel)
    let o = traxsim(&d, &["--no-scene", "--no-png", "--width", "4", "--height", "4", "--profile", "rt-llvm.s"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("cycles:"));
    let gradient = std::fs::read_to_string(format!("{}/../kernels/handwritten/gradient.s", env!("CARGO_MANIFEST_DIR"))).unwrap();
    assert_eq!(std::fs::read_to_string(d.join("rt-llvm.s")).unwrap(), gradient, "the kernel is not overwritten");
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--no-png", "--width", "4", "--height", "4", "--profile", "p.txt"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read_to_string(d.join("p.txt")).unwrap().len() > 100);
}

#[test]
fn print_instructions_and_load_mem_file() {
    let d = scratch("mem");
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--no-png", "--print-instructions", "--width", "4", "--height", "4"]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("Instruction listing:\n0\t"), "{out}");
    // a memory file written with one size is loaded and rendered at that size
    let o = traxsim(&d, &["rt-llvm.s", "--no-scene", "--width", "12", "--height", "6", "--write-mem-file", "--mem-file", "m.mem"]);
    assert!(o.status.success());
    let o = traxsim(&d, &["rt-llvm.s", "--load-mem-file", "--mem-file", "m.mem", "-o", "g.png"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("loaded from m.mem (12x6 pixels"));
    let png = std::fs::read(d.join("g.png")).unwrap();
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 12);
    std::fs::write(d.join("bad.mem"), [1u8, 2, 3]).unwrap();
    let o = traxsim(&d, &["rt-llvm.s", "--load-mem-file", "--mem-file", "bad.mem"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not a memory image"), "{}", stderr(&o));
}

#[test]
fn simtraxs_sample_script_runs_verbatim() {
    // samples/scripts/single_run.sh, with traxsim for simtrax; the files are made here
    // (rt-llvm.s: each of the 128 threads writes one red pixel, in 8 registers)
    let d = scratch("script");
    std::fs::write(d.join("rt-llvm.s"), SMALL).unwrap();
    let line = "--num-regs 36 --num-thread-procs 32 --threads-per-proc 1 --num-cores 4 --simd-width 1 \
                --width 64 --height 64 --output-prefix out --simulation-threads 2 --config-file default.config \
                --num-icaches 4 --num-icache-banks 16 --num-l2s 1 \
                --view-file cornell.view --model CornellBox.obj --light-file cornell.light --load-assembly rt-llvm.s";
    let args: Vec<&str> = line.split_whitespace().collect();
    let o = traxsim(&d, &args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "no warning for simtrax's own script: {}", stderr(&o));
    let ppm = std::fs::read(d.join("out.ppm")).unwrap();
    let header = b"P6\n64 64\n255\n";
    assert!(ppm.starts_with(header));
    // framebuffer pixel k (row 0 = the file's bottom row) is red for the 128 threads
    let red = ppm[header.len()..].chunks(3).filter(|p| p == &[255, 0, 0]).count();
    assert_eq!(red, 128);
}
