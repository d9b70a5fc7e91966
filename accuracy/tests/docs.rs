//! docs/ACCURACY.md holds the measured failure tables that `trax_accuracy::measure`
//! generates. `BLESS=1` rewrites them.

const BEGIN: &str = "<!-- BEGIN MEASURED TABLES (cargo test -p trax-accuracy --test docs; BLESS=1 to update) -->\n";
const END: &str = "<!-- END MEASURED TABLES -->\n";

#[test]
fn accuracy_tables_in_docs_are_current() {
    let tables = trax_accuracy::measure::full_markdown();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/ACCURACY.md");
    let doc = std::fs::read_to_string(path).unwrap();
    let (Some(b), Some(e)) = (doc.find(BEGIN), doc.find(END)) else { panic!("docs/ACCURACY.md lacks the markers") };
    let want = format!("{}{BEGIN}\n{tables}\n{}", &doc[..b], &doc[e..]);
    if doc != want {
        if std::env::var_os("BLESS").is_some() {
            std::fs::write(path, want).unwrap();
        } else {
            panic!("docs/ACCURACY.md is stale: run `BLESS=1 cargo test -p trax-accuracy --test docs`");
        }
    }
}
