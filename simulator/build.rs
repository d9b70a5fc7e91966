//! Records the git commit traxsim is built from (`TRAXSIM_GIT_COMMIT`, for `traxsim_version`
//! in `--stats-json`); empty when not built from a git checkout (a crate tarball, no git).
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let o = Command::new("git").args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().ok()?;
    o.status.success().then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

fn main() {
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_default();
    println!("cargo:rustc-env=TRAXSIM_GIT_COMMIT={commit}");
    // re-run when HEAD moves (a commit, checkout or merge appends to the HEAD log); the
    // paths come from git, so worktrees work too
    for p in ["HEAD", "logs/HEAD"] {
        // (a missing path would make cargo re-run the script on every build)
        if let Some(path) = git(&["rev-parse", "--path-format=absolute", "--git-path", p]).filter(|p| std::path::Path::new(p).exists()) {
            println!("cargo:rerun-if-changed={path}");
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
}
