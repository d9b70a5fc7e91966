//! Command-line mistakes and bad inputs, by golden files: each `tests/golden/cli/NAME.args`
//! holds one command line (arguments separated by blanks, run in the crate's directory) and
//! `NAME.stderr` the exit code and everything traxsim wrote to standard error (the crate's
//! directory written `<crate>`).
//! `BLESS=1 cargo test -p traxsim --test cli_golden` rewrites the `.stderr` files.

use std::path::Path;

fn bless() -> bool {
    std::env::var_os("BLESS").is_some()
}

#[test]
fn command_line_goldens() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/cli");
    let mut cases: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "args")).collect();
    cases.sort();
    assert!(cases.len() >= 10, "the goldens are missing");
    let mut failures = vec![];
    for case in cases {
        let line = std::fs::read_to_string(&case).unwrap();
        let args: Vec<&str> = line.split_whitespace().collect();
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_traxsim"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        // absolute paths name the checkout, wherever it is
        let stderr = String::from_utf8_lossy(&o.stderr).replace(env!("CARGO_MANIFEST_DIR"), "<crate>");
        let got = format!("exit code: {}\n\n{stderr}", o.status.code().map(|c| c.to_string()).unwrap_or("signal".into()));
        let want_path = case.with_extension("stderr");
        let want = std::fs::read_to_string(&want_path).unwrap_or_default();
        if got != want {
            if bless() {
                std::fs::write(&want_path, &got).unwrap();
            } else {
                failures.push(format!("{}: `traxsim {}`\n--- expected\n{want}--- got\n{got}", case.display(), line.trim()));
            }
        }
    }
    assert!(failures.is_empty(), "{}\n(BLESS=1 to accept)", failures.join("\n"));
}
