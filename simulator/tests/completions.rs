//! `--completions SHELL` and `--man-page` are generated from the command line's definition,
//! so they name every option (a new option cannot be missing from them).

use std::process::Command;

fn traxsim(args: &[&str]) -> (String, String, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(std::env::temp_dir()).output().unwrap();
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned(), o.status.code())
}

fn long_options() -> Vec<String> {
    use clap::CommandFactory;
    traxsim::cli::Args::command().get_arguments().filter(|a| !a.is_hide_set()).filter_map(|a| a.get_long().map(String::from)).collect()
}

#[test]
fn completions_name_every_option() {
    let longs = long_options();
    assert!(longs.len() > 60, "{longs:?}");
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let (out, err, code) = traxsim(&["--completions", shell]);
        assert_eq!(code, Some(0), "{shell}: {err}");
        for l in &longs {
            assert!(out.contains(l.as_str()), "{shell} completion lacks --{l}");
        }
    }
    let (out, _, _) = traxsim(&["--completions", "bash"]);
    assert!(out.contains("complete -F _traxsim"), "{out}");
    let (_, err, code) = traxsim(&["--completions", "tcsh"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("possible values: bash, elvish, fish, powershell, zsh"), "{err}");
}

#[test]
fn man_page_has_every_option() {
    let (out, err, code) = traxsim(&["--man-page"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.starts_with(".ie") || out.contains(".TH traxsim 1"), "{}", &out[..200.min(out.len())]);
    for l in long_options() {
        // roff escapes each dash
        let escaped = format!("\\-\\-{}", l.replace('-', "\\-"));
        assert!(out.contains(&escaped), "man page lacks --{l}");
    }
}
