//! Scene errors: every bad input becomes a value, never a panic.
//!
//! A located error prints as `file:line:col: what was expected`, followed by the offending line
//! and a caret, so the CLI can print it as it is and exit with code 1.

use std::fmt;
use std::io;
use std::path::{Path, PathBuf};

/// Why a scene could not be loaded.
#[derive(Debug)]
pub enum SceneError {
    /// A file could not be opened or read.
    Io {
        /// The file.
        path: PathBuf,
        /// What the file was for ("model", "view file", ...).
        what: &'static str,
        /// The operating system's reason.
        source: io::Error,
    },
    /// A syntax or value error at a position of a file.
    Syntax {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u32,
        /// 1-based column, in characters.
        col: u32,
        /// What was expected, lower case, no trailing period.
        msg: String,
        /// The text of the line, for the excerpt (may be empty).
        source_line: String,
    },
    /// A problem with a file as a whole (no useful position).
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        msg: String,
    },
    /// An option value that cannot produce a memory image.
    Options(String),
}

impl SceneError {
    pub(crate) fn io(path: &Path, what: &'static str, source: io::Error) -> Self {
        SceneError::Io { path: path.to_path_buf(), what, source }
    }

    pub(crate) fn file(path: &Path, msg: impl Into<String>) -> Self {
        SceneError::File { path: path.to_path_buf(), msg: msg.into() }
    }

    /// The 1-based (line, column) of a located error.
    pub fn position(&self) -> Option<(u32, u32)> {
        match self {
            SceneError::Syntax { line, col, .. } => Some((*line, *col)),
            _ => None,
        }
    }

    /// The file the error is about, if any.
    pub fn path(&self) -> Option<&Path> {
        match self {
            SceneError::Io { path, .. } | SceneError::Syntax { path, .. } | SceneError::File { path, .. } => {
                Some(path)
            }
            SceneError::Options(_) => None,
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Io { path, what, source } => {
                write!(f, "{}: cannot read {what}: {source}", path.display())?;
                if source.kind() == io::ErrorKind::NotFound {
                    // name what was looked for: relative names are relative to the working directory
                    if let Ok(abs) = std::path::absolute(path)
                        && abs != *path
                    {
                        write!(f, "\n  looked for {}", abs.display())?;
                    }
                    if *what == "model" {
                        write!(
                            f,
                            "\n  the built-in scenes need no file: --model {}\n  real models: see \"Scenes\" in README.md",
                            super::builtin::NAMES.replace(", builtin:", ", --model builtin:")
                        )?;
                    }
                }
                Ok(())
            }
            SceneError::Syntax { path, line, col, msg, source_line } => {
                write!(f, "{}:{line}:{col}: {msg}", path.display())?;
                if !source_line.is_empty() {
                    let num = line.to_string();
                    let pad = " ".repeat(num.len());
                    // Tabs become single spaces so that the caret lines up.
                    let text: String = source_line.chars().map(|c| if c == '\t' { ' ' } else { c }).collect();
                    let caret = (*col as usize).saturating_sub(1).min(text.chars().count());
                    write!(f, "\n{num} | {}\n{pad} | {}^", text.trim_end(), " ".repeat(caret))?;
                }
                Ok(())
            }
            SceneError::File { path, msg } => write!(f, "{}: {msg}", path.display()),
            SceneError::Options(msg) => f.write_str(msg),
        }
    }
}

impl std::error::Error for SceneError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SceneError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
