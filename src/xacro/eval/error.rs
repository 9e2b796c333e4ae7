//! Evaluation errors.
//!
//! Messages follow the text of the corresponding Python exception where
//! practical (`name 'b' is not defined`, `division by zero`, …), so that
//! diagnostics read like the reference xacro's.

use std::fmt;

/// The Python exception class an error corresponds to (or a capstan limit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// `SyntaxError`: the expression could not be parsed.
    Syntax,
    /// `NameError`: an unknown name.
    Name,
    /// `TypeError`.
    Type,
    /// `ValueError`.
    Value,
    /// `ZeroDivisionError`.
    ZeroDivision,
    /// `IndexError`.
    Index,
    /// `KeyError`.
    Key,
    /// `AttributeError`.
    Attribute,
    /// `OverflowError`, also used for integers outside the 64-bit range.
    Overflow,
    /// A capstan resource limit (length, depth, size, steps) was hit.
    Limit,
    /// A `$(…)` substitution failed.
    Subst,
    /// An error raised on purpose by `xacro.fatal()` or a xacro rule.
    Xacro,
    /// A file could not be read (reported by the host).
    Io,
    /// A YAML document could not be parsed.
    Yaml,
    /// A feature of Python that capstan does not implement.
    Unsupported,
}

impl ErrorKind {
    /// The Python exception name for this kind.
    pub fn python_name(self) -> &'static str {
        match self {
            ErrorKind::Syntax => "SyntaxError",
            ErrorKind::Name => "NameError",
            ErrorKind::Type => "TypeError",
            ErrorKind::Value => "ValueError",
            ErrorKind::ZeroDivision => "ZeroDivisionError",
            ErrorKind::Index => "IndexError",
            ErrorKind::Key => "KeyError",
            ErrorKind::Attribute => "AttributeError",
            ErrorKind::Overflow => "OverflowError",
            ErrorKind::Limit => "LimitError",
            ErrorKind::Subst => "SubstitutionException",
            ErrorKind::Xacro => "XacroException",
            ErrorKind::Io => "IOError",
            ErrorKind::Yaml => "YAMLError",
            ErrorKind::Unsupported => "NotImplementedError",
        }
    }
}

/// An error from lexing, parsing, evaluating or substituting.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalError {
    /// What went wrong, as a Python exception class.
    pub kind: ErrorKind,
    /// The message, without location.
    pub message: String,
    /// Byte offset within the expression source where the error was detected.
    pub offset: Option<usize>,
    /// Extra context lines, innermost first (e.g. `when evaluating expression 'a + b'`).
    pub context: Vec<String>,
    /// The resource limit hit, for [`ErrorKind::Limit`].
    pub limit: Option<crate::diag::Limit>,
}

/// Shorthand for results in this module.
pub type EvalResult<T> = Result<T, EvalError>;

impl EvalError {
    /// A new error without an offset.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        EvalError {
            kind,
            message: message.into(),
            offset: None,
            context: Vec::new(),
            limit: None,
        }
    }

    /// A new error at a byte offset.
    pub fn at(kind: ErrorKind, message: impl Into<String>, offset: usize) -> Self {
        EvalError {
            offset: Some(offset),
            ..EvalError::new(kind, message)
        }
    }

    /// Set the offset if none is set yet (inner offsets win).
    pub fn or_at(mut self, offset: usize) -> Self {
        if self.offset.is_none() {
            self.offset = Some(offset);
        }
        self
    }

    /// Append a context line.
    pub fn with_context(mut self, line: impl Into<String>) -> Self {
        self.context.push(line.into());
        self
    }

    /// `TypeError` shorthand.
    pub fn type_err(message: impl Into<String>) -> Self {
        EvalError::new(ErrorKind::Type, message)
    }

    /// `ValueError` shorthand.
    pub fn value_err(message: impl Into<String>) -> Self {
        EvalError::new(ErrorKind::Value, message)
    }

    /// `limit` was exceeded: `what` says how.
    pub fn limit(limit: crate::diag::Limit, what: impl std::fmt::Display) -> Self {
        EvalError {
            limit: Some(limit),
            ..EvalError::new(ErrorKind::Limit, limit.message(what))
        }
    }

    /// Integer overflow beyond the supported 64-bit range.
    pub fn int_overflow() -> Self {
        EvalError::new(
            ErrorKind::Overflow,
            "integer result outside the 64-bit range supported by capstan",
        )
    }

    /// Unsupported-feature shorthand.
    pub fn unsupported(message: impl Into<String>) -> Self {
        EvalError::new(ErrorKind::Unsupported, message)
    }
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)?;
        if let Some(off) = self.offset {
            write!(f, " (at byte {off})")?;
        }
        for line in &self.context {
            write!(f, "\n{line}")?;
        }
        Ok(())
    }
}

impl std::error::Error for EvalError {}
