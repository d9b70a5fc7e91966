//! The back end's layering, checked on the source (docs/ARCHITECTURE.md, "Compiler back
//! half"): the modules of `src/backend/` import one another without a cycle, no pass imports
//! another pass (what passes share lives in the IR modules and the analyses), and the back end
//! takes nothing from `opt/` (it compiles a `lower::Module`, whatever optimised it).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn backend() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src/backend")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The back-end module a file belongs to (`isel/` is one module), and whether `super::` in it
/// names the back end (and not its own parent module).
fn module_of(path: &Path) -> (String, bool) {
    let rel = path.strip_prefix(backend()).unwrap();
    let parts: Vec<String> = rel.iter().map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    match parts.as_slice() {
        [file] => (file.clone(), true),
        [dir, file] => (dir.clone(), file == "mod"),
        _ => panic!("{}: nested too deep for this test", path.display()),
    }
}

/// The identifiers right after `prefix` in `line` (`prefix::a`, or each item of
/// `prefix::{a::x, b}`).
fn names_after(line: &str, prefix: &str) -> Vec<String> {
    let ident = |s: &str| s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>();
    let mut out = vec![];
    let mut rest = line;
    while let Some(k) = rest.find(prefix) {
        let after = &rest[k + prefix.len()..];
        if let Some(group) = after.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            out.extend(group.split(',').map(|item| ident(item.trim())));
        } else {
            out.push(ident(after));
        }
        rest = after;
    }
    out
}

/// Module -> the back-end modules its code (not its tests) names, from `super::X` and
/// `crate::backend::X` paths.
fn imports(files: &[PathBuf], modules: &BTreeSet<String>) -> BTreeMap<String, BTreeSet<String>> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = modules.iter().map(|m| (m.clone(), BTreeSet::new())).collect();
    for f in files {
        let (module, super_is_backend) = module_of(f);
        let text = std::fs::read_to_string(f).unwrap();
        // Test modules (at the end of a file) may use anything.
        for line in text.lines().map(str::trim).take_while(|l| *l != "#[cfg(test)]").filter(|l| !l.starts_with("//")) {
            let mut named = names_after(line, "crate::backend::");
            if super_is_backend {
                named.extend(names_after(line, "super::"));
            }
            for n in named {
                if modules.contains(&n) && n != module {
                    graph.get_mut(&module).unwrap().insert(n);
                }
            }
        }
    }
    graph
}

/// A cycle of `graph` as a path `a -> b -> ... -> a`, if there is one.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(n: &str, graph: &BTreeMap<String, BTreeSet<String>>, state: &mut BTreeMap<String, u8>, path: &mut Vec<String>) -> Option<Vec<String>> {
        match state.get(n) {
            Some(2) => return None,
            Some(1) => {
                let at = path.iter().position(|p| p == n).unwrap();
                let mut cycle = path[at..].to_vec();
                cycle.push(n.to_string());
                return Some(cycle);
            }
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        for m in graph.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, graph, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    graph.keys().find_map(|n| visit(n, graph, &mut state, &mut vec![]))
}

fn backend_graph() -> (Vec<PathBuf>, BTreeMap<String, BTreeSet<String>>) {
    let mut files = vec![];
    rust_files(&backend(), &mut files);
    files.sort();
    let modules: BTreeSet<String> = files.iter().map(|f| module_of(f).0).filter(|m| m != "mod").collect();
    let graph = imports(&files, &modules);
    (files, graph)
}

#[test]
fn the_cycle_finder_finds_cycles() {
    let g = |edges: &[(&str, &str)]| {
        let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in edges {
            g.entry(a.to_string()).or_default().insert(b.to_string());
            g.entry(b.to_string()).or_default();
        }
        g
    };
    assert_eq!(find_cycle(&g(&[("a", "b"), ("b", "c"), ("a", "c")])), None);
    assert_eq!(find_cycle(&g(&[("a", "b"), ("b", "c"), ("c", "a")])), Some(vec!["a".into(), "b".into(), "c".into(), "a".into()]));
    assert_eq!(names_after("use super::{deps::bits, pcode::{PFunc}};", "super::"), vec!["deps", "pcode"]);
    assert_eq!(names_after("x = super::regs::name(super::regs::trax_reg(p))", "super::"), vec!["regs", "regs"]);
}

#[test]
fn back_end_modules_import_one_another_without_a_cycle() {
    let (files, graph) = backend_graph();
    assert!(files.len() >= 20 && graph.contains_key("pcode") && graph["delay"].contains("pcode"), "the scan sees the back end: {graph:?}");
    if let Some(c) = find_cycle(&graph) {
        panic!("import cycle in compiler/src/backend/: {}\n{graph:#?}", c.join(" -> "));
    }
}

#[test]
fn no_back_end_pass_imports_another() {
    let (_, graph) = backend_graph();
    // Each pass of the pipeline is the module of its name.
    let passes: BTreeSet<&str> = traxcc::backend::PASSES.iter().map(|p| p.name).collect();
    for p in &passes {
        assert!(graph.contains_key(*p), "pass `{p}` has no module `src/backend/{p}.rs`");
    }
    for p in &passes {
        let into: Vec<&String> = graph[*p].iter().filter(|m| passes.contains(m.as_str())).collect();
        assert!(into.is_empty(), "pass module `{p}` imports pass modules {into:?}: move what they share into the IR or an analysis module");
    }
}

#[test]
fn the_back_end_takes_nothing_from_opt() {
    let (files, _) = backend_graph();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            assert!(!line.contains("crate::opt"), "{}:{}: the back end compiles a lower::Module and must not reach into opt/: {line}", f.display(), n + 1);
        }
    }
}
