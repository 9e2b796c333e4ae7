//! Text from the input, made safe to show: control characters escaped (a
//! newline in a link name must not start a `::error::` workflow command
//! in a CI log, an ESC must not reach the terminal) and long text cut.

use std::borrow::Cow;
use std::fmt::Write;

/// The longest message any format shows, in characters; the rest is cut
/// with a note saying how much (a message quoting a 50 MB line stays short).
pub const MAX_MESSAGE: usize = 2000;

/// The longest piece of input a message quotes, in characters.
pub const MAX_QUOTE: usize = 80;

/// Whether `c` must not be shown as it is: C0 and C1 controls, DEL, the
/// bidirectional overrides and isolates (which reorder what is shown), and
/// the line and paragraph separators.
pub fn is_unsafe(c: char) -> bool {
    matches!(c,
        '\u{0}'..='\u{1f}' | '\u{7f}'..='\u{9f}'
        | '\u{61c}' | '\u{200e}' | '\u{200f}'
        | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}'
        | '\u{2028}' | '\u{2029}')
}

/// How `c` is shown when [`is_unsafe`]: `\n`, `\r`, `\t`, `\0`, else
/// `\u{1b}` (as rustc and ruff show them).
pub fn escape_char(c: char, out: &mut String) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        '\0' => out.push_str("\\0"),
        c => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
    }
}

/// `s` with every [`is_unsafe`] character escaped.
pub fn escape(s: &str) -> Cow<'_, str> {
    if !s.chars().any(is_unsafe) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if is_unsafe(c) {
            escape_char(c, &mut out);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// `s` escaped, except newlines and carriage returns, which the caller
/// encodes itself (GitHub's `%0A`).
pub fn escape_keeping_lines(s: &str) -> Cow<'_, str> {
    if !s.chars().any(|c| is_unsafe(c) && c != '\n' && c != '\r') {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if is_unsafe(c) && c != '\n' && c != '\r' {
            escape_char(c, &mut out);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// `s` cut to at most `max` characters, saying how many were left out.
pub fn truncate(s: &str, max: usize) -> Cow<'_, str> {
    match s.char_indices().nth(max) {
        None => Cow::Borrowed(s),
        Some((i, _)) => {
            let rest = s.get(i..).map_or(0, |r| r.chars().count());
            Cow::Owned(format!(
                "{}… ({rest} more characters)",
                s.get(..i).unwrap_or("")
            ))
        }
    }
}

/// A message as every format shows it: at most [`MAX_MESSAGE`]
/// characters, control characters escaped.
pub fn message(s: &str) -> Cow<'_, str> {
    match truncate(s, MAX_MESSAGE) {
        Cow::Borrowed(b) => escape(b),
        Cow::Owned(o) => Cow::Owned(escape(&o).into_owned()),
    }
}

/// A piece of input quoted in a message: at most [`MAX_QUOTE`] characters
/// (`…` marks a cut), control characters escaped.
pub fn quote(s: &str) -> String {
    let cut = match s.char_indices().nth(MAX_QUOTE) {
        Some((i, _)) => format!("{}…", s.get(..i).unwrap_or("")),
        None => s.to_string(),
    };
    escape(&cut).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controls_are_escaped_like_rustc() {
        assert_eq!(escape("a\nb"), "a\\nb");
        assert_eq!(escape("\u{1b}[31mred\u{7}"), "\\u{1b}[31mred\\u{7}");
        assert_eq!(escape("nul\0 tab\t cr\r"), "nul\\0 tab\\t cr\\r");
        assert_eq!(escape("\u{202e}evil\u{9b}"), "\\u{202e}evil\\u{9b}");
        assert!(matches!(escape("plain é 世界"), Cow::Borrowed(_)));
        assert_eq!(escape_keeping_lines("a\nb\u{1b}"), "a\nb\\u{1b}");
    }

    #[test]
    fn long_text_is_cut() {
        let long = "x".repeat(5000);
        let m = message(&long);
        assert!(m.chars().count() < MAX_MESSAGE + 40, "{}", m.len());
        assert!(m.ends_with("… (3000 more characters)"));
        assert_eq!(quote(&"é".repeat(100)).chars().count(), MAX_QUOTE + 1);
        assert_eq!(quote("a\u{1b}b"), "a\\u{1b}b");
        assert_eq!(truncate("short", 10), "short");
    }
}
