//! Python's `math` module (3.11 public names) and `round()`.
//!
//! Elementary functions use the platform libm through `f64` methods, as
//! CPython does; `hypot`/`dist` port CPython's `vector_norm` and `fsum` is
//! Shewchuk's exact summation, so results match bit for bit. `erf`, `erfc`,
//! `gamma` and `lgamma` are not available (an error says so).

use super::builtins::{BuiltinDef, BuiltinFn};
use super::error::{ErrorKind, EvalError, EvalResult};
use super::interp::{CallArgs, Ctx};
use super::ops::{self, float_to_int};
use super::value::{BuiltinRef, Value};

macro_rules! unary_fns {
    ($($name:literal => $f:expr, $inf_domain:expr;)*) => {
        fn unary_impl(name: &str) -> Option<(fn(f64) -> f64, bool)> {
            match name {
                $($name => Some(($f, $inf_domain)),)*
                _ => None,
            }
        }
        const UNARY_NAMES: &[&str] = &[$($name),*];
    };
}

unary_fns! {
    "acos" => f64::acos, false;
    "acosh" => f64::acosh, false;
    "asin" => f64::asin, false;
    "asinh" => f64::asinh, false;
    "atan" => f64::atan, false;
    "atanh" => f64::atanh, true;
    "cbrt" => f64::cbrt, false;
    "cos" => f64::cos, false;
    "cosh" => f64::cosh, false;
    "exp" => f64::exp, false;
    "exp2" => f64::exp2, false;
    "expm1" => f64::exp_m1, false;
    "fabs" => f64::abs, false;
    "log1p" => f64::ln_1p, true;
    "log10" => f64::log10, true;
    "log2" => f64::log2, true;
    "sin" => f64::sin, false;
    "sinh" => f64::sinh, false;
    "sqrt" => f64::sqrt, false;
    "tan" => f64::tan, false;
    "tanh" => f64::tanh, false;
    "degrees" => f64::to_degrees, false;
    "radians" => f64::to_radians, false;
}

fn domain() -> EvalError {
    EvalError::value_err("math domain error")
}

fn range_err() -> EvalError {
    EvalError::new(ErrorKind::Overflow, "math range error")
}

/// Apply a one-argument libm function with CPython's error rules.
fn apply_unary(name: &str, x: f64) -> EvalResult<f64> {
    let Some((f, inf_is_domain)) = unary_impl(name) else {
        return Err(EvalError::unsupported(format!("math.{name}")));
    };
    let r = f(x);
    if r.is_nan() && !x.is_nan() {
        return Err(domain());
    }
    if r.is_infinite() && x.is_finite() {
        return Err(if inf_is_domain { domain() } else { range_err() });
    }
    Ok(r)
}

const OTHER_FNS: [&str; 31] = [
    "atan2",
    "ceil",
    "comb",
    "copysign",
    "dist",
    "erf",
    "erfc",
    "factorial",
    "floor",
    "fmod",
    "frexp",
    "fsum",
    "gamma",
    "gcd",
    "hypot",
    "isclose",
    "isfinite",
    "isinf",
    "isnan",
    "isqrt",
    "lcm",
    "ldexp",
    "lgamma",
    "log",
    "modf",
    "pow",
    "remainder",
    "trunc",
    "prod",
    "perm",
    "nextafter",
];

fn math_fn(ctx: &mut Ctx<'_>, name: &str, a: CallArgs) -> EvalResult<Value> {
    if UNARY_NAMES.contains(&name) {
        a.arity(name, 1, 1)?;
        return apply_unary(name, real(a.arg(0))?).map(Value::Float);
    }
    match name {
        "ceil" | "floor" | "trunc" => round_to_int(name, &a),
        "atan2" | "copysign" | "fmod" | "remainder" | "pow" | "nextafter" => binary_fn(name, &a),
        "log" => log(&a),
        "hypot" => {
            a.no_kw("hypot")?;
            let xs: Vec<f64> = a.pos.iter().map(real).collect::<EvalResult<_>>()?;
            Ok(Value::Float(norm(&xs)))
        }
        "dist" => dist(ctx, &a),
        "fsum" => {
            a.arity("fsum", 1, 1)?;
            let xs: Vec<f64> = ctx
                .iterate(a.arg(0))?
                .iter()
                .map(real)
                .collect::<EvalResult<_>>()?;
            fsum(&xs).map(Value::Float)
        }
        "prod" => prod(ctx, a),
        "isfinite" | "isinf" | "isnan" => {
            a.arity(name, 1, 1)?;
            let x = real(a.arg(0))?;
            Ok(Value::Bool(match name {
                "isfinite" => x.is_finite(),
                "isinf" => x.is_infinite(),
                _ => x.is_nan(),
            }))
        }
        "isclose" => isclose(a),
        "frexp" => {
            a.arity("frexp", 1, 1)?;
            let (m, e) = frexp(real(a.arg(0))?);
            Ok(Value::tuple(vec![
                Value::Float(m),
                Value::Int(i64::from(e)),
            ]))
        }
        "modf" => {
            a.arity("modf", 1, 1)?;
            let x = real(a.arg(0))?;
            let ip = if x.is_infinite() { x } else { x.trunc() };
            let fp = if x.is_infinite() {
                0.0_f64.copysign(x)
            } else {
                (x - ip).copysign(x)
            };
            Ok(Value::tuple(vec![Value::Float(fp), Value::Float(ip)]))
        }
        "ldexp" => {
            a.arity("ldexp", 2, 2)?;
            let x = real(a.arg(0))?;
            let e = integer(a.arg(1))?;
            let r = ldexp(x, e);
            if r.is_infinite() && x.is_finite() {
                return Err(range_err());
            }
            Ok(Value::Float(r))
        }
        "factorial" | "gcd" | "lcm" | "isqrt" | "comb" | "perm" => int_fn(name, &a),
        "ulp" => {
            a.arity("ulp", 1, 1)?;
            Ok(Value::Float(ulp(real(a.arg(0))?)))
        }
        _ => Err(EvalError::unsupported(format!(
            "math.{name} is not supported by capstan"
        ))),
    }
}

fn real(v: &Value) -> EvalResult<f64> {
    v.as_f64()
        .ok_or_else(|| EvalError::type_err(format!("must be real number, not {}", v.type_name())))
}

fn integer(v: &Value) -> EvalResult<i64> {
    v.as_int().ok_or_else(|| {
        EvalError::type_err(format!(
            "'{}' object cannot be interpreted as an integer",
            v.type_name()
        ))
    })
}

fn round_to_int(name: &str, a: &CallArgs) -> EvalResult<Value> {
    a.arity(name, 1, 1)?;
    if let Some(i) = a.arg(0).as_int() {
        return Ok(Value::Int(i));
    }
    let x = real(a.arg(0))?;
    let r = match name {
        "ceil" => x.ceil(),
        "floor" => x.floor(),
        _ => x.trunc(),
    };
    float_to_int(r).map(Value::Int)
}

fn binary_fn(name: &str, a: &CallArgs) -> EvalResult<Value> {
    a.arity(name, 2, 2)?;
    let (x, y) = (real(a.arg(0))?, real(a.arg(1))?);
    let r = match name {
        "atan2" => x.atan2(y),
        "copysign" => x.copysign(y),
        "fmod" => {
            if y.is_infinite() && x.is_finite() {
                return Ok(Value::Float(x));
            }
            let r = x % y;
            if r.is_nan() && !x.is_nan() && !y.is_nan() {
                return Err(domain());
            }
            r
        }
        "remainder" => remainder(x, y)?,
        "nextafter" => nextafter(x, y),
        _ => math_pow(x, y)?,
    };
    Ok(Value::Float(r))
}

fn math_pow(x: f64, y: f64) -> EvalResult<f64> {
    if x.is_finite() && y.is_finite() {
        if x == 0.0 && y < 0.0 {
            return Err(domain());
        }
        if x < 0.0 && y.fract() != 0.0 {
            return Err(domain());
        }
    }
    let r = x.powf(y);
    if r.is_infinite() && x.is_finite() && y.is_finite() {
        return Err(range_err());
    }
    Ok(r)
}

fn log(a: &CallArgs) -> EvalResult<Value> {
    a.arity("log", 1, 2)?;
    let ln = |v: &Value| -> EvalResult<f64> {
        let x = real(v)?;
        if x.is_nan() {
            return Ok(x);
        }
        if x <= 0.0 {
            return Err(domain());
        }
        Ok(x.ln())
    };
    let num = ln(a.arg(0))?;
    if a.pos.len() == 1 {
        return Ok(Value::Float(num));
    }
    let den = ln(a.arg(1))?;
    if den == 0.0 {
        return Err(EvalError::new(
            ErrorKind::ZeroDivision,
            "float division by zero",
        ));
    }
    Ok(Value::Float(num / den))
}

fn remainder(x: f64, y: f64) -> EvalResult<f64> {
    if x.is_nan() || y.is_nan() {
        return Ok(f64::NAN);
    }
    if x.is_infinite() || y == 0.0 {
        return Err(domain());
    }
    if y.is_infinite() {
        return Ok(x);
    }
    let (ax, ay) = (x.abs(), y.abs());
    let m = ax % ay;
    let c = ay - m;
    let r = if m < c {
        m
    } else if m > c {
        -c
    } else {
        m - 2.0 * ((0.5 * (ax - m)) % ay)
    };
    Ok(1.0_f64.copysign(x) * r)
}

fn nextafter(x: f64, y: f64) -> f64 {
    if x.is_nan() || y.is_nan() {
        return f64::NAN;
    }
    if x == y {
        return y;
    }
    if x == 0.0 {
        return f64::from_bits(1).copysign(y);
    }
    let bits = x.to_bits();
    let up = (y > x) == (x > 0.0);
    f64::from_bits(if up { bits + 1 } else { bits - 1 })
}

fn ulp(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let x = x.abs();
    if x.is_infinite() {
        return x;
    }
    let next = nextafter(x, f64::INFINITY);
    if next.is_infinite() {
        return x - nextafter(x, f64::NEG_INFINITY);
    }
    next - x
}

/// `frexp`: `x = m * 2^e` with `0.5 <= |m| < 1` (`(x, 0)` for 0, inf, NaN).
pub(super) fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    if exp == 0 {
        let (m, e) = frexp(x * 2f64.powi(54));
        return (m, e - 54);
    }
    let m = f64::from_bits((bits & !(0x7ff << 52)) | (1022 << 52));
    (m, exp - 1022)
}

fn ldexp(x: f64, e: i64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = e.clamp(-2200, 2200) as i32;
    // Split to avoid intermediate overflow/underflow of 2^e.
    let mut r = x;
    let mut rem = e;
    while rem > 1000 {
        r *= 2f64.powi(1000);
        rem -= 1000;
    }
    while rem < -1000 {
        r *= 2f64.powi(-1000);
        rem += 1000;
    }
    r * 2f64.powi(rem)
}

struct DoubleLength {
    hi: f64,
    lo: f64,
}

fn dl_split(x: f64) -> DoubleLength {
    let t = x * 134_217_729.0;
    let hi = t - (t - x);
    DoubleLength { hi, lo: x - hi }
}

fn dl_mul(x: f64, y: f64) -> DoubleLength {
    let (xx, yy) = (dl_split(x), dl_split(y));
    let p = xx.hi * yy.hi;
    let q = xx.hi * yy.lo + xx.lo * yy.hi;
    let z = p + q;
    let zz = p - z + q + xx.lo * yy.lo;
    DoubleLength { hi: z, lo: zz }
}

fn dl_fast_sum(a: f64, b: f64) -> DoubleLength {
    let x = a + b;
    DoubleLength {
        hi: x,
        lo: (a - x) + b,
    }
}

/// CPython's `math.hypot` over coordinates.
fn norm(xs: &[f64]) -> f64 {
    let mut max = 0.0_f64;
    let mut found_nan = false;
    let abs: Vec<f64> = xs
        .iter()
        .map(|x| {
            let a = x.abs();
            found_nan |= a.is_nan();
            if a > max {
                max = a;
            }
            a
        })
        .collect();
    vector_norm(abs, max, found_nan)
}

/// CPython 3.11 `vector_norm` (accurate Euclidean norm).
fn vector_norm(mut vec: Vec<f64>, max: f64, found_nan: bool) -> f64 {
    if max.is_infinite() {
        return max;
    }
    if found_nan {
        return f64::NAN;
    }
    if max == 0.0 || vec.len() <= 1 {
        return max;
    }
    let (_, max_e) = frexp(max);
    if max_e < -1023 {
        for v in &mut vec {
            *v /= f64::MIN_POSITIVE;
        }
        return f64::MIN_POSITIVE * vector_norm(vec, max / f64::MIN_POSITIVE, found_nan);
    }
    let scale = ldexp(1.0, -i64::from(max_e));
    let (mut csum, mut frac1, mut frac2) = (1.0_f64, 0.0_f64, 0.0_f64);
    for x in vec {
        let x = x * scale;
        let pr = dl_mul(x, x);
        let sm = dl_fast_sum(csum, pr.hi);
        csum = sm.hi;
        frac1 += pr.lo;
        frac2 += sm.lo;
    }
    let mut h = (csum - 1.0 + (frac1 + frac2)).sqrt();
    let pr = dl_mul(-h, h);
    let sm = dl_fast_sum(csum, pr.hi);
    csum = sm.hi;
    frac1 += pr.lo;
    frac2 += sm.lo;
    let x = csum - 1.0 + (frac1 + frac2);
    h += x / (2.0 * h);
    h / scale
}

fn dist(ctx: &mut Ctx<'_>, a: &CallArgs) -> EvalResult<Value> {
    a.arity("dist", 2, 2)?;
    let p = ctx.iterate(a.arg(0))?;
    let q = ctx.iterate(a.arg(1))?;
    if p.len() != q.len() {
        return Err(EvalError::value_err(
            "both points must have the same number of dimensions",
        ));
    }
    let diffs: Vec<f64> = p
        .iter()
        .zip(&q)
        .map(|(x, y)| Ok(real(x)? - real(y)?))
        .collect::<EvalResult<_>>()?;
    Ok(Value::Float(norm(&diffs)))
}

/// Shewchuk/CPython exact float summation.
fn fsum(xs: &[f64]) -> EvalResult<f64> {
    let mut partials: Vec<f64> = Vec::new();
    let (mut special, mut inf_sum) = (0.0_f64, 0.0_f64);
    for &x0 in xs {
        let mut x = x0;
        if !x.is_finite() {
            if x.is_infinite() {
                inf_sum += x;
            }
            special += x;
            continue;
        }
        let mut i = 0;
        for j in 0..partials.len() {
            let mut y = partials.get(j).copied().unwrap_or(0.0);
            if x.abs() < y.abs() {
                std::mem::swap(&mut x, &mut y);
            }
            let hi = x + y;
            let lo = y - (hi - x);
            if lo != 0.0 {
                if let Some(p) = partials.get_mut(i) {
                    *p = lo;
                }
                i += 1;
            }
            x = hi;
        }
        partials.truncate(i);
        partials.push(x);
    }
    if special != 0.0 {
        if inf_sum.is_nan() {
            return Err(EvalError::value_err("-inf + inf in fsum"));
        }
        return Ok(special);
    }
    let mut n = partials.len();
    let mut hi = 0.0;
    if n > 0 {
        n -= 1;
        hi = partials.get(n).copied().unwrap_or(0.0);
        let mut lo = 0.0;
        while n > 0 {
            let x = hi;
            n -= 1;
            let y = partials.get(n).copied().unwrap_or(0.0);
            hi = x + y;
            let yr = hi - x;
            lo = y - yr;
            if lo != 0.0 {
                break;
            }
        }
        if n > 0 {
            let prev = partials.get(n - 1).copied().unwrap_or(0.0);
            if (lo < 0.0 && prev < 0.0) || (lo > 0.0 && prev > 0.0) {
                let y = lo * 2.0;
                let x = hi + y;
                let yr = x - hi;
                if y == yr {
                    hi = x;
                }
            }
        }
    }
    Ok(hi)
}

fn prod(ctx: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let start = a.take_kw("start").unwrap_or(Value::Int(1));
    a.arity("prod", 1, 1)?;
    let max = ctx.limits.max_size;
    let mut acc = start;
    for item in ctx.iterate(a.arg(0))? {
        acc = ops::binary(super::ast::BinOp::Mul, &acc, &item, max)?;
    }
    Ok(acc)
}

fn isclose(mut a: CallArgs) -> EvalResult<Value> {
    let rel = a
        .take_kw("rel_tol")
        .map(|v| real(&v))
        .transpose()?
        .unwrap_or(1e-9);
    let abs_tol = a
        .take_kw("abs_tol")
        .map(|v| real(&v))
        .transpose()?
        .unwrap_or(0.0);
    a.arity("isclose", 2, 2)?;
    let (x, y) = (real(a.arg(0))?, real(a.arg(1))?);
    if rel < 0.0 || abs_tol < 0.0 {
        return Err(EvalError::value_err("tolerances must be non-negative"));
    }
    if x == y {
        return Ok(Value::Bool(true));
    }
    if x.is_infinite() || y.is_infinite() {
        return Ok(Value::Bool(false));
    }
    let diff = (y - x).abs();
    Ok(Value::Bool(
        diff <= (rel * y).abs() || diff <= (rel * x).abs() || diff <= abs_tol,
    ))
}

fn gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i64::try_from(a).unwrap_or(i64::MAX)
}

fn int_fn(name: &str, a: &CallArgs) -> EvalResult<Value> {
    a.no_kw(name)?;
    let ns: Vec<i64> = a.pos.iter().map(integer).collect::<EvalResult<_>>()?;
    let ovf = EvalError::int_overflow;
    match (name, ns.as_slice()) {
        ("gcd", xs) => Ok(Value::Int(xs.iter().fold(0, |acc, &x| gcd(acc, x)))),
        ("lcm", xs) => {
            let mut acc: i64 = 1;
            for &x in xs {
                if x == 0 {
                    return Ok(Value::Int(0));
                }
                let g = gcd(acc, x);
                acc = (acc / g).checked_mul(x).ok_or_else(ovf)?.abs();
            }
            Ok(Value::Int(acc))
        }
        ("factorial", [n]) => {
            if *n < 0 {
                return Err(EvalError::value_err(
                    "factorial() not defined for negative values",
                ));
            }
            (1..=*n)
                .try_fold(1i64, |acc, k| acc.checked_mul(k))
                .map(Value::Int)
                .ok_or_else(ovf)
        }
        ("isqrt", [n]) => {
            if *n < 0 {
                return Err(EvalError::value_err("isqrt() argument must be nonnegative"));
            }
            let mut r = (*n as f64).sqrt() as i64;
            while r > 0 && r.checked_mul(r).is_none_or(|sq| sq > *n) {
                r -= 1;
            }
            while (r + 1).checked_mul(r + 1).is_some_and(|sq| sq <= *n) {
                r += 1;
            }
            Ok(Value::Int(r))
        }
        ("comb", [n, k]) | ("perm", [n, k]) => comb_perm(name == "comb", *n, *k),
        ("perm", [n]) => comb_perm(false, *n, *n),
        _ => Err(EvalError::type_err(format!(
            "{name}() takes a different number of arguments"
        ))),
    }
}

fn comb_perm(comb: bool, n: i64, k: i64) -> EvalResult<Value> {
    if n < 0 || k < 0 {
        return Err(EvalError::value_err("n must be a non-negative integer"));
    }
    if k > n {
        return Ok(Value::Int(0));
    }
    let k = if comb { k.min(n - k) } else { k };
    let mut acc: i128 = 1;
    for i in 0..k {
        acc = acc
            .checked_mul(i128::from(n - i))
            .ok_or_else(EvalError::int_overflow)?;
        if comb {
            acc /= i128::from(i + 1);
        }
        if acc > i128::from(i64::MAX) {
            return Err(EvalError::int_overflow());
        }
    }
    i64::try_from(acc)
        .map(Value::Int)
        .map_err(|_| EvalError::int_overflow())
}

/// Python `round(x, ndigits)`.
pub fn round(v: &Value, nd: Option<i64>) -> EvalResult<Value> {
    if let Some(i) = v.as_int() {
        return match nd {
            Some(n) if n < 0 => round_int(i, n).map(Value::Int),
            _ => Ok(Value::Int(i)),
        };
    }
    let Value::Float(x) = v else {
        return Err(EvalError::type_err(format!(
            "type {} doesn't define __round__ method",
            v.type_name()
        )));
    };
    match nd {
        None => float_to_int(x.round_ties_even()).map(Value::Int),
        Some(n) => Ok(Value::Float(round_float(*x, n))),
    }
}

fn round_int(i: i64, n: i64) -> EvalResult<i64> {
    if n < -18 {
        return Ok(0);
    }
    let p = 10i64.pow((-n) as u32);
    let q = ops::floor_div(i, p)?;
    let r = ops::floor_mod(i, p);
    let twice = i128::from(r) * 2;
    let up = twice > i128::from(p) || (twice == i128::from(p) && q % 2 != 0);
    let q = if up { q + 1 } else { q };
    q.checked_mul(p).ok_or_else(EvalError::int_overflow)
}

/// Correctly rounded `round(float, n)` (ties to even on the exact value).
fn round_float(x: f64, n: i64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    if n > 330 {
        return x;
    }
    if n >= 0 {
        let s = format!("{:.*}", n as usize, x);
        return s.parse::<f64>().map_or(x, |r| r.copysign(x));
    }
    if n < -330 {
        return 0.0_f64.copysign(x);
    }
    let p = 10f64.powi((-n) as i32);
    let y = (x / p).round_ties_even() * p;
    if y.is_infinite() { x } else { y.copysign(x) }
}

const MATH_FNS: usize = 23 + 31 + 1;

static MATH_DEFS: [BuiltinDef; MATH_FNS] = build_defs();

const fn build_defs() -> [BuiltinDef; MATH_FNS] {
    macro_rules! d {
        ($n:literal) => {
            BuiltinDef {
                name: $n,
                is_type: false,
                func: {
                    fn f(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
                        math_fn(ctx, $n, a)
                    }
                    f as BuiltinFn
                },
            }
        };
    }
    [
        d!("acos"),
        d!("acosh"),
        d!("asin"),
        d!("asinh"),
        d!("atan"),
        d!("atanh"),
        d!("cbrt"),
        d!("cos"),
        d!("cosh"),
        d!("exp"),
        d!("exp2"),
        d!("expm1"),
        d!("fabs"),
        d!("log1p"),
        d!("log10"),
        d!("log2"),
        d!("sin"),
        d!("sinh"),
        d!("sqrt"),
        d!("tan"),
        d!("tanh"),
        d!("degrees"),
        d!("radians"),
        d!("atan2"),
        d!("ceil"),
        d!("comb"),
        d!("copysign"),
        d!("dist"),
        d!("erf"),
        d!("erfc"),
        d!("factorial"),
        d!("floor"),
        d!("fmod"),
        d!("frexp"),
        d!("fsum"),
        d!("gamma"),
        d!("gcd"),
        d!("hypot"),
        d!("isclose"),
        d!("isfinite"),
        d!("isinf"),
        d!("isnan"),
        d!("isqrt"),
        d!("lcm"),
        d!("ldexp"),
        d!("lgamma"),
        d!("log"),
        d!("modf"),
        d!("pow"),
        d!("remainder"),
        d!("trunc"),
        d!("prod"),
        d!("perm"),
        d!("nextafter"),
        d!("ulp"),
    ]
}

/// A public `math` name: a function or a constant.
pub fn member(name: &str) -> Option<Value> {
    let c = match name {
        "pi" => Some(std::f64::consts::PI),
        "e" => Some(std::f64::consts::E),
        "tau" => Some(std::f64::consts::TAU),
        "inf" => Some(f64::INFINITY),
        "nan" => Some(f64::NAN),
        _ => None,
    };
    if let Some(c) = c {
        return Some(Value::Float(c));
    }
    debug_assert!(UNARY_NAMES.len() + OTHER_FNS.len() + 1 == MATH_FNS);
    MATH_DEFS.iter().find(|d| d.name == name).map(|d| {
        Value::Builtin(BuiltinRef {
            def: d,
            deprecated_ns: None,
        })
    })
}
