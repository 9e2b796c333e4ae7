//! Resource limits that keep hostile or buggy expressions from hanging or
//! exhausting memory or stack.

/// Limits applied while parsing and evaluating one expression.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Maximum expression length in bytes.
    pub max_expr_len: usize,
    /// Maximum syntactic nesting depth (brackets, unary chains, …).
    pub max_depth: usize,
    /// Maximum dynamic evaluation depth (nested evaluation + lambda calls).
    pub max_eval_depth: usize,
    /// Maximum depth of nested lambda calls.
    pub max_call_depth: usize,
    /// Maximum length of a produced string (bytes) or container (items).
    pub max_size: usize,
    /// Maximum number of evaluation steps (nodes visited + loop iterations).
    pub max_steps: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_expr_len: 1 << 20,
            max_depth: 100,
            max_eval_depth: 400,
            max_call_depth: 64,
            max_size: 16 << 20,
            max_steps: 20_000_000,
        }
    }
}
