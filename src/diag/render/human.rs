//! The human form: rustc-style snippets, optional colour, and the summary
//! line of a lint run.

use crate::diag::{Diagnostic, Severity};
use crate::source::{SourceMap, Span};
use std::fmt::Write;

/// Options for the human renderer.
#[derive(Clone, Copy, Debug, Default)]
pub struct HumanStyle {
    pub color: bool,
}

struct Paint {
    on: bool,
}

impl Paint {
    fn wrap(&self, code: &str, text: &str) -> String {
        if self.on {
            format!("\x1b[{code}m{text}\x1b[0m")
        } else {
            text.to_string()
        }
    }
    fn sev(&self, s: Severity, text: &str) -> String {
        let code = match s {
            Severity::Error => "1;31",
            Severity::Warning => "1;33",
            Severity::Info => "1;36",
        };
        self.wrap(code, text)
    }
    fn blue(&self, text: &str) -> String {
        self.wrap("1;34", text)
    }
    fn bold(&self, text: &str) -> String {
        self.wrap("1", text)
    }
}

/// Renders one diagnostic the way rustc and ruff do.
pub fn human(d: &Diagnostic, sources: &SourceMap, style: HumanStyle) -> String {
    let p = Paint { on: style.color };
    let mut out = String::new();
    let head = format!("{}[{}]", d.severity.as_str(), d.code);
    let _ = writeln!(
        out,
        "{}{} {}",
        p.sev(d.severity, &head),
        p.bold(":"),
        p.bold(&d.message)
    );
    let gutter = gutter_width(d, sources);
    match d.span.and_then(|s| sources.location(s).map(|l| (s, l))) {
        Some((span, (name, lc))) => {
            let _ = writeln!(
                out,
                "{:w$}{} {}:{}:{}",
                "",
                p.blue("-->"),
                name,
                lc.line,
                lc.col,
                w = gutter
            );
            snippet(
                &mut out,
                sources,
                span,
                d.label.as_deref(),
                d.severity,
                gutter,
                &p,
            );
        }
        None => {
            if let Some(name) = &d.file_name {
                let _ = writeln!(out, "{:w$}{} {}", "", p.blue("-->"), name, w = gutter);
            }
        }
    }
    for l in &d.labels {
        if let Some((name, lc)) = sources.location(l.span) {
            let _ = writeln!(
                out,
                "{:w$}{} {}:{}:{}",
                "",
                p.blue(":::"),
                name,
                lc.line,
                lc.col,
                w = gutter
            );
            snippet(
                &mut out,
                sources,
                l.span,
                Some(&l.message),
                Severity::Info,
                gutter,
                &p,
            );
        }
    }
    if let Some(h) = &d.help {
        let _ = writeln!(out, "{:w$} {} {}", "", p.blue("= help:"), h, w = gutter);
    }
    for n in &d.notes {
        let _ = writeln!(out, "{:w$} {} {}", "", p.blue("= note:"), n, w = gutter);
    }
    out
}

fn gutter_width(d: &Diagnostic, sources: &SourceMap) -> usize {
    let spans = d.span.into_iter().chain(d.labels.iter().map(|l| l.span));
    spans
        .filter_map(|s| sources.location(s).map(|(_, lc)| lc.line))
        .max()
        .map_or(1, |l| l.to_string().len())
}

fn snippet(
    out: &mut String,
    sources: &SourceMap,
    span: Span,
    label: Option<&str>,
    sev: Severity,
    gutter: usize,
    p: &Paint,
) {
    let Some(file) = sources.get(span.file) else {
        return;
    };
    let lc = file.line_col(span.start as usize);
    let line_idx = lc.line - 1;
    let text = file.line_text(line_idx);
    let (shown, col, width) =
        clip_line(text, lc.col - 1, caret_width(file, span, text, lc.col - 1));
    let _ = writeln!(out, "{:w$} {}", "", p.blue("|"), w = gutter);
    let _ = writeln!(
        out,
        "{} {} {}",
        p.blue(&format!("{:>w$}", lc.line, w = gutter)),
        p.blue("|"),
        shown
    );
    let carets = "^".repeat(width.max(1));
    let tail = label.map(|l| format!(" {l}")).unwrap_or_default();
    let _ = writeln!(
        out,
        "{:w$} {} {}{}",
        "",
        p.blue("|"),
        " ".repeat(col),
        p.sev(sev, &format!("{carets}{tail}")),
        w = gutter
    );
}

/// Width in characters of the part of `span` on its first line.
fn caret_width(file: &crate::source::SourceFile, span: Span, line: &str, col0: usize) -> usize {
    let end_lc = file.line_col(span.end as usize);
    let start_lc = file.line_col(span.start as usize);
    let line_chars = line.chars().count();
    if end_lc.line == start_lc.line {
        end_lc.col.saturating_sub(start_lc.col)
    } else {
        line_chars.saturating_sub(col0)
    }
}

/// Keeps very long lines (minified files) readable: at most 120 chars
/// around the caret. Returns the text shown, the caret column and width.
fn clip_line(text: &str, col: usize, width: usize) -> (String, usize, usize) {
    const MAX: usize = 120;
    let chars: Vec<char> = text
        .chars()
        .map(|c| if c == '\t' { ' ' } else { c })
        .collect();
    if chars.len() <= MAX {
        return (
            chars.iter().collect(),
            col,
            width.min(chars.len().saturating_sub(col).max(1)),
        );
    }
    let start = col.saturating_sub(40);
    let end = (start + MAX).min(chars.len());
    let mut s: String = chars
        .get(start..end)
        .map(|c| c.iter().collect())
        .unwrap_or_default();
    let mut shift = 0;
    if start > 0 {
        s.insert_str(0, "...");
        shift = 3;
    }
    if end < chars.len() {
        s.push_str("...");
    }
    (
        s,
        col - start + shift,
        width.min(end.saturating_sub(col)).max(1),
    )
}

/// The whole human report of a lint run: each file's findings, then the
/// summary line.
pub fn report(files: &[super::FileReport]) -> String {
    let s = super::summarize(files);
    let mut out: String = files.iter().map(|f| f.text.as_str()).collect();
    let n = s.files;
    if n == 0 {
        out.push_str("No URDF or xacro files found.\n");
    } else if s.errors + s.warnings == 0 {
        out.push_str(&format!("All checks passed ({n} file{}).\n", plural(n)));
    } else {
        out.push_str(&format!(
            "Found {} error{} and {} warning{} in {n} file{}.\n",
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
