//! Turning file bytes into text.

/// Why bytes are not usable text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DecodeError {
    /// Byte offset of the problem.
    pub offset: usize,
    /// 1-based line of the problem (counting `\n` before it).
    pub line: usize,
    pub message: String,
}

/// Decodes UTF-8 (with or without a byte order mark). Returns the text and
/// whether a BOM was stripped.
pub fn decode(bytes: &[u8]) -> Result<(String, bool), DecodeError> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(DecodeError {
            offset: 0,
            line: 1,
            message: "the file is UTF-16; URDF tools read UTF-8 only".into(),
        });
    }
    let (body, bom) = match bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        Some(rest) => (rest, true),
        None => (bytes, false),
    };
    match std::str::from_utf8(body) {
        Ok(s) => Ok((s.to_string(), bom)),
        Err(e) => {
            let at = e.valid_up_to();
            let line = 1 + body
                .get(..at)
                .map_or(0, |p| p.iter().filter(|&&b| b == b'\n').count());
            let looks_binary = body.iter().take(512).any(|&b| b == 0);
            let message = if looks_binary {
                "the file is binary, not XML text".to_string()
            } else {
                format!(
                    "invalid UTF-8 byte 0x{:02X}",
                    body.get(at).copied().unwrap_or(0)
                )
            };
            Err(DecodeError {
                offset: at,
                line,
                message,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes() {
        assert_eq!(decode(b"<a/>").unwrap(), ("<a/>".into(), false));
        assert_eq!(decode(b"\xEF\xBB\xBF<a/>").unwrap(), ("<a/>".into(), true));
        assert!(
            decode(b"\xFF\xFE<\0a\0")
                .unwrap_err()
                .message
                .contains("UTF-16")
        );
        let e = decode(b"<a>\n\xC3\x28</a>").unwrap_err();
        assert_eq!((e.offset, e.line), (4, 2));
        assert!(
            decode(b"\x7fELF\x00\x00\xff")
                .unwrap_err()
                .message
                .contains("binary")
        );
    }
}
