//! `--stats-json` describes itself: schema version, traxsim version, and `inputs` (command
//! line, every input file's SHA-256, image and chip shape, config text, modelling flags); the
//! committed JSON Schema (docs/stats-json.schema.json) is the one the types generate, and the
//! documents traxsim writes validate against it. `BLESS=1` rewrites the schema file.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn schema_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/stats-json.schema.json")
}

fn raycast() -> String {
    format!("{}/../kernels/handwritten/raycast.s", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("traxsim-stats-json-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn traxsim(dir: &Path, args: &[&str]) -> (String, String, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(dir).output().unwrap();
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned(), o.status.code())
}

fn sha256(path: &Path) -> String {
    traxsim::inputs::sha256_hex(&std::fs::read(path).unwrap())
}

#[test]
fn committed_schema_is_the_one_the_types_generate() {
    let generated = traxsim::report::Report::json_schema();
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(schema_path(), &generated).unwrap();
    }
    let committed = std::fs::read_to_string(schema_path()).unwrap_or_default();
    assert!(committed == generated, "docs/stats-json.schema.json is not what the report's types generate (BLESS=1 cargo test -p traxsim --test stats_json to update)");
    // and `traxsim --stats-schema` prints it
    let (out, err, code) = traxsim(&std::env::temp_dir(), &["--stats-schema"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(out, generated);
}

/// A small validator for the JSON Schema keywords schemars emits. Strict: a keyword it does
/// not know fails (so the check cannot silently pass), and an object may only have the
/// properties its schema declares (unless it gives `additionalProperties`).
fn validate(root: &Value, schema: &Value, v: &Value, at: &str, errors: &mut Vec<String>) {
    let s = schema.as_object().unwrap_or_else(|| panic!("schema at {at} is not an object"));
    for k in s.keys() {
        let known = [
            "$schema", "$defs", "$ref", "title", "description", "type", "format", "properties", "required",
            "additionalProperties", "items", "minItems", "maxItems", "minimum", "maximum", "anyOf", "oneOf", "enum", "const",
        ];
        assert!(known.contains(&k.as_str()), "schema keyword `{k}` at {at} unknown to the test's validator");
    }
    if let Some(r) = s.get("$ref").and_then(Value::as_str) {
        let name = r.strip_prefix("#/$defs/").unwrap_or_else(|| panic!("unsupported $ref {r}"));
        validate(root, &root["$defs"][name], v, at, errors);
    }
    if let Some(alts) = s.get("anyOf").or_else(|| s.get("oneOf")).and_then(Value::as_array) {
        let matching = alts
            .iter()
            .filter(|alt| {
                let mut e = vec![];
                validate(root, alt, v, at, &mut e);
                e.is_empty()
            })
            .count();
        let one_of = s.contains_key("oneOf");
        if matching == 0 || (one_of && matching > 1) {
            errors.push(format!("{at}: {matching} of the alternatives match {v}"));
        }
    }
    if let Some(t) = s.get("type") {
        let types: Vec<&str> = match t {
            Value::String(t) => vec![t.as_str()],
            Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
            _ => panic!("bad type at {at}"),
        };
        let ok = types.iter().any(|t| match *t {
            "null" => v.is_null(),
            "boolean" => v.is_boolean(),
            "integer" => v.is_i64() || v.is_u64(),
            "number" => v.is_number(),
            "string" => v.is_string(),
            "array" => v.is_array(),
            "object" => v.is_object(),
            other => panic!("type {other} at {at}"),
        });
        if !ok {
            errors.push(format!("{at}: {v} is not of type {t}"));
            return;
        }
    }
    if let (Some(min), Some(x)) = (s.get("minimum").and_then(Value::as_f64), v.as_f64())
        && x < min
    {
        errors.push(format!("{at}: {x} < minimum {min}"));
    }
    if let Some(e) = s.get("enum").and_then(Value::as_array)
        && !e.contains(v)
    {
        errors.push(format!("{at}: {v} not in {e:?}"));
    }
    if let Some(c) = s.get("const")
        && c != v
    {
        errors.push(format!("{at}: {v} is not {c}"));
    }
    if let Some(a) = v.as_array() {
        if let Some(n) = s.get("minItems").and_then(Value::as_u64)
            && (a.len() as u64) < n
        {
            errors.push(format!("{at}: fewer than {n} items"));
        }
        if let Some(n) = s.get("maxItems").and_then(Value::as_u64)
            && (a.len() as u64) > n
        {
            errors.push(format!("{at}: more than {n} items"));
        }
        if let Some(items) = s.get("items") {
            for (i, x) in a.iter().enumerate() {
                validate(root, items, x, &format!("{at}[{i}]"), errors);
            }
        }
    }
    if let Some(o) = v.as_object() {
        let props = s.get("properties").and_then(Value::as_object);
        for r in s.get("required").and_then(Value::as_array).into_iter().flatten() {
            if !o.contains_key(r.as_str().unwrap()) {
                errors.push(format!("{at}: required `{}` missing", r.as_str().unwrap()));
            }
        }
        for (k, x) in o {
            match (props.and_then(|p| p.get(k)), s.get("additionalProperties")) {
                (Some(ps), _) => validate(root, ps, x, &format!("{at}.{k}"), errors),
                (None, Some(Value::Bool(false))) => errors.push(format!("{at}: `{k}` not allowed")),
                (None, Some(ap)) if ap.is_object() => validate(root, ap, x, &format!("{at}.{k}"), errors),
                (None, _) if props.is_some() => errors.push(format!("{at}: `{k}` is not in the schema")),
                (None, _) => {}
            }
        }
    }
}

fn committed_schema() -> Value {
    serde_json::from_str(&std::fs::read_to_string(schema_path()).unwrap()).unwrap()
}

fn check_valid(doc: &Value) {
    let schema = committed_schema();
    let mut errors = vec![];
    validate(&schema, &schema, doc, "$", &mut errors);
    assert!(errors.is_empty(), "the document does not validate against docs/stats-json.schema.json:\n{}", errors.join("\n"));
}

#[test]
fn the_validator_rejects_what_the_schema_does_not_describe() {
    let schema = committed_schema();
    let mut bad = vec![];
    validate(&schema, &schema, &serde_json::json!({"schema_version": -1, "surprise": 1}), "$", &mut bad);
    assert!(bad.iter().any(|e| e.contains("minimum")), "{bad:?}");
    assert!(bad.iter().any(|e| e.contains("`surprise` is not in the schema")), "{bad:?}");
    assert!(bad.iter().any(|e| e.contains("required `cycles` missing")), "{bad:?}");
}

/// A two-triangle quad with a material library, a view and a light, written by the test.
fn scene(dir: &Path) {
    std::fs::write(dir.join("quad.mtl"), "newmtl red\nKd 0.8 0.1 0.1\n").unwrap();
    std::fs::write(dir.join("quad.obj"), "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf 1 2 3\nf 1 3 4\n").unwrap();
    std::fs::write(dir.join("quad.view"), "0 0 3  0 0 -1  0 1 0  1  -1 1 -1 1  2\n").unwrap();
    std::fs::write(dir.join("quad.light"), "0 0 2\n").unwrap();
    std::fs::write(dir.join("chip.config"), format!("# a config\n{}", traxsim::config::DEFAULT_CONFIG)).unwrap();
}

#[test]
fn a_run_describes_its_inputs_and_validates() {
    let dir = scratch("inputs");
    scene(&dir);
    let kernel = raycast();
    let args = [
        kernel.as_str(), "--model", "quad.obj", "--view-file", "quad.view", "--light-file", "quad.light", "--config-file", "chip.config",
        "--width", "12", "--height", "10", "--num-TMs", "2", "--num-thread-procs", "3", "--disable-usimm", "--no-png", "--stats-json", "s.json",
    ];
    let (out, err, code) = traxsim(&dir, &args);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("cycles:"), "the text report is still on stdout: {out}");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("s.json")).unwrap()).unwrap();
    check_valid(&v);
    assert_eq!(v["schema_version"], traxsim::inputs::SCHEMA_VERSION);
    assert!(v["traxsim_version"].as_str().unwrap().starts_with(env!("CARGO_PKG_VERSION")), "{}", v["traxsim_version"]);
    let i = &v["inputs"];
    let cl: Vec<&str> = i["command_line"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert_eq!(cl[1..], args[..], "the command line after the program name");
    assert_eq!(i["working_directory"], dir.canonicalize().unwrap().display().to_string());
    assert_eq!(i["kernel"]["path"], kernel);
    assert_eq!(i["kernel"]["sha256"], sha256(Path::new(&kernel)));
    assert_eq!(i["kernel"]["bytes"], std::fs::metadata(&kernel).unwrap().len());
    let s = &i["scene"];
    assert_eq!(s["source"], "model");
    assert_eq!(s["model"]["path"], "quad.obj");
    assert_eq!(s["model"]["sha256"], sha256(&dir.join("quad.obj")));
    assert_eq!(s["materials"][0]["sha256"], sha256(&dir.join("quad.mtl")));
    assert_eq!(s["view_file"]["sha256"], sha256(&dir.join("quad.view")));
    assert_eq!(s["light_file"]["sha256"], sha256(&dir.join("quad.light")));
    assert_eq!(s["background"], serde_json::json!([1.0, 1.0, 1.0]));
    assert_eq!(i["image"]["width"], 12);
    assert_eq!(i["image"]["height"], 10);
    assert_eq!(i["image"]["samples"], 1);
    assert_eq!(i["chip"]["tms_per_l2"], 2);
    assert_eq!(i["chip"]["threads_per_tm"], 3);
    assert_eq!(i["config"]["source"], "chip.config");
    let config_text = std::fs::read_to_string(dir.join("chip.config")).unwrap();
    assert_eq!(i["config"]["contents"], config_text);
    assert_eq!(i["config"]["sha256"], sha256(&dir.join("chip.config")));
    assert_eq!(i["modelling"]["disable_usimm"], true);
    assert_eq!(i["modelling"]["functional"], false);
    assert_eq!(v["dram"]["model"], "fixed");

    // a different input file gives a different hash, the rest equal
    std::fs::write(dir.join("quad.light"), "0 0 2.5\n").unwrap();
    let (_, err, code) = traxsim(&dir, &args);
    assert_eq!(code, Some(0), "{err}");
    let w: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("s.json")).unwrap()).unwrap();
    assert_ne!(w["inputs"]["scene"]["light_file"]["sha256"], s["light_file"]["sha256"]);
    assert_eq!(w["inputs"]["scene"]["model"], s["model"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stats_json_dash_writes_the_document_alone_to_stdout() {
    let dir = scratch("stdout");
    let kernel = raycast();
    // timing, functional and a partial (--stop-cycle) run: each validates
    for extra in [&[][..], &["--functional"][..], &["--stop-cycle", "500"][..]] {
        let mut args = vec![kernel.as_str(), "--width", "8", "--height", "8", "--num-thread-procs", "2", "--no-png", "--stats-json", "-"];
        args.extend_from_slice(extra);
        let (out, err, code) = traxsim(&dir, &args);
        let expected = if extra.first() == Some(&"--stop-cycle") { 3 } else { 0 };
        assert_eq!(code, Some(expected), "{extra:?}: {err}");
        let v: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{extra:?}: stdout is not one JSON document ({e}):\n{out}"));
        check_valid(&v);
        assert!(err.contains("instructions issued:"), "{extra:?}: the text report goes to stderr: {err}");
        assert_eq!(v["inputs"]["scene"]["source"], "builtin-cornell");
        assert_eq!(v["inputs"]["config"]["contents"], traxsim::config::DEFAULT_CONFIG);
        match extra.first() {
            Some(&"--functional") => {
                assert_eq!(v["mode"], "functional");
                assert_eq!(v["inputs"]["modelling"]["functional"], true);
            }
            Some(_) => {
                assert_eq!(v["complete"], false);
                assert_eq!(v["inputs"]["modelling"]["stop_cycle"], 500);
            }
            None => assert_eq!(v["complete"], true),
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
