//! Methods of `str`, `list`, `tuple`, `dict` and numbers.
//!
//! String positions (`find`, `index`, …) are in code points, as in Python.
//! Mutating list/dict methods exist as attributes but fail when called,
//! because capstan's containers are immutable.

use std::rc::Rc;

use super::builtins::set_operand;
use super::error::{ErrorKind, EvalError, EvalResult};
use super::format::{format_value, py_repr, py_str};
use super::interp::{CallArgs, Ctx};
use super::pyset::PySet;
use super::value::{Dict, IterKind, Value};

const STR_METHODS: [&str; 38] = [
    "upper",
    "lower",
    "capitalize",
    "title",
    "swapcase",
    "casefold",
    "strip",
    "lstrip",
    "rstrip",
    "split",
    "rsplit",
    "splitlines",
    "join",
    "replace",
    "startswith",
    "endswith",
    "find",
    "rfind",
    "index",
    "rindex",
    "count",
    "format",
    "isdigit",
    "isalpha",
    "isalnum",
    "isspace",
    "isupper",
    "islower",
    "isnumeric",
    "isdecimal",
    "zfill",
    "center",
    "ljust",
    "rjust",
    "partition",
    "rpartition",
    "removeprefix",
    "removesuffix",
];
const SEQ_METHODS: [&str; 2] = ["index", "count"];
const LIST_MUTATORS: [&str; 9] = [
    "append", "extend", "insert", "pop", "remove", "sort", "reverse", "clear", "copy",
];
const FROZENSET_METHODS: [&str; 8] = [
    "copy",
    "difference",
    "intersection",
    "isdisjoint",
    "issubset",
    "issuperset",
    "symmetric_difference",
    "union",
];
const SET_MUTATORS: [&str; 9] = [
    "add",
    "clear",
    "discard",
    "pop",
    "remove",
    "update",
    "difference_update",
    "intersection_update",
    "symmetric_difference_update",
];
const DICT_METHODS: [&str; 10] = [
    "get",
    "keys",
    "values",
    "items",
    "copy",
    "pop",
    "update",
    "setdefault",
    "clear",
    "popitem",
];

/// Whether `v.name` is a method.
pub fn has_method(v: &Value, name: &str) -> bool {
    match v {
        Value::Str(_) => STR_METHODS.contains(&name),
        Value::List(_) | Value::YamlList(_) => {
            SEQ_METHODS.contains(&name) || LIST_MUTATORS.contains(&name)
        }
        Value::Tuple(_) => SEQ_METHODS.contains(&name),
        Value::Dict(_) | Value::YamlDict(_) => DICT_METHODS.contains(&name),
        Value::Int(_) | Value::Bool(_) => matches!(name, "bit_length" | "conjugate"),
        Value::Float(_) => matches!(name, "is_integer" | "conjugate"),
        Value::Complex(..) => name == "conjugate",
        Value::Slice(_) => name == "indices",
        Value::Set(s) => {
            FROZENSET_METHODS.contains(&name) || (!s.is_frozen() && SET_MUTATORS.contains(&name))
        }
        _ => false,
    }
}

/// Call `recv.name(args)`.
pub fn call_method(
    ctx: &mut Ctx<'_>,
    recv: &Value,
    name: &str,
    args: CallArgs,
) -> EvalResult<Value> {
    match recv {
        Value::Str(s) => str_method(ctx, s, name, args),
        Value::List(items) | Value::YamlList(items) | Value::Tuple(items) => {
            seq_method(recv, items, name, args)
        }
        Value::Dict(d) | Value::YamlDict(d) => dict_method(recv, d, name, args),
        Value::Int(_) | Value::Bool(_) => {
            args.arity(name, 0, 0)?;
            let i = recv.as_int().unwrap_or(0);
            Ok(match name {
                "bit_length" => Value::Int(i64::from(64 - i.unsigned_abs().leading_zeros())),
                _ => Value::Int(i),
            })
        }
        Value::Set(set) => set_method(ctx, set, name, args),
        Value::Complex(re, im) => {
            args.arity(name, 0, 0)?;
            Ok(Value::Complex(*re, -im))
        }
        Value::Slice(p) => {
            args.arity(name, 1, 1)?;
            let len = args.arg(0).as_int().ok_or_else(|| {
                EvalError::type_err(format!(
                    "'{}' object cannot be interpreted as an integer",
                    args.arg(0).type_name()
                ))
            })?;
            if len < 0 {
                return Err(EvalError::value_err("length should not be negative"));
            }
            let [lo, hi, step] = &**p;
            let b = |v: &Value| v.as_int();
            let (start, stop, step) = super::interp::slice_indices(b(lo), b(hi), b(step), len)?;
            Ok(Value::tuple(vec![
                Value::Int(start),
                Value::Int(stop),
                Value::Int(step),
            ]))
        }
        Value::Float(f) => {
            args.arity(name, 0, 0)?;
            Ok(match name {
                "is_integer" => Value::Bool(f.is_finite() && f.fract() == 0.0),
                _ => Value::Float(*f),
            })
        }
        other => Err(EvalError::new(
            ErrorKind::Attribute,
            format!("'{}' object has no attribute '{name}'", other.type_name()),
        )),
    }
}

/// The methods of `set` and `frozenset` that return a value.
fn set_method(ctx: &mut Ctx<'_>, set: &Rc<PySet>, name: &str, args: CallArgs) -> EvalResult<Value> {
    let wrap = |s: PySet| Value::Set(Rc::new(s));
    let single = |args: &CallArgs| args.arity(name, 1, 1);
    match name {
        "copy" => {
            args.arity(name, 0, 0)?;
            Ok(if set.is_frozen() {
                Value::Set(set.clone())
            } else {
                wrap(set.copy())
            })
        }
        "union" | "intersection" | "difference" => {
            args.no_kw(name)?;
            let mut others = Vec::with_capacity(args.pos.len());
            for v in &args.pos {
                let same = matches!(v, Value::Set(o) if Rc::ptr_eq(o, set));
                others.push((set_operand(ctx, v)?, same));
            }
            let r = match name {
                "union" => set.union(&others)?,
                "intersection" => set.intersection_multi(&others)?,
                _ => set.difference_multi(&others)?,
            };
            ctx.check_size(r.len())?;
            Ok(wrap(r))
        }
        "symmetric_difference" => {
            single(&args)?;
            let other = set_operand(ctx, args.arg(0))?;
            Ok(wrap(set.symmetric_difference(&other)?))
        }
        "issubset" | "issuperset" | "isdisjoint" => {
            single(&args)?;
            let other = match args.arg(0) {
                Value::Set(o) => o.clone(),
                v => {
                    let items = set_operand(ctx, v)?;
                    Rc::new(PySet::from_other(&items, false)?)
                }
            };
            Ok(Value::Bool(match name {
                "issubset" => set.is_subset(&other),
                "issuperset" => other.is_subset(set),
                _ => set.is_disjoint(&other),
            }))
        }
        other => Err(immutable("set", other)),
    }
}

fn immutable(tn: &str, name: &str) -> EvalError {
    EvalError::unsupported(format!(
        "{tn}.{name}() is not supported: capstan containers are immutable"
    ))
}

fn seq_method(
    recv: &Value,
    items: &Rc<Vec<Value>>,
    name: &str,
    args: CallArgs,
) -> EvalResult<Value> {
    match name {
        "count" => {
            args.arity("count", 1, 1)?;
            let n = items.iter().filter(|x| x.py_eq(args.arg(0))).count();
            Ok(Value::Int(n as i64))
        }
        "index" => {
            args.arity("index", 1, 3)?;
            let start = args.pos.get(1).and_then(Value::as_int).unwrap_or(0);
            let n = items.len() as i64;
            let start = if start < 0 {
                (start + n).max(0)
            } else {
                start.min(n)
            } as usize;
            items
                .iter()
                .enumerate()
                .skip(start)
                .find(|(_, x)| x.py_eq(args.arg(0)))
                .map(|(i, _)| Value::Int(i as i64))
                .ok_or_else(|| {
                    EvalError::value_err(format!(
                        "{} is not in {}",
                        py_repr(args.arg(0)),
                        if matches!(recv, Value::Tuple(_)) {
                            "tuple"
                        } else {
                            "list"
                        }
                    ))
                })
        }
        "copy" => {
            args.arity("copy", 0, 0)?;
            Ok(Value::list(items.to_vec()))
        }
        other => Err(immutable("list", other)),
    }
}

fn dict_method(recv: &Value, d: &Rc<Dict>, name: &str, args: CallArgs) -> EvalResult<Value> {
    let wrap = |v: Value| {
        if matches!(recv, Value::YamlDict(_)) {
            v.yaml_wrap()
        } else {
            v
        }
    };
    let view = |kind, items: Vec<Value>| Value::Iter(kind, Rc::new(items));
    match name {
        "get" => {
            args.arity("get", 1, 2)?;
            args.arg(0).check_hashable()?;
            Ok(match d.get(args.arg(0)) {
                Some(v) => wrap(v.clone()),
                None => args.pos.get(1).cloned().unwrap_or(Value::None),
            })
        }
        "keys" => {
            args.arity("keys", 0, 0)?;
            Ok(view(IterKind::DictKeys, d.keys().cloned().collect()))
        }
        "values" => {
            args.arity("values", 0, 0)?;
            Ok(view(
                IterKind::DictValues,
                d.entries().iter().map(|(_, v)| v.clone()).collect(),
            ))
        }
        "items" => {
            args.arity("items", 0, 0)?;
            let items = d
                .entries()
                .iter()
                .map(|(k, v)| Value::tuple(vec![k.clone(), v.clone()]))
                .collect();
            Ok(view(IterKind::DictItems, items))
        }
        "copy" => {
            args.arity("copy", 0, 0)?;
            Ok(Value::Dict(Rc::new(Dict::clone(d))))
        }
        other => Err(immutable("dict", other)),
    }
}

// ---------------------------------------------------------------------------
// str

fn str_arg<'v>(v: &'v Value, fname: &str) -> EvalResult<&'v str> {
    match v {
        Value::Str(s) => Ok(s),
        other => Err(EvalError::type_err(format!(
            "{fname}() argument must be str, not {}",
            other.type_name()
        ))),
    }
}

fn opt_str<'v>(args: &'v CallArgs, i: usize, fname: &str) -> EvalResult<Option<&'v str>> {
    match args.pos.get(i) {
        None | Some(Value::None) => Ok(None),
        Some(v) => str_arg(v, fname).map(Some),
    }
}

fn char_pos(s: &str, byte: usize) -> i64 {
    s.get(..byte).map_or(0, |p| p.chars().count() as i64)
}

fn str_method(ctx: &mut Ctx<'_>, s: &Rc<str>, name: &str, mut args: CallArgs) -> EvalResult<Value> {
    if name == "format" {
        return str_format(ctx, s, args);
    }
    if matches!(name, "split" | "rsplit") {
        return split(s, name == "rsplit", args);
    }
    if matches!(name, "startswith" | "endswith") {
        return affix(s, name == "startswith", &args);
    }
    if name == "join" {
        args.arity("join", 1, 1)?;
        return join(ctx, s, args.arg(0));
    }
    let _ = args.take_kw("keepends");
    let r = match name {
        "upper" | "lower" | "capitalize" | "title" | "swapcase" | "casefold" => {
            args.arity(name, 0, 0)?;
            Value::str(case_change(s, name))
        }
        "strip" | "lstrip" | "rstrip" => {
            args.arity(name, 0, 1)?;
            let chars = opt_str(&args, 0, name)?;
            let pred = |c: char| chars.map_or(c.is_whitespace(), |cs| cs.contains(c));
            Value::str(match name {
                "strip" => s.trim_matches(pred),
                "lstrip" => s.trim_start_matches(pred),
                _ => s.trim_end_matches(pred),
            })
        }
        "replace" => {
            args.arity("replace", 2, 3)?;
            let (old, new) = (str_arg(args.arg(0), name)?, str_arg(args.arg(1), name)?);
            let count = args.pos.get(2).and_then(Value::as_int).unwrap_or(-1);
            let est = s.len() + new.len().saturating_mul(s.len() + 1);
            if est > ctx.limits.max_size && !new.is_empty() {
                ctx.check_size(s.replace(old, "").len() + new.len() * s.matches(old).count())?;
            }
            Value::str(if count < 0 {
                s.replace(old, new)
            } else {
                s.replacen(old, new, count as usize)
            })
        }
        "find" | "rfind" | "index" | "rindex" | "count" => return search(s, name, &args),
        "isdigit" | "isalpha" | "isalnum" | "isspace" | "isupper" | "islower" | "isnumeric"
        | "isdecimal" => {
            args.arity(name, 0, 0)?;
            Value::Bool(classify(s, name))
        }
        "zfill" | "center" | "ljust" | "rjust" => return justify(ctx, s, name, &args),
        "partition" | "rpartition" => {
            args.arity(name, 1, 1)?;
            let sep = str_arg(args.arg(0), name)?;
            if sep.is_empty() {
                return Err(EvalError::value_err("empty separator"));
            }
            let found = if name == "partition" {
                s.split_once(sep)
            } else {
                s.rsplit_once(sep)
            };
            let parts = match (found, name) {
                (Some((a, b)), _) => [a, sep, b],
                (None, "partition") => [&**s, "", ""],
                (None, _) => ["", "", &**s],
            };
            Value::tuple(parts.iter().map(Value::str).collect())
        }
        "removeprefix" | "removesuffix" => {
            args.arity(name, 1, 1)?;
            let a = str_arg(args.arg(0), name)?;
            Value::str(if name == "removeprefix" {
                s.strip_prefix(a).unwrap_or(s)
            } else {
                s.strip_suffix(a).unwrap_or(s)
            })
        }
        "splitlines" => {
            args.arity(name, 0, 0)?;
            Value::list(s.lines().map(Value::str).collect())
        }
        other => {
            return Err(EvalError::new(
                ErrorKind::Attribute,
                format!("'str' object has no attribute '{other}'"),
            ));
        }
    };
    Ok(r)
}

fn case_change(s: &str, name: &str) -> String {
    match name {
        "upper" => s.to_uppercase(),
        "lower" | "casefold" => s.to_lowercase(),
        "swapcase" => s
            .chars()
            .flat_map(|c| {
                if c.is_uppercase() {
                    c.to_lowercase().collect::<Vec<_>>()
                } else {
                    c.to_uppercase().collect()
                }
            })
            .collect(),
        "capitalize" => {
            let mut cs = s.chars();
            match cs.next() {
                Some(f) => f
                    .to_uppercase()
                    .chain(cs.as_str().to_lowercase().chars())
                    .collect(),
                None => String::new(),
            }
        }
        _ => {
            let mut out = String::with_capacity(s.len());
            let mut prev_cased = false;
            for c in s.chars() {
                if prev_cased {
                    out.extend(c.to_lowercase());
                } else {
                    out.extend(c.to_uppercase());
                }
                prev_cased = c.is_alphabetic();
            }
            out
        }
    }
}

fn classify(s: &str, name: &str) -> bool {
    if s.is_empty() {
        return false;
    }
    match name {
        "isdigit" | "isdecimal" => s.chars().all(|c| c.is_ascii_digit() || c.is_numeric()),
        "isnumeric" => s.chars().all(char::is_numeric),
        "isalpha" => s.chars().all(char::is_alphabetic),
        "isalnum" => s.chars().all(char::is_alphanumeric),
        "isspace" => s.chars().all(char::is_whitespace),
        "isupper" => s.chars().any(char::is_uppercase) && !s.chars().any(char::is_lowercase),
        _ => s.chars().any(char::is_lowercase) && !s.chars().any(char::is_uppercase),
    }
}

fn split(s: &str, from_right: bool, mut args: CallArgs) -> EvalResult<Value> {
    let fname = if from_right { "rsplit" } else { "split" };
    let sep_kw = args.take_kw("sep");
    let max_kw = args.take_kw("maxsplit");
    args.arity(fname, 0, 2)?;
    let sep = match sep_kw.as_ref().or(args.pos.first()) {
        None | Some(Value::None) => None,
        Some(v) => Some(str_arg(v, fname)?.to_string()),
    };
    let maxsplit = max_kw
        .as_ref()
        .or(args.pos.get(1))
        .and_then(Value::as_int)
        .unwrap_or(-1);
    let limit = if maxsplit < 0 {
        usize::MAX
    } else {
        maxsplit as usize
    };
    let parts: Vec<String> = match &sep {
        Some(sep) if sep.is_empty() => return Err(EvalError::value_err("empty separator")),
        Some(sep) if from_right => {
            let mut v: Vec<String> = s
                .rsplitn(limit.saturating_add(1), sep.as_str())
                .map(String::from)
                .collect();
            v.reverse();
            v
        }
        Some(sep) => s
            .splitn(limit.saturating_add(1), sep.as_str())
            .map(String::from)
            .collect(),
        None => split_whitespace(s, limit, from_right),
    };
    Ok(Value::list(parts.into_iter().map(Value::str).collect()))
}

/// Python's `str.split()` with no separator.
fn split_whitespace(s: &str, limit: usize, from_right: bool) -> Vec<String> {
    if from_right {
        let rev: String = s.chars().rev().collect();
        let mut parts = split_whitespace(&rev, limit, false);
        parts.reverse();
        return parts
            .into_iter()
            .map(|p| p.chars().rev().collect())
            .collect();
    }
    let mut out = Vec::new();
    let mut rest = s.trim_start();
    while !rest.is_empty() {
        if out.len() == limit {
            out.push(rest.to_string());
            break;
        }
        let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        out.push(rest.get(..end).unwrap_or("").to_string());
        rest = rest.get(end..).unwrap_or("").trim_start();
    }
    out
}

fn affix(s: &str, prefix: bool, args: &CallArgs) -> EvalResult<Value> {
    let fname = if prefix { "startswith" } else { "endswith" };
    args.arity(fname, 1, 3)?;
    let chars: Vec<char> = s.chars().collect();
    let n = chars.len() as i64;
    let norm = |v: Option<&Value>, d: i64| {
        let x = v.and_then(Value::as_int).unwrap_or(d);
        (if x < 0 { x + n } else { x }).clamp(0, n) as usize
    };
    let (start, end) = (norm(args.pos.get(1), 0), norm(args.pos.get(2), n));
    let sub: String = chars
        .get(start..end.max(start))
        .map(|c| c.iter().collect())
        .unwrap_or_default();
    let test = |p: &str| {
        if prefix {
            sub.starts_with(p)
        } else {
            sub.ends_with(p)
        }
    };
    match args.arg(0) {
        Value::Str(p) => Ok(Value::Bool(test(p))),
        Value::Tuple(ps) => {
            for p in ps.iter() {
                if test(str_arg(p, fname)?) {
                    return Ok(Value::Bool(true));
                }
            }
            Ok(Value::Bool(false))
        }
        other => Err(EvalError::type_err(format!(
            "{fname} first arg must be str or a tuple of str, not {}",
            other.type_name()
        ))),
    }
}

fn join(ctx: &mut Ctx<'_>, sep: &str, it: &Value) -> EvalResult<Value> {
    let items = ctx.iterate(it)?;
    let mut parts = Vec::with_capacity(items.len());
    let mut total = 0usize;
    for (i, item) in items.iter().enumerate() {
        match item {
            Value::Str(p) => {
                total = total.saturating_add(p.len() + sep.len());
                parts.push(p.to_string());
            }
            other => {
                return Err(EvalError::type_err(format!(
                    "sequence item {i}: expected str instance, {} found",
                    other.type_name()
                )));
            }
        }
    }
    ctx.check_size(total)?;
    Ok(Value::str(parts.join(sep)))
}

fn search(s: &str, name: &str, args: &CallArgs) -> EvalResult<Value> {
    args.arity(name, 1, 3)?;
    let sub = str_arg(args.arg(0), name)?;
    let chars: Vec<(usize, char)> = s.char_indices().collect();
    let n = chars.len() as i64;
    let norm = |v: Option<&Value>, d: i64| {
        let x = v.and_then(Value::as_int).unwrap_or(d);
        (if x < 0 { x + n } else { x }).clamp(0, n) as usize
    };
    let (cs, ce) = (norm(args.pos.get(1), 0), norm(args.pos.get(2), n));
    let byte = |ci: usize| chars.get(ci).map_or(s.len(), |(b, _)| *b);
    let (bs, be) = (byte(cs), byte(ce.max(cs)));
    let hay = s.get(bs..be).unwrap_or("");
    if name == "count" {
        let c = if sub.is_empty() {
            hay.chars().count() + 1
        } else {
            hay.matches(sub).count()
        };
        return Ok(Value::Int(c as i64));
    }
    let found = if name.starts_with('r') {
        hay.rfind(sub)
    } else {
        hay.find(sub)
    };
    match found {
        Some(b) => Ok(Value::Int(char_pos(s, bs + b))),
        None if name.ends_with("find") => Ok(Value::Int(-1)),
        None => Err(EvalError::value_err("substring not found")),
    }
}

fn justify(ctx: &mut Ctx<'_>, s: &str, name: &str, args: &CallArgs) -> EvalResult<Value> {
    let max = if name == "zfill" { 1 } else { 2 };
    args.arity(name, 1, max)?;
    let width = args.arg(0).as_int().ok_or_else(|| {
        EvalError::type_err(format!(
            "'{}' object cannot be interpreted as an integer",
            args.arg(0).type_name()
        ))
    })?;
    let width = usize::try_from(width).unwrap_or(0);
    ctx.check_size(width)?;
    let fill = match args.pos.get(1) {
        None => ' ',
        Some(v) => {
            let f = str_arg(v, name)?;
            let mut cs = f.chars();
            match (cs.next(), cs.next()) {
                (Some(c), None) => c,
                _ => {
                    return Err(EvalError::type_err(
                        "The fill character must be exactly one character long",
                    ));
                }
            }
        }
    };
    let len = s.chars().count();
    let n = width.saturating_sub(len);
    let f = |k: usize| fill.to_string().repeat(k);
    Ok(Value::str(match name {
        "zfill" => {
            let (sign, rest) = match s.chars().next() {
                Some(c @ ('+' | '-')) => (c.to_string(), s.get(1..).unwrap_or("")),
                _ => (String::new(), s),
            };
            format!("{sign}{}{rest}", "0".repeat(n))
        }
        "ljust" => format!("{s}{}", f(n)),
        "rjust" => format!("{}{s}", f(n)),
        _ => {
            let left = n / 2 + (n & width & 1);
            format!("{}{s}{}", f(left), f(n - left))
        }
    }))
}

// ---------------------------------------------------------------------------
// str.format

fn str_format(ctx: &mut Ctx<'_>, fmt: &str, args: CallArgs) -> EvalResult<Value> {
    for v in args.pos.iter().chain(args.kw.iter().map(|(_, v)| v)) {
        super::value::check_expanded_size(v, ctx.limits.max_size)?;
    }
    let mut out = String::new();
    let mut auto = 0usize;
    let mut rest = fmt;
    while let Some(i) = rest.find(['{', '}']) {
        out.push_str(rest.get(..i).unwrap_or(""));
        let tail = rest.get(i..).unwrap_or("");
        if tail.starts_with("{{") || tail.starts_with("}}") {
            out.push_str(tail.get(..1).unwrap_or(""));
            rest = tail.get(2..).unwrap_or("");
            continue;
        }
        if tail.starts_with('}') {
            return Err(EvalError::value_err(
                "Single '}' encountered in format string",
            ));
        }
        let end = field_end(tail)
            .ok_or_else(|| EvalError::value_err("expected '}' before end of string"))?;
        let field = tail.get(1..end).unwrap_or("");
        out.push_str(&format_field(ctx, field, &args, &mut auto)?);
        ctx.check_size(out.len())?;
        rest = tail.get(end + 1..).unwrap_or("");
    }
    out.push_str(rest);
    Ok(Value::str(out))
}

/// Index of the `}` closing the field that starts at byte 0 (nested `{}` allowed).
fn field_end(s: &str) -> Option<usize> {
    let mut depth = 0usize;
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
    }
    None
}

fn format_field(
    ctx: &mut Ctx<'_>,
    field: &str,
    args: &CallArgs,
    auto: &mut usize,
) -> EvalResult<String> {
    let (head, spec) = match field.find(':') {
        Some(i) => (
            field.get(..i).unwrap_or(""),
            field.get(i + 1..).unwrap_or(""),
        ),
        None => (field, ""),
    };
    let (name, conv) = match head.find('!') {
        Some(i) => (head.get(..i).unwrap_or(""), head.get(i + 1..)),
        None => (head, None),
    };
    let split = name.find(['.', '[']).unwrap_or(name.len());
    let (first, accessors) = name.split_at(split);
    let mut v = if first.is_empty() {
        let v = args.pos.get(*auto).cloned();
        *auto += 1;
        v.ok_or_else(|| {
            EvalError::new(
                ErrorKind::Index,
                format!(
                    "Replacement index {} out of range for positional args tuple",
                    *auto - 1
                ),
            )
        })?
    } else if let Ok(i) = first.parse::<usize>() {
        args.pos.get(i).cloned().ok_or_else(|| {
            EvalError::new(
                ErrorKind::Index,
                format!("Replacement index {i} out of range for positional args tuple"),
            )
        })?
    } else {
        args.kw
            .iter()
            .find(|(k, _)| k == first)
            .map(|(_, v)| v.clone())
            .ok_or_else(|| super::value::key_error(&Value::str(first)))?
    };
    v = apply_accessors(ctx, v, accessors)?;
    let text_value = match conv {
        None => v,
        Some("r") => Value::str(py_repr(&v)),
        Some("s") => Value::str(py_str(&v)),
        Some(c) => {
            return Err(EvalError::value_err(format!(
                "Unknown conversion specifier {c}"
            )));
        }
    };
    let spec = if spec.contains('{') {
        match str_format(
            ctx,
            spec,
            CallArgs {
                pos: args.pos.clone(),
                kw: args.kw.clone(),
            },
        )? {
            Value::Str(s) => s.to_string(),
            other => py_str(&other),
        }
    } else {
        spec.to_string()
    };
    format_value(&text_value, &spec, ctx.limits.max_size)
}

fn apply_accessors(ctx: &mut Ctx<'_>, mut v: Value, mut acc: &str) -> EvalResult<Value> {
    while !acc.is_empty() {
        if let Some(r) = acc.strip_prefix('.') {
            let end = r.find(['.', '[']).unwrap_or(r.len());
            let attr = r.get(..end).unwrap_or("");
            if attr.starts_with("__") {
                return Err(EvalError::value_err("invalid attribute in format string"));
            }
            v = ctx.getattr(&v, attr)?;
            acc = r.get(end..).unwrap_or("");
        } else if let Some(r) = acc.strip_prefix('[') {
            let end = r
                .find(']')
                .ok_or_else(|| EvalError::value_err("Missing ']' in format string"))?;
            let key = r.get(..end).unwrap_or("");
            let k = key
                .parse::<i64>()
                .map(Value::Int)
                .unwrap_or_else(|_| Value::str(key));
            v = ctx.getitem(&v, &k)?;
            acc = r.get(end + 1..).unwrap_or("");
        } else {
            return Err(EvalError::value_err(
                "Only '.' or '[' may follow ']' in format field specifier",
            ));
        }
    }
    Ok(v)
}
