//! Generates the parser from `src/syntax/grammar.lalrpop` into `$OUT_DIR`, and the table of
//! runtime headers (`runtime/**/*.h`) embedded in traxcc (`pp/embedded.rs`), so an installed
//! traxcc finds `trax.h` without the source tree.
use std::path::Path;

fn headers(dir: &Path, prefix: &str, out: &mut Vec<(String, String)>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            headers(&p, &format!("{prefix}{name}/"), out);
        } else if name.ends_with(".h") {
            out.push((format!("{prefix}{name}"), p.canonicalize().unwrap().display().to_string()));
        }
    }
}

fn main() {
    lalrpop::Configuration::new()
        .use_cargo_dir_conventions()
        .emit_rerun_directives(true)
        .process()
        .expect("lalrpop failed to generate the parser");

    let runtime = Path::new(env!("CARGO_MANIFEST_DIR")).join("../runtime");
    let mut found = vec![];
    headers(&runtime, "", &mut found);
    let mut table = String::from("/// (name relative to runtime/, contents) of every runtime header.\npub const HEADERS: &[(&str, &str)] = &[\n");
    for (name, path) in &found {
        table.push_str(&format!("    ({name:?}, include_str!({path:?})),\n"));
    }
    table.push_str("];\n");
    let out = Path::new(&std::env::var("OUT_DIR").unwrap()).join("runtime_headers.rs");
    std::fs::write(out, table).unwrap();
    println!("cargo:rerun-if-changed={}", runtime.display());
    println!("cargo:rerun-if-changed={}", runtime.join("host").display());
}
