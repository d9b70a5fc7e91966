//! docs/isa.md contains the instruction table generated from the code. `BLESS=1 cargo test`
//! rewrites it.

const BEGIN: &str = "<!-- BEGIN GENERATED INSTRUCTION TABLE (cargo test -p trax-isa --test docs; BLESS=1 to update) -->\n";
const END: &str = "<!-- END GENERATED INSTRUCTION TABLE -->\n";

#[test]
fn isa_doc_table_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/isa.md");
    let doc = std::fs::read_to_string(path).expect("docs/isa.md exists");
    let (Some(b), Some(e)) = (doc.find(BEGIN), doc.find(END)) else { panic!("docs/isa.md lacks the generated-table markers") };
    let want = format!("{}{BEGIN}{}{}", &doc[..b], trax_isa::doc::instruction_table(), &doc[e..]);
    if doc != want {
        if std::env::var_os("BLESS").is_some() {
            std::fs::write(path, want).unwrap();
        } else {
            panic!("docs/isa.md's instruction table is stale: run `BLESS=1 cargo test -p trax-isa --test docs`");
        }
    }
}
