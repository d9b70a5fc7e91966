//! The workspace's layering rules, checked on the manifests: the scene side (trax-scene) and
//! the accuracy toolkit (trax-accuracy) are crates below traxsim, so neither can call the
//! machine or the run of a kernel (`src/run.rs`), which calls them; the toolkit reads memory
//! images and the scene side depends on neither. A dependency in the wrong direction would
//! also be a cycle that cargo refuses, except as a dev-dependency (a test of the toolkit
//! running traxsim): that is what this checks too.

use std::path::PathBuf;

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every crate named in any dependency table (`[dependencies]`, `[dev-dependencies]`,
/// `[build-dependencies]`, target-specific ones) of `crate_dir/Cargo.toml`.
fn dependencies(crate_dir: &str) -> Vec<String> {
    let path = workspace().join(crate_dir).join("Cargo.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut in_deps = false;
    let mut out = vec![];
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line.trim_matches(|c| c == '[' || c == ']').ends_with("dependencies");
            // `[dependencies.foo]` tables name one crate each
            if let Some((_, name)) = line.trim_matches(|c| c == '[' || c == ']').split_once("dependencies.") {
                out.push(name.to_string());
                in_deps = false;
            }
        } else if in_deps && !line.is_empty() && !line.starts_with('#') {
            let name = line.split(['=', '.', ' ']).next().unwrap().trim_matches('"');
            out.push(name.to_string());
        }
    }
    out
}

#[test]
fn the_manifest_reader_sees_dependencies() {
    let sim = dependencies("simulator");
    for d in ["trax-isa", "trax-scene", "trax-accuracy", "clap", "image"] {
        assert!(sim.contains(&d.to_string()), "{d} not found in {sim:?}");
    }
}

#[test]
fn the_scene_side_depends_on_neither_the_simulator_nor_the_toolkit() {
    let deps = dependencies("scene");
    assert!(deps.contains(&"tobj".to_string()), "{deps:?}");
    for bad in ["traxsim", "trax-accuracy", "traxcc"] {
        assert!(!deps.contains(&bad.to_string()), "trax-scene must not depend on {bad}: {deps:?}");
    }
}

#[test]
fn the_accuracy_toolkit_does_not_depend_on_the_simulator() {
    let deps = dependencies("accuracy");
    assert!(deps.contains(&"trax-scene".to_string()), "{deps:?}");
    for bad in ["traxsim", "traxcc"] {
        assert!(!deps.contains(&bad.to_string()), "trax-accuracy must not depend on {bad} (the toolkit must not run kernels): {deps:?}");
    }
}
