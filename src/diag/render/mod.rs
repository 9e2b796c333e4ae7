//! Every rendering of diagnostics, in one place: the human form
//! (rustc-style snippets, [`human`]), JSON (`docs/json-format.md`), and
//! the whole-run reports CI systems read — SARIF 2.1.0 (GitHub code
//! scanning), GitHub workflow commands, JUnit XML.
//!
//! A lint run renders each file in the one format asked for while the
//! file's source is at hand ([`file`]), then joins the files ([`report`]).

pub mod human;
pub mod json;

mod github;
mod junit;
mod sarif;
mod snippet;

pub use human::{HumanStyle, human};
pub use json::json_value;

use super::located::{Located, locate};
use super::{Diagnostic, Severity};
use crate::source::SourceMap;

/// The output format of a lint run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Human { color: bool },
    Json,
    Sarif,
    Github,
    Junit,
}

/// What one file produced, rendered in the run's format.
#[derive(Clone, Debug, Default)]
pub struct FileReport {
    /// The path as shown to the user.
    pub path: String,
    pub errors: usize,
    pub warnings: usize,
    /// Diagnostics of the file (for JUnit's counts).
    pub count: usize,
    /// The file could not be read at all.
    pub io_error: bool,
    /// Not a file linted: a path the folder walk skipped (its warning).
    pub skipped: bool,
    /// The human rendering (snippets), for [`Format::Human`].
    pub text: String,
    /// The JSON objects, for [`Format::Json`].
    pub json: Vec<serde_json::Value>,
    /// Positions resolved, for SARIF, GitHub and JUnit.
    pub located: Vec<Located>,
}

/// Renders one file's diagnostics in `format`, while its source is at hand.
pub fn file(
    format: Format,
    path: &str,
    diags: &[Diagnostic],
    sources: &SourceMap,
    io_error: bool,
) -> FileReport {
    let count = |s: Severity| diags.iter().filter(|d| d.severity == s).count();
    let mut r = FileReport {
        path: path.to_string(),
        errors: count(Severity::Error),
        warnings: count(Severity::Warning),
        count: diags.len(),
        io_error,
        ..FileReport::default()
    };
    match format {
        Format::Human { color } => {
            for d in diags {
                r.text.push_str(&human(d, sources, HumanStyle { color }));
                r.text.push('\n');
            }
        }
        Format::Json => r.json = diags.iter().map(|d| json_value(d, sources)).collect(),
        Format::Sarif | Format::Github | Format::Junit => {
            r.located = diags.iter().map(|d| locate(d, sources, path)).collect();
        }
    }
    r
}

/// What SARIF says about a rule (`tool.driver.rules`).
#[derive(Clone, Copy, Debug)]
pub struct RuleDoc {
    pub name: &'static str,
    pub summary: &'static str,
    pub doc: &'static str,
    pub severity: Severity,
}

/// Finds the documentation of a code (the lint registry, given by the
/// caller: diagnostics sit below the rules).
pub type Rules<'a> = dyn Fn(&str) -> Option<RuleDoc> + 'a;

/// The whole run's report in `format`.
pub fn report(format: Format, files: &[FileReport], rules: &Rules<'_>) -> String {
    match format {
        Format::Human { .. } => human::report(files),
        Format::Json => json::report(files),
        Format::Sarif => sarif::sarif(files, rules),
        Format::Github => github::github(files),
        Format::Junit => junit::junit(files),
    }
}

/// Counts over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Summary {
    /// Files linted.
    pub files: usize,
    /// Paths the folder walk skipped (each a warning too).
    pub skipped: usize,
    pub errors: usize,
    pub warnings: usize,
}

pub fn summarize(files: &[FileReport]) -> Summary {
    Summary {
        files: files.iter().filter(|f| !f.skipped).count(),
        skipped: files.iter().filter(|f| f.skipped).count(),
        errors: files.iter().map(|f| f.errors).sum(),
        warnings: files.iter().map(|f| f.warnings).sum(),
    }
}
