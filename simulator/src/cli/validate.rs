//! The command line checked as a whole before any file is read: a mistake in the options is a
//! usage error (exit code 2, [`UsageError`]) found at once, never after a scene has loaded for
//! a minute; what the files contain is checked by the run (exit code 1).
//!
//! Unknown option names get clap's message, except that a name differing only in case from a
//! real one (`--num-tms` for simtrax's `--num-TMs`) is suggested as such: clap's own
//! suggestion is by edit distance and would offer `--num-l2s`.

use super::Args;
use clap::{CommandFactory, FromArgMatches};
use std::ffi::OsString;
use std::fmt;

/// A command-line mistake (exit code 2).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// The exit code of a command-line mistake.
pub const USAGE_EXIT: i32 = 2;

/// Parse `argv` (program name first). A clap error (unknown option, bad number, missing value,
/// `--help`, `--version`) comes back as clap's error, with a case-insensitive suggestion for
/// an unknown option name when one exists; the caller prints it and exits with its code.
pub fn parse_from<I, T>(argv: I) -> Result<Args, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let argv: Vec<OsString> = argv.into_iter().map(Into::into).collect();
    let mut cmd = Args::command();
    let m = match cmd.try_get_matches_from_mut(&argv) {
        Ok(m) => m,
        Err(e) => return Err(with_case_suggestion(e, &mut cmd)),
    };
    let mut a = Args::from_arg_matches(&m).map_err(|e| e.format(&mut cmd))?;
    a.apply_compat();
    a.command_line = argv.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    Ok(a)
}

/// Every long option name and visible or hidden alias of `cmd`.
fn long_names(cmd: &clap::Command) -> Vec<String> {
    let mut v = vec![];
    for a in cmd.get_arguments() {
        if let Some(l) = a.get_long() {
            v.push(l.to_string());
        }
        if let Some(al) = a.get_all_aliases() {
            v.extend(al.into_iter().map(String::from));
        }
    }
    v.push("help".into());
    v.push("version".into());
    v
}

/// The real option an unknown `--name` differs from only in case (and `_` for `-`).
pub fn case_insensitive_match(cmd: &clap::Command, given: &str) -> Option<String> {
    let name = given.strip_prefix("--")?;
    let name = name.split('=').next().unwrap_or(name);
    let norm = |s: &str| s.to_ascii_lowercase().replace('_', "-");
    long_names(cmd).into_iter().find(|l| l != name && norm(l) == norm(name))
}

fn with_case_suggestion(e: clap::Error, cmd: &mut clap::Command) -> clap::Error {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() != ErrorKind::UnknownArgument {
        return e;
    }
    let Some(ContextValue::String(arg)) = e.get(ContextKind::InvalidArg) else { return e };
    let Some(real) = case_insensitive_match(cmd, arg) else { return e };
    let value = arg.split_once('=').map(|(_, v)| format!("={v}")).unwrap_or_default();
    let mut fixed = clap::Error::new(ErrorKind::UnknownArgument).with_cmd(cmd);
    fixed.insert(ContextKind::InvalidArg, ContextValue::String(arg.clone()));
    fixed.insert(
        ContextKind::Suggested,
        ContextValue::StyledStrs(vec![format!("did you mean '--{real}{value}'? option names are case-sensitive, as in simtrax").into()]),
    );
    fixed.insert(ContextKind::Usage, ContextValue::StyledStr(cmd.render_usage()));
    fixed
}

/// The `--trace-cycles FROM..TO` window, both ends included; `FROM..` and `..TO` leave one
/// end open.
pub fn parse_window(w: &str) -> Result<(u64, u64), UsageError> {
    let bad = |why: &str| {
        UsageError(format!(
            "--trace-cycles: expected FROM..TO (cycle numbers, both included, e.g. 100..200), got `{w}`{why}"
        ))
    };
    let Some((a, b)) = w.split_once("..") else {
        let hint = w.split_once('-').filter(|(a, b)| a.trim().parse::<u64>().is_ok() && b.trim().parse::<u64>().is_ok());
        return Err(match hint {
            Some((a, b)) => bad(&format!(": write `{}..{}`", a.trim(), b.trim())),
            None => bad(""),
        });
    };
    let num = |s: &str, open: u64| -> Result<u64, UsageError> {
        let s = s.trim();
        if s.is_empty() { Ok(open) } else { s.parse().map_err(|_| bad(&format!(": `{s}` is not a cycle number"))) }
    };
    let (from, to) = (num(a, 0)?, num(b.strip_prefix('=').unwrap_or(b), u64::MAX)?);
    if from > to {
        return Err(bad(": FROM is after TO"));
    }
    Ok((from, to))
}

impl Args {
    /// What the command asks for: a kernel run, or one of the modes that need none.
    fn needs_kernel(&self) -> bool {
        !(self.bench
            || self.stats_schema
            || self.completions.is_some()
            || self.man_page
            || self.compare.is_some()
            || self.mem_image.is_some()
            || (self.reference.is_some() && self.kernel.is_none() && self.load_assembly.is_none()))
    }

    /// Check every option and their combinations, reading no file.
    pub fn validate(&self) -> Result<(), UsageError> {
        let err = |m: String| Err(UsageError(m));
        if let Some(files) = &self.compare {
            if let Some(k) = self.kernel.as_ref().or(self.load_assembly.as_ref()) {
                return err(format!(
                    "--compare compares two image files and runs no kernel, but `{}` was given too: run them as two commands",
                    k.display()
                ));
            }
            if files.len() != 2 {
                return err("--compare takes two image files: REFERENCE TEST".into());
            }
        }
        if let Some(m) = &self.mem_image {
            if let Some(k) = self.kernel.as_ref().or(self.load_assembly.as_ref()) {
                return err(format!(
                    "--mem-image converts the framebuffer of `{}` and runs no kernel, but `{}` was given too",
                    m.display(),
                    k.display()
                ));
            }
            if self.compare.is_some() {
                return err("--mem-image and --compare are two commands: give one".into());
            }
        }
        if let Some(p) = self.ppd
            && !(p.is_finite() && p > 0.0)
        {
            return err(format!("--ppd: expected a positive number of pixels per degree, got {p}"));
        }
        if self.needs_kernel() {
            self.kernel_path().map_err(UsageError)?;
        }
        if let Some(m) = &self.reference {
            let probe = crate::scene::MemoryImage {
                words: vec![],
                regions: vec![],
                layout: crate::scene::Layout::Compact,
                width: 1,
                height: 1,
                end: 0,
                address_space_words: 0,
            };
            crate::reference::RefMode::parse(m, &probe).map_err(|e| UsageError(format!("--reference: {e}")))?;
        }
        if let Some(Some(Err(e))) = self.model.as_ref().map(|m| m.to_str().and_then(crate::scene::builtin::parse)) {
            return err(format!("--model {e}"));
        }
        if self.width == 0 || self.height == 0 {
            return err(format!("--width and --height must be at least 1, got {}x{}", self.width, self.height));
        }
        // the framebuffer (3 words a pixel) must be addressable by a 32-bit word address
        if 3 * self.width as u64 * self.height as u64 > i32::MAX as u64 / 2 {
            return err(format!("a {}x{} image does not fit TRaX's global memory (3 words a pixel)", self.width, self.height));
        }
        if let Err(e) = self.chip_shape() {
            return err(e);
        }
        for (name, v) in [("--num-icaches", self.num_icaches), ("--num-icache-banks", self.num_icache_banks), ("--num-samples", self.num_samples), ("--rays-per-pixel", self.rays_per_pixel)] {
            if v == 0 {
                return err(format!("{name} must be at least 1"));
            }
        }
        if self.num_regs == 0 {
            return err("--num-regs must be at least 1".into());
        }
        if self.num_regs > 1 << 16 {
            // instructions hold register numbers in 16 bits
            return err(format!("--num-regs must be at most 65536, got {}", self.num_regs));
        }
        if !(1..=127).contains(&self.max_leaf_size) {
            return err(format!(
                "--max-leaf-size must be 1 to 127 (simtrax's builder keeps leaf counts in a signed byte), got {}",
                self.max_leaf_size
            ));
        }
        if !self.epsilon.is_finite() || !self.far_value.is_finite() || self.background.iter().any(|c| !c.is_finite()) {
            return err("--epsilon, --far-value and --background must be finite numbers".into());
        }
        if self.background.len() != 3 {
            return err("--background takes three numbers: R G B".into());
        }
        if !(self.clock_mhz.is_finite() && self.clock_mhz > 0.0) {
            return err(format!("--clock-mhz must be a positive number, got {}", self.clock_mhz));
        }
        if self.stop_cycle == Some(0) {
            return err("--stop-cycle must be at least 1 (it stops after that many cycles)".into());
        }
        if self.max_instructions == 0 {
            return err("--max-instructions must be at least 1".into());
        }
        if self.issue_verbosity > 1 {
            return err(format!("--issue-verbosity is 0 (no trace) or 1 (what each thread issued or why it stalled), got {}", self.issue_verbosity));
        }
        if let Some(w) = &self.trace_cycles {
            parse_window(w)?;
            if self.issue_verbosity == 0 && self.trace_json.is_none() {
                return err("--trace-cycles limits the issue trace, which is off: add --issue-verbosity 1 or --trace-json FILE".into());
            }
            if self.functional {
                return err("--trace-cycles and --issue-verbosity trace the cycle-level model; --functional has no cycles".into());
            }
        }
        if self.trace_json.is_some() && self.functional {
            return err("--trace-json traces the cycle-level model; --functional has no cycles".into());
        }
        if self.no_png && (self.output.is_some() || self.output_prefix.is_some()) {
            return err("--no-png writes no image, but --output or --output-prefix names one: drop one of them".into());
        }
        if self.output.is_some() && self.output_prefix.is_some() {
            return err("--output and --output-prefix both name the image: give one".into());
        }
        for (name, p) in [("--output", self.output.as_deref()), ("--flip-map", self.flip_map.as_deref())] {
            if let Some(p) = p {
                check_image_name(name, p, name == "--flip-map")?;
            }
        }
        if self.write_mem_file && (self.dump_memory.is_some() || self.profile.is_some()) {
            return err("--write-mem-file writes the memory image and exits before the run: --dump-memory and --profile would write nothing".into());
        }
        Ok(())
    }
}

fn check_image_name(option: &str, p: &std::path::Path, pfm_ok: bool) -> Result<(), UsageError> {
    let ext = p.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    let ok = match ext.as_deref() {
        Some("png") | Some("ppm") => true,
        Some("pfm") => pfm_ok,
        _ => false,
    };
    if ok {
        return Ok(());
    }
    let kinds = if pfm_ok { "`.png`, `.ppm` or `.pfm`" } else { "`.png` or `.ppm`" };
    Err(UsageError(format!("{option} `{}`: the name must end in {kinds} (the extension picks the format)", p.display())))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Result<Args, clap::Error> {
        parse_from(std::iter::once("traxsim").chain(a.iter().copied()))
    }

    #[test]
    fn windows_are_inclusive_and_misspellings_are_named() {
        assert_eq!(parse_window("5..10"), Ok((5, 10)));
        assert_eq!(parse_window("5..=10"), Ok((5, 10)));
        assert_eq!(parse_window("..10"), Ok((0, 10)));
        assert_eq!(parse_window("7.."), Ok((7, u64::MAX)));
        assert!(parse_window("5-10").unwrap_err().0.ends_with("write `5..10`"));
        assert!(parse_window("10..5").unwrap_err().0.contains("FROM is after TO"));
        assert!(parse_window("a..5").unwrap_err().0.contains("`a` is not a cycle number"));
    }

    #[test]
    fn case_only_misspellings_suggest_the_real_name() {
        let cmd = Args::command();
        assert_eq!(case_insensitive_match(&cmd, "--num-tms").as_deref(), Some("num-TMs"));
        assert_eq!(case_insensitive_match(&cmd, "--NUM-THREAD-PROCS=4").as_deref(), Some("num-thread-procs"));
        assert_eq!(case_insensitive_match(&cmd, "--num_samples").as_deref(), Some("num-samples"));
        assert_eq!(case_insensitive_match(&cmd, "--num-TMs"), None);
        let e = args(&["k.s", "--num-tms", "4"]).unwrap_err().to_string();
        assert!(e.contains("'--num-tms'") && e.contains("--num-TMs") && !e.contains("num-l2s"), "{e}");
    }

    #[test]
    fn mistakes_are_usage_errors_before_any_file_is_read() {
        let bad = |a: &[&str]| args(a).unwrap().validate().unwrap_err().0;
        assert!(bad(&[]).contains("no kernel given"));
        assert!(bad(&["nope.s", "--width", "0"]).contains("--width and --height must be at least 1"));
        assert!(bad(&["nope.s", "--reference", "bogus"]).contains("unknown reference mode `bogus`"));
        assert!(bad(&["nope.s", "--trace-cycles", "5-10", "--issue-verbosity", "1"]).contains("write `5..10`"));
        assert!(bad(&["nope.s", "--trace-cycles", "5..10"]).contains("add --issue-verbosity 1"));
        assert!(bad(&["nope.s", "-o", "x.jpg"]).contains("must end in `.png` or `.ppm`"));
        assert!(bad(&["nope.s", "--num-TMs", "0"]).contains("--num-TMs must be at least 1"));
        assert!(bad(&["nope.s", "--no-png", "-o", "a.png"]).contains("--no-png"));
        assert!(bad(&["k.s", "--compare", "a.png", "b.png"]).contains("runs no kernel"));
        assert!(bad(&["k.s", "--model", "builtin:flake:12"]).contains("must be 0 to 5"));
        assert!(bad(&["k.s", "--mem-image", "after.mem"]).contains("runs no kernel"));
        assert!(bad(&["--mem-image", "after.mem", "-o", "a.gif"]).contains("must end in"));
        assert!(args(&["--mem-image", "after.mem"]).unwrap().validate().is_ok());
        assert!(bad(&["k.s", "--model", "builtin:sponza"]).contains("unknown built-in scene `builtin:sponza`"));
        assert!(args(&["nope.s", "--trace-cycles", "5..10", "--issue-verbosity", "1"]).unwrap().validate().is_ok());
        assert!(args(&["--compare", "a.png", "b.png"]).unwrap().validate().is_ok());
        assert!(args(&["--bench"]).unwrap().validate().is_ok());
        assert!(args(&["--reference", "path:4"]).unwrap().validate().is_ok());
    }
}
