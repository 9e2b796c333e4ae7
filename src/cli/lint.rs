//! `capstan lint FILE…`: read each file, run every rule, print findings.

use super::output::{Failure, print};
use super::{ColorChoice, EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS, InputArgs};
use crate::diag::render::{HumanStyle, human, json_value};
use crate::diag::{Diagnostic, Severity};
use crate::session::Session;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LintFormat {
    #[default]
    Human,
    Json,
}

#[derive(Args, Debug)]
pub struct LintArgs {
    /// URDF or xacro files to check (xacro is expanded first; see --arg).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    #[arg(long, value_enum, default_value_t)]
    pub format: LintFormat,
    #[arg(long, value_enum, default_value_t)]
    pub color: ColorChoice,
    #[command(flatten)]
    pub input: InputArgs,
}

struct FileResult {
    diags: Vec<Diagnostic>,
    io_error: bool,
}

pub fn run(a: &LintArgs) -> Result<i32, Failure> {
    let resolver = a.input.resolver().map_err(Failure::Usage)?;
    let mut session = Session::new(resolver, a.input.limits());
    session.expand = a.input.expand_options().map_err(Failure::Usage)?;
    let mut results = Vec::new();
    for path in &a.files {
        let loaded = session.load_file(path);
        let diags = session.lint(&loaded);
        results.push(FileResult {
            diags,
            io_error: loaded.io_error,
        });
    }
    let errors = count(&results, Severity::Error);
    let warnings = count(&results, Severity::Warning);
    match a.format {
        LintFormat::Human => print(&render_human(
            &session,
            &results,
            a.color.enabled(),
            errors,
            warnings,
        ))?,
        LintFormat::Json => print(&render_json(
            &session,
            &results,
            a.files.len(),
            errors,
            warnings,
        ))?,
    }
    Ok(if results.iter().any(|r| r.io_error) {
        EXIT_ERROR
    } else if errors > 0 {
        EXIT_FINDINGS
    } else {
        EXIT_CLEAN
    })
}

fn count(results: &[FileResult], sev: Severity) -> usize {
    results
        .iter()
        .flat_map(|r| &r.diags)
        .filter(|d| d.severity == sev)
        .count()
}

fn render_human(
    s: &Session,
    results: &[FileResult],
    color: bool,
    errors: usize,
    warnings: usize,
) -> String {
    let style = HumanStyle { color };
    let mut out = String::new();
    for d in results.iter().flat_map(|r| &r.diags) {
        out.push_str(&human(d, &s.sources, style));
        out.push('\n');
    }
    let files = results.len();
    if errors + warnings == 0 {
        out.push_str(&format!(
            "All checks passed ({files} file{}).\n",
            plural(files)
        ));
    } else {
        out.push_str(&format!(
            "Found {errors} error{} and {warnings} warning{} in {files} file{}.\n",
            plural(errors),
            plural(warnings),
            plural(files)
        ));
    }
    out
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

fn render_json(
    s: &Session,
    results: &[FileResult],
    files: usize,
    errors: usize,
    warnings: usize,
) -> String {
    let diags: Vec<serde_json::Value> = results
        .iter()
        .flat_map(|r| &r.diags)
        .map(|d| json_value(d, &s.sources))
        .collect();
    let v = serde_json::json!({
        "version": 1,
        "diagnostics": diags,
        "summary": { "files": files, "errors": errors, "warnings": warnings },
    });
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text
}
