//! `load_yaml`: PyYAML `safe_load` semantics on top of `yaml-rust2` events.
//!
//! Plain scalars are typed with PyYAML's YAML 1.1 implicit resolvers
//! (`yes/no/on/off` are booleans, `0o`-less octal `017`, `1_000`, floats
//! need a `.`, exponents need a sign, `~`/`null`/empty are `None`,
//! sexagesimal `1:30`), quoted scalars stay strings, `<<` merge keys are
//! honoured, and xacro's unit tags `!radians !degrees !meters !millimeters
//! !foot !inches` evaluate their scalar as an expression (with xacro's
//! global symbols only) and scale it. Timestamps stay strings.

use std::collections::HashMap;

use yaml_rust2::Event;
use yaml_rust2::parser::{MarkedEventReceiver, Parser, Tag};
use yaml_rust2::scanner::{Marker, TScalarStyle};

use super::error::{ErrorKind, EvalError, EvalResult};
use super::host::{EmptyScope, NoSubst};
use super::literal::parse_py_float;
use super::value::{Dict, Value};

/// Parse a YAML document and wrap it like `YamlListWrapper.wrap`.
pub fn load_yaml_str(text: &str) -> EvalResult<Value> {
    parse_yaml(text).map(Value::yaml_wrap)
}

/// Parse a YAML document into plain values (no wrapping).
pub fn parse_yaml(text: &str) -> EvalResult<Value> {
    let mut b = Builder::default();
    let mut parser = Parser::new_from_str(text);
    parser
        .load(&mut b, true)
        .map_err(|e| EvalError::new(ErrorKind::Yaml, e.to_string()))?;
    if let Some(e) = b.error {
        return Err(e);
    }
    if b.docs.len() > 1 {
        return Err(EvalError::new(
            ErrorKind::Yaml,
            "expected a single document in the stream",
        ));
    }
    Ok(b.docs.pop().unwrap_or(Value::None))
}

/// The unit conversion factor of a xacro YAML tag.
pub fn unit_factor(tag: &str) -> Option<f64> {
    Some(match tag {
        "radians" | "meters" => 1.0,
        "degrees" => std::f64::consts::PI / 180.0,
        "millimeters" => 0.001,
        "foot" => 0.3048,
        "inches" => 0.0254,
        _ => return None,
    })
}

enum Node {
    Seq(Vec<Value>, usize),
    Map(Dict, Option<Value>, usize, Vec<Value>),
}

#[derive(Default)]
struct Builder {
    stack: Vec<Node>,
    docs: Vec<Value>,
    anchors: HashMap<usize, Value>,
    error: Option<EvalError>,
}

impl Builder {
    fn fail(&mut self, e: EvalError, mark: Marker) {
        if self.error.is_none() {
            self.error = Some(e.with_context(format!(
                "at YAML line {}, column {}",
                mark.line(),
                mark.col()
            )));
        }
    }

    fn push_value(&mut self, v: Value, anchor: usize) -> EvalResult<()> {
        if anchor > 0 {
            self.anchors.insert(anchor, v.clone());
        }
        match self.stack.last_mut() {
            None => self.docs.push(v),
            Some(Node::Seq(items, _)) => items.push(v),
            Some(Node::Map(d, key, _, merges)) => match key.take() {
                None => {
                    v.check_hashable()
                        .map_err(|_| EvalError::new(ErrorKind::Yaml, "found unhashable key"))?;
                    *key = Some(v);
                }
                Some(Value::Str(k)) if &*k == "<<" => merges.push(v),
                Some(k) => d.insert(k, v)?,
            },
        }
        Ok(())
    }

    fn handle(&mut self, ev: Event) -> EvalResult<()> {
        match ev {
            Event::Scalar(text, style, anchor, tag) => {
                let v = scalar(&text, style, tag.as_ref())?;
                self.push_value(v, anchor)
            }
            Event::SequenceStart(anchor, _) => {
                self.stack.push(Node::Seq(Vec::new(), anchor));
                Ok(())
            }
            Event::MappingStart(anchor, _) => {
                self.stack
                    .push(Node::Map(Dict::new(), None, anchor, Vec::new()));
                Ok(())
            }
            Event::SequenceEnd => match self.stack.pop() {
                Some(Node::Seq(items, anchor)) => self.push_value(Value::list(items), anchor),
                _ => Err(EvalError::new(ErrorKind::Yaml, "unbalanced sequence")),
            },
            Event::MappingEnd => match self.stack.pop() {
                Some(Node::Map(d, _, anchor, merges)) => {
                    let d = apply_merges(d, merges)?;
                    self.push_value(Value::dict(d), anchor)
                }
                _ => Err(EvalError::new(ErrorKind::Yaml, "unbalanced mapping")),
            },
            Event::Alias(id) => {
                let v = self
                    .anchors
                    .get(&id)
                    .cloned()
                    .ok_or_else(|| EvalError::new(ErrorKind::Yaml, "found undefined alias"))?;
                self.push_value(v, 0)
            }
            _ => Ok(()),
        }
    }
}

impl MarkedEventReceiver for Builder {
    fn on_event(&mut self, ev: Event, mark: Marker) {
        if self.error.is_some() {
            return;
        }
        if let Err(e) = self.handle(ev) {
            self.fail(e, mark);
        }
    }
}

/// PyYAML merge: explicit keys win over merged ones; earlier merges win.
fn apply_merges(d: Dict, merges: Vec<Value>) -> EvalResult<Dict> {
    if merges.is_empty() {
        return Ok(d);
    }
    let mut sources: Vec<Value> = Vec::new();
    for m in merges {
        match m {
            Value::List(items) => sources.extend(items.iter().cloned()),
            other => sources.push(other),
        }
    }
    let mut out = Dict::new();
    for src in sources.iter().rev() {
        let Some(sd) = src.as_dict() else {
            return Err(EvalError::new(
                ErrorKind::Yaml,
                "expected a mapping or list of mappings for merging",
            ));
        };
        for (k, v) in sd.entries() {
            out.insert(k.clone(), v.clone())?;
        }
    }
    for (k, v) in d.entries() {
        out.insert(k.clone(), v.clone())?;
    }
    Ok(out)
}

fn scalar(text: &str, style: TScalarStyle, tag: Option<&Tag>) -> EvalResult<Value> {
    if let Some(t) = tag {
        return tagged(text, t);
    }
    if style != TScalarStyle::Plain {
        return Ok(Value::str(text));
    }
    Ok(resolve_plain(text))
}

fn tagged(text: &str, tag: &Tag) -> EvalResult<Value> {
    let core = tag.handle == "tag:yaml.org,2002:";
    if tag.handle == "!"
        && let Some(factor) = unit_factor(&tag.suffix)
    {
        return unit_value(text, factor);
    }
    if !core {
        return Err(EvalError::new(
            ErrorKind::Yaml,
            format!(
                "could not determine a constructor for the tag '{}{}'",
                tag.handle, tag.suffix
            ),
        ));
    }
    let bad = || {
        EvalError::new(
            ErrorKind::Yaml,
            format!("invalid !!{} value: {text}", tag.suffix),
        )
    };
    match tag.suffix.as_str() {
        "str" => Ok(Value::str(text)),
        "int" => yaml_int(text).map(Value::Int).ok_or_else(bad),
        "float" => yaml_float(text).map(Value::Float).ok_or_else(bad),
        "bool" => yaml_bool(text).map(Value::Bool).ok_or_else(bad),
        "null" => Ok(Value::None),
        _ => Ok(resolve_plain(text)),
    }
}

/// `float(safe_eval(value, _global_symbols)) * factor`.
fn unit_value(text: &str, factor: f64) -> EvalResult<Value> {
    let v = super::text::eval_expr(text, &EmptyScope, &NoSubst).map_err(|e| {
        if e.kind == ErrorKind::Syntax {
            EvalError::new(ErrorKind::Xacro, format!("invalid expression: {text}"))
        } else {
            e
        }
    })?;
    let f = match &v {
        Value::Str(s) => parse_py_float(s).ok_or_else(|| {
            EvalError::value_err(format!(
                "could not convert string to float: {}",
                super::format::str_repr(s)
            ))
        })?,
        other => other.as_f64().ok_or_else(|| {
            EvalError::type_err(format!(
                "float() argument must be a string or a real number, not '{}'",
                other.type_name()
            ))
        })?,
    };
    Ok(Value::Float(f * factor))
}

/// PyYAML's implicit resolution of a plain scalar.
pub fn resolve_plain(text: &str) -> Value {
    if matches!(text, "" | "~" | "null" | "Null" | "NULL") {
        return Value::None;
    }
    if let Some(b) = yaml_bool(text) {
        return Value::Bool(b);
    }
    if is_yaml_int(text)
        && let Some(i) = yaml_int(text)
    {
        return Value::Int(i);
    }
    if is_yaml_float(text)
        && let Some(f) = yaml_float(text)
    {
        return Value::Float(f);
    }
    Value::str(text)
}

fn yaml_bool(t: &str) -> Option<bool> {
    match t {
        "yes" | "Yes" | "YES" | "true" | "True" | "TRUE" | "on" | "On" | "ON" => Some(true),
        "no" | "No" | "NO" | "false" | "False" | "FALSE" | "off" | "Off" | "OFF" => Some(false),
        _ => None,
    }
}

fn split_sign(t: &str) -> (bool, &str) {
    match t.as_bytes().first() {
        Some(b'-') => (true, t.get(1..).unwrap_or("")),
        Some(b'+') => (false, t.get(1..).unwrap_or("")),
        _ => (false, t),
    }
}

fn all_of(s: &str, f: impl Fn(char) -> bool) -> bool {
    !s.is_empty() && s.chars().all(f)
}

fn is_sexagesimal_tail(parts: &[&str]) -> bool {
    parts.iter().all(|p| {
        !p.is_empty()
            && p.len() <= 2
            && p.chars().all(|c| c.is_ascii_digit())
            && p.chars().next().is_some_and(|c| c <= '5' || p.len() == 1)
    })
}

/// PyYAML's int regex.
fn is_yaml_int(t: &str) -> bool {
    let (_, b) = split_sign(t);
    if let Some(r) = b.strip_prefix("0b") {
        return all_of(r, |c| matches!(c, '0' | '1' | '_'));
    }
    if let Some(r) = b.strip_prefix("0x") {
        return all_of(r, |c| c.is_ascii_hexdigit() || c == '_');
    }
    if b == "0" {
        return true;
    }
    if let Some(r) = b.strip_prefix('0') {
        return all_of(r, |c| matches!(c, '0'..='7' | '_'));
    }
    if b.contains(':') {
        let parts: Vec<&str> = b.split(':').collect();
        let head = parts.first().copied().unwrap_or("");
        return head.starts_with(|c: char| ('1'..='9').contains(&c))
            && all_of(head, |c| c.is_ascii_digit() || c == '_')
            && is_sexagesimal_tail(parts.get(1..).unwrap_or(&[]));
    }
    b.starts_with(|c: char| ('1'..='9').contains(&c))
        && all_of(b, |c| c.is_ascii_digit() || c == '_')
}

/// PyYAML's `construct_yaml_int`.
fn yaml_int(t: &str) -> Option<i64> {
    let clean: String = t.chars().filter(|c| *c != '_').collect();
    let (neg, b) = split_sign(&clean);
    let sign = if neg { -1 } else { 1 };
    let mag = if b == "0" {
        0
    } else if let Some(r) = b.strip_prefix("0b") {
        i64::from_str_radix(r, 2).ok()?
    } else if let Some(r) = b.strip_prefix("0x") {
        i64::from_str_radix(r, 16).ok()?
    } else if let Some(r) = b.strip_prefix('0') {
        i64::from_str_radix(r, 8).ok()?
    } else if b.contains(':') {
        b.split(':').try_fold(0i64, |acc, p| {
            acc.checked_mul(60)?.checked_add(p.parse::<i64>().ok()?)
        })?
    } else {
        b.parse::<i64>().ok()?
    };
    mag.checked_mul(sign)
}

/// PyYAML's float regex.
fn is_yaml_float(t: &str) -> bool {
    let (_, b) = split_sign(t);
    if matches!(b, ".inf" | ".Inf" | ".INF") {
        return true;
    }
    if matches!(t, ".nan" | ".NaN" | ".NAN") {
        return true;
    }
    let (mant, exp) = match b.find(['e', 'E']) {
        Some(i) => (b.get(..i).unwrap_or(""), Some(b.get(i + 1..).unwrap_or(""))),
        None => (b, None),
    };
    if let Some(e) = exp {
        let (_, digits) = split_sign(e);
        if !matches!(e.as_bytes().first(), Some(b'+' | b'-'))
            || !all_of(digits, |c| c.is_ascii_digit())
        {
            return false;
        }
    }
    if mant.contains(':') {
        if exp.is_some() {
            return false;
        }
        let parts: Vec<&str> = mant.split(':').collect();
        let Some((last, mid)) = parts.split_last() else {
            return false;
        };
        let Some((first, mid)) = mid.split_first() else {
            return false;
        };
        let Some((sec, frac)) = last.split_once('.') else {
            return false;
        };
        let mut tail: Vec<&str> = mid.to_vec();
        tail.push(sec);
        return first.starts_with(|c: char| c.is_ascii_digit())
            && all_of(first, |c| c.is_ascii_digit() || c == '_')
            && is_sexagesimal_tail(&tail)
            && frac.chars().all(|c| c.is_ascii_digit() || c == '_');
    }
    let Some((ip, fp)) = mant.split_once('.') else {
        return false;
    };
    let frac_ok = fp.chars().all(|c| c.is_ascii_digit() || c == '_');
    if ip.is_empty() {
        // `\.[0-9][0-9_]*` (no sign allowed by PyYAML's regex here)
        return !t.starts_with(['+', '-'])
            && fp.starts_with(|c: char| c.is_ascii_digit())
            && frac_ok;
    }
    ip.starts_with(|c: char| c.is_ascii_digit())
        && ip.chars().all(|c| c.is_ascii_digit() || c == '_')
        && frac_ok
}

/// PyYAML's `construct_yaml_float`.
fn yaml_float(t: &str) -> Option<f64> {
    let clean: String = t
        .chars()
        .filter(|c| *c != '_')
        .collect::<String>()
        .to_lowercase();
    let (neg, b) = split_sign(&clean);
    let sign = if neg { -1.0 } else { 1.0 };
    if b == ".inf" {
        return Some(sign * f64::INFINITY);
    }
    if b == ".nan" {
        return Some(f64::NAN);
    }
    if b.contains(':') {
        let mut v = 0.0;
        for p in b.split(':') {
            v = v * 60.0 + p.parse::<f64>().ok()?;
        }
        return Some(sign * v);
    }
    b.parse::<f64>().ok().map(|v| sign * v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::xacro::eval::format::py_str;

    fn y(s: &str) -> String {
        match parse_yaml(s) {
            Ok(v) => py_str(&v),
            Err(e) => format!("ERR {e}"),
        }
    }

    #[test]
    fn resolution() {
        assert_eq!(
            y("a: 1\nb: 1.5\nc: yes\nd: ~\ne: '1'\nf: 1e3\ng: 1.0e+3\nh: 0x1f\ni: 017"),
            "{'a': 1, 'b': 1.5, 'c': True, 'd': None, 'e': '1', 'f': '1e3', 'g': 1000.0, 'h': 31, 'i': 15}"
        );
        assert_eq!(
            y("- 1:30\n- .inf\n- -.5\n- 1_000"),
            "[90, inf, '-.5', 1000]"
        );
    }

    #[test]
    fn units() {
        assert_eq!(
            y("a: !degrees 180\nb: !millimeters 5\nc: !degrees 90*2"),
            "{'a': 3.141592653589793, 'b': 0.005, 'c': 3.141592653589793}"
        );
    }

    #[test]
    fn merge_and_alias() {
        assert_eq!(
            y("base: &b {x: 1, y: 2}\nd:\n  <<: *b\n  y: 3"),
            "{'base': {'x': 1, 'y': 2}, 'd': {'x': 1, 'y': 3}}"
        );
    }
}
