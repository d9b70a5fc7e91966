//! docs/traxcc.md contains `traxcc --help` as the binary prints it. `BLESS=1` rewrites it.

const BEGIN: &str = "<!-- BEGIN GENERATED HELP (cargo test -p traxcc --test help; BLESS=1 to update) -->\n";
const END: &str = "<!-- END GENERATED HELP -->\n";

#[test]
fn help_in_docs_is_current() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_traxcc")).arg("--help").output().unwrap();
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/traxcc.md");
    let doc = std::fs::read_to_string(path).unwrap();
    let (Some(b), Some(e)) = (doc.find(BEGIN), doc.find(END)) else { panic!("docs/traxcc.md lacks the markers") };
    let want = format!("{}{BEGIN}```text\n{help}```\n{}", &doc[..b], &doc[e..]);
    if doc != want {
        if std::env::var_os("BLESS").is_some() {
            std::fs::write(path, want).unwrap();
        } else {
            panic!("docs/traxcc.md is stale: run `BLESS=1 cargo test -p traxcc --test help`");
        }
    }
}
