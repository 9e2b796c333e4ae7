//! Expansion errors: a message, the source span, and the macro/include
//! stack turned into notes.

use crate::source::Span;

/// A fatal expansion error.
#[derive(Debug, Clone)]
pub struct XError {
    /// Diagnostic code.
    pub code: crate::diag::Code,
    pub message: String,
    pub span: Option<Span>,
    /// Context lines (`when evaluating expression …`, macro stack).
    pub notes: Vec<String>,
    pub help: Option<String>,
}

/// Result shorthand for the expander.
pub type XResult<T> = Result<T, Box<XError>>;

impl XError {
    /// A new error.
    pub fn new(
        code: crate::diag::Code,
        message: impl Into<String>,
        span: Option<Span>,
    ) -> Box<XError> {
        Box::new(XError {
            code,
            message: message.into(),
            span,
            notes: Vec::new(),
            help: None,
        })
    }
}
