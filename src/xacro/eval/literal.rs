//! Literal typing and Python's string-to-number conversions.
//!
//! * [`eval_literal`] is xacro's `Table._eval_literal`, applied to property
//!   values: `'quoted'` strips the quotes, strings containing `_` stay
//!   strings, otherwise `int()`, then `float()`, then the boolean words.
//! * [`get_boolean_value`] is xacro's conversion for `xacro:if`/`unless`.
//! * [`convert_auto`] is roslaunch's `convert_value(v, 'auto')` used for
//!   bare names in `$(eval …)`.

use super::error::{EvalError, EvalResult};
use super::format::str_repr;
use super::value::Value;

/// Remove PEP 515 underscores, requiring each to sit between two digits.
fn strip_underscores(s: &str, is_digit: impl Fn(char) -> bool) -> Option<String> {
    let cs: Vec<char> = s.chars().collect();
    let mut out = String::with_capacity(s.len());
    for (i, &c) in cs.iter().enumerate() {
        if c == '_' {
            let prev = i.checked_sub(1).and_then(|j| cs.get(j)).copied();
            let next = cs.get(i + 1).copied();
            if !(prev.is_some_and(&is_digit) && next.is_some_and(&is_digit)) {
                return None;
            }
        } else {
            out.push(c);
        }
    }
    Some(out)
}

/// Python `int(s, base)` for strings; `Ok(None)` if not a valid literal,
/// `Err` only for values outside the 64-bit range.
pub fn parse_py_int(s: &str, base: u32) -> EvalResult<Option<i64>> {
    let t = s.trim();
    let (neg, body) = match t.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, t.strip_prefix('+').unwrap_or(t)),
    };
    let lower = body.to_ascii_lowercase();
    let prefixed = |p: &str, b: u32| lower.starts_with(p) && (base == b || base == 0);
    let (radix, digits) = if prefixed("0x", 16) {
        (16, body.get(2..).unwrap_or(""))
    } else if prefixed("0o", 8) {
        (8, body.get(2..).unwrap_or(""))
    } else if prefixed("0b", 2) {
        (2, body.get(2..).unwrap_or(""))
    } else if base == 0 {
        if body.len() > 1 && body.starts_with('0') && body.chars().any(|c| c != '0' && c != '_') {
            return Ok(None);
        }
        (10, body)
    } else {
        (base, body)
    };
    // After a base prefix a leading underscore is allowed (`0x_ff`).
    let digits = if radix != base || base == 0 {
        digits.strip_prefix('_').unwrap_or(digits)
    } else {
        digits
    };
    let Some(clean) = strip_underscores(digits, |c| c.is_digit(radix)) else {
        return Ok(None);
    };
    if clean.is_empty() || !clean.chars().all(|c| c.is_digit(radix)) {
        return Ok(None);
    }
    let signed = if neg { format!("-{clean}") } else { clean };
    match i64::from_str_radix(&signed, radix) {
        Ok(v) => Ok(Some(v)),
        Err(_) => Err(EvalError::int_overflow()),
    }
}

/// Python `float(s)` for strings.
pub fn parse_py_float(s: &str) -> Option<f64> {
    let t = s.trim();
    let lower = t.to_ascii_lowercase();
    let word = lower.trim_start_matches(['+', '-']);
    if matches!(word, "inf" | "infinity" | "nan") {
        return t.parse::<f64>().ok();
    }
    if !t
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-' | '_'))
    {
        return None;
    }
    let clean = strip_underscores(t, |c| c.is_ascii_digit())?;
    clean.parse::<f64>().ok()
}

/// xacro's `Table._eval_literal` for a property value string.
pub fn eval_literal(value: &str) -> Value {
    typed_literal(value).unwrap_or_else(|| Value::str(value))
}

/// [`eval_literal`], or `None` when its value is the string `value` itself
/// (so a caller holding the text can keep it instead of copying it).
pub fn typed_literal(value: &str) -> Option<Value> {
    if value.len() >= 2 && value.starts_with('\'') && value.ends_with('\'') {
        return Some(Value::str(value.get(1..value.len() - 1).unwrap_or("")));
    }
    if value.contains('_') {
        return None;
    }
    // A plain decimal integer (no spaces, no underscores, 18 digits at
    // most, so no overflow): what `parse_py_int(value, 10)` gives.
    let digits = value.strip_prefix(['-', '+']).unwrap_or(value);
    if !digits.is_empty() && digits.len() <= 18 && digits.bytes().all(|b| b.is_ascii_digit()) {
        if let Ok(i) = value.parse::<i64>() {
            return Some(Value::Int(i));
        }
    }
    // A plain decimal float (digits, `.`, exponent; no spaces and no
    // underscores): `parse_py_int` rejects it (a `.` or an `e`), and
    // `parse_py_float` comes down to Rust's parse of the same text, which
    // rounds as Python's `float()` does.
    if value.bytes().any(|b| matches!(b, b'.' | b'e' | b'E'))
        && value
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-'))
    {
        return value.parse::<f64>().ok().map(Value::Float);
    }
    // Neither an int nor a float starts otherwise (after spaces).
    let numeric = value.trim_start().as_bytes().first().is_some_and(|b| {
        b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'.' | b'i' | b'I' | b'n' | b'N')
    });
    if numeric {
        if let Ok(Some(i)) = parse_py_int(value, 10) {
            return Some(Value::Int(i));
        }
        if let Some(f) = parse_py_float(value) {
            return Some(Value::Float(f));
        }
    }
    match value {
        "true" | "True" => Some(Value::Bool(true)),
        "false" | "False" => Some(Value::Bool(false)),
        _ => None,
    }
}

/// xacro's `get_boolean_value` for `xacro:if` / `xacro:unless`.
///
/// `condition` is the original attribute text, used in the error message.
pub fn get_boolean_value(value: &Value, condition: &str) -> EvalResult<bool> {
    match value {
        Value::Str(s) => get_boolean_text(s, condition),
        other => Ok(other.truthy()),
    }
}

/// [`get_boolean_value`] of a string value, read in place: what a
/// condition with no `$` evaluates to.
pub fn get_boolean_text(text: &str, condition: &str) -> EvalResult<bool> {
    match text {
        "true" | "True" => Ok(true),
        "false" | "False" => Ok(false),
        other => match parse_py_int(other, 10) {
            Ok(Some(i)) => Ok(i != 0),
            _ => Err(EvalError::new(
                super::error::ErrorKind::Xacro,
                format!(
                    "Xacro conditional \"{condition}\" evaluated to \"{text}\", which is not a boolean expression."
                ),
            )),
        },
    }
}

/// roslaunch's `convert_value(value, 'auto')`.
pub fn convert_auto(value: &str) -> Value {
    if value.contains('.') {
        if let Some(f) = parse_py_float(value) {
            return Value::Float(f);
        }
    } else if let Ok(Some(i)) = parse_py_int(value, 10) {
        return Value::Int(i);
    }
    match value.to_lowercase().as_str() {
        "true" => Value::Bool(true),
        "false" => Value::Bool(false),
        _ => Value::str(value),
    }
}

/// The `ValueError` message of a failed `int()` conversion.
pub fn int_literal_error(s: &str, base: u32) -> EvalError {
    EvalError::value_err(format!(
        "invalid literal for int() with base {base}: {}",
        str_repr(s)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals() {
        assert!(matches!(eval_literal("12"), Value::Int(12)));
        assert!(matches!(eval_literal(" 12 "), Value::Int(12)));
        assert!(matches!(eval_literal("1.5"), Value::Float(f) if f == 1.5));
        assert!(matches!(eval_literal("1e3"), Value::Float(f) if f == 1000.0));
        assert!(matches!(eval_literal("inf"), Value::Float(f) if f.is_infinite()));
        assert!(matches!(eval_literal("1_000"), Value::Str(_)));
        assert!(matches!(eval_literal("True"), Value::Bool(true)));
        assert!(matches!(eval_literal("TRUE"), Value::Str(_)));
        assert!(matches!(eval_literal("'a b'"), Value::Str(s) if &*s == "a b"));
    }

    #[test]
    fn ints() {
        assert_eq!(parse_py_int("0x1f", 16).ok().flatten(), Some(31));
        assert_eq!(parse_py_int("0x1f", 0).ok().flatten(), Some(31));
        assert_eq!(parse_py_int("0x1f", 10).ok().flatten(), None);
        assert_eq!(parse_py_int("1_0", 10).ok().flatten(), Some(10));
        assert_eq!(parse_py_int("_1", 10).ok().flatten(), None);
        assert_eq!(parse_py_int("-7", 10).ok().flatten(), Some(-7));
    }
}
