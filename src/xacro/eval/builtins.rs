//! The global symbols xacro exposes (`create_global_symbols`) and the
//! `$(eval …)` namespace of `substitution_args.py`.
//!
//! * Direct: `list dict map len str float int bool min max round`.
//! * Direct with a deprecation warning: `sorted range` (→ `python.`) and
//!   `load_yaml abs_filename dotify` (→ `xacro.`).
//! * `python.`: the direct ones plus `abs all any complex divmod enumerate
//!   filter frozenset hash isinstance issubclass ord repr reversed slice set
//!   sum tuple type vars zip sorted range`.
//! * All public `math` names, as `math.X` and directly.
//! * `xacro.`: `load_yaml abs_filename dotify arg message warning error
//!   print_location fatal tokenize`.

use std::rc::Rc;

use super::error::{ErrorKind, EvalError, EvalResult};
use super::format::{py_repr, py_str};
use super::host::MessageLevel;
use super::interp::{CallArgs, Ctx};
use super::literal::{int_literal_error, parse_py_float, parse_py_int};
use super::mathmod;
use super::ops::{self, float_to_int, py_cmp};
use super::pyset::{Other, PySet};
use super::value::{BuiltinRef, Dict, IterKind, Module, Value};

/// A builtin's implementation.
pub type BuiltinFn = fn(&mut Ctx<'_>, CallArgs) -> EvalResult<Value>;

/// A builtin function or type.
pub struct BuiltinDef {
    /// Its Python name.
    pub name: &'static str,
    /// Whether it is a class (`<class 'int'>`), usable with `isinstance`.
    pub is_type: bool,
    /// Implementation.
    pub func: BuiltinFn,
}

const fn def(name: &'static str, is_type: bool, func: BuiltinFn) -> BuiltinDef {
    BuiltinDef {
        name,
        is_type,
        func,
    }
}

/// The `python.` namespace (and the direct builtins).
pub static PYTHON: [BuiltinDef; 33] = [
    def("list", true, b_list),
    def("dict", true, b_dict),
    def("map", true, b_map),
    def("len", false, b_len),
    def("str", true, b_str),
    def("float", true, b_float),
    def("int", true, b_int),
    def("bool", true, b_bool),
    def("min", false, b_min),
    def("max", false, b_max),
    def("round", false, b_round),
    def("abs", false, b_abs),
    def("all", false, b_all),
    def("any", false, b_any),
    def("complex", true, b_complex),
    def("divmod", false, b_divmod),
    def("enumerate", true, b_enumerate),
    def("filter", true, b_filter),
    def("frozenset", true, b_frozenset),
    def("hash", false, b_hash),
    def("isinstance", false, b_isinstance),
    def("issubclass", false, b_issubclass),
    def("ord", false, b_ord),
    def("repr", false, b_repr),
    def("reversed", true, b_reversed),
    def("slice", true, b_slice),
    def("set", true, b_set),
    def("sum", false, b_sum),
    def("tuple", true, b_tuple),
    def("type", true, b_type),
    def("vars", false, b_vars),
    def("zip", true, b_zip),
    def("sorted", false, b_sorted),
];

/// `range` (separate so that `type(range(3))` can find it).
pub static RANGE: BuiltinDef = def("range", true, b_range);

/// The `xacro.` namespace.
pub static XACRO: [BuiltinDef; 10] = [
    def("load_yaml", false, x_load_yaml),
    def("abs_filename", false, x_abs_filename),
    def("dotify", true, x_dotify),
    def("arg", false, x_arg),
    def("message", false, x_message),
    def("warning", false, x_warning),
    def("error", false, x_error),
    def("print_location", false, x_print_location),
    def("fatal", false, x_fatal),
    def("tokenize", false, x_tokenize),
];

/// Functions of the `$(eval …)` namespace.
pub static SUBST_EVAL: [BuiltinDef; 5] = [
    def("env", false, s_env),
    def("optenv", false, s_optenv),
    def("find", false, s_find),
    def("arg", false, s_arg),
    def("dirname", false, s_dirname),
];

fn find_def(table: &'static [BuiltinDef], name: &str) -> Option<&'static BuiltinDef> {
    table.iter().find(|d| d.name == name)
}

fn plain(d: &'static BuiltinDef) -> Value {
    Value::Builtin(BuiltinRef {
        def: d,
        deprecated_ns: None,
    })
}

/// Whether `name` is one of xacro's global symbols (for the expander's
/// `redefining global symbol` warning).
pub fn is_global_symbol(name: &str) -> bool {
    xacro_global(name).is_some() || name == "True" || name == "False"
}

/// A `python.` member.
pub fn python_member(name: &str) -> Option<Value> {
    match name {
        "True" => Some(Value::Bool(true)),
        "False" => Some(Value::Bool(false)),
        "range" => Some(plain(&RANGE)),
        _ => find_def(&PYTHON, name).map(plain),
    }
}

/// A member of `math`, `python` or `xacro`.
pub fn module_member(m: Module, name: &str) -> Option<Value> {
    match m {
        Module::Math => mathmod::member(name),
        Module::Python => python_member(name),
        Module::Xacro => find_def(&XACRO, name).map(plain),
    }
}

/// Resolve a global name in `${…}` (after the scope).
pub fn xacro_global(name: &str) -> Option<Value> {
    const DIRECT: [&str; 11] = [
        "list", "dict", "map", "len", "str", "float", "int", "bool", "min", "max", "round",
    ];
    match name {
        "python" => return Some(Value::Module(Module::Python)),
        "math" => return Some(Value::Module(Module::Math)),
        "xacro" => return Some(Value::Module(Module::Xacro)),
        "sorted" | "range" => {
            let d = if name == "range" {
                &RANGE
            } else {
                find_def(&PYTHON, name)?
            };
            return Some(Value::Builtin(BuiltinRef {
                def: d,
                deprecated_ns: Some("python"),
            }));
        }
        "load_yaml" | "abs_filename" | "dotify" => {
            return Some(Value::Builtin(BuiltinRef {
                def: find_def(&XACRO, name)?,
                deprecated_ns: Some("xacro"),
            }));
        }
        _ => {}
    }
    if DIRECT.contains(&name) {
        return python_member(name);
    }
    mathmod::member(name)
}

/// Resolve a name in `$(eval …)` before the auto-typed args.
pub fn subst_eval_global(name: &str) -> Option<Value> {
    match name {
        "true" | "True" => Some(Value::Bool(true)),
        "false" | "False" => Some(Value::Bool(false)),
        _ => find_def(&SUBST_EVAL, name)
            .map(plain)
            .or_else(|| mathmod::member(name)),
    }
}

// ---------------------------------------------------------------------------
// Helpers.

fn int_arg(v: &Value) -> EvalResult<i64> {
    v.as_int().ok_or_else(|| {
        EvalError::type_err(format!(
            "'{}' object cannot be interpreted as an integer",
            v.type_name()
        ))
    })
}

fn str_arg<'v>(v: &'v Value, what: &str) -> EvalResult<&'v str> {
    match v {
        Value::Str(s) => Ok(s),
        other => Err(EvalError::type_err(format!(
            "{what} must be str, not {}",
            other.type_name()
        ))),
    }
}

fn iter_of(kind: IterKind, items: Vec<Value>) -> Value {
    Value::Iter(kind, Rc::new(items))
}

// ---------------------------------------------------------------------------
// Constructors and conversions.

fn b_list(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("list", 0, 1)?;
    if a.pos.is_empty() {
        return Ok(Value::list(Vec::new()));
    }
    Ok(Value::list(ctx.iterate(a.arg(0))?))
}

fn b_tuple(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("tuple", 0, 1)?;
    if a.pos.is_empty() {
        return Ok(Value::tuple(Vec::new()));
    }
    Ok(Value::tuple(ctx.iterate(a.arg(0))?))
}

fn b_dict(ctx: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let kw = std::mem::take(&mut a.kw);
    a.arity("dict", 0, 1)?;
    let mut d = Dict::new();
    if let Some(src) = a.pos.first() {
        dict_update(ctx, &mut d, src)?;
    }
    for (k, v) in kw {
        d.insert(Value::str(k), v)?;
    }
    Ok(Value::dict(d))
}

/// `dict.update`-style merge of a mapping or an iterable of pairs.
pub fn dict_update(ctx: &mut Ctx<'_>, d: &mut Dict, src: &Value) -> EvalResult<()> {
    if let Some(m) = src.as_dict() {
        for (k, v) in m.entries() {
            d.insert(k.clone(), v.clone())?;
        }
        return Ok(());
    }
    for (i, item) in ctx.iterate(src)?.into_iter().enumerate() {
        let pair = ctx.iterate(&item).map_err(|_| {
            EvalError::type_err(format!(
                "cannot convert dictionary update sequence element #{i} to a sequence"
            ))
        })?;
        match pair.as_slice() {
            [k, v] => d.insert(k.clone(), v.clone())?,
            _ => {
                return Err(EvalError::value_err(format!(
                    "dictionary update sequence element #{i} has length {}; 2 is required",
                    pair.len()
                )));
            }
        }
    }
    Ok(())
}

/// The operand of a set operation: a set, an exact dict, or the items of
/// any other iterable.
pub fn set_operand<'v>(ctx: &mut Ctx<'_>, v: &'v Value) -> EvalResult<Other<'v>> {
    Ok(match v {
        Value::Set(s) => Other::Set(s),
        Value::Dict(d) => Other::Dict(d),
        other => Other::Items(ctx.iterate(other)?),
    })
}

fn make_set(ctx: &mut Ctx<'_>, a: &CallArgs, frozen: bool) -> EvalResult<Value> {
    let name = if frozen { "frozenset" } else { "set" };
    a.arity(name, 0, 1)?;
    let Some(v) = a.pos.first() else {
        return Ok(Value::Set(Rc::new(PySet::new(frozen))));
    };
    if frozen && matches!(v, Value::Set(s) if s.is_frozen()) {
        return Ok(v.clone());
    }
    let other = set_operand(ctx, v)?;
    let s = PySet::from_other(&other, frozen)?;
    ctx.check_size(s.len())?;
    Ok(Value::Set(Rc::new(s)))
}

fn b_set(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    make_set(ctx, &a, false)
}

fn b_frozenset(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    make_set(ctx, &a, true)
}

fn b_hash(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("hash", 1, 1)?;
    super::hash::py_hash(a.arg(0)).map(Value::Int)
}

fn b_slice(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("slice", 1, 3)?;
    let p = |i: usize| a.pos.get(i).cloned().unwrap_or(Value::None);
    let parts = if a.pos.len() == 1 {
        [Value::None, p(0), Value::None]
    } else {
        [p(0), p(1), p(2)]
    };
    Ok(Value::Slice(Rc::new(parts)))
}

fn b_complex(_: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let real_kw = a.take_kw("real");
    let imag_kw = a.take_kw("imag");
    a.arity("complex", 0, 2)?;
    let r = a.pos.first().cloned().or(real_kw).unwrap_or(Value::Int(0));
    let i = a.pos.get(1).cloned().or(imag_kw);
    if let Value::Str(text) = &r {
        if i.is_some() {
            return Err(EvalError::type_err(
                "complex() can't take second arg if first is a string",
            ));
        }
        let (re, im) = super::complex::parse(text)?;
        return Ok(Value::Complex(re, im));
    }
    if matches!(i, Some(Value::Str(_))) {
        return Err(EvalError::type_err(
            "complex() second arg can't be a string",
        ));
    }
    let (mut cr, cr_is_complex) = complex_part(&r, "first")?;
    let (mut ci, ci_is_complex) = match &i {
        None => ((cr.1, 0.0), false),
        Some(v) => complex_part(v, "second")?,
    };
    if ci_is_complex {
        cr.0 -= ci.1;
    }
    if cr_is_complex && i.is_some() {
        ci.0 += cr.1;
    }
    Ok(Value::Complex(cr.0, ci.0))
}

/// A `complex()` argument as a complex number, and whether it was one.
fn complex_part(v: &Value, which: &str) -> EvalResult<((f64, f64), bool)> {
    match v {
        Value::Complex(re, im) => Ok(((*re, *im), true)),
        other => other.as_f64().map(|f| ((f, 0.0), false)).ok_or_else(|| {
            let what = if which == "first" {
                "first argument must be a string or a number"
            } else {
                "second argument must be a number"
            };
            EvalError::type_err(format!("complex() {what}, not '{}'", other.type_name()))
        }),
    }
}

/// `vars(obj)`: xacro's namespaces are `Table` objects whose `__dict__` is
/// the same empty-table state; YAML wrappers and lambdas have an empty
/// `__dict__`; the builtin values have none.
fn b_vars(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("vars", 0, 1)?;
    let Some(v) = a.pos.first() else {
        return Err(EvalError::unsupported(
            "vars() without an argument (xacro's internal symbol table) is not supported by capstan",
        ));
    };
    match v {
        Value::Module(_) => {
            let mut d = Dict::new();
            d.insert(Value::str("parent"), Value::dict(Dict::new()))?;
            d.insert(Value::str("root"), Value::dict(Dict::new()))?;
            d.insert(Value::str("depth"), Value::Int(0))?;
            d.insert(
                Value::str("unevaluated"),
                Value::Set(Rc::new(PySet::new(false))),
            )?;
            d.insert(Value::str("recursive"), Value::list(Vec::new()))?;
            Ok(Value::dict(d))
        }
        Value::YamlDict(_) | Value::YamlList(_) | Value::Lambda(_) => Ok(Value::dict(Dict::new())),
        Value::Builtin(b) if b.def.is_type => Err(EvalError::unsupported(
            "vars() of a class (its mappingproxy) is not supported by capstan",
        )),
        Value::Object(o) => Err(EvalError::unsupported(format!(
            "vars() of a '{}' object is not supported by capstan",
            o.type_name()
        ))),
        _ => Err(EvalError::type_err(
            "vars() argument must have __dict__ attribute",
        )),
    }
}

fn b_str(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("str", 0, 1)?;
    Ok(match a.pos.first() {
        None => Value::str(""),
        Some(v) => {
            super::value::check_expanded_size(v, ctx.limits.max_size)?;
            Value::str(py_str(v))
        }
    })
}

fn b_repr(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("repr", 1, 1)?;
    super::value::check_expanded_size(a.arg(0), ctx.limits.max_size)?;
    Ok(Value::str(py_repr(a.arg(0))))
}

fn b_bool(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("bool", 0, 1)?;
    Ok(Value::Bool(a.pos.first().is_some_and(Value::truthy)))
}

fn b_float(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("float", 0, 1)?;
    match a.pos.first() {
        None => Ok(Value::Float(0.0)),
        Some(Value::Str(s)) => parse_py_float(s).map(Value::Float).ok_or_else(|| {
            EvalError::value_err(format!(
                "could not convert string to float: {}",
                super::format::str_repr(s)
            ))
        }),
        Some(v) => v.as_f64().map(Value::Float).ok_or_else(|| {
            EvalError::type_err(format!(
                "float() argument must be a string or a real number, not '{}'",
                v.type_name()
            ))
        }),
    }
}

fn b_int(_: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let base_kw = a.take_kw("base");
    a.arity("int", 0, 2)?;
    let base = match base_kw.as_ref().or(a.pos.get(1)) {
        None => None,
        Some(b) => Some(int_arg(b)?),
    };
    let Some(v) = a.pos.first() else {
        return Ok(Value::Int(0));
    };
    if let Some(b) = base {
        let Value::Str(s) = v else {
            return Err(EvalError::type_err(
                "int() can't convert non-string with explicit base",
            ));
        };
        if b != 0 && !(2..=36).contains(&b) {
            return Err(EvalError::value_err(
                "int() base must be >= 2 and <= 36, or 0",
            ));
        }
        let b = b as u32;
        return parse_py_int(s, b)?
            .map(Value::Int)
            .ok_or_else(|| int_literal_error(s, b));
    }
    match v {
        Value::Str(s) => parse_py_int(s, 10)?
            .map(Value::Int)
            .ok_or_else(|| int_literal_error(s, 10)),
        Value::Float(f) => float_to_int(*f).map(Value::Int),
        other => other.as_int().map(Value::Int).ok_or_else(|| {
            EvalError::type_err(format!(
                "int() argument must be a string, a bytes-like object or a real number, not '{}'",
                other.type_name()
            ))
        }),
    }
}

fn b_range(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("range", 1, 3)?;
    let n: Vec<i64> = a.pos.iter().map(int_arg).collect::<EvalResult<_>>()?;
    let _ = ctx;
    let (start, stop, step) = match n.as_slice() {
        [stop] => (0, *stop, 1),
        [start, stop] => (*start, *stop, 1),
        [start, stop, step] => (*start, *stop, *step),
        _ => (0, 0, 1),
    };
    if step == 0 {
        return Err(EvalError::value_err("range() arg 3 must not be zero"));
    }
    Ok(Value::Range(start, stop, step))
}

fn b_len(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("len", 1, 1)?;
    ops::length(a.arg(0)).map(Value::Int)
}

// ---------------------------------------------------------------------------
// Numbers.

fn b_abs(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("abs", 1, 1)?;
    match a.arg(0) {
        Value::Float(f) => Ok(Value::Float(f.abs())),
        Value::Complex(re, im) => super::complex::abs((*re, *im)).map(Value::Float),
        v => match v.as_int() {
            Some(i) => i
                .checked_abs()
                .map(Value::Int)
                .ok_or_else(EvalError::int_overflow),
            None => Err(EvalError::type_err(format!(
                "bad operand type for abs(): '{}'",
                v.type_name()
            ))),
        },
    }
}

fn b_divmod(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("divmod", 2, 2)?;
    let (x, y) = (a.arg(0), a.arg(1));
    let q = ops::binary(super::ast::BinOp::FloorDiv, x, y, usize::MAX)?;
    let r = ops::binary(super::ast::BinOp::Mod, x, y, usize::MAX)?;
    Ok(Value::tuple(vec![q, r]))
}

fn b_round(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    let mut a = a;
    let nd_kw = a.take_kw("ndigits");
    a.arity("round", 1, 2)?;
    let nd = match nd_kw.as_ref().or(a.pos.get(1)) {
        None | Some(Value::None) => None,
        Some(v) => Some(int_arg(v)?),
    };
    mathmod::round(a.arg(0), nd)
}

fn b_sum(ctx: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let start_kw = a.take_kw("start");
    a.arity("sum", 1, 2)?;
    let mut acc = start_kw
        .or_else(|| a.pos.get(1).cloned())
        .unwrap_or(Value::Int(0));
    if matches!(acc, Value::Str(_)) {
        return Err(EvalError::type_err(
            "sum() can't sum strings [use ''.join(seq) instead]",
        ));
    }
    let max = ctx.limits.max_size;
    for item in ctx.iterate(a.arg(0))? {
        acc = ops::binary(super::ast::BinOp::Add, &acc, &item, max)?;
    }
    Ok(acc)
}

fn minmax(ctx: &mut Ctx<'_>, mut a: CallArgs, want_max: bool) -> EvalResult<Value> {
    let name = if want_max { "max" } else { "min" };
    let key = a.take_kw("key").filter(|k| !matches!(k, Value::None));
    let default = a.take_kw("default");
    a.no_kw(name)?;
    let items = match a.pos.len() {
        0 => {
            return Err(EvalError::type_err(format!(
                "{name} expected at least 1 argument, got 0"
            )));
        }
        1 => ctx.iterate(a.arg(0))?,
        _ => {
            if default.is_some() {
                return Err(EvalError::type_err(format!(
                    "Cannot specify a default for {name}() with multiple positional arguments"
                )));
            }
            a.pos
        }
    };
    let mut best: Option<(Value, Value)> = None;
    for item in items {
        let k = match &key {
            Some(f) => ctx.call(f, CallArgs::positional(vec![item.clone()]))?,
            None => item.clone(),
        };
        let better = match &best {
            None => true,
            Some((bk, _)) => {
                let op = if want_max {
                    super::ast::CmpOp::Gt
                } else {
                    super::ast::CmpOp::Lt
                };
                ops::compare(op, &k, bk)?
            }
        };
        if better {
            best = Some((k, item));
        }
    }
    match (best, default) {
        (Some((_, v)), _) => Ok(v),
        (None, Some(d)) => Ok(d),
        (None, None) => Err(EvalError::value_err(format!(
            "{name}() arg is an empty sequence"
        ))),
    }
}

fn b_min(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    minmax(ctx, a, false)
}

fn b_max(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    minmax(ctx, a, true)
}

fn b_ord(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("ord", 1, 1)?;
    let s = str_arg(a.arg(0), "ord() argument")?;
    let mut cs = s.chars();
    match (cs.next(), cs.next()) {
        (Some(c), None) => Ok(Value::Int(i64::from(u32::from(c)))),
        _ => Err(EvalError::type_err(format!(
            "ord() expected a character, but string of length {} found",
            s.chars().count()
        ))),
    }
}

// ---------------------------------------------------------------------------
// Iteration.

fn b_all(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("all", 1, 1)?;
    Ok(Value::Bool(
        ctx.iterate(a.arg(0))?.iter().all(Value::truthy),
    ))
}

fn b_any(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("any", 1, 1)?;
    Ok(Value::Bool(
        ctx.iterate(a.arg(0))?.iter().any(Value::truthy),
    ))
}

fn b_map(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.no_kw("map")?;
    if a.pos.len() < 2 {
        return Err(EvalError::type_err(
            "map() must have at least two arguments.",
        ));
    }
    let f = a.arg(0).clone();
    let lists: Vec<Vec<Value>> = a
        .pos
        .iter()
        .skip(1)
        .map(|v| ctx.iterate(v))
        .collect::<EvalResult<_>>()?;
    let n = lists.iter().map(Vec::len).min().unwrap_or(0);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let args: Vec<Value> = lists.iter().filter_map(|l| l.get(i).cloned()).collect();
        out.push(ctx.call(&f, CallArgs::positional(args))?);
    }
    Ok(iter_of(IterKind::Map, out))
}

fn b_filter(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("filter", 2, 2)?;
    let f = a.arg(0).clone();
    let mut out = Vec::new();
    for item in ctx.iterate(a.arg(1))? {
        let keep = match &f {
            Value::None => item.truthy(),
            f => ctx
                .call(f, CallArgs::positional(vec![item.clone()]))?
                .truthy(),
        };
        if keep {
            out.push(item);
        }
    }
    Ok(iter_of(IterKind::Filter, out))
}

fn b_zip(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.no_kw("zip")?;
    let lists: Vec<Vec<Value>> = a
        .pos
        .iter()
        .map(|v| ctx.iterate(v))
        .collect::<EvalResult<_>>()?;
    let n = if lists.is_empty() {
        0
    } else {
        lists.iter().map(Vec::len).min().unwrap_or(0)
    };
    let out = (0..n)
        .map(|i| Value::tuple(lists.iter().filter_map(|l| l.get(i).cloned()).collect()))
        .collect();
    Ok(iter_of(IterKind::Zip, out))
}

fn b_enumerate(ctx: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let start_kw = a.take_kw("start");
    a.arity("enumerate", 1, 2)?;
    let start = int_arg(start_kw.as_ref().or(a.pos.get(1)).unwrap_or(&Value::Int(0)))?;
    let items = ctx.iterate(a.arg(0))?;
    let mut out = Vec::with_capacity(items.len());
    for (i, v) in items.into_iter().enumerate() {
        let idx = start
            .checked_add(i as i64)
            .ok_or_else(EvalError::int_overflow)?;
        out.push(Value::tuple(vec![Value::Int(idx), v]));
    }
    Ok(iter_of(IterKind::Enumerate, out))
}

fn b_reversed(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("reversed", 1, 1)?;
    if matches!(
        a.arg(0),
        Value::Dict(_) | Value::YamlDict(_) | Value::Iter(..)
    ) {
        return Err(EvalError::type_err(format!(
            "'{}' object is not reversible",
            a.arg(0).type_name()
        )));
    }
    let mut items = ctx.iterate(a.arg(0))?;
    items.reverse();
    Ok(iter_of(IterKind::Reversed, items))
}

fn b_sorted(ctx: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let key = a.take_kw("key").filter(|k| !matches!(k, Value::None));
    let reverse = a.take_kw("reverse").is_some_and(|r| r.truthy());
    a.arity("sorted", 1, 1)?;
    let items = ctx.iterate(a.arg(0))?;
    let keys: Vec<Value> = match &key {
        Some(f) => items
            .iter()
            .map(|v| ctx.call(f, CallArgs::positional(vec![v.clone()])))
            .collect::<EvalResult<_>>()?,
        None => items.clone(),
    };
    sort_by_keys(items, &keys, reverse).map(Value::list)
}

/// Stable sort of `items` by `keys` using Python `<`.
pub fn sort_by_keys(items: Vec<Value>, keys: &[Value], reverse: bool) -> EvalResult<Vec<Value>> {
    let mut idx: Vec<usize> = (0..items.len()).collect();
    let mut err: Option<EvalError> = None;
    idx.sort_by(|&i, &j| {
        let (Some(x), Some(y)) = (keys.get(i), keys.get(j)) else {
            return std::cmp::Ordering::Equal;
        };
        let (x, y) = if reverse { (y, x) } else { (x, y) };
        match py_cmp(x, y) {
            Ok(Some(o)) => o,
            Ok(None) => std::cmp::Ordering::Equal,
            Err(()) => {
                if err.is_none() {
                    err = Some(EvalError::type_err(format!(
                        "'<' not supported between instances of '{}' and '{}'",
                        y.type_name(),
                        x.type_name()
                    )));
                }
                std::cmp::Ordering::Equal
            }
        }
    });
    if let Some(e) = err {
        return Err(e);
    }
    Ok(idx
        .into_iter()
        .filter_map(|i| items.get(i).cloned())
        .collect())
}

// ---------------------------------------------------------------------------
// Types.

fn type_def_of(v: &Value) -> Option<&'static BuiltinDef> {
    let name = match v {
        Value::Bool(_) => "bool",
        Value::Int(_) => "int",
        Value::Float(_) => "float",
        Value::Str(_) => "str",
        Value::List(_) => "list",
        Value::Tuple(_) => "tuple",
        Value::Dict(_) => "dict",
        Value::Complex(..) => "complex",
        Value::Set(s) if s.is_frozen() => "frozenset",
        Value::Set(_) => "set",
        Value::Slice(_) => "slice",
        Value::Range(..) => return Some(&RANGE),
        Value::Iter(IterKind::Map, _) => "map",
        Value::Iter(IterKind::Filter, _) => "filter",
        Value::Iter(IterKind::Zip, _) => "zip",
        Value::Iter(IterKind::Enumerate, _) => "enumerate",
        Value::Builtin(b) if b.def.is_type => "type",
        _ => return None,
    };
    find_def(&PYTHON, name)
}

fn b_type(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("type", 1, 1)?;
    type_def_of(a.arg(0)).map(plain).ok_or_else(|| {
        EvalError::unsupported(format!(
            "type() of a '{}' value is not supported",
            a.arg(0).type_name()
        ))
    })
}

fn is_instance_of(v: &Value, cls: &BuiltinDef) -> bool {
    match (cls.name, v) {
        ("int", Value::Int(_) | Value::Bool(_)) => true,
        ("bool", Value::Bool(_)) => true,
        ("float", Value::Float(_)) => true,
        ("str", Value::Str(_)) => true,
        ("list", Value::List(_) | Value::YamlList(_)) => true,
        ("tuple", Value::Tuple(_)) => true,
        ("dict", Value::Dict(_) | Value::YamlDict(_)) => true,
        ("dotify", Value::YamlDict(_)) => true,
        ("range", Value::Range(..)) => true,
        ("type", Value::Builtin(b)) => b.def.is_type,
        _ => type_def_of(v).is_some_and(|d| std::ptr::eq(d, cls)),
    }
}

fn class_list(v: &Value, fname: &str) -> EvalResult<Vec<&'static BuiltinDef>> {
    match v {
        Value::Builtin(b) if b.def.is_type => Ok(vec![b.def]),
        Value::Tuple(items) => items.iter().try_fold(Vec::new(), |mut acc, it| {
            acc.extend(class_list(it, fname)?);
            Ok(acc)
        }),
        _ => Err(EvalError::type_err(format!(
            "{fname}() arg 2 must be a type, a tuple of types, or a union"
        ))),
    }
}

fn b_isinstance(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("isinstance", 2, 2)?;
    let classes = class_list(a.arg(1), "isinstance")?;
    Ok(Value::Bool(
        classes.iter().any(|c| is_instance_of(a.arg(0), c)),
    ))
}

fn b_issubclass(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("issubclass", 2, 2)?;
    let Value::Builtin(sub) = a.arg(0) else {
        return Err(EvalError::type_err("issubclass() arg 1 must be a class"));
    };
    let classes = class_list(a.arg(1), "issubclass")?;
    Ok(Value::Bool(classes.iter().any(|c| {
        std::ptr::eq(*c, sub.def) || (c.name == "int" && sub.def.name == "bool")
    })))
}

// ---------------------------------------------------------------------------
// xacro.*

fn x_load_yaml(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("load_yaml", 1, 1)?;
    let path = py_str(a.arg(0));
    let text = ctx.scope.load_file(&path)?;
    super::yaml::load_yaml_str(&text).map_err(|e| e.with_context(format!("in YAML file: {path}")))
}

fn x_abs_filename(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("abs_filename", 1, 1)?;
    let p = str_arg(a.arg(0), "abs_filename() argument")?;
    ctx.scope.abs_filename(p).map(Value::str)
}

fn x_dotify(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("dotify", 0, 1)?;
    let mut d = Dict::new();
    if let Some(src) = a.pos.first() {
        dict_update(ctx, &mut d, src)?;
    }
    Ok(Value::YamlDict(Rc::new(d)))
}

fn x_arg(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("arg", 1, 1)?;
    let name = py_str(a.arg(0));
    ctx.subst
        .arg(&name)
        .map(Value::str)
        .ok_or_else(|| super::value::key_error(a.arg(0)))
}

fn message_text(a: &CallArgs) -> String {
    a.pos.iter().map(py_str).collect::<Vec<_>>().join(" ")
}

fn emit(ctx: &mut Ctx<'_>, mut a: CallArgs, level: MessageLevel) -> EvalResult<Value> {
    let default_loc = matches!(level, MessageLevel::Warning | MessageLevel::Error);
    let loc = a
        .take_kw("print_location")
        .map_or(default_loc, |v| v.truthy());
    let _ = a.take_kw("file");
    let _ = a.take_kw("color");
    let _ = a.take_kw("alt_text");
    a.no_kw("message")?;
    ctx.scope.message(level, &message_text(&a), loc);
    Ok(Value::str(""))
}

fn x_message(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    emit(ctx, a, MessageLevel::Message)
}

fn x_warning(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    emit(ctx, a, MessageLevel::Warning)
}

fn x_error(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    emit(ctx, a, MessageLevel::Error)
}

fn x_print_location(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    emit(ctx, a, MessageLevel::Location)
}

fn x_fatal(_: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.no_kw("fatal")?;
    Err(EvalError::new(ErrorKind::Xacro, message_text(&a)))
}

fn x_tokenize(_: &mut Ctx<'_>, mut a: CallArgs) -> EvalResult<Value> {
    let sep_kw = a.take_kw("sep");
    let skip_kw = a.take_kw("skip_empty");
    a.arity("tokenize", 1, 3)?;
    let s = str_arg(a.arg(0), "tokenize() argument")?;
    let sep = match sep_kw.as_ref().or(a.pos.get(1)) {
        Some(v) => str_arg(v, "sep")?.to_string(),
        None => ",; ".to_string(),
    };
    let skip = skip_kw.as_ref().or(a.pos.get(2)).is_none_or(Value::truthy);
    let parts = s
        .split(|c: char| sep.contains(c))
        .filter(|p| !skip || !p.is_empty())
        .map(Value::str)
        .collect();
    Ok(Value::list(parts))
}

// ---------------------------------------------------------------------------
// $(eval …) functions.

fn s_env(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("env", 1, 1)?;
    let name = py_str(a.arg(0));
    ctx.subst.env(&name).map(Value::str).ok_or_else(|| {
        EvalError::new(
            ErrorKind::Subst,
            format!("environment variable '{name}' is not set"),
        )
    })
}

fn s_optenv(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("optenv", 1, 2)?;
    let name = py_str(a.arg(0));
    Ok(match ctx.subst.env(&name) {
        Some(v) => Value::str(v),
        None => a.pos.get(1).cloned().unwrap_or_else(|| Value::str("")),
    })
}

fn s_find(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("find", 1, 1)?;
    ctx.subst.find(&py_str(a.arg(0))).map(Value::str)
}

fn s_arg(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("arg", 1, 1)?;
    let name = py_str(a.arg(0));
    ctx.subst
        .arg(&name)
        .map(|v| super::literal::convert_auto(&v))
        .ok_or_else(|| {
            EvalError::new(
                ErrorKind::Subst,
                format!("Undefined substitution argument {name}"),
            )
        })
}

fn s_dirname(ctx: &mut Ctx<'_>, a: CallArgs) -> EvalResult<Value> {
    a.arity("dirname", 0, 0)?;
    ctx.subst.dirname().map(Value::str).ok_or_else(|| {
        EvalError::new(
            ErrorKind::Subst,
            "Cannot substitute $(dirname),no file/directory information available.",
        )
    })
}
