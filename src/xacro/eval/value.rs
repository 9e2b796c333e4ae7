//! Runtime values with Python semantics.
//!
//! Integers are `i64`; an operation whose exact result does not fit fails
//! with an `OverflowError` (Python would switch to a big integer). Containers
//! are immutable and reference-counted: the mutating list/dict methods are
//! not provided.

use std::fmt;
use std::rc::Rc;

use super::ast::LambdaDef;
use super::error::{ErrorKind, EvalError, EvalResult};

/// A host-provided object with attribute access, e.g. an include namespace
/// (`ns.prop`) implemented by the expander.
pub trait PyObject {
    /// The Python type name used in error messages (e.g. `NameSpace`).
    fn type_name(&self) -> &str;
    /// `obj.name`; `Ok(None)` makes the evaluator raise the usual error.
    fn getattr(&self, name: &str) -> EvalResult<Option<Value>>;
    /// `obj[key]`; `Ok(None)` raises `KeyError`.
    fn getitem(&self, key: &Value) -> EvalResult<Option<Value>> {
        let _ = key;
        Err(EvalError::type_err(format!(
            "'{}' object is not subscriptable",
            self.type_name()
        )))
    }
    /// `key in obj`.
    fn contains(&self, key: &Value) -> EvalResult<bool> {
        Ok(self.getitem(key)?.is_some())
    }
    /// `str(obj)`.
    fn py_str(&self) -> String {
        format!("<{} object>", self.type_name())
    }
}

/// An insertion-ordered dictionary.
#[derive(Clone, Default, PartialEq)]
pub struct Dict {
    entries: Vec<(Value, Value)>,
}

impl Dict {
    /// An empty dict.
    pub fn new() -> Self {
        Dict::default()
    }

    /// Entries in insertion order.
    pub fn entries(&self) -> &[(Value, Value)] {
        &self.entries
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether the dict is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Look a key up (Python equality: `1`, `1.0` and `True` are one key).
    pub fn get(&self, key: &Value) -> Option<&Value> {
        self.entries
            .iter()
            .find(|(k, _)| k.py_eq(key))
            .map(|(_, v)| v)
    }

    /// Look a string key up.
    pub fn get_str(&self, key: &str) -> Option<&Value> {
        self.entries
            .iter()
            .find(|(k, _)| matches!(k, Value::Str(s) if &**s == key))
            .map(|(_, v)| v)
    }

    /// Insert or replace (a replaced key keeps its position, as in Python).
    pub fn insert(&mut self, key: Value, value: Value) -> EvalResult<()> {
        key.check_hashable()?;
        if let Some(slot) = self.entries.iter_mut().find(|(k, _)| k.py_eq(&key)) {
            slot.1 = value;
        } else {
            self.entries.push((key, value));
        }
        Ok(())
    }

    /// Keys in order.
    pub fn keys(&self) -> impl Iterator<Item = &Value> {
        self.entries.iter().map(|(k, _)| k)
    }
}

/// The kinds of lazily-printed iterator/view objects (materialized eagerly).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IterKind {
    /// `map(...)`
    Map,
    /// `filter(...)`
    Filter,
    /// `zip(...)`
    Zip,
    /// `enumerate(...)`
    Enumerate,
    /// `reversed(...)`
    Reversed,
    /// A generator expression.
    Generator,
    /// `d.keys()`
    DictKeys,
    /// `d.values()`
    DictValues,
    /// `d.items()`
    DictItems,
}

impl IterKind {
    /// Python type name.
    pub fn type_name(self) -> &'static str {
        match self {
            IterKind::Map => "map",
            IterKind::Filter => "filter",
            IterKind::Zip => "zip",
            IterKind::Enumerate => "enumerate",
            IterKind::Reversed => "list_reverseiterator",
            IterKind::Generator => "generator",
            IterKind::DictKeys => "dict_keys",
            IterKind::DictValues => "dict_values",
            IterKind::DictItems => "dict_items",
        }
    }
}

/// The namespaces xacro exposes as objects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Module {
    /// `math.*`
    Math,
    /// `python.*`
    Python,
    /// `xacro.*`
    Xacro,
}

impl Module {
    /// The namespace name.
    pub fn name(self) -> &'static str {
        match self {
            Module::Math => "math",
            Module::Python => "python",
            Module::Xacro => "xacro",
        }
    }
}

/// A reference to a builtin function or type.
#[derive(Clone, Copy)]
pub struct BuiltinRef {
    /// The builtin.
    pub def: &'static super::builtins::BuiltinDef,
    /// Set when reached through a deprecated direct name: the namespace to
    /// recommend (`Using sorted() directly is deprecated. Use python.sorted() instead.`).
    pub deprecated_ns: Option<&'static str>,
}

/// A method bound to its receiver (`'a,b'.split`).
#[derive(Clone)]
pub struct BoundMethod {
    /// The receiver.
    pub recv: Value,
    /// Method name.
    pub name: String,
}

/// A lambda with its captured local variables.
pub struct Closure {
    /// The definition.
    pub def: Rc<LambdaDef>,
    /// Evaluated defaults.
    pub defaults: Vec<Value>,
    /// Captured local frame.
    pub env: super::interp::Env,
}

/// A Python value.
#[derive(Clone)]
pub enum Value {
    /// `None`
    None,
    /// `True` / `False`
    Bool(bool),
    /// `int` (64-bit).
    Int(i64),
    /// `float`
    Float(f64),
    /// `complex` (real, imaginary).
    Complex(f64, f64),
    /// `str`
    Str(Rc<str>),
    /// `list`
    List(Rc<Vec<Value>>),
    /// `tuple`
    Tuple(Rc<Vec<Value>>),
    /// `dict`
    Dict(Rc<Dict>),
    /// `set` or `frozenset`.
    Set(Rc<super::pyset::PySet>),
    /// `slice(start, stop, step)`.
    Slice(Rc<[Value; 3]>),
    /// xacro's `YamlListWrapper`: items are wrapped on access.
    YamlList(Rc<Vec<Value>>),
    /// xacro's `YamlDictWrapper`: `d.key` access, missing keys raise `AttributeError`.
    YamlDict(Rc<Dict>),
    /// `range(start, stop, step)`
    Range(i64, i64, i64),
    /// An iterator or dict view, materialized.
    Iter(IterKind, Rc<Vec<Value>>),
    /// A builtin function or type.
    Builtin(BuiltinRef),
    /// A namespace object (`math`, `python`, `xacro`).
    Module(Module),
    /// A bound method.
    Method(Rc<BoundMethod>),
    /// A lambda.
    Lambda(Rc<Closure>),
    /// A host object.
    Object(Rc<dyn PyObject>),
}

impl fmt::Debug for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&super::format::py_repr(self))
    }
}

impl PartialEq for Value {
    fn eq(&self, other: &Self) -> bool {
        self.py_eq(other)
    }
}

impl Value {
    /// A `str` value.
    pub fn str(s: impl AsRef<str>) -> Value {
        Value::Str(Rc::from(s.as_ref()))
    }

    /// A `list` value.
    pub fn list(v: Vec<Value>) -> Value {
        Value::List(Rc::new(v))
    }

    /// A `tuple` value.
    pub fn tuple(v: Vec<Value>) -> Value {
        Value::Tuple(Rc::new(v))
    }

    /// A `dict` value.
    pub fn dict(d: Dict) -> Value {
        Value::Dict(Rc::new(d))
    }

    /// Wrap like `YamlListWrapper.wrap`: dicts become dotted, lists wrapped.
    pub fn yaml_wrap(self) -> Value {
        match self {
            Value::Dict(d) => Value::YamlDict(d),
            Value::List(l) => Value::YamlList(l),
            other => other,
        }
    }

    /// The Python type name.
    pub fn type_name(&self) -> &str {
        match self {
            Value::None => "NoneType",
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Complex(..) => "complex",
            Value::Set(s) => s.type_name(),
            Value::Slice(_) => "slice",
            Value::Str(_) => "str",
            Value::List(_) => "list",
            Value::Tuple(_) => "tuple",
            Value::Dict(_) => "dict",
            Value::YamlList(_) => "YamlListWrapper",
            Value::YamlDict(_) => "YamlDictWrapper",
            Value::Range(..) => "range",
            Value::Iter(k, _) => k.type_name(),
            Value::Builtin(b) if b.def.is_type => "type",
            Value::Builtin(_) => "builtin_function_or_method",
            Value::Module(_) => "NameSpace",
            Value::Method(_) => "builtin_function_or_method",
            Value::Lambda(_) => "function",
            Value::Object(o) => o.type_name(),
        }
    }

    /// Python truthiness.
    pub fn truthy(&self) -> bool {
        match self {
            Value::None => false,
            Value::Bool(b) => *b,
            Value::Int(i) => *i != 0,
            Value::Float(f) => *f != 0.0,
            Value::Complex(re, im) => *re != 0.0 || *im != 0.0,
            Value::Set(s) => !s.is_empty(),
            Value::Str(s) => !s.is_empty(),
            Value::List(v) | Value::Tuple(v) | Value::YamlList(v) => !v.is_empty(),
            Value::Dict(d) | Value::YamlDict(d) => !d.is_empty(),
            Value::Range(a, b, s) => range_len(*a, *b, *s) > 0,
            _ => true,
        }
    }

    /// The sequence items of a list-like value (list, tuple, yaml list).
    pub fn as_seq(&self) -> Option<&[Value]> {
        match self {
            Value::List(v) | Value::Tuple(v) | Value::YamlList(v) => Some(v),
            _ => None,
        }
    }

    /// The dict of a dict-like value.
    pub fn as_dict(&self) -> Option<&Dict> {
        match self {
            Value::Dict(d) | Value::YamlDict(d) => Some(d),
            _ => None,
        }
    }

    /// Numeric view: ints and bools as `i64`.
    pub fn as_int(&self) -> Option<i64> {
        match self {
            Value::Int(i) => Some(*i),
            Value::Bool(b) => Some(i64::from(*b)),
            _ => None,
        }
    }

    /// Numeric view as `f64` (ints, bools, floats).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Float(f) => Some(*f),
            other => other.as_int().map(|i| i as f64),
        }
    }

    /// Whether this is an int, bool or float.
    pub fn is_number(&self) -> bool {
        matches!(self, Value::Int(_) | Value::Bool(_) | Value::Float(_))
    }

    /// `TypeError` unless the value can be a dict key.
    pub fn check_hashable(&self) -> EvalResult<()> {
        match self {
            Value::List(_)
            | Value::Dict(_)
            | Value::YamlList(_)
            | Value::YamlDict(_)
            | Value::Slice(_)
            | Value::Iter(..) => Err(EvalError::type_err(format!(
                "unhashable type: '{}'",
                self.type_name()
            ))),
            Value::Tuple(items) => items.iter().try_for_each(Value::check_hashable),
            Value::Set(s) if !s.is_frozen() => Err(EvalError::type_err("unhashable type: 'set'")),
            _ => Ok(()),
        }
    }

    /// Python `==`.
    pub fn py_eq(&self, other: &Value) -> bool {
        use Value as V;
        match (self, other) {
            (V::None, V::None) => true,
            (V::Str(a), V::Str(b)) => a == b,
            (V::Float(a), V::Float(b)) => a == b,
            (V::Complex(ar, ai), V::Complex(br, bi)) => ar == br && ai == bi,
            (V::Complex(re, im), o) | (o, V::Complex(re, im)) => {
                *im == 0.0 && o.is_number() && V::Float(*re).py_eq(o)
            }
            (V::Float(f), o) | (o, V::Float(f)) => o.as_int().is_some_and(|i| int_eq_float(i, *f)),
            (a, b) if a.as_int().is_some() && b.as_int().is_some() => a.as_int() == b.as_int(),
            (V::Tuple(a), V::Tuple(b)) => seq_eq(a, b),
            (V::List(a) | V::YamlList(a), V::List(b) | V::YamlList(b)) => seq_eq(a, b),
            (V::Dict(a) | V::YamlDict(a), V::Dict(b) | V::YamlDict(b)) => dict_eq(a, b),
            (V::Set(a), V::Set(b)) => a.set_eq(b),
            (V::Slice(a), V::Slice(b)) => seq_eq(&a[..], &b[..]),
            (V::Range(a1, b1, s1), V::Range(a2, b2, s2)) => {
                range_eq((*a1, *b1, *s1), (*a2, *b2, *s2))
            }
            (V::Iter(_, a), V::Iter(_, b)) => Rc::ptr_eq(a, b),
            (V::Builtin(a), V::Builtin(b)) => std::ptr::eq(a.def, b.def),
            (V::Module(a), V::Module(b)) => a == b,
            (V::Lambda(a), V::Lambda(b)) => Rc::ptr_eq(a, b),
            (V::Method(a), V::Method(b)) => Rc::ptr_eq(a, b),
            (V::Object(a), V::Object(b)) => Rc::ptr_eq(a, b),
            _ => false,
        }
    }

    /// Python `is` (identity; immutable scalars compare by value).
    pub fn py_is(&self, other: &Value) -> bool {
        use Value as V;
        match (self, other) {
            (V::None, V::None) => true,
            (V::Bool(a), V::Bool(b)) => a == b,
            (V::Int(a), V::Int(b)) => a == b,
            (V::Float(a), V::Float(b)) => a.to_bits() == b.to_bits(),
            (V::Str(a), V::Str(b)) => a == b,
            (V::List(a) | V::YamlList(a), V::List(b) | V::YamlList(b)) => Rc::ptr_eq(a, b),
            (V::Tuple(a), V::Tuple(b)) => Rc::ptr_eq(a, b) || (a.is_empty() && b.is_empty()),
            (V::Dict(a) | V::YamlDict(a), V::Dict(b) | V::YamlDict(b)) => Rc::ptr_eq(a, b),
            (V::Set(a), V::Set(b)) => Rc::ptr_eq(a, b),
            (V::Slice(a), V::Slice(b)) => Rc::ptr_eq(a, b),
            (V::Builtin(_) | V::Module(_) | V::Lambda(_) | V::Method(_) | V::Object(_), _) => {
                self.py_eq(other)
            }
            _ => false,
        }
    }
}

fn seq_eq(a: &[Value], b: &[Value]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.py_eq(y))
}

fn dict_eq(a: &Dict, b: &Dict) -> bool {
    a.len() == b.len()
        && a.entries()
            .iter()
            .all(|(k, v)| b.get(k).is_some_and(|w| w.py_eq(v)))
}

fn range_eq(a: (i64, i64, i64), b: (i64, i64, i64)) -> bool {
    let (la, lb) = (range_len(a.0, a.1, a.2), range_len(b.0, b.1, b.2));
    if la != lb {
        return false;
    }
    la == 0 || (a.0 == b.0 && (la == 1 || a.2 == b.2))
}

/// 2^63 as a float: the first value past the `i64` range.
const TWO_POW_63: f64 = 9_223_372_036_854_775_808.0;

/// Exact comparison of an integer with a float, as Python does.
pub fn int_eq_float(i: i64, f: f64) -> bool {
    cmp_int_float(i, f) == Some(std::cmp::Ordering::Equal)
}

/// Exact ordering of an integer and a float (`None` for NaN).
pub fn cmp_int_float(i: i64, f: f64) -> Option<std::cmp::Ordering> {
    use std::cmp::Ordering;
    if f.is_nan() {
        return None;
    }
    if f >= TWO_POW_63 {
        return Some(Ordering::Less);
    }
    if f < -TWO_POW_63 {
        return Some(Ordering::Greater);
    }
    let t = f.trunc();
    let ti = t as i64;
    match i.cmp(&ti) {
        Ordering::Equal => {
            let frac = f - t;
            Some(if frac > 0.0 {
                Ordering::Less
            } else if frac < 0.0 {
                Ordering::Greater
            } else {
                Ordering::Equal
            })
        }
        o => Some(o),
    }
}

/// Number of items in `range(start, stop, step)`.
pub fn range_len(start: i64, stop: i64, step: i64) -> u64 {
    let (start, stop, step) = (i128::from(start), i128::from(stop), i128::from(step));
    let n = if step > 0 && start < stop {
        (stop - start + step - 1) / step
    } else if step < 0 && start > stop {
        (start - stop - step - 1) / (-step)
    } else {
        0
    };
    u64::try_from(n).unwrap_or(0)
}

/// How big `str()` of a value is, counted the way the size limit counts:
/// one per item of every container, however deep, plus the bytes of every
/// string; a container shared by several others (`[[0] * 1000] * 1000` is
/// one inner list, 1000 times) counts every time it is reached. Each
/// distinct container is walked once; the count stops past `cap`.
#[derive(Default)]
pub struct SizeCounter {
    seen: std::collections::HashMap<*const (), usize>,
}

impl SizeCounter {
    /// A counter with no containers seen.
    pub fn new() -> Self {
        SizeCounter::default()
    }

    /// The expanded size of `v` (saturating just past `cap`). The values
    /// measured must stay alive while the counter is used (it remembers
    /// containers by address).
    pub fn size(&mut self, v: &Value, cap: usize) -> usize {
        self.measure(v, cap, 0)
    }

    fn measure(&mut self, v: &Value, cap: usize, depth: usize) -> usize {
        let over = cap.saturating_add(1);
        let (ptr, len): (*const (), usize) = match v {
            Value::Str(s) => return s.len(),
            Value::List(x) | Value::Tuple(x) | Value::YamlList(x) | Value::Iter(_, x) => {
                (Rc::as_ptr(x).cast(), x.len())
            }
            Value::Dict(d) | Value::YamlDict(d) => (Rc::as_ptr(d).cast(), d.len()),
            Value::Set(s) => (Rc::as_ptr(s).cast(), s.len()),
            Value::Slice(p) => (Rc::as_ptr(p).cast(), 3),
            _ => return 1,
        };
        if let Some(&n) = self.seen.get(&ptr) {
            return n;
        }
        if depth > 10_000 {
            return over;
        }
        let mut total = len;
        let mut add = |me: &mut Self, item: &Value| {
            if total <= cap {
                total = total.saturating_add(me.measure(item, cap, depth + 1));
            }
        };
        match v {
            Value::List(x) | Value::Tuple(x) | Value::YamlList(x) | Value::Iter(_, x) => {
                x.iter().for_each(|i| add(self, i));
            }
            Value::Dict(d) | Value::YamlDict(d) => {
                for (k, val) in d.entries() {
                    add(self, k);
                    add(self, val);
                }
            }
            Value::Set(s) => s.iter().for_each(|i| add(self, i)),
            Value::Slice(p) => p.iter().for_each(|i| add(self, i)),
            _ => {}
        }
        let total = total.min(over);
        self.seen.insert(ptr, total);
        total
    }
}

/// `LimitError` unless `str()` of `v` stays within `max_size`.
pub fn check_expanded_size(v: &Value, max_size: usize) -> EvalResult<()> {
    if !matches!(
        v,
        Value::List(_)
            | Value::Tuple(_)
            | Value::YamlList(_)
            | Value::Iter(..)
            | Value::Dict(_)
            | Value::YamlDict(_)
            | Value::Set(_)
            | Value::Slice(_)
    ) {
        return Ok(());
    }
    let n = SizeCounter::new().size(v, max_size);
    super::ops::check_size(n, max_size)
}

/// `KeyError` with Python's `repr(key)` message.
pub fn key_error(key: &Value) -> EvalError {
    EvalError::new(ErrorKind::Key, super::format::py_repr(key))
}
