//! `--layout simtrax` gives kernels simtrax's whole memory (its MEMORY size, 2^29 words by
//! default), allocated only where touched; the compact layout's memory ends with the image.

use std::process::Command;

/// Every thread loads and stores far beyond the image (word 2^22 + its index), as simtrax's
/// memory benchmark reads past the scene.
const FAR: &str = "\tREG\t$HI\n\tREG\t$LO\n\tREG\t$zero\n\tREG\t$at\n\tREG\t$2\n\tREG\t$3\n\tREG\t$4\n\tREG\t$sp\n\tREG\t$ra\n\
.TRaX_START_PREAMBLE:\n\txor_m\t$zero, $zero, $zero\n.start:\n\
\tlui\t$4, 64\n\taddu\t$4, $4, $TID\n\tLOAD\t$2, $4, 0\n\taddiu\t$2, $2, 7\n\tSTORE\t$4, $2, 0\n\tLOAD\t$3, $4, 0\n\tHALT\n.TRaX_INIT:\n";

fn run(args: &[&str], name: &str) -> (std::process::Output, traxsim::testing::Scratch) {
    let d = traxsim::testing::Scratch::new(&format!("space-{name}"));
    std::fs::write(d.join("far.s"), FAR).unwrap();
    let small = traxsim::config::DEFAULT_CONFIG.replace("MEMORY 100 536870912", "MEMORY 100 1048576");
    std::fs::write(d.join("small.config"), small).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).arg("far.s").args(args).current_dir(&d).output().unwrap();
    (o, d)
}

#[test]
fn simtrax_layout_addresses_simtraxs_whole_memory() {
    let args = ["--no-scene", "--no-png", "--layout", "simtrax", "--num-thread-procs", "4", "--stats-json", "s.json", "--dump-memory", "m.bin"];
    let (o, d) = run(&args, "simtrax");
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}{}", out, String::from_utf8_lossy(&o.stderr));
    assert!(out.contains("address space: 536870912 words (2048.0 MiB), allocated where the kernel touches it"), "{out}");
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(d.join("s.json")).unwrap()).unwrap();
    // 2 GiB of address space, a few pages resident
    let rss = j["host"]["peak_rss_kib"].as_u64();
    if let Some(kib) = rss {
        assert!(kib < 256 * 1024, "peak memory {kib} KiB: the address space was not allocated lazily");
    }
    // the stores landed at 2^22 + thread; the dump ends with the last non-zero word
    let bytes = std::fs::read(d.join("m.bin")).unwrap();
    let far = 1usize << 22;
    assert_eq!(bytes.len(), 4 * (far + 4));
    for t in 0..4 {
        assert_eq!(u32::from_le_bytes(bytes[4 * (far + t)..4 * (far + t) + 4].try_into().unwrap()), 7);
    }
    // header word 15 holds the last valid address
    let (o, d) = run(&["--no-scene", "--layout", "simtrax", "--write-mem-file", "--mem-file", "img.mem"], "header");
    assert!(o.status.success());
    let img = std::fs::read(d.join("img.mem")).unwrap();
    assert!(img.len() < 1 << 20, "--write-mem-file writes the image, not the address space");
    assert_eq!(u32::from_le_bytes(img[60..64].try_into().unwrap()), (1 << 29) - 1);
    // a config's MEMORY line sets the size: 2^20 words, so the kernel's load faults
    let (o, _) = run(&["--no-scene", "--no-png", "--layout", "simtrax", "--config-file", "small.config"], "small");
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("outside"));
}

#[test]
fn compact_layout_memory_ends_with_the_image() {
    let (o, _) = run(&["--no-scene", "--no-png"], "compact");
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("outside"), "{err}");
}

#[test]
fn a_chip_too_big_for_the_host_is_refused_up_front() {
    // 2 x 10^9 threads: about 62 TiB of local stores, more than any machine has
    let start = std::time::Instant::now();
    let (o, _) = run(&["--no-scene", "--no-png", "--num-TMs", "100000", "--num-thread-procs", "20000"], "huge");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.starts_with("error: a chip of 100000 TM(s) x 20000 thread(s) x 1 L2(s) needs about "), "{err}");
    assert!(err.contains("GiB of host memory") && err.contains("available"), "{err}");
    assert!(start.elapsed().as_secs() < 30, "refused before allocating");
}
