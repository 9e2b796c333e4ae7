//! Arithmetic, comparison and membership with Python 3 semantics.

use crate::diag::Limit;
use std::cmp::Ordering;

use super::ast::{BinOp, CmpOp, UnOp};
use super::error::{ErrorKind, EvalError, EvalResult};
use super::format::percent_format;
use std::rc::Rc;

use super::complex;
use super::pyset::{Other, PySet};
use super::value::{SizeCounter, Value, cmp_int_float, range_len};

/// 2^63 as a float: the first value past the `i64` range.
const TWO_POW_63: f64 = 9_223_372_036_854_775_808.0;

fn zero_div(msg: &str) -> EvalError {
    EvalError::new(ErrorKind::ZeroDivision, msg)
}

fn unsupported(op: BinOp, a: &Value, b: &Value) -> EvalError {
    EvalError::type_err(format!(
        "unsupported operand type(s) for {}: '{}' and '{}'",
        op.symbol(),
        a.type_name(),
        b.type_name()
    ))
}

/// `int(f)` for a float: truncation, errors for NaN/inf/out of range.
pub fn float_to_int(f: f64) -> EvalResult<i64> {
    if f.is_nan() {
        return Err(EvalError::value_err("cannot convert float NaN to integer"));
    }
    if f.is_infinite() {
        return Err(EvalError::new(
            ErrorKind::Overflow,
            "cannot convert float infinity to integer",
        ));
    }
    let t = f.trunc();
    if !(-TWO_POW_63..TWO_POW_63).contains(&t) {
        return Err(EvalError::int_overflow());
    }
    Ok(t as i64)
}

/// Apply a binary operator.
pub fn binary(op: BinOp, a: &Value, b: &Value, max_size: usize) -> EvalResult<Value> {
    if let (Some(x), Some(y)) = (a.as_int(), b.as_int()) {
        return int_op(op, x, y);
    }
    if a.is_number() && b.is_number() {
        let (x, y) = (a.as_f64().unwrap_or(0.0), b.as_f64().unwrap_or(0.0));
        if op == BinOp::Pow && x < 0.0 && x.is_finite() && y.is_finite() && y.fract() != 0.0 {
            // float_pow: a negative number to a fractional power is complex.
            return complex::pow((x, 0.0), (y, 0.0)).map(|(re, im)| Value::Complex(re, im));
        }
        return float_op(op, x, y).map(Value::Float);
    }
    if matches!(a, Value::Complex(..)) || matches!(b, Value::Complex(..)) {
        if let (Some(x), Some(y)) = (complex::as_complex(a), complex::as_complex(b)) {
            if let Some(r) = complex::binary(op, x, y) {
                return r;
            }
        }
    }
    if let (Value::Set(x), Value::Set(y)) = (a, b) {
        if let Some(r) = set_op(op, x, y) {
            let r = r?;
            check_size(r.len(), max_size)?;
            return Ok(Value::Set(Rc::new(r)));
        }
    }
    sequence_op(op, a, b, max_size)
}

/// `|`, `&`, `-`, `^` between two sets (the result has the left operand's type).
fn set_op(op: BinOp, x: &Rc<PySet>, y: &Rc<PySet>) -> Option<EvalResult<PySet>> {
    let same = Rc::ptr_eq(x, y);
    let other = Other::Set(y);
    Some(match op {
        BinOp::BitOr => x.union(&[(other, same)]),
        BinOp::BitAnd => x.intersection(&other, same),
        BinOp::Sub => x.difference(&other, same),
        BinOp::BitXor => x.symmetric_difference(&other),
        _ => return None,
    })
}

fn sequence_op(op: BinOp, a: &Value, b: &Value, max_size: usize) -> EvalResult<Value> {
    match (op, a, b) {
        (BinOp::Add, Value::Str(x), Value::Str(y)) => {
            check_size(x.len() + y.len(), max_size)?;
            Ok(Value::str(format!("{x}{y}")))
        }
        (BinOp::Add, Value::Str(_), other) => Err(EvalError::type_err(format!(
            "can only concatenate str (not \"{}\") to str",
            other.type_name()
        ))),
        (BinOp::Add, Value::List(x) | Value::YamlList(x), Value::List(y) | Value::YamlList(y)) => {
            check_size(x.len() + y.len(), max_size)?;
            check_sum(a, b, max_size)?;
            Ok(Value::list(x.iter().chain(y.iter()).cloned().collect()))
        }
        (BinOp::Add, Value::List(_) | Value::YamlList(_), other) => {
            Err(EvalError::type_err(format!(
                "can only concatenate list (not \"{}\") to list",
                other.type_name()
            )))
        }
        (BinOp::Add, Value::Tuple(x), Value::Tuple(y)) => {
            check_size(x.len() + y.len(), max_size)?;
            check_sum(a, b, max_size)?;
            Ok(Value::tuple(x.iter().chain(y.iter()).cloned().collect()))
        }
        (BinOp::Add, Value::Tuple(_), other) => Err(EvalError::type_err(format!(
            "can only concatenate tuple (not \"{}\") to tuple",
            other.type_name()
        ))),
        (BinOp::Mul, seq, n) | (BinOp::Mul, n, seq) if is_repeatable(seq) && !is_repeatable(n) => {
            match n.as_int() {
                Some(count) => repeat(seq, count, max_size),
                None => Err(EvalError::type_err(format!(
                    "can't multiply sequence by non-int of type '{}'",
                    n.type_name()
                ))),
            }
        }
        (BinOp::Mod, Value::Str(fmt), args) => {
            super::value::check_expanded_size(args, max_size)?;
            percent_format(fmt, args, max_size).map(Value::str)
        }
        _ => Err(unsupported(op, a, b)),
    }
}

/// The size limit on the nested contents of `a + b`.
fn check_sum(a: &Value, b: &Value, max_size: usize) -> EvalResult<()> {
    let mut counter = SizeCounter::new();
    let n = counter
        .size(a, max_size)
        .saturating_add(counter.size(b, max_size));
    check_size(n, max_size)
}

fn is_repeatable(v: &Value) -> bool {
    matches!(
        v,
        Value::Str(_) | Value::List(_) | Value::YamlList(_) | Value::Tuple(_)
    )
}

/// Enforce the size limit on a result of `n` bytes/items.
pub fn check_size(n: usize, max_size: usize) -> EvalResult<()> {
    if n > max_size {
        return Err(EvalError::limit(
            Limit::MaxExprSize,
            format!("result of {n} bytes or items (limit {max_size})"),
        ));
    }
    Ok(())
}

fn repeat(seq: &Value, count: i64, max_size: usize) -> EvalResult<Value> {
    let n = usize::try_from(count.max(0)).unwrap_or(usize::MAX);
    match seq {
        Value::Str(s) => {
            check_size(s.len().saturating_mul(n), max_size)?;
            Ok(Value::str(s.repeat(n)))
        }
        Value::List(v) | Value::YamlList(v) | Value::Tuple(v) => {
            check_size(v.len().saturating_mul(n), max_size)?;
            // The items count with everything nested in them: `[[0] * 1000]
            // * 1000` is small in memory but a million items in `str()`.
            let nested = SizeCounter::new().size(seq, max_size);
            check_size(nested.saturating_mul(n), max_size)?;
            let items: Vec<Value> = v.iter().cloned().cycle().take(v.len() * n).collect();
            Ok(if matches!(seq, Value::Tuple(_)) {
                Value::tuple(items)
            } else {
                Value::list(items)
            })
        }
        _ => Ok(seq.clone()),
    }
}

fn int_op(op: BinOp, a: i64, b: i64) -> EvalResult<Value> {
    let ovf = EvalError::int_overflow;
    let r = match op {
        BinOp::Add => a.checked_add(b).ok_or_else(ovf)?,
        BinOp::Sub => a.checked_sub(b).ok_or_else(ovf)?,
        BinOp::Mul => a.checked_mul(b).ok_or_else(ovf)?,
        BinOp::Div => {
            if b == 0 {
                return Err(zero_div("division by zero"));
            }
            return Ok(Value::Float(a as f64 / b as f64));
        }
        BinOp::FloorDiv => {
            if b == 0 {
                return Err(zero_div("integer division or modulo by zero"));
            }
            floor_div(a, b)?
        }
        BinOp::Mod => {
            if b == 0 {
                return Err(zero_div("integer modulo by zero"));
            }
            floor_mod(a, b)
        }
        BinOp::Pow => return int_pow(a, b),
        BinOp::LShift => {
            if b < 0 {
                return Err(EvalError::value_err("negative shift count"));
            }
            shl(a, b)?
        }
        BinOp::RShift => {
            if b < 0 {
                return Err(EvalError::value_err("negative shift count"));
            }
            a >> b.min(63)
        }
        BinOp::BitAnd => a & b,
        BinOp::BitOr => a | b,
        BinOp::BitXor => a ^ b,
    };
    Ok(Value::Int(r))
}

fn shl(a: i64, b: i64) -> EvalResult<i64> {
    if a == 0 {
        return Ok(0);
    }
    if b >= 63 {
        return Err(EvalError::int_overflow());
    }
    let r = a << b;
    if r >> b != a {
        return Err(EvalError::int_overflow());
    }
    Ok(r)
}

/// Python `a // b` for ints (`b != 0`).
pub fn floor_div(a: i64, b: i64) -> EvalResult<i64> {
    let q = a.checked_div(b).ok_or_else(EvalError::int_overflow)?;
    let r = a.wrapping_rem(b);
    Ok(if r != 0 && ((r < 0) != (b < 0)) {
        q - 1
    } else {
        q
    })
}

/// Python `a % b` for ints (`b != 0`).
pub fn floor_mod(a: i64, b: i64) -> i64 {
    let r = a.wrapping_rem(b);
    if r != 0 && ((r < 0) != (b < 0)) {
        r + b
    } else {
        r
    }
}

fn int_pow(a: i64, b: i64) -> EvalResult<Value> {
    if b < 0 {
        if a == 0 {
            return Err(zero_div("0.0 cannot be raised to a negative power"));
        }
        return float_op(BinOp::Pow, a as f64, b as f64).map(Value::Float);
    }
    let mut result: i64 = 1;
    let mut base = a;
    let mut e = b;
    while e > 0 {
        if e & 1 == 1 {
            result = result
                .checked_mul(base)
                .ok_or_else(EvalError::int_overflow)?;
        }
        e >>= 1;
        if e > 0 {
            base = base.checked_mul(base).ok_or_else(EvalError::int_overflow)?;
        }
    }
    Ok(Value::Int(result))
}

/// CPython's `float_divmod`: (floor quotient, modulo).
pub fn float_divmod(vx: f64, wx: f64) -> (f64, f64) {
    let mut m = vx % wx;
    let mut div = (vx - m) / wx;
    if m != 0.0 {
        if (wx < 0.0) != (m < 0.0) {
            m += wx;
            div -= 1.0;
        }
    } else {
        m = 0.0_f64.copysign(wx);
    }
    let floordiv = if div != 0.0 {
        let mut fd = div.floor();
        if div - fd > 0.5 {
            fd += 1.0;
        }
        fd
    } else {
        0.0_f64.copysign(vx / wx)
    };
    (floordiv, m)
}

fn float_op(op: BinOp, a: f64, b: f64) -> EvalResult<f64> {
    Ok(match op {
        BinOp::Add => a + b,
        BinOp::Sub => a - b,
        BinOp::Mul => a * b,
        BinOp::Div => {
            if b == 0.0 {
                return Err(zero_div("float division by zero"));
            }
            a / b
        }
        BinOp::FloorDiv => {
            if b == 0.0 {
                return Err(zero_div("float floor division by zero"));
            }
            float_divmod(a, b).0
        }
        BinOp::Mod => {
            if b == 0.0 {
                return Err(zero_div("float modulo"));
            }
            float_divmod(a, b).1
        }
        BinOp::Pow => float_pow(a, b)?,
        _ => {
            return Err(unsupported(op, &Value::Float(a), &Value::Float(b)));
        }
    })
}

/// Python `float.__pow__`.
pub fn float_pow(a: f64, b: f64) -> EvalResult<f64> {
    if a == 0.0 && b < 0.0 && b.is_finite() {
        return Err(zero_div("0.0 cannot be raised to a negative power"));
    }
    let r = a.powf(b);
    if r.is_infinite() && a.is_finite() && b.is_finite() {
        return Err(EvalError::new(
            ErrorKind::Overflow,
            "(34, 'Numerical result out of range')",
        ));
    }
    Ok(r)
}

/// Apply a unary operator.
pub fn unary(op: UnOp, v: &Value) -> EvalResult<Value> {
    let bad = || {
        let sym = match op {
            UnOp::Neg => "-",
            UnOp::Pos => "+",
            UnOp::Invert => "~",
        };
        EvalError::type_err(format!(
            "bad operand type for unary {sym}: '{}'",
            v.type_name()
        ))
    };
    match (op, v) {
        (UnOp::Neg, Value::Complex(re, im)) => Ok(Value::Complex(-re, -im)),
        (UnOp::Pos, Value::Complex(re, im)) => Ok(Value::Complex(*re, *im)),
        (UnOp::Neg, Value::Float(f)) => Ok(Value::Float(-f)),
        (UnOp::Pos, Value::Float(f)) => Ok(Value::Float(*f)),
        (_, Value::Int(_) | Value::Bool(_)) => {
            let i = v.as_int().unwrap_or(0);
            Ok(Value::Int(match op {
                UnOp::Neg => i.checked_neg().ok_or_else(EvalError::int_overflow)?,
                UnOp::Pos => i,
                UnOp::Invert => !i,
            }))
        }
        _ => Err(bad()),
    }
}

/// Apply one comparison of a chain.
pub fn compare(op: CmpOp, a: &Value, b: &Value) -> EvalResult<bool> {
    match op {
        CmpOp::Eq => Ok(a.py_eq(b)),
        CmpOp::Ne => Ok(!a.py_eq(b)),
        CmpOp::Is => Ok(a.py_is(b)),
        CmpOp::IsNot => Ok(!a.py_is(b)),
        CmpOp::In => contains(b, a),
        CmpOp::NotIn => contains(b, a).map(|r| !r),
        CmpOp::Lt | CmpOp::Le | CmpOp::Gt | CmpOp::Ge if is_set_pair(a, b) => {
            Ok(set_compare(op, a, b))
        }
        CmpOp::Lt | CmpOp::Le | CmpOp::Gt | CmpOp::Ge => {
            let ord = py_cmp(a, b).map_err(|()| {
                EvalError::type_err(format!(
                    "'{}' not supported between instances of '{}' and '{}'",
                    op.symbol(),
                    a.type_name(),
                    b.type_name()
                ))
            })?;
            Ok(match ord {
                None => false,
                Some(o) => match op {
                    CmpOp::Lt => o == Ordering::Less,
                    CmpOp::Le => o != Ordering::Greater,
                    CmpOp::Gt => o == Ordering::Greater,
                    _ => o != Ordering::Less,
                },
            })
        }
    }
}

fn is_set_pair(a: &Value, b: &Value) -> bool {
    matches!((a, b), (Value::Set(_), Value::Set(_)))
}

/// `set_richcompare`: subset and superset tests.
fn set_compare(op: CmpOp, a: &Value, b: &Value) -> bool {
    let (Value::Set(x), Value::Set(y)) = (a, b) else {
        return false;
    };
    match op {
        CmpOp::Lt => x.len() < y.len() && x.is_subset(y),
        CmpOp::Le => x.is_subset(y),
        CmpOp::Gt => x.len() > y.len() && y.is_subset(x),
        _ => y.is_subset(x),
    }
}

/// Ordering for `<` and friends: `Err` if the types are not orderable,
/// `Ok(None)` if unordered (NaN).
#[allow(clippy::result_unit_err)]
pub fn py_cmp(a: &Value, b: &Value) -> Result<Option<Ordering>, ()> {
    use Value as V;
    match (a, b) {
        (V::Float(x), V::Float(y)) => Ok(x.partial_cmp(y)),
        (V::Float(x), o) if o.as_int().is_some() => {
            Ok(cmp_int_float(o.as_int().unwrap_or(0), *x).map(Ordering::reverse))
        }
        (o, V::Float(y)) if o.as_int().is_some() => Ok(cmp_int_float(o.as_int().unwrap_or(0), *y)),
        (x, y) if x.as_int().is_some() && y.as_int().is_some() => {
            Ok(x.as_int().partial_cmp(&y.as_int()))
        }
        (V::Str(x), V::Str(y)) => Ok(Some(x.cmp(y))),
        (V::Set(x), V::Set(y)) => Ok(if x.set_eq(y) {
            Some(Ordering::Equal)
        } else if x.len() < y.len() && x.is_subset(y) {
            Some(Ordering::Less)
        } else if y.len() < x.len() && y.is_subset(x) {
            Some(Ordering::Greater)
        } else {
            None
        }),
        (V::Slice(x), V::Slice(y)) => seq_cmp(&x[..], &y[..]),
        (V::List(x) | V::YamlList(x), V::List(y) | V::YamlList(y)) | (V::Tuple(x), V::Tuple(y)) => {
            seq_cmp(x, y)
        }
        _ => Err(()),
    }
}

fn seq_cmp(x: &[Value], y: &[Value]) -> Result<Option<Ordering>, ()> {
    for (p, q) in x.iter().zip(y) {
        if !p.py_eq(q) {
            return py_cmp(p, q);
        }
    }
    Ok(Some(x.len().cmp(&y.len())))
}

/// `item in container`.
pub fn contains(container: &Value, item: &Value) -> EvalResult<bool> {
    match container {
        Value::Str(s) => match item {
            Value::Str(sub) => Ok(s.contains(&**sub)),
            other => Err(EvalError::type_err(format!(
                "'in <string>' requires string as left operand, not {}",
                other.type_name()
            ))),
        },
        Value::List(v) | Value::Tuple(v) | Value::YamlList(v) | Value::Iter(_, v) => {
            Ok(v.iter().any(|x| x.py_eq(item)))
        }
        Value::Dict(d) | Value::YamlDict(d) => {
            item.check_hashable()?;
            Ok(d.get(item).is_some())
        }
        Value::Range(start, stop, step) => Ok(match item.as_int() {
            Some(i) => range_contains(*start, *stop, *step, i),
            None => item.as_f64().is_some_and(|f| {
                f.fract() == 0.0 && range_contains(*start, *stop, *step, f as i64)
            }),
        }),
        Value::Object(o) => o.contains(item),
        Value::Set(set) => set.contains(item),
        other => Err(EvalError::type_err(format!(
            "argument of type '{}' is not iterable",
            other.type_name()
        ))),
    }
}

fn range_contains(start: i64, stop: i64, step: i64, i: i64) -> bool {
    let in_bounds = if step > 0 {
        start <= i && i < stop
    } else {
        stop < i && i <= start
    };
    in_bounds && (i128::from(i) - i128::from(start)) % i128::from(step) == 0
}

/// Number of elements, for `len()`.
pub fn length(v: &Value) -> EvalResult<i64> {
    let n = match v {
        Value::Str(s) => s.chars().count(),
        Value::List(x) | Value::Tuple(x) | Value::YamlList(x) => x.len(),
        Value::Iter(
            super::value::IterKind::DictKeys
            | super::value::IterKind::DictValues
            | super::value::IterKind::DictItems,
            x,
        ) => x.len(),
        Value::Dict(d) | Value::YamlDict(d) => d.len(),
        Value::Set(set) => set.len(),
        Value::Range(a, b, s) => {
            return i64::try_from(range_len(*a, *b, *s)).map_err(|_| EvalError::int_overflow());
        }
        other => {
            return Err(EvalError::type_err(format!(
                "object of type '{}' has no len()",
                other.type_name()
            )));
        }
    };
    i64::try_from(n).map_err(|_| EvalError::int_overflow())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_semantics() {
        assert_eq!(floor_div(-7, 2).ok(), Some(-4));
        assert_eq!(floor_mod(-7, 2), 1);
        assert_eq!(floor_mod(7, -2), -1);
        assert_eq!(float_divmod(7.5, -2.0), (-4.0, -0.5));
    }

    #[test]
    fn pow_overflow_is_fast() {
        assert!(int_pow(10, 10_000_000_000).is_err());
        assert!(matches!(int_pow(1, i64::MAX), Ok(Value::Int(1))));
        assert!(matches!(int_pow(-1, i64::MAX), Ok(Value::Int(-1))));
    }
}
