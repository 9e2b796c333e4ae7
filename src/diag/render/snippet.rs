//! The source lines under a diagnostic, with carets. Columns are display
//! columns: a wide character (CJK, most emoji) takes two, a combining mark
//! none, a control character the width of its escape (`\u{1b}`), so the
//! carets stand under what they mark. A span over several lines is drawn
//! the way rustc draws it (`/` or `_^` at the start, `|` down the side,
//! `|_^` at the end); long lines are cut around the caret.

use crate::diag::Severity;
use crate::diag::text::{escape_char, is_unsafe};
use crate::source::{SourceFile, Span};
use std::fmt::Write;
use unicode_width::UnicodeWidthChar;

/// The widest part of a line shown, in display columns.
const MAX_WIDTH: usize = 120;
/// How far before the caret a cut line starts.
const LEAD: usize = 40;
/// A span over more lines than this shows its first and last two.
const MAX_LINES: usize = 6;

/// One character as shown.
struct Cell {
    /// Byte offset in the line.
    byte: usize,
    text: String,
    width: usize,
}

/// A line as shown: its cells.
struct Shown {
    cells: Vec<Cell>,
}

impl Shown {
    fn new(line: &str) -> Shown {
        let cells = line
            .char_indices()
            .map(|(byte, c)| {
                let mut text = String::new();
                let width = if c == '\t' {
                    text.push(' ');
                    1
                } else if is_unsafe(c) {
                    escape_char(c, &mut text);
                    text.len()
                } else {
                    text.push(c);
                    c.width().unwrap_or(0)
                };
                Cell { byte, text, width }
            })
            .collect();
        Shown { cells }
    }

    fn width(&self) -> usize {
        self.cells.iter().map(|c| c.width).sum()
    }

    /// The display column where the character at byte `b` starts (the
    /// line's width for `b` at or past its end).
    fn col(&self, b: usize) -> usize {
        self.cells
            .iter()
            .take_while(|c| c.byte < b)
            .map(|c| c.width)
            .sum()
    }

    /// The part of the line shown around display column `focus`: the text,
    /// the offset to add to a column to find it in that text, and the
    /// column where the part shown ends.
    fn window(&self, focus: usize) -> (String, isize, usize) {
        let total = self.width();
        if total <= MAX_WIDTH {
            let text = self.cells.iter().map(|c| c.text.as_str()).collect();
            return (text, 0, total);
        }
        let from = focus.saturating_sub(LEAD);
        let to = from + MAX_WIDTH;
        let mut out = String::new();
        let mut shift = -(from as isize);
        if from > 0 {
            out.push_str("...");
            shift += 3;
        }
        let mut at = 0;
        for c in &self.cells {
            if at >= from && at + c.width <= to {
                out.push_str(&c.text);
            }
            at += c.width;
        }
        if to < total {
            out.push_str("...");
        }
        (out, shift, to.min(total))
    }
}

fn place(col: usize, shift: isize) -> usize {
    usize::try_from(col as isize + shift).unwrap_or(0)
}

/// Writes the snippet of `span` (first and last line, with carets and
/// `label`) into `out`.
pub(super) fn write(
    out: &mut String,
    file: &SourceFile,
    span: Span,
    label: Option<&str>,
    sev: Severity,
    gutter: usize,
    p: &Paint,
) {
    let start = span.start as usize;
    let last = (span.end as usize).saturating_sub(1).max(start);
    let (l0, l1) = (file.line_index(start), file.line_index(last));
    let _ = writeln!(out, "{:w$} {}", "", p.blue("|"), w = gutter);
    if l0 == l1 || span.is_empty() {
        single(out, file, span, label, sev, gutter, p);
    } else {
        multi(out, file, (start, last), (l0, l1), label, sev, gutter, p);
    }
}

fn single(
    out: &mut String,
    file: &SourceFile,
    span: Span,
    label: Option<&str>,
    sev: Severity,
    gutter: usize,
    p: &Paint,
) {
    let line = file.line_index(span.start as usize);
    let base = file.line_start(line);
    let shown = Shown::new(file.line_text(line));
    let c0 = shown.col(span.start as usize - base);
    let c1 = shown
        .col((span.end as usize).saturating_sub(base))
        .max(c0 + 1);
    let (text, shift, shown_end) = shown.window(c0);
    let width = c1.min(shown_end.max(c0 + 1)) - c0;
    let _ = writeln!(out, "{} {} {text}", number(line, gutter, p), p.blue("|"));
    let tail = label.map(|l| format!(" {l}")).unwrap_or_default();
    let _ = writeln!(
        out,
        "{:w$} {} {}{}",
        "",
        p.blue("|"),
        " ".repeat(place(c0, shift)),
        p.sev(sev, &format!("{}{tail}", "^".repeat(width.max(1)))),
        w = gutter
    );
}

#[allow(clippy::too_many_arguments)]
fn multi(
    out: &mut String,
    file: &SourceFile,
    (start, last): (usize, usize),
    (l0, l1): (usize, usize),
    label: Option<&str>,
    sev: Severity,
    gutter: usize,
    p: &Paint,
) {
    let bar = p.blue("|");
    let first = Shown::new(file.line_text(l0));
    let c0 = first.col(start - file.line_start(l0));
    let (text, shift, _) = first.window(c0);
    let indent_only = file
        .line_text(l0)
        .get(..start - file.line_start(l0))
        .is_some_and(|s| s.chars().all(char::is_whitespace));
    if indent_only {
        let _ = writeln!(
            out,
            "{} {bar} {} {text}",
            number(l0, gutter, p),
            p.sev(sev, "/")
        );
    } else {
        let _ = writeln!(out, "{} {bar}   {text}", number(l0, gutter, p));
        let under = format!("{}^", "_".repeat(place(c0, shift) + 1));
        let _ = writeln!(out, "{:w$} {bar}  {}", "", p.sev(sev, &under), w = gutter);
    }
    let side = p.sev(sev, "|");
    let inner: Vec<usize> = (l0 + 1..l1).collect();
    let elide = inner.len() > MAX_LINES;
    for (k, &l) in inner.iter().enumerate() {
        if elide && k == 2 {
            let _ = writeln!(out, "{:w$} {bar} {side} ...", "", w = gutter);
        }
        if elide && (2..inner.len() - 2).contains(&k) {
            continue;
        }
        let (text, _, _) = Shown::new(file.line_text(l)).window(0);
        let _ = writeln!(out, "{} {bar} {side} {text}", number(l, gutter, p));
    }
    let end = Shown::new(file.line_text(l1));
    let c1 = end.col(last - file.line_start(l1));
    let (text, shift, _) = end.window(c1);
    let _ = writeln!(out, "{} {bar} {side} {text}", number(l1, gutter, p));
    let tail = label.map(|l| format!(" {l}")).unwrap_or_default();
    let under = format!("|{}^{tail}", "_".repeat(place(c1, shift) + 1));
    let _ = writeln!(out, "{:w$} {bar} {}", "", p.sev(sev, &under), w = gutter);
}

fn number(line: usize, gutter: usize, p: &Paint) -> String {
    p.blue(&format!("{:>w$}", line + 1, w = gutter))
}

pub(super) struct Paint {
    pub(super) on: bool,
}

impl Paint {
    pub(super) fn wrap(&self, code: &str, text: &str) -> String {
        if self.on {
            format!("\x1b[{code}m{text}\x1b[0m")
        } else {
            text.to_string()
        }
    }
    pub(super) fn sev(&self, s: Severity, text: &str) -> String {
        let code = match s {
            Severity::Error => "1;31",
            Severity::Warning => "1;33",
            Severity::Info => "1;36",
        };
        self.wrap(code, text)
    }
    pub(super) fn blue(&self, text: &str) -> String {
        self.wrap("1;34", text)
    }
    pub(super) fn bold(&self, text: &str) -> String {
        self.wrap("1", text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceMap;

    fn render(text: &str, start: usize, end: usize) -> String {
        let mut sm = SourceMap::new();
        let id = sm.add("f", None, text);
        let mut out = String::new();
        let f = sm.get(id).unwrap();
        let gutter = (f.line_index(end.saturating_sub(1).max(start)) + 1)
            .to_string()
            .len();
        write(
            &mut out,
            f,
            Span::new(id, start, end),
            Some("here"),
            Severity::Error,
            gutter,
            &Paint { on: false },
        );
        out
    }

    #[test]
    fn carets_count_display_columns() {
        // 世界 are two columns each; the caret stands under `x`
        let t = "<a n=\"世界x\"/>";
        let x = t.find('x').unwrap();
        let out = render(t, x, x + 1);
        // `<a n="` is 6 columns and 世界 4: the caret is at column 10
        let expected = format!("  |\n1 | <a n=\"世界x\"/>\n  | {}^ here\n", " ".repeat(10));
        assert_eq!(out, expected);
        // a control character is shown escaped, and counted as shown
        let t = "<a n=\"\u{1b}[2Jx\"/>";
        let x = t.find('x').unwrap();
        let out = render(t, x, x + 1);
        assert!(out.contains("<a n=\"\\u{1b}[2Jx\"/>"), "{out}");
        assert!(out.ends_with("              ^ here\n"), "{out:?}");
        assert!(!out.contains('\u{1b}'));
    }

    #[test]
    fn multi_line_spans_show_their_first_and_last_line() {
        let t = "<robot>\n  <link name=\"a\">\n    <visual/>\n  </link>\n</robot>\n";
        let s = t.find("<link").unwrap();
        let e = t.find("</link>").unwrap() + "</link>".len();
        let out = render(t, s, e);
        assert_eq!(
            out,
            "  |\n2 | /   <link name=\"a\">\n3 | |     <visual/>\n4 | |   </link>\n  | |_________^ here\n"
        );
        let s = t.find("name").unwrap();
        let out = render(t, s, e);
        assert_eq!(
            out,
            "  |\n2 |     <link name=\"a\">\n  |  _________^\n3 | |     <visual/>\n4 | |   </link>\n  | |_________^ here\n"
        );
        // a long span elides its middle
        let t: String = (0..20).map(|i| format!("line {i}\n")).collect();
        let out = render(&t, 0, t.len() - 1);
        assert!(out.contains(" | | ...\n"), "{out}");
        assert_eq!(out.lines().count(), 9, "{out}");
    }

    #[test]
    fn long_lines_are_cut_around_the_caret() {
        let t = format!("{}X{}", "a".repeat(500), "b".repeat(500));
        let out = render(&t, 500, 501);
        let lines: Vec<&str> = out.lines().collect();
        assert!(lines[1].starts_with("1 | ...") && lines[1].ends_with("..."));
        let caret = lines[2].find('^').unwrap();
        assert_eq!(lines[1].as_bytes()[caret], b'X');
        // a span longer than the part shown stops at its end
        let out = render(&t, 10, 990);
        let carets = out.lines().nth(2).unwrap().matches('^').count();
        assert!(carets <= MAX_WIDTH, "{carets}");
    }
}
