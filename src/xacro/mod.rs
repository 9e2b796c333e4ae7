//! Native xacro support.
//!
//! [`eval`] holds the pure expression machinery: the Python-subset
//! evaluator used for `${…}`, the `$(…)` substitution-arg parser, literal
//! typing of property values, Python `str()` formatting and `load_yaml`.

pub mod eval;
pub mod expand;
