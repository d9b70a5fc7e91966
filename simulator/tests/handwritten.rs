//! The hand-written kernels in kernels/handwritten assemble cleanly.

#[test]
fn handwritten_kernels_assemble_without_warnings() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../kernels/handwritten");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "s") {
            let text = std::fs::read_to_string(&p).unwrap();
            let prog = trax_isa::assemble(&p.display().to_string(), &text).unwrap_or_else(|e| panic!("{e}"));
            assert!(prog.warnings.is_empty(), "{}: {:?}", p.display(), prog.warnings);
            n += 1;
        }
    }
    assert!(n >= 2);
}
