//! Traits through which the expander supplies names, files, messages and
//! substitution args.

use super::error::{ErrorKind, EvalError, EvalResult};
use super::value::Value;

/// Severity of a message emitted by `xacro.message()` and friends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MessageLevel {
    /// `xacro.message(...)`
    Message,
    /// `xacro.warning(...)` and deprecation warnings.
    Warning,
    /// `xacro.error(...)`
    Error,
    /// `xacro.print_location()` (text is empty: print the location stack).
    Location,
}

/// The property scope seen by an expression (xacro's `Table` chain).
///
/// Builtins (`math`, `python`, `xacro`, `pi`, `len`, …) are resolved by the
/// evaluator *after* `lookup` returns `None`, so a property may shadow a
/// builtin exactly as in xacro.
pub trait Scope {
    /// Resolve a user-defined name; lazy properties are evaluated here.
    fn lookup(&self, name: &str) -> EvalResult<Option<Value>>;

    /// Read a file for `xacro.load_yaml(path)`: the host resolves `path`
    /// relative to the current file (and records it as a dependency).
    fn load_file(&self, path: &str) -> EvalResult<String> {
        Err(EvalError::new(
            ErrorKind::Io,
            format!("No such file or directory: '{path}' (no file access in this context)"),
        ))
    }

    /// `xacro.abs_filename(path)`: resolve relative to the current file.
    fn abs_filename(&self, path: &str) -> EvalResult<String> {
        Ok(path.to_string())
    }

    /// Emit a message; `print_location` asks for the macro/file stack.
    fn message(&self, level: MessageLevel, text: &str, print_location: bool) {
        let _ = print_location;
        match level {
            MessageLevel::Message => eprintln!("{text}"),
            MessageLevel::Warning => eprintln!("warning: {text}"),
            MessageLevel::Error => eprintln!("error: {text}"),
            MessageLevel::Location => {}
        }
    }
}

/// A scope with no user properties.
#[derive(Debug, Default, Clone, Copy)]
pub struct EmptyScope;

impl Scope for EmptyScope {
    fn lookup(&self, _name: &str) -> EvalResult<Option<Value>> {
        Ok(None)
    }
}

/// The `$(…)` commands whose data lives outside the evaluator.
pub trait SubstArgs {
    /// `$(arg name)`: the CLI mapping or `xacro:arg` default, if any.
    fn arg(&self, name: &str) -> Option<String>;

    /// `$(env NAME)` / `$(optenv NAME …)`.
    fn env(&self, name: &str) -> Option<String> {
        std::env::var(name).ok()
    }

    /// `$(find pkg)`: the package's share directory.
    fn find(&self, pkg: &str) -> EvalResult<String> {
        let _ = pkg;
        Err(EvalError::new(
            ErrorKind::Subst,
            "substitution args not supported:  No module named 'ament_index_python'",
        ))
    }

    /// `$(dirname)`: absolute directory of the current file, if known.
    fn dirname(&self) -> Option<String> {
        None
    }

    /// `$(cwd)`: absolute root directory.
    fn cwd(&self) -> EvalResult<String> {
        std::env::current_dir()
            .map(|p| p.to_string_lossy().into_owned())
            .map_err(|e| EvalError::new(ErrorKind::Io, e.to_string()))
    }
}

/// Substitution args with no `arg` values (environment and cwd still work).
#[derive(Debug, Default, Clone, Copy)]
pub struct NoSubst;

impl SubstArgs for NoSubst {
    fn arg(&self, _name: &str) -> Option<String> {
        None
    }
}
