//! Turning file bytes into text.

/// Why bytes are not usable text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DecodeError {
    /// Byte offset of the problem.
    pub offset: usize,
    /// 1-based line of the problem (counting `\n` before it).
    pub line: usize,
    pub message: String,
    /// The bytes look binary (a NUL byte): nothing of them should be shown.
    pub binary: bool,
}

/// [`decode`] of bytes the caller gives away: the text reuses their buffer
/// (a 13 MB file is not copied once more). Bytes that [`decode`] refuses
/// come back unchanged, for its diagnostic.
pub fn decode_owned(mut bytes: Vec<u8>) -> Result<(String, bool), Vec<u8>> {
    const BOM: [u8; 3] = [0xEF, 0xBB, 0xBF];
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(bytes);
    }
    let bom = bytes.starts_with(&BOM);
    if bom {
        bytes.drain(..BOM.len());
    }
    match String::from_utf8(bytes) {
        Ok(s) => Ok((s, bom)),
        Err(e) => {
            let mut bytes = e.into_bytes();
            if bom {
                bytes.splice(0..0, BOM);
            }
            Err(bytes)
        }
    }
}

/// Decodes UTF-8 (with or without a byte order mark). Returns the text and
/// whether a BOM was stripped.
pub fn decode(bytes: &[u8]) -> Result<(String, bool), DecodeError> {
    decode_owned(bytes.to_vec()).map_err(|_| why_not_text(bytes))
}

/// Why [`decode_owned`] refused `bytes`.
fn why_not_text(bytes: &[u8]) -> DecodeError {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return DecodeError {
            offset: 0,
            line: 1,
            message: "the file is UTF-16; URDF tools read UTF-8 only".into(),
            binary: false,
        };
    }
    let body = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    // decode_owned refused it, so the body is not UTF-8.
    let at = std::str::from_utf8(body)
        .err()
        .map_or(0, |e| e.valid_up_to());
    let line = 1 + body
        .get(..at)
        .map_or(0, |p| p.iter().filter(|&&b| b == b'\n').count());
    let byte = body.get(at).copied().unwrap_or(0);
    // Markup starts with `<`: a file whose valid prefix does not
    // (an invalid byte first, or text first) is binary, and none
    // of it is shown.
    let markup = std::str::from_utf8(body.get(..at).unwrap_or(&[]))
        .is_ok_and(|p| p.trim_start().starts_with('<'));
    let looks_binary = !markup || body.iter().take(512).any(|&b| b == 0);
    let message = if looks_binary {
        format!("the file is binary, not XML text (byte 0x{byte:02X} at offset {at} is not UTF-8)")
    } else {
        format!("invalid UTF-8 byte 0x{byte:02X}")
    };
    DecodeError {
        offset: at,
        line,
        message,
        binary: looks_binary,
    }
}

/// Why decoded text is not XML at a glance, or `None`: binary (a NUL
/// byte, which XML forbids), or text that does not start with `<`. The
/// reason says what the file is and quotes at most its first
/// [`QUOTED`] characters, escaped, never its content (a file such as
/// `/proc/self/environ` holds secrets).
pub fn not_xml(text: &str) -> Option<NotXml> {
    // (the `memchr` crate's search: this reads every input file whole)
    if let Some(i) = memchr::memchr(0, text.as_bytes()) {
        return Some(NotXml {
            binary: true,
            message: format!("the file is binary, not XML (a NUL byte at offset {i})"),
        });
    }
    let body = text.trim_start_matches('\u{feff}').trim_start();
    let first = body.chars().next()?;
    if first == '<' {
        return None;
    }
    let head: String = body
        .chars()
        .take(QUOTED)
        .flat_map(char::escape_debug)
        .collect();
    let more = if body.chars().nth(QUOTED).is_some() {
        "…"
    } else {
        ""
    };
    Some(NotXml {
        binary: false,
        message: format!("the file is not XML: it starts with `{head}{more}`, not `<`"),
    })
}

/// How many characters of a file that is not XML a message quotes.
pub const QUOTED: usize = 16;

/// What [`not_xml`] found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NotXml {
    pub binary: bool,
    pub message: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes() {
        assert_eq!(decode(b"<a/>").unwrap(), ("<a/>".into(), false));
        for bytes in [
            &b"<a/>"[..],
            b"\xEF\xBB\xBF<a/>",
            b"\xFF\xFE<\0a\0",
            b"\xEF\xBB\xBF<a>\xC3\x28</a>",
            b"",
        ] {
            match decode_owned(bytes.to_vec()) {
                Ok(got) => assert_eq!(Ok(got), decode(bytes)),
                Err(back) => {
                    assert_eq!(back, bytes);
                    assert!(decode(bytes).is_err());
                }
            }
        }
        assert_eq!(decode(b"\xEF\xBB\xBF<a/>").unwrap(), ("<a/>".into(), true));
        assert!(
            decode(b"\xFF\xFE<\0a\0")
                .unwrap_err()
                .message
                .contains("UTF-16")
        );
        assert!(not_xml("<robot/>").is_none() && not_xml("  \n<a/>").is_none());
        assert!(not_xml("").is_none());
        let env = "PATH=/usr/bin\0SECRET_TOKEN=hunter2\0";
        let n = not_xml(env).unwrap();
        assert!(n.binary && !n.message.contains("PATH"), "{n:?}");
        let n = not_xml("SECRET_TOKEN=hunter2 and more text\n").unwrap();
        assert!(!n.binary && !n.message.contains("hunter2"), "{n:?}");
        assert!(n.message.contains("`SECRET_TOKEN=hun…`"), "{n:?}");
        let e = decode(b"<a>\n\xC3\x28</a>").unwrap_err();
        assert_eq!((e.offset, e.line), (4, 2));
        assert!(!e.binary);
        // text that is not markup, then a byte that is not UTF-8: binary,
        // and the text before the byte is not shown
        for bytes in [&b"SECRET=hunter2\n\xB5"[..], b"\xFF<a/>", b"  x\xC3\x28"] {
            let e = decode(bytes).unwrap_err();
            assert!(e.binary && !e.message.contains("hunter2"), "{e:?}");
        }
        assert!(
            decode(b"\x7fELF\x00\x00\xff")
                .unwrap_err()
                .message
                .contains("binary")
        );
    }
}
