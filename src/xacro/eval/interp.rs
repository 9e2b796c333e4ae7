//! Tree-walking evaluator.

use crate::diag::Limit;
use std::cell::RefCell;
use std::rc::Rc;

use super::ast::{Arg, Comprehension, Expr, ExprKind, Subscript, Target};
use super::builtins;
use super::error::{ErrorKind, EvalError, EvalResult};
use super::host::{MessageLevel, Scope, SubstArgs};
use super::limits::Limits;
use super::methods;
use super::ops;
use super::value::{BoundMethod, Closure, Dict, IterKind, SizeCounter, Value, range_len};

/// A chain of local variable frames (lambda parameters, comprehension variables).
pub type Env = Option<Rc<Frame>>;

/// One frame of local variables.
pub struct Frame {
    vars: RefCell<Vec<(String, Value)>>,
    parent: Env,
}

impl Frame {
    fn new(parent: &Env) -> Rc<Frame> {
        Rc::new(Frame {
            vars: RefCell::new(Vec::new()),
            parent: parent.clone(),
        })
    }

    fn set(&self, name: &str, v: Value) {
        let mut vars = self.vars.borrow_mut();
        if let Some(slot) = vars.iter_mut().find(|(n, _)| n == name) {
            slot.1 = v;
        } else {
            vars.push((name.to_string(), v));
        }
    }

    fn get(env: &Env, name: &str) -> Option<Value> {
        let mut cur = env.as_ref();
        while let Some(f) = cur {
            if let Some((_, v)) = f.vars.borrow().iter().find(|(n, _)| n == name) {
                return Some(v.clone());
            }
            cur = f.parent.as_ref();
        }
        None
    }
}

/// Which global namespace names resolve against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// `${…}`: the scope, then xacro's global symbols.
    Xacro,
    /// `$(eval …)`: substitution-arg functions, math, auto-typed args, builtins.
    SubstEval,
}

/// Positional and keyword arguments of a call.
#[derive(Default)]
pub struct CallArgs {
    /// Positional arguments.
    pub pos: Vec<Value>,
    /// Keyword arguments in call order.
    pub kw: Vec<(String, Value)>,
}

impl CallArgs {
    /// Positional-only call.
    pub fn positional(pos: Vec<Value>) -> Self {
        CallArgs {
            pos,
            kw: Vec::new(),
        }
    }

    /// Remove and return a keyword argument.
    pub fn take_kw(&mut self, name: &str) -> Option<Value> {
        let i = self.kw.iter().position(|(k, _)| k == name)?;
        Some(self.kw.remove(i).1)
    }

    /// Fail if keyword arguments remain.
    pub fn no_kw(&self, fname: &str) -> EvalResult<()> {
        match self.kw.first() {
            None => Ok(()),
            Some((k, _)) => Err(EvalError::type_err(format!(
                "{fname}() got an unexpected keyword argument '{k}'"
            ))),
        }
    }

    /// Check the positional count is within `min..=max` and no keywords remain.
    pub fn arity(&self, fname: &str, min: usize, max: usize) -> EvalResult<()> {
        self.no_kw(fname)?;
        let n = self.pos.len();
        if n < min || n > max {
            let want = if min == max {
                format!("exactly {min} argument{}", if min == 1 { "" } else { "s" })
            } else if n < min {
                format!("at least {min} argument{}", if min == 1 { "" } else { "s" })
            } else {
                format!("at most {max} argument{}", if max == 1 { "" } else { "s" })
            };
            return Err(EvalError::type_err(format!(
                "{fname}() takes {want} ({n} given)"
            )));
        }
        Ok(())
    }

    /// Positional argument `i` (after an arity check).
    pub fn arg(&self, i: usize) -> &Value {
        self.pos.get(i).unwrap_or(&Value::None)
    }
}

/// Evaluation context: scope, substitution args, limits and counters.
pub struct Ctx<'a> {
    /// User properties.
    pub scope: &'a dyn Scope,
    /// `$(…)` data.
    pub subst: &'a dyn SubstArgs,
    /// Name-resolution mode.
    pub mode: Mode,
    /// Resource limits.
    pub limits: Limits,
    steps: u64,
    depth: usize,
    calls: usize,
}

impl<'a> Ctx<'a> {
    /// A new context.
    pub fn new(scope: &'a dyn Scope, subst: &'a dyn SubstArgs, mode: Mode, limits: Limits) -> Self {
        Ctx {
            scope,
            subst,
            mode,
            limits,
            steps: 0,
            depth: 0,
            calls: 0,
        }
    }

    /// Count `n` evaluation steps against the step limit.
    pub fn step(&mut self, n: u64) -> EvalResult<()> {
        self.steps = self.steps.saturating_add(n);
        if self.steps > self.limits.max_steps {
            return Err(EvalError::limit(
                Limit::MaxExprSteps,
                format!("more than {} evaluation steps", self.limits.max_steps),
            ));
        }
        Ok(())
    }

    /// Enforce the size limit.
    pub fn check_size(&self, n: usize) -> EvalResult<()> {
        ops::check_size(n, self.limits.max_size)
    }

    /// Evaluate an expression in a local environment.
    pub fn eval(&mut self, e: &Expr, env: &Env) -> EvalResult<Value> {
        self.step(1)?;
        if self.depth >= self.limits.max_eval_depth {
            return Err(EvalError::limit(
                Limit::ExprEvalDepth,
                format!(
                    "evaluation nested deeper than {}",
                    self.limits.max_eval_depth
                ),
            )
            .or_at(e.pos));
        }
        self.depth += 1;
        let r = self.eval_kind(e, env).map_err(|err| err.or_at(e.pos));
        self.depth -= 1;
        r
    }

    fn eval_kind(&mut self, e: &Expr, env: &Env) -> EvalResult<Value> {
        match &e.kind {
            ExprKind::Const(v) => Ok(v.clone()),
            ExprKind::Name(n) => self.lookup(n, env),
            ExprKind::List(items) => self.eval_all(items, env).map(Value::list),
            ExprKind::Tuple(items) => self.eval_all(items, env).map(Value::tuple),
            ExprKind::Dict(items) => self.eval_dict(items, env),
            ExprKind::Unary(op, a) => self.eval_unary(*op, a, env),
            ExprKind::Binary(op, a, b) => self.eval_binary(*op, a, b, env),
            ExprKind::And(a, b) => self.eval_bool_op(true, a, b, env),
            ExprKind::Or(a, b) => self.eval_bool_op(false, a, b, env),
            ExprKind::Not(a) => self.eval_not(a, env),
            ExprKind::Compare(first, rest) => self.eval_compare(first, rest, env),
            ExprKind::IfElse(c, t, o) => self.eval_if(c, t, o, env),
            ExprKind::Attr(obj, name) => self.eval_attr(obj, name, env),
            ExprKind::Subscript(obj, sub) => self.eval_sub(obj, sub, env),
            ExprKind::Call(f, args) => self.eval_call(f, args, env),
            ExprKind::ListComp(elt, comps) => self.eval_comp(elt, comps, env).map(Value::list),
            ExprKind::Set(items) => {
                let items = self.eval_all(items, env)?;
                self.set_of(items)
            }
            ExprKind::SetComp(elt, comps) => {
                let items = self.eval_comp(elt, comps, env)?;
                self.set_of(items)
            }
            ExprKind::GenExp(elt, comps) => self
                .eval_comp(elt, comps, env)
                .map(|v| Value::Iter(IterKind::Generator, Rc::new(v))),
            ExprKind::Lambda(def) => self.eval_lambda(def, env),
        }
    }

    #[inline(never)]
    fn eval_unary(&mut self, op: super::ast::UnOp, a: &Expr, env: &Env) -> EvalResult<Value> {
        let v = self.eval(a, env)?;
        ops::unary(op, &v)
    }

    #[inline(never)]
    fn eval_binary(
        &mut self,
        op: super::ast::BinOp,
        a: &Expr,
        b: &Expr,
        env: &Env,
    ) -> EvalResult<Value> {
        let x = self.eval(a, env)?;
        let y = self.eval(b, env)?;
        ops::binary(op, &x, &y, self.limits.max_size)
    }

    #[inline(never)]
    fn eval_bool_op(&mut self, is_and: bool, a: &Expr, b: &Expr, env: &Env) -> EvalResult<Value> {
        let x = self.eval(a, env)?;
        if x.truthy() == is_and {
            self.eval(b, env)
        } else {
            Ok(x)
        }
    }

    #[inline(never)]
    fn eval_not(&mut self, a: &Expr, env: &Env) -> EvalResult<Value> {
        Ok(Value::Bool(!self.eval(a, env)?.truthy()))
    }

    #[inline(never)]
    fn eval_if(&mut self, c: &Expr, t: &Expr, o: &Expr, env: &Env) -> EvalResult<Value> {
        if self.eval(c, env)?.truthy() {
            self.eval(t, env)
        } else {
            self.eval(o, env)
        }
    }

    #[inline(never)]
    fn eval_attr(&mut self, obj: &Expr, name: &str, env: &Env) -> EvalResult<Value> {
        let v = self.eval(obj, env)?;
        self.getattr(&v, name)
    }

    #[inline(never)]
    fn eval_sub(&mut self, obj: &Expr, sub: &Subscript, env: &Env) -> EvalResult<Value> {
        let v = self.eval(obj, env)?;
        self.eval_subscript(&v, sub, env)
    }

    #[inline(never)]
    fn eval_call(&mut self, f: &Expr, args: &[Arg], env: &Env) -> EvalResult<Value> {
        let fv = self.eval(f, env)?;
        let args = self.eval_args(args, env)?;
        self.call(&fv, args)
    }

    #[inline(never)]
    fn eval_lambda(&mut self, def: &Rc<super::ast::LambdaDef>, env: &Env) -> EvalResult<Value> {
        let defaults = self.eval_all(&def.defaults, env)?;
        Ok(Value::Lambda(Rc::new(Closure {
            def: def.clone(),
            defaults,
            env: env.clone(),
        })))
    }

    fn eval_all(&mut self, items: &[Expr], env: &Env) -> EvalResult<Vec<Value>> {
        items.iter().map(|e| self.eval(e, env)).collect()
    }

    fn set_of(&mut self, items: Vec<Value>) -> EvalResult<Value> {
        let s = super::pyset::PySet::from_other(&super::pyset::Other::Items(items), false)?;
        Ok(Value::Set(Rc::new(s)))
    }

    fn eval_dict(&mut self, items: &[(Expr, Expr)], env: &Env) -> EvalResult<Value> {
        let mut d = Dict::new();
        for (k, v) in items {
            let key = self.eval(k, env)?;
            let val = self.eval(v, env)?;
            d.insert(key, val).map_err(|e| e.or_at(k.pos))?;
        }
        Ok(Value::dict(d))
    }

    fn eval_compare(
        &mut self,
        first: &Expr,
        rest: &[(super::ast::CmpOp, Expr)],
        env: &Env,
    ) -> EvalResult<Value> {
        let mut left = self.eval(first, env)?;
        for (op, e) in rest {
            let right = self.eval(e, env)?;
            if !ops::compare(*op, &left, &right).map_err(|err| err.or_at(e.pos))? {
                return Ok(Value::Bool(false));
            }
            left = right;
        }
        Ok(Value::Bool(true))
    }

    /// Resolve a name: locals, then the mode's globals.
    fn lookup(&mut self, name: &str, env: &Env) -> EvalResult<Value> {
        if let Some(v) = Frame::get(env, name) {
            return Ok(v);
        }
        let found = match self.mode {
            Mode::Xacro => match self.scope.lookup(name)? {
                Some(v) => Some(v),
                None => builtins::xacro_global(name),
            },
            Mode::SubstEval => self.subst_eval_name(name),
        };
        found
            .ok_or_else(|| EvalError::new(ErrorKind::Name, format!("name '{name}' is not defined")))
    }

    fn subst_eval_name(&self, name: &str) -> Option<Value> {
        if let Some(v) = builtins::subst_eval_global(name) {
            return Some(v);
        }
        if let Some(raw) = self.subst.arg(name) {
            return Some(super::literal::convert_auto(&raw));
        }
        builtins::python_member(name)
    }

    fn eval_args(&mut self, args: &[Arg], env: &Env) -> EvalResult<CallArgs> {
        let mut out = CallArgs::default();
        for a in args {
            match a {
                Arg::Pos(e) => out.pos.push(self.eval(e, env)?),
                Arg::Star(e) => {
                    let v = self.eval(e, env)?;
                    out.pos
                        .extend(self.iterate(&v).map_err(|err| err.or_at(e.pos))?);
                }
                Arg::Kw(k, e) => {
                    let v = self.eval(e, env)?;
                    push_kw(&mut out, k.clone(), v)?;
                }
                Arg::StarStar(e) => {
                    let v = self.eval(e, env)?;
                    let d = v.as_dict().ok_or_else(|| {
                        EvalError::type_err(format!(
                            "argument after ** must be a mapping, not {}",
                            v.type_name()
                        ))
                    })?;
                    for (k, val) in d.entries() {
                        let Value::Str(k) = k else {
                            return Err(EvalError::type_err("keywords must be strings"));
                        };
                        push_kw(&mut out, k.to_string(), val.clone())?;
                    }
                }
            }
        }
        Ok(out)
    }

    /// Call a callable value.
    pub fn call(&mut self, f: &Value, args: CallArgs) -> EvalResult<Value> {
        self.step(1)?;
        match f {
            Value::Builtin(b) => {
                if let Some(ns) = b.deprecated_ns {
                    let msg = format!(
                        "Using {name}() directly is deprecated. Use {ns}.{name}() instead.",
                        name = b.def.name
                    );
                    self.scope.message(MessageLevel::Warning, &msg, false);
                }
                (b.def.func)(self, args)
            }
            Value::Method(m) => methods::call_method(self, &m.recv, &m.name, args),
            Value::Lambda(c) => self.call_lambda(c, args),
            other => Err(EvalError::type_err(format!(
                "'{}' object is not callable",
                other.type_name()
            ))),
        }
    }

    fn call_lambda(&mut self, c: &Closure, mut args: CallArgs) -> EvalResult<Value> {
        let def = &c.def;
        let nparams = def.params.len();
        if args.pos.len() > nparams {
            return Err(EvalError::type_err(format!(
                "<lambda>() takes {nparams} positional argument{} but {} were given",
                if nparams == 1 { "" } else { "s" },
                args.pos.len()
            )));
        }
        let frame = Frame::new(&c.env);
        let first_default = nparams - c.defaults.len();
        let mut pos = std::mem::take(&mut args.pos).into_iter();
        for (i, p) in def.params.iter().enumerate() {
            let v = match pos.next() {
                Some(v) => {
                    if args.kw.iter().any(|(k, _)| k == p) {
                        return Err(EvalError::type_err(format!(
                            "<lambda>() got multiple values for argument '{p}'"
                        )));
                    }
                    v
                }
                None => match args.take_kw(p) {
                    Some(v) => v,
                    None if i >= first_default => c
                        .defaults
                        .get(i - first_default)
                        .cloned()
                        .unwrap_or(Value::None),
                    None => {
                        return Err(EvalError::type_err(format!(
                            "<lambda>() missing 1 required positional argument: '{p}'"
                        )));
                    }
                },
            };
            frame.set(p, v);
        }
        args.no_kw("<lambda>")?;
        if self.calls >= self.limits.max_call_depth {
            return Err(EvalError::limit(
                Limit::ExprCallDepth,
                format!(
                    "lambda calls nested deeper than {}",
                    self.limits.max_call_depth
                ),
            ));
        }
        self.calls += 1;
        let r = self.eval(&def.body, &Some(frame));
        self.calls -= 1;
        r
    }

    /// `obj.name`.
    pub fn getattr(&mut self, v: &Value, name: &str) -> EvalResult<Value> {
        let no_attr = || {
            EvalError::new(
                ErrorKind::Attribute,
                format!("'{}' object has no attribute '{name}'", v.type_name()),
            )
        };
        match v {
            Value::Module(m) => builtins::module_member(*m, name).ok_or_else(|| {
                EvalError::new(ErrorKind::Name, format!("name '{name}' is not defined"))
            }),
            Value::YamlDict(d) if !methods::has_method(v, name) => d
                .get_str(name)
                .cloned()
                .map(Value::yaml_wrap)
                .ok_or_else(|| yaml_missing(name)),
            Value::Object(o) => o.getattr(name)?.ok_or_else(no_attr),
            Value::Complex(re, _) if name == "real" => Ok(Value::Float(*re)),
            Value::Complex(_, im) if name == "imag" => Ok(Value::Float(*im)),
            Value::Slice(p) if matches!(name, "start" | "stop" | "step") => {
                let i = usize::from(name != "start") + usize::from(name == "step");
                Ok(p.get(i).cloned().unwrap_or(Value::None))
            }
            Value::Float(f) if name == "real" => Ok(Value::Float(*f)),
            Value::Float(_) if name == "imag" => Ok(Value::Float(0.0)),
            Value::Int(_) | Value::Bool(_) if name == "real" || name == "numerator" => {
                Ok(Value::Int(v.as_int().unwrap_or(0)))
            }
            Value::Int(_) | Value::Bool(_) if name == "imag" => Ok(Value::Int(0)),
            Value::Int(_) | Value::Bool(_) if name == "denominator" => Ok(Value::Int(1)),
            _ if methods::has_method(v, name) => Ok(Value::Method(Rc::new(BoundMethod {
                recv: v.clone(),
                name: name.to_string(),
            }))),
            _ => Err(no_attr()),
        }
    }

    fn eval_subscript(&mut self, v: &Value, sub: &Subscript, env: &Env) -> EvalResult<Value> {
        match sub {
            Subscript::Index(i) => {
                let key = self.eval(i, env)?;
                self.getitem(v, &key).map_err(|e| e.or_at(i.pos))
            }
            Subscript::Slice(lo, hi, step) => {
                let mut bound = |e: &Option<Expr>| -> EvalResult<Option<i64>> {
                    match e {
                        None => Ok(None),
                        Some(e) => slice_bound(&self.eval(e, env)?).map_err(|err| err.or_at(e.pos)),
                    }
                };
                let (lo, hi, step) = (bound(lo)?, bound(hi)?, bound(step)?);
                slice(v, lo, hi, step)
            }
        }
    }

    /// `v[key]`.
    pub fn getitem(&mut self, v: &Value, key: &Value) -> EvalResult<Value> {
        if let Value::Slice(p) = key {
            if v.as_seq().is_some() || matches!(v, Value::Str(_) | Value::Range(..)) {
                let [lo, hi, step] = &**p;
                return slice(v, slice_bound(lo)?, slice_bound(hi)?, slice_bound(step)?);
            }
        }
        match v {
            Value::List(items) | Value::Tuple(items) | Value::YamlList(items) => {
                let i = seq_index(v, key, items.len())?;
                let item = items.get(i).cloned().unwrap_or(Value::None);
                Ok(if matches!(v, Value::YamlList(_)) {
                    item.yaml_wrap()
                } else {
                    item
                })
            }
            Value::Str(s) => {
                let n = s.chars().count();
                let i = seq_index(v, key, n)?;
                Ok(s.chars()
                    .nth(i)
                    .map(|c| Value::str(c.to_string()))
                    .unwrap_or(Value::None))
            }
            Value::Range(a, b, st) => {
                let n = usize::try_from(range_len(*a, *b, *st)).unwrap_or(usize::MAX);
                let i = seq_index(v, key, n)?;
                Ok(Value::Int(a + st * i as i64))
            }
            Value::Dict(d) => {
                key.check_hashable()?;
                d.get(key)
                    .cloned()
                    .ok_or_else(|| super::value::key_error(key))
            }
            Value::YamlDict(d) => d
                .get(key)
                .cloned()
                .map(Value::yaml_wrap)
                .ok_or_else(|| yaml_missing(&super::format::py_str(key))),
            Value::Object(o) => o.getitem(key)?.ok_or_else(|| super::value::key_error(key)),
            other => Err(EvalError::type_err(format!(
                "'{}' object is not subscriptable",
                other.type_name()
            ))),
        }
    }

    /// Materialize the items of an iterable.
    pub fn iterate(&mut self, v: &Value) -> EvalResult<Vec<Value>> {
        let items: Vec<Value> = match v {
            Value::List(x) | Value::Tuple(x) | Value::Iter(_, x) => x.to_vec(),
            Value::YamlList(x) => x.iter().cloned().map(Value::yaml_wrap).collect(),
            Value::Str(s) => s.chars().map(|c| Value::str(c.to_string())).collect(),
            Value::Dict(d) | Value::YamlDict(d) => d.keys().cloned().collect(),
            Value::Set(set) => set.iter().cloned().collect(),
            Value::Range(a, b, s) => {
                let n = range_len(*a, *b, *s);
                self.check_size(usize::try_from(n).unwrap_or(usize::MAX))?;
                self.step(n)?;
                (0..n as i64).map(|i| Value::Int(a + s * i)).collect()
            }
            other => {
                return Err(EvalError::type_err(format!(
                    "'{}' object is not iterable",
                    other.type_name()
                )));
            }
        };
        self.step(items.len() as u64)?;
        Ok(items)
    }

    fn eval_comp(
        &mut self,
        elt: &Expr,
        comps: &[Comprehension],
        env: &Env,
    ) -> EvalResult<Vec<Value>> {
        let frame = Frame::new(env);
        let inner: Env = Some(frame.clone());
        let mut out = Vec::new();
        let mut size = (SizeCounter::new(), 0usize);
        let first_iter = match comps.first() {
            Some(c) => {
                let it = self.eval(&c.iter, env)?;
                self.iterate(&it).map_err(|e| e.or_at(c.iter.pos))?
            }
            None => return Ok(out),
        };
        self.comp_level(
            elt,
            comps,
            0,
            first_iter,
            (&frame, &inner),
            &mut out,
            &mut size,
        )?;
        Ok(out)
    }

    /// One `for` level of a comprehension; `size` counts the nested size
    /// of what `out` holds so far.
    #[allow(clippy::too_many_arguments)]
    fn comp_level(
        &mut self,
        elt: &Expr,
        comps: &[Comprehension],
        level: usize,
        items: Vec<Value>,
        (frame, inner): (&Rc<Frame>, &Env),
        out: &mut Vec<Value>,
        size: &mut (SizeCounter, usize),
    ) -> EvalResult<()> {
        let Some(c) = comps.get(level) else {
            return Ok(());
        };
        'items: for item in items {
            self.step(1)?;
            assign(frame, &c.target, item)?;
            for cond in &c.ifs {
                if !self.eval(cond, inner)?.truthy() {
                    continue 'items;
                }
            }
            if level + 1 == comps.len() {
                let v = self.eval(elt, inner)?;
                size.1 = size
                    .1
                    .saturating_add(1 + size.0.size(&v, self.limits.max_size));
                out.push(v);
                self.check_size(out.len())?;
                self.check_size(size.1)?;
            } else if let Some(next) = comps.get(level + 1) {
                let it = self.eval(&next.iter, inner)?;
                let sub = self.iterate(&it).map_err(|e| e.or_at(next.iter.pos))?;
                self.comp_level(elt, comps, level + 1, sub, (frame, inner), out, size)?;
            }
        }
        Ok(())
    }
}

fn push_kw(out: &mut CallArgs, k: String, v: Value) -> EvalResult<()> {
    if out.kw.iter().any(|(n, _)| *n == k) {
        return Err(EvalError::type_err(format!(
            "keyword argument repeated: {k}"
        )));
    }
    out.kw.push((k, v));
    Ok(())
}

fn yaml_missing(key: &str) -> EvalError {
    EvalError::new(
        ErrorKind::Attribute,
        format!("The yaml dictionary has no key '{key}'"),
    )
}

/// Bind a comprehension target.
fn assign(frame: &Frame, target: &Target, v: Value) -> EvalResult<()> {
    match target {
        Target::Name(n) => {
            frame.set(n, v);
            Ok(())
        }
        Target::Tuple(ts) => {
            let items: Vec<Value> = match &v {
                Value::List(x) | Value::Tuple(x) | Value::Iter(_, x) => x.to_vec(),
                Value::YamlList(x) => x.iter().cloned().map(Value::yaml_wrap).collect(),
                Value::Str(s) => s.chars().map(|c| Value::str(c.to_string())).collect(),
                Value::Dict(d) | Value::YamlDict(d) => d.keys().cloned().collect(),
                other => {
                    return Err(EvalError::type_err(format!(
                        "cannot unpack non-iterable {} object",
                        other.type_name()
                    )));
                }
            };
            if items.len() != ts.len() {
                return Err(EvalError::value_err(if items.len() > ts.len() {
                    format!("too many values to unpack (expected {})", ts.len())
                } else {
                    format!(
                        "not enough values to unpack (expected {}, got {})",
                        ts.len(),
                        items.len()
                    )
                }));
            }
            for (t, item) in ts.iter().zip(items) {
                assign(frame, t, item)?;
            }
            Ok(())
        }
    }
}

/// Normalize a sequence index (negative from the end).
fn seq_index(v: &Value, key: &Value, len: usize) -> EvalResult<usize> {
    let tn = match v {
        Value::Str(_) => "string",
        Value::Tuple(_) => "tuple",
        Value::Range(..) => "range object",
        _ => "list",
    };
    let Some(i) = key.as_int() else {
        let what = if matches!(v, Value::Range(..)) {
            "range"
        } else {
            tn
        };
        return Err(EvalError::type_err(format!(
            "{what} indices must be integers or slices, not {}",
            key.type_name()
        )));
    };
    let n = i64::try_from(len).unwrap_or(i64::MAX);
    let j = if i < 0 { i + n } else { i };
    if j < 0 || j >= n {
        return Err(EvalError::new(
            ErrorKind::Index,
            format!("{tn} index out of range"),
        ));
    }
    Ok(j as usize)
}

/// A slice bound: an int or `None`.
fn slice_bound(v: &Value) -> EvalResult<Option<i64>> {
    match v {
        Value::None => Ok(None),
        x => x.as_int().map(Some).ok_or_else(|| {
            EvalError::type_err(
                "slice indices must be integers or None or have an __index__ method",
            )
        }),
    }
}

/// Python's `slice.indices(len)`.
pub fn slice_indices(
    lo: Option<i64>,
    hi: Option<i64>,
    step: Option<i64>,
    len: i64,
) -> EvalResult<(i64, i64, i64)> {
    let step = step.unwrap_or(1);
    if step == 0 {
        return Err(EvalError::value_err("slice step cannot be zero"));
    }
    let (lower, upper) = if step < 0 { (-1, len - 1) } else { (0, len) };
    let norm = |v: Option<i64>, default: i64| match v {
        None => default,
        Some(x) if x < 0 => (x.saturating_add(len)).max(lower),
        Some(x) => x.min(upper),
    };
    let start = norm(lo, if step < 0 { upper } else { lower });
    let stop = norm(hi, if step < 0 { lower } else { upper });
    Ok((start, stop, step))
}

fn slice(v: &Value, lo: Option<i64>, hi: Option<i64>, step: Option<i64>) -> EvalResult<Value> {
    let pick = |len: usize| -> EvalResult<Vec<usize>> {
        let (start, stop, step) = slice_indices(lo, hi, step, len as i64)?;
        let n = range_len(start, stop, step);
        Ok((0..n as i64).map(|k| (start + k * step) as usize).collect())
    };
    match v {
        Value::List(x) | Value::YamlList(x) | Value::Tuple(x) => {
            let items: Vec<Value> = pick(x.len())?
                .into_iter()
                .filter_map(|i| x.get(i).cloned())
                .collect();
            Ok(match v {
                Value::Tuple(_) => Value::tuple(items),
                Value::YamlList(_) => Value::YamlList(Rc::new(items)),
                _ => Value::list(items),
            })
        }
        Value::Str(s) => {
            let chars: Vec<char> = s.chars().collect();
            let out: String = pick(chars.len())?
                .into_iter()
                .filter_map(|i| chars.get(i))
                .collect();
            Ok(Value::str(out))
        }
        Value::Range(a, b, st) => {
            let len = range_len(*a, *b, *st) as i64;
            let (start, stop, step) = slice_indices(lo, hi, step, len)?;
            let at = |k: i64| a + st * k;
            Ok(Value::Range(at(start), at(stop), st * step))
        }
        other => Err(EvalError::type_err(format!(
            "'{}' object is not subscriptable",
            other.type_name()
        ))),
    }
}
