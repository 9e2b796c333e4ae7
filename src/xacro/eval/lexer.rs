//! Tokenizer for the Python expression subset.
//!
//! Follows Python 3's lexical rules for the tokens that can occur in an
//! `eval()` expression: numbers (with PEP 515 underscores, `0x`/`0o`/`0b`),
//! string literals with prefixes and escapes, names, operators, comments and
//! line continuations. A newline outside brackets is a syntax error, as it is
//! for `compile(…, 'eval')`.

use super::error::{ErrorKind, EvalError, EvalResult};

/// One token kind.
#[derive(Debug, Clone, PartialEq)]
pub enum Tok {
    /// An integer literal.
    Int(i64),
    /// A float literal.
    Float(f64),
    /// An imaginary literal (`2j`).
    Imag(f64),
    /// A (non-bytes) string literal, escapes already processed.
    Str(String),
    /// An identifier or keyword.
    Name(String),
    /// An operator or delimiter.
    Op(&'static str),
    /// End of input.
    End,
}

/// A token with the byte offset where it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    /// The token.
    pub tok: Tok,
    /// Byte offset in the source.
    pub pos: usize,
}

const OPS3: [&str; 3] = ["**=", "//=", "..."];
const OPS2: [&str; 12] = [
    "**", "//", "==", "!=", "<=", ">=", "<<", ">>", "->", ":=", "+=", "-=",
];
const OPS1: [&str; 24] = [
    "+", "-", "*", "/", "%", "<", ">", "(", ")", "[", "]", "{", "}", ",", ":", ".", "~", "&", "|",
    "^", "=", "@", ";", "!",
];

fn syntax(msg: impl Into<String>, pos: usize) -> EvalError {
    EvalError::at(ErrorKind::Syntax, msg, pos)
}

/// Tokenize a whole expression.
pub fn tokenize(src: &str) -> EvalResult<Vec<Token>> {
    let mut lx = Lexer {
        src,
        pos: 0,
        depth: 0,
    };
    let mut out = Vec::new();
    loop {
        let t = lx.next_token()?;
        let end = t.tok == Tok::End;
        out.push(t);
        if end {
            return Ok(out);
        }
    }
}

struct Lexer<'a> {
    src: &'a str,
    pos: usize,
    depth: usize,
}

impl Lexer<'_> {
    fn rest(&self) -> &str {
        self.src.get(self.pos..).unwrap_or("")
    }

    fn peek(&self) -> Option<char> {
        self.rest().chars().next()
    }

    fn peek_at(&self, n: usize) -> Option<char> {
        self.rest().chars().nth(n)
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        Some(c)
    }

    fn skip_trivia(&mut self) -> EvalResult<()> {
        while let Some(c) = self.peek() {
            match c {
                ' ' | '\t' | '\x0c' | '\r' => {
                    self.bump();
                }
                '\n' if self.depth > 0 => {
                    self.bump();
                }
                '\n' => return Err(syntax("invalid syntax", self.pos)),
                '\\' if matches!(self.peek_at(1), Some('\n')) => {
                    self.pos += 2;
                }
                '\\' if self.rest().starts_with("\\\r\n") => {
                    self.pos += 3;
                }
                '#' => {
                    while let Some(c) = self.peek() {
                        if c == '\n' {
                            break;
                        }
                        self.bump();
                    }
                }
                _ => return Ok(()),
            }
        }
        Ok(())
    }

    fn next_token(&mut self) -> EvalResult<Token> {
        self.skip_trivia()?;
        let pos = self.pos;
        let Some(c) = self.peek() else {
            return Ok(Token { tok: Tok::End, pos });
        };
        let tok = if c.is_ascii_digit()
            || (c == '.' && self.peek_at(1).is_some_and(|d| d.is_ascii_digit()))
        {
            self.number()?
        } else if c == '\'' || c == '"' {
            Tok::Str(self.string("")?)
        } else if is_ident_start(c) {
            self.name_or_prefixed_string()?
        } else {
            self.operator()?
        };
        Ok(Token { tok, pos })
    }

    fn name_or_prefixed_string(&mut self) -> EvalResult<Tok> {
        let start = self.pos;
        while self.peek().is_some_and(is_ident_continue) {
            self.bump();
        }
        let name = self.src.get(start..self.pos).unwrap_or("");
        let lower = name.to_ascii_lowercase();
        let is_prefix = matches!(
            lower.as_str(),
            "r" | "u" | "b" | "br" | "rb" | "f" | "fr" | "rf"
        );
        if is_prefix && matches!(self.peek(), Some('\'' | '"')) {
            if lower.contains('b') {
                return Err(EvalError::at(
                    ErrorKind::Unsupported,
                    "bytes literals are not supported",
                    start,
                ));
            }
            let s = self.string(&lower)?;
            // `}` can never reach an expression (xacro's lexer stops at it),
            // so only placeholder-free f-strings are meaningful.
            if lower.contains('f') && (s.contains('{') || s.contains('}')) {
                return Err(EvalError::at(
                    ErrorKind::Unsupported,
                    "f-string placeholders are not supported",
                    start,
                ));
            }
            return Ok(Tok::Str(s));
        }
        Ok(Tok::Name(name.to_string()))
    }

    fn operator(&mut self) -> EvalResult<Tok> {
        let rest = self.rest();
        let found = OPS3
            .iter()
            .chain(OPS2.iter())
            .chain(OPS1.iter())
            .find(|op| rest.starts_with(**op));
        let Some(op) = found else {
            let c = self.peek().unwrap_or('?');
            return Err(syntax(format!("invalid character '{c}'"), self.pos));
        };
        match *op {
            "(" | "[" | "{" => self.depth += 1,
            ")" | "]" | "}" => self.depth = self.depth.saturating_sub(1),
            _ => {}
        }
        self.pos += op.len();
        Ok(Tok::Op(op))
    }

    /// Scan digits of `radix` with PEP 515 underscores; returns them without `_`.
    fn digits(&mut self, radix: u32, allow_leading_underscore: bool) -> EvalResult<String> {
        let mut out = String::new();
        let mut last_underscore = false;
        while let Some(c) = self.peek() {
            if c == '_' {
                if last_underscore || (out.is_empty() && !allow_leading_underscore) {
                    return Err(syntax("invalid decimal literal", self.pos));
                }
                last_underscore = true;
            } else if c.is_digit(radix) {
                out.push(c);
                last_underscore = false;
            } else if c.is_ascii_alphanumeric() && radix != 10 {
                return Err(syntax(format!("invalid digit '{c}' in literal"), self.pos));
            } else {
                break;
            }
            self.bump();
        }
        if last_underscore {
            return Err(syntax("invalid decimal literal", self.pos));
        }
        Ok(out)
    }

    fn number(&mut self) -> EvalResult<Tok> {
        let start = self.pos;
        if self.peek() == Some('0') {
            let radix = match self.peek_at(1) {
                Some('x' | 'X') => 16,
                Some('o' | 'O') => 8,
                Some('b' | 'B') => 2,
                _ => 0,
            };
            if radix != 0 {
                self.pos += 2;
                let ds = self.digits(radix, true)?;
                if ds.is_empty() {
                    return Err(syntax("invalid literal", start));
                }
                return i64::from_str_radix(&ds, radix)
                    .map(Tok::Int)
                    .map_err(|_| EvalError::int_overflow().or_at(start));
            }
        }
        let int_part = self.digits(10, false)?;
        let mut is_float = false;
        let mut text = int_part.clone();
        if self.peek() == Some('.') {
            self.bump();
            is_float = true;
            text.push('.');
            if self.peek().is_some_and(|c| c.is_ascii_digit()) {
                text.push_str(&self.digits(10, false)?);
            }
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            let sign_len = usize::from(matches!(self.peek_at(1), Some('+' | '-')));
            if self
                .peek_at(1 + sign_len)
                .is_some_and(|c| c.is_ascii_digit())
            {
                is_float = true;
                text.push('e');
                self.bump();
                if sign_len == 1 {
                    text.push(self.bump().unwrap_or('+'));
                }
                text.push_str(&self.digits(10, false)?);
            }
        }
        if matches!(self.peek(), Some('j' | 'J')) {
            self.bump();
            return text
                .parse::<f64>()
                .map(Tok::Imag)
                .map_err(|_| syntax("invalid imaginary literal", start));
        }
        if is_float {
            return text
                .parse::<f64>()
                .map(Tok::Float)
                .map_err(|_| syntax("invalid float literal", start));
        }
        if int_part.len() > 1 && int_part.starts_with('0') && int_part.bytes().any(|b| b != b'0') {
            return Err(syntax(
                "leading zeros in decimal integer literals are not permitted",
                start,
            ));
        }
        int_part
            .parse::<i64>()
            .map(Tok::Int)
            .map_err(|_| EvalError::int_overflow().or_at(start))
    }

    fn string(&mut self, prefix: &str) -> EvalResult<String> {
        let start = self.pos;
        let raw = prefix.contains('r');
        let quote = self.bump().unwrap_or('\'');
        let triple = self.peek() == Some(quote) && self.peek_at(1) == Some(quote);
        if triple {
            self.pos += 2;
        }
        let mut out = String::new();
        loop {
            let Some(c) = self.bump() else {
                return Err(syntax("unterminated string literal", start));
            };
            if c == quote {
                if !triple {
                    return Ok(out);
                }
                if self.peek() == Some(quote) && self.peek_at(1) == Some(quote) {
                    self.pos += 2;
                    return Ok(out);
                }
                out.push(c);
            } else if c == '\n' && !triple {
                return Err(syntax("unterminated string literal", start));
            } else if c == '\\' {
                self.escape(raw, &mut out, start)?;
            } else {
                out.push(c);
            }
        }
    }

    fn escape(&mut self, raw: bool, out: &mut String, start: usize) -> EvalResult<()> {
        let esc_pos = self.pos - 1;
        let Some(c) = self.bump() else {
            return Err(syntax("unterminated string literal", start));
        };
        if raw {
            out.push('\\');
            out.push(c);
            return Ok(());
        }
        let simple = match c {
            '\n' => Some(None),
            '\\' => Some(Some('\\')),
            '\'' => Some(Some('\'')),
            '"' => Some(Some('"')),
            'a' => Some(Some('\x07')),
            'b' => Some(Some('\x08')),
            'f' => Some(Some('\x0c')),
            'n' => Some(Some('\n')),
            'r' => Some(Some('\r')),
            't' => Some(Some('\t')),
            'v' => Some(Some('\x0b')),
            _ => None,
        };
        if let Some(ch) = simple {
            out.extend(ch);
            return Ok(());
        }
        match c {
            '0'..='7' => {
                let mut v = c.to_digit(8).unwrap_or(0);
                for _ in 0..2 {
                    match self.peek().and_then(|d| d.to_digit(8)) {
                        Some(d) => {
                            v = v * 8 + d;
                            self.bump();
                        }
                        None => break,
                    }
                }
                out.push(char::from_u32(v).unwrap_or('\u{fffd}'));
            }
            'x' => out.push(self.hex_escape(2, esc_pos)?),
            'u' => out.push(self.hex_escape(4, esc_pos)?),
            'U' => out.push(self.hex_escape(8, esc_pos)?),
            'N' => {
                return Err(EvalError::at(
                    ErrorKind::Unsupported,
                    "\\N{…} escapes are not supported",
                    esc_pos,
                ));
            }
            other => {
                out.push('\\');
                out.push(other);
            }
        }
        Ok(())
    }

    fn hex_escape(&mut self, n: usize, esc_pos: usize) -> EvalResult<char> {
        let mut v: u32 = 0;
        for _ in 0..n {
            let d = self
                .peek()
                .and_then(|d| d.to_digit(16))
                .ok_or_else(|| syntax("truncated \\xXX escape", esc_pos))?;
            v = v * 16 + d;
            self.bump();
        }
        char::from_u32(v).ok_or_else(|| syntax("illegal Unicode character", esc_pos))
    }
}

/// Whether `c` may start an identifier.
pub fn is_ident_start(c: char) -> bool {
    c == '_' || c.is_alphabetic()
}

/// Whether `c` may continue an identifier.
pub fn is_ident_continue(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        tokenize(s)
            .map(|v| v.into_iter().map(|t| t.tok).collect())
            .unwrap_or_default()
    }

    #[test]
    fn numbers() {
        assert_eq!(toks("1_000"), vec![Tok::Int(1000), Tok::End]);
        assert_eq!(toks("0x_ff"), vec![Tok::Int(255), Tok::End]);
        assert_eq!(toks("1e-3"), vec![Tok::Float(1e-3), Tok::End]);
        assert_eq!(toks(".5"), vec![Tok::Float(0.5), Tok::End]);
        assert_eq!(toks("1."), vec![Tok::Float(1.0), Tok::End]);
        assert!(tokenize("1__0").is_err());
        assert!(tokenize("1_").is_err());
        assert!(tokenize("012").is_err());
        assert_eq!(toks("00"), vec![Tok::Int(0), Tok::End]);
    }

    #[test]
    fn strings() {
        assert_eq!(toks(r"'a\nb'"), vec![Tok::Str("a\nb".into()), Tok::End]);
        assert_eq!(toks(r"r'a\nb'"), vec![Tok::Str("a\\nb".into()), Tok::End]);
        assert_eq!(
            toks(r#""\x41\u00e9""#),
            vec![Tok::Str("Aé".into()), Tok::End]
        );
        assert!(tokenize("'abc").is_err());
    }

    #[test]
    fn newline_rules() {
        assert!(tokenize("1 +\n 2").is_err());
        assert!(tokenize("(1 +\n 2)").is_ok());
        assert!(tokenize("1 + \\\n 2").is_ok());
    }
}
