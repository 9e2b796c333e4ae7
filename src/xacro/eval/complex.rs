//! `complex`: CPython 3.11's `Objects/complexobject.c` arithmetic, `repr`
//! and string parsing.

use super::ast::BinOp;
use super::error::{ErrorKind, EvalError, EvalResult};
use super::format::float_repr_flags;
use super::value::Value;

/// A complex number `(real, imag)`.
pub type C = (f64, f64);

/// The complex view of a number (`int`, `bool`, `float`, `complex`).
pub fn as_complex(v: &Value) -> Option<C> {
    match v {
        Value::Complex(re, im) => Some((*re, *im)),
        other => other.as_f64().map(|f| (f, 0.0)),
    }
}

fn prod(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// `_Py_c_quot` (Smith's algorithm); `None` for a zero divisor.
fn quot(a: C, b: C) -> Option<C> {
    let (abs_br, abs_bi) = (b.0.abs(), b.1.abs());
    if abs_br >= abs_bi {
        if abs_br == 0.0 {
            return None;
        }
        let ratio = b.1 / b.0;
        let denom = b.0 + b.1 * ratio;
        Some(((a.0 + a.1 * ratio) / denom, (a.1 - a.0 * ratio) / denom))
    } else if abs_bi >= abs_br {
        let ratio = b.0 / b.1;
        let denom = b.0 * ratio + b.1;
        Some(((a.0 * ratio + a.1) / denom, (a.1 * ratio - a.0) / denom))
    } else {
        Some((f64::NAN, f64::NAN))
    }
}

/// `c_powu`: `x ** n` by repeated squaring.
fn powu(x: C, n: i64) -> C {
    let (mut r, mut p, mut mask) = ((1.0, 0.0), x, 1i64);
    while mask > 0 && n >= mask {
        if n & mask != 0 {
            r = prod(r, p);
        }
        mask <<= 1;
        p = prod(p, p);
    }
    r
}

/// `_Py_c_pow`; `Err(())` where C sets `EDOM`.
fn pow_general(a: C, b: C) -> Result<C, ()> {
    if b.0 == 0.0 && b.1 == 0.0 {
        return Ok((1.0, 0.0));
    }
    if a.0 == 0.0 && a.1 == 0.0 {
        if b.1 != 0.0 || b.0 < 0.0 {
            return Err(());
        }
        return Ok((0.0, 0.0));
    }
    let vabs = a.0.hypot(a.1);
    let mut len = vabs.powf(b.0);
    let at = a.1.atan2(a.0);
    let mut phase = at * b.0;
    if b.1 != 0.0 {
        len /= (at * b.1).exp();
        phase += b.1 * vabs.ln();
    }
    Ok((len * phase.cos(), len * phase.sin()))
}

/// `complex_pow`.
pub fn pow(a: C, b: C) -> EvalResult<C> {
    let zero_pow = || {
        EvalError::new(
            ErrorKind::ZeroDivision,
            "0.0 to a negative or complex power",
        )
    };
    let r = if b.1 == 0.0 && b.0 == b.0.floor() && b.0.abs() <= 100.0 {
        let n = b.0 as i64;
        if n > 0 {
            powu(a, n)
        } else {
            quot((1.0, 0.0), powu(a, -n)).ok_or_else(zero_pow)?
        }
    } else {
        pow_general(a, b).map_err(|()| zero_pow())?
    };
    if (r.0.is_infinite() || r.1.is_infinite()) && a.0.is_finite() && a.1.is_finite() {
        return Err(EvalError::new(
            ErrorKind::Overflow,
            "complex exponentiation",
        ));
    }
    Ok(r)
}

/// A binary operator with at least one complex operand (`None`: not a
/// complex operation, so the caller raises the usual `TypeError`).
pub fn binary(op: BinOp, a: C, b: C) -> Option<EvalResult<Value>> {
    let r = match op {
        BinOp::Add => Ok((a.0 + b.0, a.1 + b.1)),
        BinOp::Sub => Ok((a.0 - b.0, a.1 - b.1)),
        BinOp::Mul => Ok(prod(a, b)),
        BinOp::Div => quot(a, b)
            .ok_or_else(|| EvalError::new(ErrorKind::ZeroDivision, "complex division by zero")),
        BinOp::Pow => pow(a, b),
        _ => return None,
    };
    Some(r.map(|(re, im)| Value::Complex(re, im)))
}

/// `abs(z)`.
pub fn abs(z: C) -> EvalResult<f64> {
    let r = z.0.hypot(z.1);
    if r.is_infinite() && z.0.is_finite() && z.1.is_finite() {
        return Err(EvalError::new(
            ErrorKind::Overflow,
            "absolute value too large",
        ));
    }
    Ok(r)
}

/// `repr(z)`: `1j`, `(1+2j)`, `(-0-0j)`.
pub fn repr(re: f64, im: f64) -> String {
    if re == 0.0 && re.is_sign_positive() {
        format!("{}j", float_repr_flags(im, false, false))
    } else {
        format!(
            "({}{}j)",
            float_repr_flags(re, false, false),
            float_repr_flags(im, false, true)
        )
    }
}

fn value_error() -> EvalError {
    EvalError::value_err("complex() arg is a malformed string")
}

/// Length of the float literal at the start of `s` (`_Py_string_to_number_with_underscores`
/// is not used by `complex()`: no underscores), or 0.
fn float_prefix(s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    if matches!(b.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    for word in ["infinity", "inf", "nan"] {
        if s.get(i..i + word.len())
            .is_some_and(|w| w.eq_ignore_ascii_case(word))
        {
            return i + word.len();
        }
    }
    let digits_from = |mut j: usize| {
        while b.get(j).is_some_and(u8::is_ascii_digit) {
            j += 1;
        }
        j
    };
    let int_end = digits_from(i);
    let mut j = int_end;
    let mut frac_digits = 0;
    if b.get(j) == Some(&b'.') {
        let f = digits_from(j + 1);
        frac_digits = f - (j + 1);
        j = f;
    }
    if int_end == i && frac_digits == 0 {
        return 0;
    }
    if matches!(b.get(j), Some(b'e' | b'E')) {
        let mut k = j + 1;
        if matches!(b.get(k), Some(b'+' | b'-')) {
            k += 1;
        }
        let e = digits_from(k);
        if e > k {
            j = e;
        }
    }
    j
}

fn parse_float(s: &str) -> EvalResult<f64> {
    s.parse::<f64>().map_err(|_| value_error())
}

/// `complex('…')` (`complex_from_string_inner`).
pub fn parse(text: &str) -> EvalResult<C> {
    let mut s = text.trim();
    if let Some(inner) = s.strip_prefix('(').and_then(|r| r.strip_suffix(')')) {
        s = inner.trim();
    }
    let n1 = float_prefix(s);
    let (head, rest) = s.split_at(n1);
    if n1 == 0 {
        // `j`, `+j`, `-j`.
        return match s.to_ascii_lowercase().as_str() {
            "j" | "+j" => Ok((0.0, 1.0)),
            "-j" => Ok((0.0, -1.0)),
            _ => Err(value_error()),
        };
    }
    let x = parse_float(head)?;
    match rest {
        "" => Ok((x, 0.0)),
        "j" | "J" => Ok((0.0, x)),
        _ if rest.starts_with(['+', '-']) => {
            let n2 = float_prefix(rest);
            let (y, tail) = if n2 == 0 {
                let one = if rest.starts_with('-') { -1.0 } else { 1.0 };
                (one, rest.get(1..).unwrap_or(""))
            } else {
                let (imag, tail) = rest.split_at(n2);
                (parse_float(imag)?, tail)
            };
            if !tail.eq_ignore_ascii_case("j") {
                return Err(value_error());
            }
            Ok((x, y))
        }
        _ => Err(value_error()),
    }
}
