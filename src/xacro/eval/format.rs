//! Python `str()` / `repr()` formatting, the format-spec mini-language
//! (`format()`, `str.format`) and printf-style `%` formatting.

use super::error::{EvalError, EvalResult};
use super::value::{IterKind, Value};
use crate::diag::Limit;
use crate::xml::num::{push_digits, short_decimal};

/// Python `str(v)`.
pub fn py_str(v: &Value) -> String {
    match v {
        // (`String::from`, not `to_string`: no formatter for a copy)
        Value::Str(s) => String::from(&**s),
        Value::Object(o) => o.py_str(),
        other => py_repr(other),
    }
}

/// Appends Python `str(v)` to `out` ([`py_str`] without a `String` of its own).
pub fn write_py_str(v: &Value, out: &mut String) {
    match v {
        Value::Str(s) => out.push_str(s),
        Value::Object(o) => out.push_str(&o.py_str()),
        other => write_repr(other, out),
    }
}

/// Python `repr(v)`.
pub fn py_repr(v: &Value) -> String {
    let mut out = String::new();
    write_repr(v, &mut out);
    out
}

fn write_seq(items: &[Value], open: &str, close: &str, out: &mut String) {
    out.push_str(open);
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        write_repr(item, out);
    }
    out.push_str(close);
}

fn write_repr(v: &Value, out: &mut String) {
    match v {
        Value::None => out.push_str("None"),
        Value::Bool(true) => out.push_str("True"),
        Value::Bool(false) => out.push_str("False"),
        Value::Int(i) => {
            use std::fmt::Write;
            let _ = write!(out, "{i}");
        }
        Value::Float(f) => write_float_repr(*f, true, false, out),
        Value::Str(s) => out.push_str(&str_repr(s)),
        Value::List(items) | Value::YamlList(items) => write_seq(items, "[", "]", out),
        Value::Tuple(items) if items.len() == 1 => write_seq(items, "(", ",)", out),
        Value::Tuple(items) => write_seq(items, "(", ")", out),
        Value::Dict(d) | Value::YamlDict(d) => {
            out.push('{');
            for (i, (k, val)) in d.entries().iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                write_repr(k, out);
                out.push_str(": ");
                write_repr(val, out);
            }
            out.push('}');
        }
        Value::Complex(re, im) => out.push_str(&super::complex::repr(*re, *im)),
        Value::Set(set) => write_set(set, out),
        Value::Slice(parts) => write_seq(&parts[..], "slice(", ")", out),
        Value::Range(a, b, 1) => out.push_str(&format!("range({a}, {b})")),
        Value::Range(a, b, s) => out.push_str(&format!("range({a}, {b}, {s})")),
        Value::Iter(kind, items) => write_iter(*kind, items, out),
        Value::Builtin(b) if b.def.is_type => out.push_str(&format!("<class '{}'>", b.def.name)),
        Value::Builtin(b) => out.push_str(&format!("<built-in function {}>", b.def.name)),
        Value::Module(m) => out.push_str(&format!("<namespace '{}'>", m.name())),
        Value::Method(m) => out.push_str(&format!(
            "<built-in method {} of {} object>",
            m.name,
            m.recv.type_name()
        )),
        Value::Lambda(_) => out.push_str("<function <lambda>>"),
        Value::Object(o) => out.push_str(&o.py_str()),
    }
}

fn write_set(set: &super::pyset::PySet, out: &mut String) {
    let frozen = set.is_frozen();
    if set.is_empty() {
        out.push_str(if frozen { "frozenset()" } else { "set()" });
        return;
    }
    out.push_str(if frozen { "frozenset({" } else { "{" });
    for (i, item) in set.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        write_repr(item, out);
    }
    out.push_str(if frozen { "})" } else { "}" });
}

fn write_iter(kind: IterKind, items: &[Value], out: &mut String) {
    match kind {
        IterKind::DictKeys | IterKind::DictValues | IterKind::DictItems => {
            out.push_str(kind.type_name());
            write_seq(items, "([", "])", out);
        }
        IterKind::Generator => out.push_str("<generator object <genexpr>>"),
        other => out.push_str(&format!("<{} object>", other.type_name())),
    }
}

/// Python's `repr(float)`: shortest round-trip digits, exponent form when
/// the decimal point position is `<= -4` or `> 16`.
pub fn float_repr(f: f64) -> String {
    float_repr_flags(f, true, false)
}

/// `PyOS_double_to_string(f, 'r', 0, flags)`: `add_dot_zero` is
/// `Py_DTSF_ADD_DOT_0` (`1.0`, not `1`), `sign` is `Py_DTSF_SIGN` (`+1`).
pub fn float_repr_flags(f: f64, add_dot_zero: bool, sign: bool) -> String {
    let mut out = String::with_capacity(24);
    write_float_repr(f, add_dot_zero, sign, &mut out);
    out
}

/// [`float_repr_flags`] appended to `out`, with nothing allocated for a
/// value written in positional form (about one float in six of PR2's
/// expansion went through the digits of `{:e}`).
fn write_float_repr(f: f64, add_dot_zero: bool, sign: bool, out: &mut String) {
    let plus = if sign { "+" } else { "" };
    if f.is_nan() {
        out.push_str(plus);
        out.push_str("nan");
        return;
    }
    if f.is_infinite() {
        out.push_str(if f > 0.0 { plus } else { "-" });
        out.push_str("inf");
        return;
    }
    if let Some((m, k)) = short_decimal(f) {
        out.push_str(if f < 0.0 { "-" } else { plus });
        let p = 10u64.pow(k);
        let (int, frac) = (m / p, m % p);
        push_digits(int, 0, out);
        if k > 0 {
            out.push('.');
            push_digits(frac, k as usize, out);
        } else if add_dot_zero {
            out.push_str(".0");
        }
        return;
    }
    write_general(f, add_dot_zero, plus, out);
}

/// [`write_float_repr`] of a finite `f` from its shortest digits.
fn write_general(f: f64, add_dot_zero: bool, plus: &str, out: &mut String) {
    let (neg, digits, exp) = shortest_digits(f);
    let decpt = exp + 1;
    out.push_str(if neg { "-" } else { plus });
    if decpt > -4 && decpt <= 16 {
        place_point(digits.as_str(), decpt, add_dot_zero, out);
    } else {
        out.push_str(&sci(digits.as_str(), exp));
    }
}

/// Text of at most [`Small::CAP`] bytes, kept on the stack.
struct Small {
    bytes: [u8; Small::CAP],
    len: usize,
}

impl Small {
    /// More than the longest `{:e}` of an `f64`
    /// (`-2.2250738585072014e-308`, 24 bytes).
    const CAP: usize = 40;

    fn new() -> Small {
        Small {
            bytes: [0; Small::CAP],
            len: 0,
        }
    }

    fn as_str(&self) -> &str {
        self.bytes
            .get(..self.len)
            .and_then(|b| std::str::from_utf8(b).ok())
            .unwrap_or("")
    }
}

impl std::fmt::Write for Small {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let end = self.len + s.len();
        let to = self.bytes.get_mut(self.len..end).ok_or(std::fmt::Error)?;
        to.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// Shortest round-trip decimal digits of `|f|` and the exponent of the
/// first digit.
fn shortest_digits(f: f64) -> (bool, Small, i32) {
    use std::fmt::Write;
    let mut s = Small::new();
    // (cannot fail: no `{:e}` of an f64 is longer than `Small::CAP`)
    let _ = write!(s, "{f:e}");
    let text = s.as_str();
    let neg = text.starts_with('-');
    let body = text.trim_start_matches('-');
    let (mant, exp) = body.split_once('e').unwrap_or((body, "0"));
    let mut digits = Small::new();
    for part in mant.split('.') {
        let _ = digits.write_str(part);
    }
    (neg, digits, exp.parse().unwrap_or(0))
}

/// Digits with the decimal point after `decpt` digits; `.0` added if
/// integral (appended to `out`).
fn place_point(digits: &str, decpt: i32, add_dot_zero: bool, out: &mut String) {
    let n = digits.len() as i32;
    if decpt <= 0 {
        out.push_str("0.");
        for _ in 0..decpt.unsigned_abs() {
            out.push('0');
        }
        out.push_str(digits);
    } else if decpt >= n {
        out.push_str(digits);
        for _ in 0..(decpt - n) {
            out.push('0');
        }
        if add_dot_zero {
            out.push_str(".0");
        }
    } else {
        let (a, b) = digits.split_at(decpt as usize);
        out.push_str(a);
        out.push('.');
        out.push_str(b);
    }
}

fn exp_suffix(exp: i32) -> String {
    let sign = if exp < 0 { '-' } else { '+' };
    format!("e{sign}{:02}", exp.unsigned_abs())
}

fn sci(digits: &str, exp: i32) -> String {
    let (first, rest) = digits.split_at(digits.len().min(1));
    if rest.is_empty() {
        format!("{first}{}", exp_suffix(exp))
    } else {
        format!("{first}.{rest}{}", exp_suffix(exp))
    }
}

/// Python's `repr(str)`.
pub fn str_repr(s: &str) -> String {
    let quote = if s.contains('\'') && !s.contains('"') {
        '"'
    } else {
        '\''
    };
    let mut out = String::with_capacity(s.len() + 2);
    out.push(quote);
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c == quote => {
                out.push('\\');
                out.push(c);
            }
            c if !is_printable(c) => out.push_str(&escape_char(c)),
            c => out.push(c),
        }
    }
    out.push(quote);
    out
}

fn escape_char(c: char) -> String {
    let v = c as u32;
    if v < 0x100 {
        format!("\\x{v:02x}")
    } else if v < 0x10000 {
        format!("\\u{v:04x}")
    } else {
        format!("\\U{v:08x}")
    }
}

/// Approximation of Python's `str.isprintable` for single characters.
fn is_printable(c: char) -> bool {
    let v = c as u32;
    !(c.is_control()
        || v == 0xa0
        || v == 0xad
        || (0x2000..=0x200f).contains(&v)
        || (0x2028..=0x202f).contains(&v)
        || (0x205f..=0x206f).contains(&v)
        || v == 0x3000
        || v == 0xfeff
        || (0xd800..=0xdfff).contains(&v)
        || (0xfff9..=0xfffb).contains(&v))
}

// ---------------------------------------------------------------------------
// Number rendering shared by format specs and `%`.

/// Most digits Rust's formatter is asked for. Rust panics on a precision
/// above `u16::MAX` (Python takes any); a double's exact decimal expansion
/// has at most 1074 digits after the point and 767 significant digits, so
/// every digit past this many is a zero and is appended instead (a
/// `'%.99999f' % x` used to panic; found by the xacro_expr fuzz target).
const MAX_RUST_PREC: usize = 1100;

/// `s` followed by `n` zeros.
fn zeros_after(mut s: String, n: usize) -> String {
    s.extend(std::iter::repeat_n('0', n));
    s
}

/// Fixed-point rendering of `|f|` with `prec` decimals (correctly rounded).
pub fn fixed(f: f64, prec: usize) -> String {
    let p = prec.min(MAX_RUST_PREC);
    let s = format!("{:.*}", p, f.abs());
    if f.is_finite() {
        zeros_after(s, prec - p)
    } else {
        s
    }
}

/// Exponent rendering of `|f|` with `prec` mantissa decimals, Python style.
pub fn expo(f: f64, prec: usize, upper: bool) -> String {
    let p = prec.min(MAX_RUST_PREC);
    let s = format!("{:.*e}", p, f.abs());
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let mant = if f.is_finite() {
        zeros_after(mant.to_string(), prec - p)
    } else {
        mant.to_string()
    };
    let exp: i32 = exp.parse().unwrap_or(0);
    let r = format!("{mant}{}", exp_suffix(exp));
    if upper { r.to_uppercase() } else { r }
}

/// `%g` rendering of `|f|` with precision `prec` (0 means 1).
pub fn general(f: f64, prec: usize, upper: bool, alt: bool) -> String {
    let p = prec.max(1);
    if f == 0.0 {
        let mut s = "0".to_string();
        if alt && p > 1 {
            s = format!("0.{}", "0".repeat(p - 1));
        }
        return s;
    }
    let e = format!("{:.*e}", (p - 1).min(MAX_RUST_PREC), f.abs());
    let x: i32 = e
        .split_once('e')
        .and_then(|(_, x)| x.parse().ok())
        .unwrap_or(0);
    let s = if x >= -4 && x < p as i32 {
        let s = fixed(f, (p as i32 - 1 - x).max(0) as usize);
        if alt { s } else { strip_zeros(&s) }
    } else {
        let s = expo(f, p - 1, upper);
        if alt {
            s
        } else {
            let (m, rest) = s.split_at(s.find(['e', 'E']).unwrap_or(s.len()));
            format!("{}{rest}", strip_zeros(m))
        }
    };
    if upper { s.to_uppercase() } else { s }
}

fn strip_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

fn non_finite(f: f64, upper: bool) -> Option<String> {
    let s = if f.is_nan() {
        "nan"
    } else if f.is_infinite() {
        "inf"
    } else {
        return None;
    };
    Some(if upper { s.to_uppercase() } else { s.into() })
}

/// Render `|f|` for a float presentation type (`e f g % n` or none).
fn float_body(f: f64, ty: Option<char>, prec: Option<usize>, alt: bool) -> String {
    let upper = matches!(ty, Some('E' | 'F' | 'G'));
    if let Some(s) = non_finite(f, upper) {
        return if ty == Some('%') { format!("{s}%") } else { s };
    }
    match ty {
        Some('e' | 'E') => expo(f, prec.unwrap_or(6), upper),
        Some('f' | 'F') => fixed(f, prec.unwrap_or(6)),
        Some('g' | 'G' | 'n') => general(f, prec.unwrap_or(6), upper, alt),
        Some('%') => format!("{}%", fixed(f * 100.0, prec.unwrap_or(6))),
        _ => match prec {
            None => float_repr(f.abs()),
            Some(p) => {
                let s = general(f, p, false, alt);
                if s.contains(['.', 'e']) {
                    s
                } else {
                    format!("{s}.0")
                }
            }
        },
    }
}

fn group_digits(int_part: &str, sep: char) -> String {
    let n = int_part.len();
    let mut out = String::with_capacity(n + n / 3);
    for (i, c) in int_part.chars().enumerate() {
        if i > 0 && (n - i) % 3 == 0 {
            out.push(sep);
        }
        out.push(c);
    }
    out
}

fn apply_grouping(body: &str, sep: Option<char>) -> String {
    let Some(sep) = sep else {
        return body.to_string();
    };
    let end = body
        .find(|c: char| !c.is_ascii_digit())
        .unwrap_or(body.len());
    let (int_part, rest) = body.split_at(end);
    format!("{}{rest}", group_digits(int_part, sep))
}

// ---------------------------------------------------------------------------
// Format-spec mini-language.

/// A parsed format spec `[[fill]align][sign][#][0][width][,|_][.prec][type]`.
#[derive(Debug, Default, Clone)]
pub struct Spec {
    fill: Option<char>,
    align: Option<char>,
    sign: Option<char>,
    alt: bool,
    zero: bool,
    width: usize,
    grouping: Option<char>,
    prec: Option<usize>,
    ty: Option<char>,
}

fn bad_spec() -> EvalError {
    EvalError::value_err("Invalid format specifier")
}

/// Parse a format spec.
pub fn parse_spec(spec: &str, max_size: usize) -> EvalResult<Spec> {
    let cs: Vec<char> = spec.chars().collect();
    let mut s = Spec::default();
    let mut i = 0;
    let is_align = |c: Option<&char>| matches!(c, Some('<' | '>' | '^' | '='));
    if cs.len() >= 2 && is_align(cs.get(1)) {
        s.fill = cs.first().copied();
        s.align = cs.get(1).copied();
        i = 2;
    } else if is_align(cs.first()) {
        s.align = cs.first().copied();
        i = 1;
    }
    if let Some(c @ ('+' | '-' | ' ')) = cs.get(i) {
        s.sign = Some(*c);
        i += 1;
    }
    if cs.get(i) == Some(&'#') {
        s.alt = true;
        i += 1;
    }
    if cs.get(i) == Some(&'0') {
        s.zero = true;
        i += 1;
    }
    let (w, ni) = read_num(&cs, i);
    s.width = w.unwrap_or(0);
    i = ni;
    if let Some(c @ (',' | '_')) = cs.get(i) {
        s.grouping = Some(*c);
        i += 1;
    }
    if cs.get(i) == Some(&'.') {
        let (p, ni) = read_num(&cs, i + 1);
        s.prec = Some(p.ok_or_else(|| EvalError::value_err("Format specifier missing precision"))?);
        i = ni;
    }
    if let Some(c) = cs.get(i) {
        s.ty = Some(*c);
        i += 1;
    }
    if i != cs.len() {
        return Err(bad_spec());
    }
    if s.width > max_size || s.prec.unwrap_or(0) > max_size {
        return Err(EvalError::limit(
            Limit::MaxExprSize,
            "format width or precision too large",
        ));
    }
    Ok(s)
}

fn read_num(cs: &[char], mut i: usize) -> (Option<usize>, usize) {
    let start = i;
    let mut v: usize = 0;
    while let Some(d) = cs.get(i).and_then(|c| c.to_digit(10)) {
        v = v.saturating_mul(10).saturating_add(d as usize);
        i += 1;
    }
    (if i > start { Some(v) } else { None }, i)
}

/// Pad `body` (which excludes the sign) to the spec's width.
fn pad(sign: &str, body: &str, spec: &Spec, default_align: char) -> String {
    let (fill, align) = if spec.zero && spec.align.is_none() {
        (spec.fill.unwrap_or('0'), '=')
    } else {
        (
            spec.fill.unwrap_or(' '),
            spec.align.unwrap_or(default_align),
        )
    };
    let len = sign.chars().count() + body.chars().count();
    let n = spec.width.saturating_sub(len);
    let fills = |k: usize| fill.to_string().repeat(k);
    match align {
        '<' => format!("{sign}{body}{}", fills(n)),
        '^' => format!("{}{sign}{body}{}", fills(n / 2), fills(n - n / 2)),
        '=' => format!("{sign}{}{body}", fills(n)),
        _ => format!("{}{sign}{body}", fills(n)),
    }
}

fn sign_str(neg: bool, spec: &Spec) -> &'static str {
    match (neg, spec.sign) {
        (true, _) => "-",
        (false, Some('+')) => "+",
        (false, Some(' ')) => " ",
        _ => "",
    }
}

/// Python `format(value, spec)`.
pub fn format_value(v: &Value, spec_str: &str, max_size: usize) -> EvalResult<String> {
    if spec_str.is_empty() {
        return Ok(py_str(v));
    }
    let spec = parse_spec(spec_str, max_size)?;
    match v {
        Value::Str(s) => format_str(s, &spec),
        Value::Int(_) | Value::Bool(_) => format_int(v.as_int().unwrap_or(0), &spec),
        Value::Float(f) => format_float(*f, &spec),
        Value::Complex(re, im) => format_complex(*re, *im, &spec),
        other => Err(EvalError::type_err(format!(
            "unsupported format string passed to {}.__format__",
            other.type_name()
        ))),
    }
}

fn format_str(s: &str, spec: &Spec) -> EvalResult<String> {
    if !matches!(spec.ty, None | Some('s')) {
        return Err(EvalError::value_err(format!(
            "Unknown format code '{}' for object of type 'str'",
            spec.ty.unwrap_or('?')
        )));
    }
    if spec.sign.is_some() {
        return Err(EvalError::value_err(
            "Sign not allowed in string format specifier",
        ));
    }
    let body: String = match spec.prec {
        Some(p) => s.chars().take(p).collect(),
        None => s.to_string(),
    };
    Ok(pad("", &body, spec, '<'))
}

fn format_int(i: i64, spec: &Spec) -> EvalResult<String> {
    let mag = i.unsigned_abs();
    let body = match spec.ty {
        None | Some('d' | 'n') => apply_grouping(&mag.to_string(), spec.grouping),
        Some('x') => with_prefix(format!("{mag:x}"), "0x", spec.alt),
        Some('X') => with_prefix(format!("{mag:X}"), "0X", spec.alt),
        Some('o') => with_prefix(format!("{mag:o}"), "0o", spec.alt),
        Some('b') => with_prefix(format!("{mag:b}"), "0b", spec.alt),
        Some('c') => char::from_u32(u32::try_from(i).unwrap_or(u32::MAX))
            .map(String::from)
            .ok_or_else(|| {
                EvalError::new(
                    super::error::ErrorKind::Overflow,
                    "%c arg not in range(0x110000)",
                )
            })?,
        Some('e' | 'E' | 'f' | 'F' | 'g' | 'G' | '%') => return format_float(i as f64, spec),
        Some(c) => {
            return Err(EvalError::value_err(format!(
                "Unknown format code '{c}' for object of type 'int'"
            )));
        }
    };
    Ok(pad(sign_str(i < 0, spec), &body, spec, '>'))
}

fn with_prefix(digits: String, prefix: &str, alt: bool) -> String {
    if alt {
        format!("{prefix}{digits}")
    } else {
        digits
    }
}

fn format_float(f: f64, spec: &Spec) -> EvalResult<String> {
    if let Some(c) = spec.ty
        && !matches!(c, 'e' | 'E' | 'f' | 'F' | 'g' | 'G' | 'n' | '%')
    {
        return Err(EvalError::value_err(format!(
            "Unknown format code '{c}' for object of type 'float'"
        )));
    }
    let body = apply_grouping(&float_body(f, spec.ty, spec.prec, spec.alt), spec.grouping);
    let neg = f.is_sign_negative() && !f.is_nan();
    Ok(pad(sign_str(neg, spec), &body, spec, '>'))
}

/// `format_complex_internal`: both parts formatted like floats, the
/// imaginary one always signed; with no presentation type, `str()`-like
/// (parentheses unless the real part is +0).
fn format_complex(re: f64, im: f64, spec: &Spec) -> EvalResult<String> {
    if spec.zero {
        return Err(EvalError::value_err(
            "Zero padding is not allowed in complex format specifier",
        ));
    }
    if spec.align == Some('=') {
        return Err(EvalError::value_err(
            "Alignment '=' is not allowed in complex format specifier",
        ));
    }
    if let Some(c) = spec.ty
        && !matches!(c, 'e' | 'E' | 'f' | 'F' | 'g' | 'G' | 'n')
    {
        return Err(EvalError::value_err(format!(
            "Unknown format code '{c}' for object of type 'complex'"
        )));
    }
    let omitted = spec.ty.is_none();
    let skip_re = omitted && re == 0.0 && re.is_sign_positive();
    let part = |x: f64| match (spec.ty, spec.prec) {
        (None, None) => float_repr_flags(x.abs(), false, false),
        (None, Some(p)) => general(x.abs(), p, false, spec.alt),
        (ty, prec) => float_body(
            x.abs(),
            ty.map(|t| if t == 'n' { 'g' } else { t }),
            prec,
            spec.alt,
        ),
    };
    let neg = |x: f64| x.is_sign_negative() && !x.is_nan();
    let mut body = String::new();
    if omitted && !skip_re {
        body.push('(');
    }
    if !skip_re {
        body.push_str(sign_str(neg(re), spec));
        body.push_str(&part(re));
    }
    body.push_str(if skip_re {
        sign_str(neg(im), spec)
    } else if neg(im) {
        "-"
    } else {
        "+"
    });
    body.push_str(&part(im));
    body.push('j');
    if omitted && !skip_re {
        body.push(')');
    }
    Ok(pad("", &body, spec, '>'))
}

// ---------------------------------------------------------------------------
// printf-style formatting.

struct PctSpec {
    key: Option<String>,
    left: bool,
    plus: bool,
    space: bool,
    alt: bool,
    zero: bool,
    width: Option<usize>,
    prec: Option<usize>,
    ty: char,
}

/// Python `fmt % args`.
pub fn percent_format(fmt: &str, args: &Value, max_size: usize) -> EvalResult<String> {
    let (positional, mapping): (Vec<Value>, Option<&super::value::Dict>) = match args {
        Value::Tuple(items) => (items.to_vec(), None),
        Value::Dict(d) | Value::YamlDict(d) => (vec![args.clone()], Some(d)),
        other => (vec![other.clone()], None),
    };
    let mut next = 0usize;
    let mut out = String::new();
    let mut chars = fmt.chars().peekable();
    let mut used_mapping = false;
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let mut spec = parse_pct(&mut chars)?;
        if spec.ty == '%' {
            out.push('%');
            continue;
        }
        if spec.width == Some(usize::MAX) {
            spec.width = Some(take_star(&positional, &mut next)?);
        }
        if spec.prec == Some(usize::MAX) {
            spec.prec = Some(take_star(&positional, &mut next)?);
        }
        if spec.width.unwrap_or(0) > max_size || spec.prec.unwrap_or(0) > max_size {
            return Err(EvalError::limit(
                Limit::MaxExprSize,
                "format width or precision too large",
            ));
        }
        let arg = if let Some(key) = &spec.key {
            used_mapping = true;
            let d = mapping.ok_or_else(|| EvalError::type_err("format requires a mapping"))?;
            d.get_str(key)
                .cloned()
                .ok_or_else(|| super::value::key_error(&Value::str(key)))?
        } else {
            let a = positional
                .get(next)
                .cloned()
                .ok_or_else(|| EvalError::type_err("not enough arguments for format string"))?;
            next += 1;
            a
        };
        out.push_str(&pct_one(&spec, &arg)?);
        if out.len() > max_size {
            return Err(EvalError::limit(
                Limit::MaxExprSize,
                "formatted string too large",
            ));
        }
    }
    if !used_mapping && mapping.is_none() && next < positional.len() {
        return Err(EvalError::type_err(
            "not all arguments converted during string formatting",
        ));
    }
    Ok(out)
}

fn take_star(args: &[Value], next: &mut usize) -> EvalResult<usize> {
    let v = args
        .get(*next)
        .and_then(Value::as_int)
        .ok_or_else(|| EvalError::type_err("* wants int"))?;
    *next += 1;
    Ok(usize::try_from(v).unwrap_or(0))
}

fn parse_pct(chars: &mut std::iter::Peekable<std::str::Chars<'_>>) -> EvalResult<PctSpec> {
    let mut s = PctSpec {
        key: None,
        left: false,
        plus: false,
        space: false,
        alt: false,
        zero: false,
        width: None,
        prec: None,
        ty: '%',
    };
    if chars.peek() == Some(&'(') {
        chars.next();
        let mut key = String::new();
        let mut depth = 1;
        for c in chars.by_ref() {
            match c {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                _ => {}
            }
            key.push(c);
        }
        if depth != 0 {
            return Err(EvalError::value_err("incomplete format key"));
        }
        s.key = Some(key);
    }
    while let Some(&c) = chars.peek() {
        match c {
            '-' => s.left = true,
            '+' => s.plus = true,
            ' ' => s.space = true,
            '#' => s.alt = true,
            '0' => s.zero = true,
            _ => break,
        }
        chars.next();
    }
    s.width = pct_num(chars);
    if chars.peek() == Some(&'.') {
        chars.next();
        s.prec = Some(pct_num(chars).unwrap_or(0));
    }
    while matches!(chars.peek(), Some('h' | 'l' | 'L')) {
        chars.next();
    }
    s.ty = chars
        .next()
        .ok_or_else(|| EvalError::value_err("incomplete format"))?;
    Ok(s)
}

/// Digits, or `*` (returned as `usize::MAX`).
fn pct_num(chars: &mut std::iter::Peekable<std::str::Chars<'_>>) -> Option<usize> {
    if chars.peek() == Some(&'*') {
        chars.next();
        return Some(usize::MAX);
    }
    let mut v: Option<usize> = None;
    while let Some(d) = chars.peek().and_then(|c| c.to_digit(10)) {
        v = Some(v.unwrap_or(0).saturating_mul(10).saturating_add(d as usize));
        chars.next();
    }
    v
}

fn pct_one(s: &PctSpec, arg: &Value) -> EvalResult<String> {
    let spec = Spec {
        fill: None,
        align: if s.left { Some('<') } else { None },
        sign: if s.plus {
            Some('+')
        } else if s.space {
            Some(' ')
        } else {
            None
        },
        alt: s.alt,
        zero: s.zero && !s.left,
        width: s.width.unwrap_or(0),
        grouping: None,
        prec: s.prec,
        ty: None,
    };
    match s.ty {
        's' | 'r' | 'a' => {
            let text = if s.ty == 's' {
                py_str(arg)
            } else {
                py_repr(arg)
            };
            let body: String = match s.prec {
                Some(p) => text.chars().take(p).collect(),
                None => text,
            };
            let spec = Spec {
                zero: false,
                ..spec
            };
            Ok(pad("", &body, &spec, '>'))
        }
        'd' | 'i' | 'u' => {
            let i = pct_int(arg, s.ty, true)?;
            let mut body = i.unsigned_abs().to_string();
            if let Some(p) = s.prec {
                let n = p.saturating_sub(body.len());
                body = "0".repeat(n) + &body;
            }
            Ok(pad(sign_str(i < 0, &spec), &body, &spec, '>'))
        }
        'x' | 'X' | 'o' => {
            let i = pct_int(arg, s.ty, false)?;
            let m = i.unsigned_abs();
            let body = match s.ty {
                'x' => with_prefix(format!("{m:x}"), "0x", s.alt),
                'X' => with_prefix(format!("{m:X}"), "0X", s.alt),
                _ => with_prefix(format!("{m:o}"), "0o", s.alt),
            };
            Ok(pad(sign_str(i < 0, &spec), &body, &spec, '>'))
        }
        'e' | 'E' | 'f' | 'F' | 'g' | 'G' => {
            let f = arg.as_f64().ok_or_else(|| {
                EvalError::type_err(format!("must be real number, not {}", arg.type_name()))
            })?;
            let body = float_body(f, Some(s.ty), Some(s.prec.unwrap_or(6)), s.alt);
            let neg = f.is_sign_negative() && !f.is_nan();
            Ok(pad(sign_str(neg, &spec), &body, &spec, '>'))
        }
        'c' => {
            let body = match arg {
                Value::Str(t) if t.chars().count() == 1 => t.to_string(),
                other => other
                    .as_int()
                    .and_then(|i| u32::try_from(i).ok())
                    .and_then(char::from_u32)
                    .map(String::from)
                    .ok_or_else(|| EvalError::type_err("%c requires int or char"))?,
            };
            Ok(pad(
                "",
                &body,
                &Spec {
                    zero: false,
                    ..spec
                },
                '>',
            ))
        }
        other => Err(EvalError::value_err(format!(
            "unsupported format character '{other}' (0x{:x})",
            other as u32
        ))),
    }
}

fn pct_int(arg: &Value, ty: char, allow_float: bool) -> EvalResult<i64> {
    match arg {
        Value::Float(f) if allow_float => super::ops::float_to_int(*f),
        other => other.as_int().ok_or_else(|| {
            let what = if allow_float {
                "a real number is required"
            } else {
                "an integer is required"
            };
            EvalError::type_err(format!("%{ty} format: {what}, not {}", other.type_name()))
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shortcut of [`short_decimal`] writes what the general path
    /// writes, on decimal-looking values, neighbours and random bits.
    #[test]
    fn short_decimal_is_shortest_repr() {
        let mut vals: Vec<f64> = Vec::new();
        for k in 0..=16i32 {
            let p = 10f64.powi(k);
            for m in [
                1u64,
                3,
                7,
                25,
                99,
                123,
                5000,
                12345,
                999_999,
                1_234_567_891,
                314_159_265_358_979,
            ] {
                vals.push(m as f64 / p);
                vals.push(m as f64 * p);
            }
        }
        for i in 0..20000u64 {
            vals.push(i as f64 / 1000.0);
            vals.push(i as f64 * 0.001);
            vals.push((i as f64 * 0.1).sin());
            vals.push(0.1 * i as f64 + 0.2);
        }
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..50_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            vals.push(f64::from_bits(x));
            vals.push(f64::from_bits((x >> 12) | 0x3FF0_0000_0000_0000) * 1e3);
        }
        let mut more = Vec::new();
        for &v in &vals {
            if v.is_finite() && v != 0.0 {
                more.push(f64::from_bits(v.to_bits() + 1));
                more.push(f64::from_bits(v.to_bits() - 1));
                more.push(-v);
            }
        }
        vals.extend(more);
        let general_repr = |v: f64, dot: bool, plus: &str| {
            let mut out = String::new();
            write_general(v, dot, plus, &mut out);
            out
        };
        let mut hits = 0;
        for v in vals.into_iter().filter(|v| v.is_finite()) {
            // The digits read on the stack are those of `{:e}`'s text.
            let text = format!("{v:e}");
            let body = text.trim_start_matches('-');
            let (mant, exp) = body.split_once('e').unwrap();
            let (neg, digits, e) = shortest_digits(v);
            assert_eq!(
                (neg, digits.as_str(), e),
                (
                    text.starts_with('-'),
                    mant.replace('.', "").as_str(),
                    exp.parse().unwrap()
                ),
            );
            for (dot, plus) in [(true, ""), (false, ""), (false, "+")] {
                let want = general_repr(v, dot, plus);
                assert_eq!(float_repr_flags(v, dot, plus == "+"), want, "{v:e}");
            }
            hits += usize::from(short_decimal(v).is_some());
        }
        assert!(hits > 50_000, "{hits}");
    }

    #[test]
    fn float_reprs() {
        let cases = [
            (0.1, "0.1"),
            (1.0, "1.0"),
            (1e-5, "1e-05"),
            (1e16, "1e+16"),
            (1e15, "1000000000000000.0"),
            (0.0001, "0.0001"),
            (-0.0, "-0.0"),
            (0.1 + 0.2, "0.30000000000000004"),
            (1.5e300, "1.5e+300"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "nan"),
            (123456789.125, "123456789.125"),
        ];
        for (f, want) in cases {
            assert_eq!(float_repr(f), want, "{f:e}");
        }
    }

    #[test]
    fn str_reprs() {
        assert_eq!(str_repr("a"), "'a'");
        assert_eq!(str_repr("it's"), "\"it's\"");
        assert_eq!(str_repr("a'\""), "'a\\'\"'");
        assert_eq!(str_repr("\n\x01"), "'\\n\\x01'");
    }

    #[test]
    fn percent() {
        let r = percent_format(
            "%.2f|%5d|%-3s|%x",
            &Value::tuple(vec![
                Value::Float(0.125),
                Value::Int(42),
                Value::str("a"),
                Value::Int(255),
            ]),
            1000,
        );
        assert_eq!(r.ok().as_deref(), Some("0.12|   42|a  |ff"));
    }
}
