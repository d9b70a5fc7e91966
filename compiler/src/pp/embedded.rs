//! The runtime headers (`runtime/*.h`, `runtime/host/*.h`) built into traxcc: the last place
//! `#include` looks, after `-I` and the runtime directory, so a traxcc installed with
//! `cargo install` (or copied anywhere) compiles kernels that include `trax.h` with no source
//! tree. Files found on disk win: an edited runtime/ is used as it is.

include!(concat!(env!("OUT_DIR"), "/runtime_headers.rs"));

/// How an embedded header is named in diagnostics and `.file` lines.
pub const PREFIX: &str = "<traxcc runtime>";

/// The embedded header `name` (`trax.h`, `host/trax_printf.h`), if there is one.
pub fn header(name: &str) -> Option<&'static str> {
    HEADERS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_runtime_header_is_embedded_as_on_disk() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../runtime");
        let mut on_disk = 0;
        for sub in ["", "host/"] {
            for e in std::fs::read_dir(dir.join(sub)).unwrap() {
                let p = e.unwrap().path();
                if p.extension().is_some_and(|x| x == "h") {
                    let name = format!("{sub}{}", p.file_name().unwrap().to_string_lossy());
                    assert_eq!(header(&name), Some(std::fs::read_to_string(&p).unwrap().as_str()), "{name}");
                    on_disk += 1;
                }
            }
        }
        assert_eq!(on_disk, HEADERS.len());
        assert!(header("trax.h").is_some() && header("nope.h").is_none());
    }
}
