//! The xacro expander: a port of the reference xacro 2.1.1's in-order
//! single pass (`eval_all`) onto a span-carrying DOM.
//!
//! Entry point: [`expand_file`]. The result keeps, for every output node,
//! the span of the xacro source node that produced it and the chain of
//! macro calls that led there ([`Expansion::call_chain`]).

mod dom;
mod error;
mod files;
mod include;
mod macros;
mod output;
mod params;
mod prefetch;
mod process;
mod props;
mod table;
pub mod write;

pub use error::XError;
pub use files::{DiskFiles, Files, MemoryFiles};
pub use params::parse_macro_arg;
pub use props::is_valid_name;

use crate::diag::codes;
use crate::diag::{Diagnostic, Limit};
use crate::source::{PackageResolver, SourceMap, Span};
use crate::xacro::eval::{Limits as EvalLimits, MessageLevel};
use crate::xml::{Document, ParseOptions};
use dom::{ChainId, DKind, Dom, Id};
use error::XResult;
use foldhash::HashMap;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;
use table::{Shared, TableRef};

/// Options of one expansion.
#[derive(Debug, Clone)]
pub struct ExpandOptions {
    /// `NAME:=VALUE` mappings (names starting with a single `_` are ignored, as in xacro).
    pub args: Vec<(String, String)>,
    /// Deepest element/expansion nesting.
    pub max_depth: usize,
    /// Deepest macro call nesting (recursion).
    pub max_macro_depth: usize,
    /// Deepest include nesting.
    pub max_include_depth: usize,
    /// Most DOM nodes created (output size).
    pub max_nodes: usize,
    /// Most directory entries one include glob may visit.
    pub max_glob_entries: usize,
    /// Expression limits.
    pub eval: EvalLimits,
    /// XML parse limits for every file read.
    pub parse: ParseOptions,
    /// `--root-dir`: `$(cwd)`.
    pub root_dir: PathBuf,
    /// The file name shown in the banner (the path as given by default).
    pub banner_name: Option<String>,
    /// Where included files, `load_yaml` files and `$(find)` packages come
    /// from ([`DiskFiles`] by default; [`MemoryFiles`] for no disk access).
    pub files: Arc<dyn Files>,
    /// Build [`Expansion::doc`] (the span-carrying document that lint and
    /// convert read); `false` when only the output text is needed.
    pub document: bool,
    /// The process exits right after this expansion (the `expand`
    /// command): the expander's DOM, tables and parsed files are left to
    /// the OS instead of being freed one allocation at a time. `false` in
    /// a library or a long-running process, where they must be freed.
    pub exit_after: bool,
    /// Read and parse included files ahead of the pass, on the calling
    /// thread (see `prefetch.rs`); the output is the same either way.
    pub prefetch: bool,
}

impl Default for ExpandOptions {
    fn default() -> Self {
        ExpandOptions {
            args: Vec::new(),
            max_depth: 2000,
            max_macro_depth: 500,
            max_include_depth: 100,
            max_nodes: 1_000_000,
            max_glob_entries: 100_000,
            eval: EvalLimits::default(),
            parse: ParseOptions::default(),
            root_dir: PathBuf::from("."),
            banner_name: None,
            files: Arc::new(DiskFiles::default()),
            document: true,
            exit_after: false,
            prefetch: true,
        }
    }
}

/// One macro call in a chain.
#[derive(Debug, Clone)]
pub struct Chain {
    /// The enclosing chain (0 = top level).
    pub parent: ChainId,
    pub macro_name: String,
    /// Where the macro was defined.
    pub def_span: Span,
    /// Where it was called.
    pub call_span: Span,
}

/// The result of [`expand_file`].
#[derive(Debug)]
pub struct Expansion {
    /// The expanded document (spans point into the xacro sources); `None`
    /// after an error or without [`ExpandOptions::document`].
    pub doc: Option<Document>,
    /// The output text as the reference writes it (banner + pretty XML).
    pub text: Option<String>,
    /// Errors and warnings.
    pub diags: Vec<Diagnostic>,
    /// Macro call chains; index 0 is the top level.
    pub chains: Vec<Chain>,
    /// For each node of `doc` (by index), its chain.
    pub node_chain: Vec<ChainId>,
    /// Files read (includes and YAML).
    pub deps: Vec<PathBuf>,
}

impl Expansion {
    /// The call sites (innermost first) that produced node `id` of `doc`.
    pub fn call_chain(&self, id: crate::xml::NodeId) -> Vec<&Chain> {
        let mut out = Vec::new();
        let mut c = self.node_chain.get(id.0 as usize).copied().unwrap_or(0);
        while c != 0 {
            let Some(ch) = self.chains.get(c as usize) else {
                break;
            };
            out.push(ch);
            c = ch.parent;
        }
        out
    }
}

/// A macro definition.
pub(crate) struct Macro {
    name: String,
    body: Id,
    params: Vec<Rc<str>>,
    defaults: HashMap<String, (Option<String>, Option<String>)>,
    def_span: Span,
}

pub(crate) enum MEntry {
    Macro(Rc<Macro>),
    Ns(MTableRef),
}

impl Clone for MEntry {
    fn clone(&self) -> Self {
        match self {
            MEntry::Macro(m) => MEntry::Macro(m.clone()),
            MEntry::Ns(t) => MEntry::Ns(t.clone()),
        }
    }
}

/// A macro table (macros are scoped like properties).
#[derive(Default)]
pub(crate) struct MTable {
    map: HashMap<String, MEntry>,
    parent: Option<MTableRef>,
}

pub(crate) type MTableRef = Rc<RefCell<MTable>>;

fn new_mtable(parent: Option<MTableRef>) -> MTableRef {
    Rc::new(RefCell::new(MTable {
        map: HashMap::default(),
        parent,
    }))
}

fn mget(t: &MTableRef, name: &str) -> Option<MEntry> {
    let mut cur = t.clone();
    loop {
        if let Some(e) = cur.borrow().map.get(name) {
            return Some(e.clone());
        }
        let p = cur.borrow().parent.clone()?;
        cur = p;
    }
}

/// The expander state.
pub(crate) struct Expander<'a> {
    dom: Dom,
    sh: Rc<Shared>,
    sources: &'a mut SourceMap,
    /// Where included files read ahead are left ([`prefetch::Prefetch`]).
    prefetch: Option<&'a prefetch::Prefetch>,
    opts: ExpandOptions,
    macrostack: Vec<(Rc<Macro>, Span)>,
    chains: Vec<Chain>,
    depth: usize,
    singleton: Option<Id>,
    diags: Vec<Diagnostic>,
    declared_args: Vec<(String, Span)>,
    ns_macro_tables: Vec<MTableRef>,
    /// The symbol tables of `<xacro:include ns=…>`: each points at its
    /// parent, which holds it, so they are emptied when the run ends.
    ns_symbol_tables: Vec<TableRef>,
    /// Files parsed so far, by path (a file included twice is parsed once).
    parsed: HashMap<PathBuf, Parsed>,
    /// Reused for the text of every evaluated attribute and text node.
    buf: String,
}

/// One parsed file.
struct Parsed {
    text: crate::source::Text,
    file: crate::source::FileId,
    doc: Rc<Document>,
    warnings: Vec<Diagnostic>,
}

impl Drop for Expander<'_> {
    /// Breaks the reference cycles of the namespace tables (table → parent
    /// → `Entry::Ns(table)`, or a property holding its own namespace),
    /// which would otherwise leak every table of the run.
    fn drop(&mut self) {
        for t in self.ns_symbol_tables.drain(..) {
            if let Ok(mut t) = t.try_borrow_mut() {
                t.clear();
            }
        }
    }
}

/// Expand the xacro file at `path`.
pub fn expand_file(
    path: &Path,
    sources: &mut SourceMap,
    resolver: &PackageResolver,
    opts: &ExpandOptions,
) -> Expansion {
    let text = match opts.files.read_to_string(path) {
        Ok(t) => t,
        Err(e) => {
            let d = match crate::source::ReadError::from_io(&e).and_then(|r| r.limit_message(path))
            {
                Some(limit) => crate::diag::Limit::diagnostic(limit),
                None => Diagnostic::new(codes::IO_ERROR, format!("{}: {e}", path.display())),
            };
            return Expansion {
                doc: None,
                text: None,
                diags: vec![d.in_file(path.display().to_string())],
                chains: Vec::new(),
                node_chain: Vec::new(),
                deps: Vec::new(),
            };
        }
    };
    expand_text(path, text, sources, resolver, opts)
}

/// Stack for the expansion thread: the pass is recursive (as the
/// reference's is), bounded by [`ExpandOptions::max_depth`].
const EXPAND_STACK: usize = 256 << 20;

/// Expand xacro `text` that was read from `path`.
///
/// Runs on a thread of its own with a large stack, so that the depth
/// limits, not the caller's stack size, bound the recursion.
pub fn expand_text(
    path: &Path,
    text: String,
    sources: &mut SourceMap,
    resolver: &PackageResolver,
    opts: &ExpandOptions,
) -> Expansion {
    let ahead = prefetch::Prefetch::default();
    let ahead = &ahead;
    std::thread::scope(|s| {
        let job = std::thread::Builder::new()
            .name("xacro-expand".into())
            .stack_size(EXPAND_STACK)
            .spawn_scoped(s, move || {
                let _end = EndPrefetch(ahead);
                let prefetch = opts.prefetch.then_some(ahead);
                expand_here(path, text, sources, resolver, prefetch, opts)
            });
        if job.is_ok() && opts.prefetch {
            // A panic while reading ahead (a bug) must not unwind into the
            // caller: the pass, which reads what was not read ahead, goes on
            // and reports as it would have.
            let serve = || ahead.serve(&*opts.files, resolver, &opts.parse);
            let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(serve));
        }
        match job {
            Ok(h) => h.join().unwrap_or_else(|_| Expansion {
                doc: None,
                text: None,
                diags: vec![
                    Diagnostic::new(codes::XACRO_ERROR, "internal error while expanding xacro")
                        .in_file(path.display().to_string()),
                ],
                chains: Vec::new(),
                node_chain: Vec::new(),
                deps: Vec::new(),
            }),
            Err(e) => {
                let mut x = Expansion {
                    doc: None,
                    text: None,
                    diags: vec![],
                    chains: Vec::new(),
                    node_chain: Vec::new(),
                    deps: Vec::new(),
                };
                x.diags.push(
                    Diagnostic::new(
                        codes::XACRO_ERROR,
                        format!("cannot start the expansion thread: {e}"),
                    )
                    .in_file(path.display().to_string()),
                );
                x
            }
        }
    })
}

/// Ends the fetching ahead when the expansion ends, even by a panic.
struct EndPrefetch<'a>(&'a prefetch::Prefetch);

impl Drop for EndPrefetch<'_> {
    fn drop(&mut self) {
        self.0.end();
    }
}

/// What the expansion thread's heap is grown by before its many small
/// allocations ([`crate::source::warm_heap`]): 144 `mprotect` calls in
/// expanding PR2 became 20.
const WARM_BYTES: usize = 12 * (96 << 10);

fn expand_here(
    path: &Path,
    text: String,
    sources: &mut SourceMap,
    resolver: &PackageResolver,
    prefetch: Option<&prefetch::Prefetch>,
    opts: &ExpandOptions,
) -> Expansion {
    crate::source::warm_heap(WARM_BYTES);
    let args = opts
        .args
        .iter()
        .filter(|(k, _)| k.len() < 2 || !k.starts_with('_') || k.starts_with("__"))
        .cloned()
        .collect();
    let sh = Rc::new(Shared {
        args: RefCell::new(args),
        used_args: RefCell::default(),
        filestack: RefCell::new(vec![path.to_path_buf()]),
        deps: RefCell::default(),
        messages: RefCell::default(),
        resolver: resolver.clone(),
        limits: opts.eval,
        root_dir: opts.root_dir.clone(),
        files: opts.files.clone(),
        lazy_depth: std::cell::Cell::new(0),
        found: RefCell::default(),
    });
    let mut x = Expander {
        dom: Dom::for_text_only(!opts.document),
        sh: sh.clone(),
        sources,
        prefetch,
        opts: opts.clone(),
        macrostack: Vec::new(),
        chains: vec![Chain {
            parent: 0,
            macro_name: String::new(),
            def_span: Span::default(),
            call_span: Span::default(),
        }],
        depth: 0,
        singleton: None,
        diags: Vec::new(),
        declared_args: Vec::new(),
        ns_macro_tables: Vec::new(),
        ns_symbol_tables: Vec::new(),
        parsed: HashMap::default(),
        buf: String::new(),
    };
    let result = x.run(path, text);
    x.flush_messages(None);
    let deps = sh.deps.borrow().clone();
    let out = finish(&mut x, result, path, opts, deps);
    if opts.exit_after {
        // Freeing the DOM, the tables and the parsed files was 7% of
        // expanding PR2; the process is about to exit.
        crate::xacro::eval::forget_parse_cache();
        std::mem::forget(x);
    }
    out
}

/// The [`Expansion`] of a finished run.
fn finish(
    x: &mut Expander<'_>,
    result: XResult<Vec<Id>>,
    path: &Path,
    opts: &ExpandOptions,
    deps: Vec<PathBuf>,
) -> Expansion {
    match result {
        Ok(top) => {
            x.post_checks(&top);
            let banner = opts
                .banner_name
                .clone()
                .unwrap_or_else(|| path.display().to_string());
            let text = write::to_pretty(&x.dom, &top, &banner);
            let (doc, node_chain) = if opts.document {
                let (d, c) = output::to_document(&x.dom, &top, x.sources, path);
                (Some(d), c)
            } else {
                (None, Vec::new())
            };
            Expansion {
                doc,
                text: Some(text),
                diags: std::mem::take(&mut x.diags),
                chains: std::mem::take(&mut x.chains),
                node_chain,
                deps,
            }
        }
        Err(e) => {
            let mut d = Diagnostic::new(e.code, e.message.clone()).at_opt(e.span);
            if e.span.is_none() {
                d = d.in_file(path.display().to_string());
            }
            for n in &e.notes {
                d = d.note(n.clone());
            }
            if let Some(h) = e.help.clone() {
                d = d.help(h);
            }
            x.diags.push(d);
            Expansion {
                doc: None,
                text: None,
                diags: std::mem::take(&mut x.diags),
                chains: std::mem::take(&mut x.chains),
                node_chain: Vec::new(),
                deps,
            }
        }
    }
}

/// The code of a file that is not XML: binary, or text that is not markup.
fn not_xml_code(n: &crate::source::NotXml) -> crate::diag::Code {
    if n.binary {
        codes::NOT_UTF8
    } else {
        codes::XML_SYNTAX
    }
}

impl Expander<'_> {
    fn run(&mut self, path: &Path, text: String) -> XResult<Vec<Id>> {
        let (top, root) = self.parse_top(path, text)?;
        let symbols: TableRef = table::new_table(None, false);
        let macros = new_mtable(None);
        if let Some(tns) = self
            .dom
            .attr(root, "xacro:targetNamespace")
            .map(str::to_string)
        {
            if !tns.is_empty() {
                let span = self.dom.attr_span(root, "xacro:targetNamespace");
                self.dom.remove_attr(root, "xacro:targetNamespace");
                let tns = self.dom.make(&tns);
                self.dom.set_attr(root, "xmlns", tns, span);
            }
        }
        self.eval_all(root, &macros, &symbols)?;
        Ok(top)
    }

    /// Parse the top-level file: all top-level nodes and the root.
    fn parse_top(&mut self, path: &Path, text: String) -> XResult<(Vec<Id>, Id)> {
        if let Some(n) = crate::source::not_xml(&text) {
            // About the whole file: at its start, in an empty source, so
            // nothing of it is quoted.
            let id = self
                .sources
                .add(path.display().to_string(), Some(path.to_path_buf()), "");
            let span = Some(crate::source::Span::point(id, 0));
            return Err(XError::new(not_xml_code(&n), n.message, span));
        }
        let (doc, _) = self.parse_doc(path, text.into(), None)?;
        if let Some(p) = self.prefetch {
            p.begin(path, &doc);
        }
        let (top, root) = self.dom.import(&doc, 0);
        let root = root.ok_or_else(|| XError::new(codes::XML_SYNTAX, "no root element", None))?;
        Ok((top, root))
    }

    /// Parse an included file and return its root element.
    fn parse_file(
        &mut self,
        path: &Path,
        text: crate::source::Text,
        early: Option<prefetch::Early>,
        chain: ChainId,
    ) -> XResult<Id> {
        // (a parse made ahead was of a text already found to be XML)
        if let Some(n) = early
            .is_none()
            .then(|| crate::source::not_xml(&text))
            .flatten()
        {
            // Named, not quoted; the error points at the include.
            let msg = format!("{}: {}", path.display(), n.message);
            return Err(XError::new(not_xml_code(&n), msg, None));
        }
        let (doc, _) = self.parse_doc(path, text, early)?;
        let (_, root) = self.dom.import(&doc, chain);
        root.ok_or_else(|| XError::new(codes::XML_SYNTAX, "no root element", None))
    }

    /// Parse `text`, the file at `path`, or take `early`, its parse made
    /// ahead of time.
    fn parse_doc(
        &mut self,
        path: &Path,
        text: crate::source::Text,
        early: Option<prefetch::Early>,
    ) -> XResult<(Rc<Document>, crate::source::FileId)> {
        // A file included again with the same text is parsed once; its
        // warnings are reported again, as a new parse would.
        if let Some(p) = self.parsed.get(path) {
            if *p.text == *text {
                let (doc, id, warnings) = (p.doc.clone(), p.file, p.warnings.clone());
                self.diags.extend(warnings);
                return Ok((doc, id));
            }
        }
        let id = self.sources.add(
            path.display().to_string(),
            Some(path.to_path_buf()),
            text.clone(),
        );
        let (doc, diags) = match early {
            Some(e) => {
                let (doc, diags) = e.into_parts(id);
                (Some(doc), diags)
            }
            None => crate::xml::parse(&text, id, &self.opts.parse),
        };
        let mut warnings = Vec::new();
        for d in diags {
            if d.is_error() || d.code == codes::UNBOUND_PREFIX {
                let mut e = XError::new(
                    if d.code == codes::UNBOUND_PREFIX {
                        codes::XML_SYNTAX
                    } else {
                        d.code
                    },
                    if d.code == codes::UNBOUND_PREFIX {
                        format!("XML parsing error: unbound prefix: {}", d.message)
                    } else {
                        format!("XML parsing error: {}", d.message)
                    },
                    d.span,
                );
                e.help = d.help.clone().or_else(|| {
                    Some("check that the XML is well-formed and declares xmlns:xacro=\"http://www.ros.org/wiki/xacro\"".into())
                });
                return Err(e);
            }
            warnings.push(d);
        }
        let doc = doc.ok_or_else(|| XError::new(codes::XML_SYNTAX, "XML parsing error", None))?;
        let doc = Rc::new(doc);
        self.diags.extend(warnings.iter().cloned());
        self.parsed.insert(
            path.to_path_buf(),
            Parsed {
                text,
                file: id,
                doc: doc.clone(),
                warnings,
            },
        );
        Ok((doc, id))
    }

    /// An error at node `n` with the macro/include stack as notes.
    fn err(&self, n: Id, msg: impl Into<String>) -> Box<XError> {
        let mut e = XError::new(codes::XACRO_ERROR, msg, Some(self.dom.span(n)));
        e.notes = self.location_notes();
        e
    }

    /// A resource-limit error.
    fn limit(&self, n: Id, limit: Limit, what: impl std::fmt::Display) -> Box<XError> {
        let mut e = self.err(n, limit.message(what));
        e.code = codes::RESOURCE_LIMIT;
        e.help = Some(limit.help());
        e
    }

    /// `when instantiating macro: m (file:line)` / `instantiated from: …`.
    fn location_notes(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (i, (m, call)) in self.macrostack.iter().rev().enumerate() {
            let lead = if i == 0 { "in macro" } else { "inside macro" };
            out.push(format!(
                "{lead} `{}` (defined at {}), called from {}",
                m.name,
                self.describe_span(m.def_span),
                self.describe_span(*call)
            ));
        }
        let stack = self.sh.filestack.borrow();
        for (i, f) in stack.iter().rev().enumerate() {
            if i > 0 {
                out.push(format!("included from: {}", f.display()));
            }
        }
        out
    }

    /// `file:line:col` of a span.
    fn describe_span(&self, s: Span) -> String {
        match self.sources.get(s.file) {
            Some(f) => {
                let lc = f.line_col(s.start as usize);
                format!("{}:{}:{}", f.name, lc.line, lc.col)
            }
            None => "?".into(),
        }
    }

    /// A warning at node `n`.
    fn warn_at(&mut self, code: crate::diag::Code, n: Id, msg: impl Into<String>) {
        let d = Diagnostic::new(code, msg).at(self.dom.span(n));
        self.diags.push(d);
    }

    /// Turn queued messages (`xacro.warning()`, table warnings) into diagnostics.
    fn flush_messages(&mut self, at: Option<Id>) {
        let msgs: Vec<_> = std::mem::take(&mut *self.sh.messages.borrow_mut());
        for m in msgs {
            if m.level == MessageLevel::Location {
                continue;
            }
            let mut d = match m.level {
                MessageLevel::Warning => Diagnostic::new(codes::XACRO_WARNING, m.text),
                // `xacro.error()` does not stop the expansion: XA006's warning.
                MessageLevel::Error => Diagnostic::secondary(codes::XACRO_MESSAGE, m.text),
                _ => Diagnostic::new(codes::XACRO_MESSAGE, m.text),
            };
            d = d.at_opt(at.map(|n| self.dom.span(n)));
            self.diags.push(d);
        }
    }

    /// The reference's single `_empty_text_node` ("\n\n").
    fn singleton(&mut self) -> Id {
        if let Some(s) = self.singleton {
            return s;
        }
        let text = self.dom.make("\n\n");
        let s = self.dom.alloc(DKind::Text(text), Span::default(), 0);
        self.singleton = Some(s);
        s
    }

    fn check_size(&mut self, n: Id) -> XResult<()> {
        if self.dom.len() > self.opts.max_nodes {
            return Err(self.limit(
                n,
                Limit::MaxExpandNodes,
                format!("expansion exceeds {} nodes", self.opts.max_nodes),
            ));
        }
        Ok(())
    }

    /// Warnings for what the reference silently accepts.
    fn post_checks(&mut self, top: &[Id]) {
        let used = self.sh.used_args.borrow().clone();
        let mut seen = std::collections::HashSet::new();
        for (name, span) in self.declared_args.clone() {
            if !used.contains(&name) && seen.insert(name.clone()) {
                self.diags.push(
                    Diagnostic::new(
                        codes::XACRO_UNUSED_ARG,
                        format!("xacro:arg `{name}` is never used"),
                    )
                    .at(span)
                    .help(format!(
                        "read it with $(arg {name}) or remove the declaration"
                    )),
                );
            }
        }
        let Some(&root) = top.iter().find(|&&t| self.dom.is_element(t)) else {
            return;
        };
        let has_content = self
            .dom
            .children(root)
            .any(|c| matches!(self.dom.tag(c), Some("link" | "joint")));
        if self.dom.tag(root) == Some("robot") && !has_content {
            self.diags.push(
                Diagnostic::new(
                    codes::XACRO_EMPTY,
                    "the expansion produced a robot without links or joints",
                )
                .at(self.dom.span(root))
                .help("a file that only defines macros must be included and its macros called"),
            );
        }
    }
}
