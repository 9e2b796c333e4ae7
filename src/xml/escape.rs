//! Character references and escaping.

/// Why a reference could not be replaced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RefError {
    /// Byte offset of the `&` in the raw text.
    pub offset: usize,
    pub len: usize,
    pub message: String,
}

/// Replaces the five predefined entities and character references.
/// In attribute values (`attr = true`) literal tabs, newlines and carriage
/// returns become spaces, as XML 1.0 §3.3.3 requires (references to them
/// are kept).
/// Text with nothing to replace is borrowed, not copied.
pub fn unescape(raw: &str, attr: bool) -> Result<std::borrow::Cow<'_, str>, RefError> {
    if !(raw.contains('&') || attr && raw.contains(['\t', '\n', '\r'])) {
        return Ok(std::borrow::Cow::Borrowed(raw));
    }
    let mut out = String::with_capacity(raw.len());
    let mut rest = raw;
    let mut base = 0;
    while let Some(i) = rest.find(|c| c == '&' || (attr && matches!(c, '\t' | '\n' | '\r'))) {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        if !tail.starts_with('&') {
            // CRLF counts as one line break.
            let skip = if tail.starts_with("\r\n") { 2 } else { 1 };
            out.push(' ');
            rest = &tail[skip..];
            base += i + skip;
            continue;
        }
        let Some(semi) = tail.find(';').filter(|&s| s <= 40) else {
            return Err(RefError {
                offset: base + i,
                len: 1,
                message:
                    "`&` must start a reference like `&amp;`; write `&amp;` for a literal ampersand"
                        .into(),
            });
        };
        let name = &tail[1..semi];
        match resolve(name) {
            Some(c) => out.push(c),
            None => {
                let message = if name.starts_with('#') {
                    format!("`&{name};` is not a valid character reference")
                } else {
                    format!(
                        "unknown entity `&{name};` (only &lt; &gt; &amp; &apos; &quot; and character references are allowed; DTD entities are not expanded)"
                    )
                };
                return Err(RefError {
                    offset: base + i,
                    len: semi + 1,
                    message,
                });
            }
        }
        rest = &tail[semi + 1..];
        base += i + semi + 1;
    }
    out.push_str(rest);
    Ok(std::borrow::Cow::Owned(out))
}

fn resolve(name: &str) -> Option<char> {
    match name {
        "lt" => Some('<'),
        "gt" => Some('>'),
        "amp" => Some('&'),
        "apos" => Some('\''),
        "quot" => Some('"'),
        _ => {
            let num = name.strip_prefix('#')?;
            let code = match num.strip_prefix('x') {
                Some(hex) => u32::from_str_radix(hex, 16).ok()?,
                None => num.parse::<u32>().ok()?,
            };
            char::from_u32(code).filter(|&c| is_xml_char(c))
        }
    }
}

fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r') || c >= ' '
}

/// Escapes text content (`&`, `<`, `>`).
pub fn escape_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            _ => out.push(c),
        }
    }
    out
}

/// Text for generated markup (SVG, HTML): content and attribute values
/// in double quotes: `& < > " '`
/// escaped, and characters XML 1.0 cannot carry at all (control characters,
/// unpaired surrogates cannot occur in `str`) replaced by U+FFFD.
pub fn escape_markup(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    escape_markup_into(&mut out, s);
    out
}

/// [`escape_markup`] appended to `out` (no string of its own; text with
/// nothing to escape is copied in one step).
pub fn escape_markup_into(out: &mut String, s: &str) {
    let plain = |b: u8| b >= 0x20 && !matches!(b, b'&' | b'<' | b'>' | b'"' | b'\'' | 0xEF);
    if s.bytes().all(plain) {
        out.push_str(s);
        return;
    }
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push(' '),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
}

/// Escapes an attribute value for double quotes; whitespace that would be
/// normalised away is written as character references.
pub fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    escape_attr_into(&mut out, s);
    out
}

/// [`escape_attr`] appended to `out` (no string of its own; a value with
/// nothing to escape, as every number, is copied in one step).
pub fn escape_attr_into(out: &mut String, s: &str) {
    if !s
        .bytes()
        .any(|b| matches!(b, b'&' | b'<' | b'>' | b'"' | b'\n' | b'\r' | b'\t'))
    {
        out.push_str(s);
        return;
    }
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            _ => out.push(c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references() {
        assert_eq!(
            unescape("a &amp; b &#x41;&#66;", false).unwrap(),
            "a & b AB"
        );
        assert_eq!(unescape("1\n2\t3", true).unwrap(), "1 2 3");
        assert_eq!(unescape("1\r\n2", true).unwrap(), "1 2");
        assert_eq!(unescape("1\n2", false).unwrap(), "1\n2");
        assert_eq!(unescape("&#10;", true).unwrap(), "\n");
        let e = unescape("x &lol9; y", false).unwrap_err();
        assert_eq!(e.offset, 2);
        assert_eq!(e.len, 6);
        assert!(unescape("a & b", false).is_err());
        assert!(unescape("&#0;", false).is_err());
        assert_eq!(escape_attr("a\"<&\n"), "a&quot;&lt;&amp;&#10;");
    }
}
