//! The human form: rustc-style snippets, optional colour, and the summary
//! line of a lint run.

use super::snippet::Paint;
use crate::diag::{Diagnostic, Severity, text};
use crate::source::{SourceMap, Span};
use std::fmt::Write;

/// Options for the human renderer.
#[derive(Clone, Copy, Debug, Default)]
pub struct HumanStyle {
    pub color: bool,
}

/// Renders one diagnostic the way rustc and ruff do. Every text from the
/// input (message, labels, help, notes, file names, source lines) has its
/// control characters escaped, and the message is cut at
/// [`text::MAX_MESSAGE`] characters.
pub fn human(d: &Diagnostic, sources: &SourceMap, style: HumanStyle) -> String {
    let p = Paint { on: style.color };
    let mut out = String::new();
    let head = format!("{}[{}]", d.severity.as_str(), d.code);
    let _ = writeln!(
        out,
        "{}{} {}",
        p.sev(d.severity, &head),
        p.bold(":"),
        p.bold(&text::message(&d.message))
    );
    let gutter = gutter_width(d, sources);
    let label = d.label.as_deref().map(text::message);
    match d.span {
        Some(span) if sources.get(span.file).is_some() => {
            located(
                &mut out,
                sources,
                span,
                "-->",
                label.as_deref(),
                d.severity,
                gutter,
                &p,
            );
        }
        _ => {
            if let Some(name) = &d.file_name {
                let name = text::escape(name);
                let _ = writeln!(out, "{:w$}{} {name}", "", p.blue("-->"), w = gutter);
            }
        }
    }
    for l in &d.labels {
        let msg = text::message(&l.message);
        located(
            &mut out,
            sources,
            l.span,
            ":::",
            Some(&msg),
            Severity::Info,
            gutter,
            &p,
        );
    }
    if let Some(h) = &d.help {
        let h = text::message(h);
        let _ = writeln!(out, "{:w$} {} {h}", "", p.blue("= help:"), w = gutter);
    }
    for n in &d.notes {
        let n = text::message(n);
        let _ = writeln!(out, "{:w$} {} {n}", "", p.blue("= note:"), w = gutter);
    }
    out
}

/// `--> file:line:col` (or `:::`) and the snippet under it.
#[allow(clippy::too_many_arguments)]
fn located(
    out: &mut String,
    sources: &SourceMap,
    span: Span,
    arrow: &str,
    label: Option<&str>,
    sev: Severity,
    gutter: usize,
    p: &Paint,
) {
    let Some(file) = sources.get(span.file) else {
        return;
    };
    let lc = file.line_col(span.start as usize);
    let name = text::escape(&file.name);
    let _ = writeln!(
        out,
        "{:w$}{} {name}:{}:{}",
        "",
        p.blue(arrow),
        lc.line,
        lc.col,
        w = gutter
    );
    super::snippet::write(out, file, span, label, sev, gutter, p);
}

/// Width of the largest line number any snippet shows.
fn gutter_width(d: &Diagnostic, sources: &SourceMap) -> usize {
    let spans = d.span.into_iter().chain(d.labels.iter().map(|l| l.span));
    spans
        .filter_map(|s| {
            let f = sources.get(s.file)?;
            let last = (s.end as usize).saturating_sub(1).max(s.start as usize);
            Some(f.line_index(last) + 1)
        })
        .max()
        .map_or(1, |l| l.to_string().len())
}

/// The whole human report of a lint run: each file's findings, then the
/// summary line.
pub fn report(files: &[super::FileReport]) -> String {
    let s = super::summarize(files);
    let mut out: String = files.iter().map(|f| f.text.as_str()).collect();
    let n = s.files;
    let skipped = match s.skipped {
        0 => String::new(),
        k => format!(" ({k} path{} skipped)", plural(k)),
    };
    if n == 0 && s.skipped == 0 {
        out.push_str("No URDF or xacro files found.\n");
    } else if s.errors + s.warnings == 0 {
        out.push_str(&format!("All checks passed ({n} file{}).\n", plural(n)));
    } else {
        out.push_str(&format!(
            "Found {} error{} and {} warning{} in {n} file{}{skipped}.\n",
            s.errors,
            plural(s.errors),
            s.warnings,
            plural(s.warnings),
            plural(n)
        ));
    }
    out
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}
