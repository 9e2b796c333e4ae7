//! xacro's `Table` / `NameSpace` symbol tables with lazy evaluation, and
//! the shared run state that the evaluator's [`Scope`] and [`SubstArgs`]
//! hooks need.

use super::dom::Id;
use crate::source::PackageResolver;
use crate::xacro::eval::{
    self, ErrorKind, EvalError, EvalResult, Limits, MessageLevel, PyObject, Scope, SubstArgs, Value,
};
use foldhash::{HashMap, HashSet};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// A value stored in a symbol table.
#[derive(Clone)]
pub enum Entry {
    /// An evaluated value.
    Val(Value),
    /// Raw text, evaluated on first access in the defining table.
    Lazy(String),
    /// A block (`**name` property or `*param`/`**param` block argument).
    Block(Id),
    /// An include namespace (`ns.prop`).
    Ns(TableRef),
}

/// One symbol table.
#[derive(Default)]
pub struct Table {
    vars: HashMap<Rc<str>, Entry>,
    /// `None` for the document-level table (its parent is the builtins).
    pub parent: Option<TableRef>,
    /// A `NameSpace` created by `<xacro:include ns=…>`.
    pub is_ns: bool,
    /// Names being resolved in this table, innermost last (for the error
    /// message), and the same as a set (for the check on every lookup).
    recursive: Vec<String>,
    resolving: HashSet<String>,
}

impl Table {
    /// Drops every entry and the parent link (ends reference cycles).
    pub fn clear(&mut self) {
        self.vars.clear();
        self.parent = None;
        self.recursive.clear();
        self.resolving.clear();
    }
}

/// Shared handle to a table.
pub type TableRef = Rc<RefCell<Table>>;

/// A new table below `parent`.
pub fn new_table(parent: Option<TableRef>, is_ns: bool) -> TableRef {
    Rc::new(RefCell::new(Table {
        parent,
        is_ns,
        ..Table::default()
    }))
}

/// A message emitted while expanding (warnings, `xacro.message()` …).
#[derive(Debug, Clone)]
pub struct Message {
    pub level: MessageLevel,
    pub text: String,
}

/// A `$(find)` question: the package and the folder of the file asking.
pub type FindKey = (String, Option<PathBuf>);

/// State shared by every scope of one run.
pub struct Shared {
    /// `$(arg)` values: the CLI mappings plus `xacro:arg` defaults.
    pub args: RefCell<BTreeMap<String, String>>,
    /// Names read through `$(arg)` or `xacro.arg()`.
    pub used_args: RefCell<HashSet<String>>,
    /// The file stack (`filestack`): the current file is last.
    pub filestack: RefCell<Vec<PathBuf>>,
    /// Files read (includes and YAML), for `--deps`.
    pub deps: RefCell<Vec<PathBuf>>,
    /// Messages produced by expressions and table operations.
    pub messages: RefCell<Vec<Message>>,
    pub resolver: PackageResolver,
    pub limits: Limits,
    /// The `--root-dir` (the process directory by default).
    pub root_dir: PathBuf,
    /// Where files and packages come from.
    pub files: std::sync::Arc<dyn super::Files>,
    /// Lazy properties being resolved, one inside the other.
    pub lazy_depth: std::cell::Cell<usize>,
    /// `$(find)` answers of this run by (package, folder of the file): the
    /// resolver scans folders, and a description asks for its own package
    /// hundreds of times (5% of expanding PR2 before this memo).
    pub found: RefCell<HashMap<FindKey, Option<PathBuf>>>,
}

impl Shared {
    /// Resolve `path` like xacro's `abs_filename_spec`.
    pub fn abs_filename_spec(&self, path: &str) -> PathBuf {
        abs_filename_spec_in(self.filestack.borrow().last().map(PathBuf::as_path), path)
    }

    /// Record a warning.
    pub fn warn(&self, text: impl Into<String>) {
        self.messages.borrow_mut().push(Message {
            level: MessageLevel::Warning,
            text: text.into(),
        });
    }

    fn current_dir(&self) -> Option<PathBuf> {
        find_from(self.filestack.borrow().last().map(PathBuf::as_path))
    }
}

/// xacro's `abs_filename_spec` for a `path` named in `file` (the file being
/// expanded; `None` before any): relative to `file`'s folder.
pub fn abs_filename_spec_in(file: Option<&Path>, path: &str) -> PathBuf {
    let p = Path::new(path);
    if p.is_absolute() {
        return p.to_path_buf();
    }
    let base = file
        .and_then(Path::parent)
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    base.join(p)
}

/// The folder `$(find)` looks for packages from, for a `$(find)` in
/// `file`: its folder (`.` for a bare file name).
pub fn find_from(file: Option<&Path>) -> Option<PathBuf> {
    file.and_then(Path::parent).map(|d| {
        if d.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            d.to_path_buf()
        }
    })
}

impl SubstArgs for Shared {
    fn arg(&self, name: &str) -> Option<String> {
        self.used_args.borrow_mut().insert(name.to_string());
        self.args.borrow().get(name).cloned()
    }

    fn find(&self, pkg: &str) -> EvalResult<String> {
        let from = self.current_dir();
        let key = (pkg.to_string(), from);
        let known = self.found.borrow().get(&key).cloned();
        let dir = match known {
            Some(dir) => dir,
            None => {
                let dir = self
                    .files
                    .find_package(&self.resolver, pkg, key.1.as_deref());
                self.found.borrow_mut().insert(key, dir.clone());
                dir
            }
        };
        dir.map(|p| p.to_string_lossy().into_owned())
            .ok_or_else(|| {
                EvalError::new(
                    ErrorKind::Subst,
                    format!(
                        "package '{pkg}' not found (use --package {pkg}=DIR, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH)"
                    ),
                )
            })
    }

    fn cwd(&self) -> EvalResult<String> {
        std::path::absolute(&self.root_dir)
            .map(|p| p.to_string_lossy().into_owned())
            .map_err(|e| EvalError::new(ErrorKind::Io, e.to_string()))
    }
}

/// A [`Scope`] for evaluating in one table.
pub struct Env<'a> {
    pub table: TableRef,
    pub sh: &'a Rc<Shared>,
}

impl Scope for Env<'_> {
    fn lookup(&self, name: &str) -> EvalResult<Option<Value>> {
        get(&self.table, name, self.sh)
    }

    fn load_file(&self, path: &str) -> EvalResult<String> {
        let p = self.sh.abs_filename_spec(path);
        self.sh.deps.borrow_mut().push(p.clone());
        self.sh.files.read_to_string(&p).map_err(|e| {
            match crate::source::ReadError::from_io(&e).and_then(|r| r.too_large(&p)) {
                Some(what) => EvalError::limit(crate::diag::Limit::MaxFileSize, what),
                None => EvalError::new(ErrorKind::Io, format!("[Errno 2] {e}: '{}'", p.display())),
            }
        })
    }

    fn abs_filename(&self, path: &str) -> EvalResult<String> {
        Ok(self
            .sh
            .abs_filename_spec(path)
            .to_string_lossy()
            .into_owned())
    }

    fn message(&self, level: MessageLevel, text: &str, _print_location: bool) {
        self.sh.messages.borrow_mut().push(Message {
            level,
            text: text.to_string(),
        });
    }
}

/// `xacro.NameSpace` seen from an expression.
struct NsObject {
    table: TableRef,
    sh: Rc<Shared>,
}

impl PyObject for NsObject {
    fn type_name(&self) -> &str {
        "NameSpace"
    }

    fn getattr(&self, name: &str) -> EvalResult<Option<Value>> {
        match get(&self.table, name, &self.sh)? {
            Some(v) => Ok(Some(v)),
            None => match eval::builtins::xacro_global(name) {
                Some(v) => Ok(Some(v)),
                None => Err(EvalError::new(
                    ErrorKind::Name,
                    format!("name '{name}' is not defined"),
                )),
            },
        }
    }
}

/// Evaluate text in `table` (typed result).
pub fn eval_in(text: &str, table: &TableRef, sh: &Rc<Shared>) -> EvalResult<Value> {
    let env = Env {
        table: table.clone(),
        sh,
    };
    eval::eval_text_with(text, &env, &**sh, &sh.limits)
}

/// `str()` of [`eval_in`]'s value; a text with no `$` is returned as it is.
pub fn str_in<'a>(
    text: &'a str,
    table: &TableRef,
    sh: &Rc<Shared>,
) -> EvalResult<std::borrow::Cow<'a, str>> {
    let env = Env {
        table: table.clone(),
        sh,
    };
    eval::text_str(text, &env, &**sh, &sh.limits)
}

/// `str()` of [`eval_in`]'s value, appended to `out`.
pub fn eval_in_into(
    text: &str,
    table: &TableRef,
    sh: &Rc<Shared>,
    out: &mut String,
) -> EvalResult<()> {
    let env = Env {
        table: table.clone(),
        sh,
    };
    eval::eval_text_into(text, &env, &**sh, &sh.limits, out)
}

/// Look `name` up along the chain, resolving a lazy value in the table
/// that defines it.
pub fn get(table: &TableRef, name: &str, sh: &Rc<Shared>) -> EvalResult<Option<Value>> {
    let mut cur = table.clone();
    loop {
        let entry = cur.borrow().vars.get(name).cloned();
        match entry {
            Some(Entry::Val(v)) => return Ok(Some(v)),
            Some(Entry::Ns(t)) => {
                return Ok(Some(Value::Object(Rc::new(NsObject {
                    table: t,
                    sh: sh.clone(),
                }))));
            }
            Some(Entry::Block(_)) => return Ok(None),
            Some(Entry::Lazy(raw)) => return resolve_lazy(&cur, name, &raw, sh).map(Some),
            None => {}
        }
        let parent = cur.borrow().parent.clone();
        match parent {
            Some(p) => cur = p,
            None => return Ok(None),
        }
    }
}

fn resolve_lazy(table: &TableRef, name: &str, raw: &str, sh: &Rc<Shared>) -> EvalResult<Value> {
    {
        let mut t = table.borrow_mut();
        if t.resolving.contains(name) {
            let mut chain = t.recursive.clone();
            chain.push(name.to_string());
            return Err(EvalError::new(
                ErrorKind::Xacro,
                format!(
                    "circular variable definition: {}\nConsider disabling lazy evaluation via lazy_eval=\"false\"",
                    chain.join(" -> ")
                ),
            ));
        }
        let depth = sh.lazy_depth.get();
        if depth >= sh.limits.max_eval_depth {
            return Err(EvalError::limit(
                crate::diag::Limit::ExprEvalDepth,
                format!(
                    "lazy properties nested deeper than {} (`{name}` needs a property that needs another …; the reference xacro stops at about 150 with `maximum recursion depth exceeded`)",
                    sh.limits.max_eval_depth
                ),
            ));
        }
        sh.lazy_depth.set(depth + 1);
        t.recursive.push(name.to_string());
        t.resolving.insert(name.to_string());
    }
    let result = eval_in(raw, table, sh).map(literal_typed);
    sh.lazy_depth.set(sh.lazy_depth.get().saturating_sub(1));
    let mut t = table.borrow_mut();
    t.resolving.remove(name);
    if t.recursive.last().is_some_and(|r| r == name) {
        t.recursive.pop();
    } else {
        t.recursive.retain(|r| r != name);
    }
    let v = result?;
    t.vars.insert(Rc::from(name), Entry::Val(v.clone()));
    Ok(v)
}

/// `_eval_literal` applied to a typed value (only strings change).
pub fn literal_typed(v: Value) -> Value {
    match &v {
        Value::Str(s) => eval::typed_literal(s).unwrap_or(v),
        _ => v,
    }
}

/// A raw entry lookup (blocks, namespaces) along the chain.
pub fn get_entry(table: &TableRef, name: &str) -> Option<Entry> {
    let mut cur = table.clone();
    loop {
        if let Some(e) = cur.borrow().vars.get(name) {
            return Some(e.clone());
        }
        let parent = cur.borrow().parent.clone()?;
        cur = parent;
    }
}

/// `name in table`: the chain or the builtins.
pub fn contains(table: &TableRef, name: &str) -> bool {
    get_entry(table, name).is_some() || eval::is_global_symbol(name)
}

/// `Table._setitem`: literal-type strings; lazy strings stay unevaluated.
///
/// `name` is the key: a macro's parameter names are shared, not copied.
pub fn set_item(
    table: &TableRef,
    name: impl Into<Rc<str>> + AsRef<str>,
    entry: Entry,
    unevaluated: bool,
    sh: &Shared,
) {
    if eval::is_global_symbol(name.as_ref()) {
        let name = name.as_ref();
        sh.warn(format!("redefining global symbol: {name}"));
    }
    let entry = match entry {
        Entry::Val(v) => Entry::Val(literal_typed(v)),
        Entry::Lazy(raw) => match eval::typed_literal(&raw) {
            None if unevaluated => Entry::Lazy(raw),
            None => Entry::Val(Value::str(raw)),
            Some(Value::Str(s)) if unevaluated => Entry::Lazy(s.to_string()),
            Some(v) => Entry::Val(v),
        },
        e => e,
    };
    table.borrow_mut().vars.insert(name.into(), entry);
}

/// `del table[name]`: remove from every table up to the builtins.
pub fn remove(table: &TableRef, name: &str, sh: &Shared) {
    let mut cur = Some(table.clone());
    while let Some(t) = cur {
        t.borrow_mut().vars.remove(name);
        cur = t.borrow().parent.clone();
    }
    if eval::is_global_symbol(name) {
        sh.warn(format!("Cannot remove global symbol: {name}"));
    }
}

/// `table.top()`: the document-level table.
pub fn top(table: &TableRef) -> TableRef {
    let mut cur = table.clone();
    loop {
        let parent = cur.borrow().parent.clone();
        match parent {
            Some(p) => cur = p,
            None => return cur,
        }
    }
}
