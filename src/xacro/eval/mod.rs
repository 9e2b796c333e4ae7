//! Expression evaluation for xacro, matching the reference Python xacro 2.1.1.
//!
//! * [`eval_text`] substitutes `${…}` and `$(…)` in attribute/text values
//!   exactly like xacro's `eval_text` (single token → typed value).
//! * [`eval_expr`] evaluates one Python expression (xacro's `safe_eval`).
//! * [`py_str`] formats a value as Python's `str()` does — what xacro
//!   writes into the output document.
//! * [`eval_literal`] types a property value (`Table._eval_literal`).
//! * [`load_yaml_str`] is `xacro.load_yaml` on already-read text.
//!
//! The host (the xacro expander) implements [`Scope`] for property lookup,
//! file loading and messages, and [`SubstArgs`] for `$(arg)`, `$(find)`,
//! `$(env)`, `$(dirname)` and `$(cwd)`.
//!
//! Deviations from CPython are listed in `docs/xacro.md`.

pub mod ast;
pub mod builtins;
pub mod complex;
pub mod error;
pub mod format;
pub mod hash;
pub mod host;
pub mod interp;
pub mod lexer;
pub mod limits;
pub mod literal;
pub mod mathmod;
pub mod methods;
pub mod ops;
pub mod parser;
pub mod pyset;
pub mod text;
pub mod value;
pub mod yaml;

pub use builtins::is_global_symbol;
pub use error::{ErrorKind, EvalError, EvalResult};
pub use format::{float_repr, py_repr, py_str, write_py_str};
pub use host::{EmptyScope, MessageLevel, NoSubst, Scope, SubstArgs};
pub use limits::Limits;
pub use literal::{convert_auto, eval_literal, get_boolean_text, get_boolean_value, typed_literal};
pub use parser::parse_expr;
pub use text::{
    Piece, eval_expr, eval_expr_with, eval_extension, eval_text, eval_text_into, eval_text_str,
    eval_text_with, forget_parse_cache, lex_text, resolve_args, text_str,
};
pub use value::{Dict, PyObject, Value};
pub use yaml::{load_yaml_str, parse_yaml};
