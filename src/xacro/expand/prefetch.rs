//! Included files read and parsed ahead of the expander, on the thread
//! that started it and would otherwise only wait for it.
//!
//! The expander is one thread (its pass is in order, like the
//! reference's). Reading and parsing the files it includes were a third
//! of expanding PR2 (50 includes), and need nothing from the pass when
//! the include's `filename` is known before it runs: literal text and
//! `$(find pkg)` only, at a place the pass always reaches
//! (not inside a `xacro:` element such as a macro or a conditional).
//! [`Prefetch::serve`] walks those includes depth first, in the order the
//! pass meets them, starting from the top file's (which the pass hands it,
//! [`Prefetch::begin`]), and leaves each file's text and parse in a slot.
//!
//! The pass still decides everything: it evaluates each `filename` itself
//! and asks for the file by the path it found ([`Prefetch::take`]). A file
//! fetched ahead is the one the pass would read (same [`Files`], same
//! parse options); a guess the pass does not ask for is never used. What
//! differs is only which thread read it, and the parse's file id, which
//! [`Early::into_parts`] changes to the one the source map gives.

use super::Files;
use super::table::{abs_filename_spec_in, find_from};
use crate::diag::Diagnostic;
use crate::source::{FileId, PackageResolver, Text};
use crate::xacro::eval::{Piece, lex_text};
use crate::xml::{Document, NodeId, NodeKind, ParseOptions};
use foldhash::HashMap;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::{Condvar, Mutex, MutexGuard, PoisonError};

/// The file id a file is parsed under ahead of time: no source map holds
/// that many files ([`FileId::new`] saturates).
const AHEAD: FileId = FileId::new(u32::MAX);

/// Most includes one run fetches ahead (each is a file read and parsed).
const MAX_AHEAD: usize = 10_000;

/// The state shared by the expander and the thread fetching for it.
#[derive(Default)]
pub(crate) struct Prefetch {
    state: Mutex<State>,
    changed: Condvar,
}

#[derive(Default)]
struct State {
    /// Includes still to fetch; the next is last.
    todo: Vec<Want>,
    slots: HashMap<PathBuf, Slot>,
    /// The expander handed over the top file's includes.
    begun: bool,
    /// The expander has finished: nothing more is wanted.
    ended: bool,
    fetched: usize,
}

/// An include found in a fetched file: its `filename` and the file it is in.
struct Want {
    spec: String,
    from: PathBuf,
}

enum Slot {
    /// Being read and parsed.
    Fetching,
    Ready(Box<Fetched>),
    /// Taken by the expander, or left for it to read.
    Gone,
}

/// A file read ahead: its text or the error reading it, and the parse.
pub(crate) struct Fetched {
    pub text: io::Result<Text>,
    /// `None` when the text is not XML ([`crate::source::not_xml`]) or
    /// could not be read: the expander reports that itself.
    pub early: Option<Early>,
}

/// A parse made ahead of time, under the file id [`AHEAD`].
pub(crate) struct Early {
    doc: Document,
    diags: Vec<Diagnostic>,
}

impl Early {
    /// The document and the parse's diagnostics, as parsing under `file`
    /// would have made them.
    pub fn into_parts(self, file: FileId) -> (Document, Vec<Diagnostic>) {
        let Early { mut doc, mut diags } = self;
        doc.move_to_file(file);
        for d in &mut diags {
            if let Some(s) = d.span.as_mut().filter(|s| s.file == AHEAD) {
                s.file = file;
            }
            for l in d.labels.iter_mut().filter(|l| l.span.file == AHEAD) {
                l.span.file = file;
            }
        }
        (doc, diags)
    }
}

fn lock(m: &Mutex<State>) -> MutexGuard<'_, State> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

impl Prefetch {
    /// The expander parsed the top file `top`, whose root has `doc`'s
    /// includes: fetching may start.
    pub fn begin(&self, top: &Path, doc: &Document) {
        let specs = static_includes(doc);
        let mut st = lock(&self.state);
        st.todo.extend(specs.into_iter().rev().map(|spec| Want {
            spec,
            from: top.to_path_buf(),
        }));
        st.begun = true;
        drop(st);
        self.changed.notify_all();
    }

    /// The expander has finished (or failed): fetching stops.
    pub fn end(&self) {
        lock(&self.state).ended = true;
        self.changed.notify_all();
    }

    /// The file at `path`, if it was fetched ahead; waits while it is being
    /// fetched. `None`: the expander reads it itself (and it is not
    /// fetched after this).
    pub fn take(&self, path: &Path) -> Option<Fetched> {
        let mut st = lock(&self.state);
        loop {
            match st.slots.get(path) {
                Some(Slot::Fetching) => {
                    st = self
                        .changed
                        .wait(st)
                        .unwrap_or_else(PoisonError::into_inner);
                }
                Some(Slot::Ready(_)) => {
                    return match st.slots.insert(path.to_path_buf(), Slot::Gone) {
                        Some(Slot::Ready(f)) => Some(*f),
                        _ => None,
                    };
                }
                Some(Slot::Gone) => return None,
                None => {
                    st.slots.insert(path.to_path_buf(), Slot::Gone);
                    return None;
                }
            }
        }
    }

    /// Fetch includes until none is left or the expander has finished.
    /// Runs on its own thread, beside the expander's.
    pub fn serve(&self, files: &dyn Files, resolver: &PackageResolver, parse: &ParseOptions) {
        let _end = EndOnDrop(self);
        while let Some(want) = self.next_want() {
            let Some(path) = predict(files, resolver, &want) else {
                continue;
            };
            {
                let mut st = lock(&self.state);
                if st.slots.contains_key(&path) || st.fetched >= MAX_AHEAD {
                    continue;
                }
                st.fetched += 1;
                st.slots.insert(path.clone(), Slot::Fetching);
            }
            let fetched = fetch(files, &path, parse);
            let nested = fetched
                .early
                .as_ref()
                .map(|e| static_includes(&e.doc))
                .unwrap_or_default();
            let mut st = lock(&self.state);
            st.todo.extend(nested.into_iter().rev().map(|spec| Want {
                spec,
                from: path.clone(),
            }));
            st.slots.insert(path, Slot::Ready(Box::new(fetched)));
            drop(st);
            self.changed.notify_all();
        }
    }

    /// The next include to fetch; `None` when the work is done.
    fn next_want(&self) -> Option<Want> {
        let mut st = lock(&self.state);
        loop {
            if st.ended {
                return None;
            }
            if let Some(w) = st.todo.pop() {
                return Some(w);
            }
            if st.begun {
                return None;
            }
            st = self
                .changed
                .wait(st)
                .unwrap_or_else(PoisonError::into_inner);
        }
    }
}

/// Whatever way [`Prefetch::serve`] returns, a file still marked as being
/// fetched is left to the expander, which may be waiting for it.
struct EndOnDrop<'a>(&'a Prefetch);

impl Drop for EndOnDrop<'_> {
    fn drop(&mut self) {
        let mut st = lock(&self.0.state);
        for slot in st.slots.values_mut() {
            if matches!(slot, Slot::Fetching) {
                *slot = Slot::Gone;
            }
        }
        st.ended = true;
        drop(st);
        self.0.changed.notify_all();
    }
}

/// Read and parse the file at `path` as the expander would.
fn fetch(files: &dyn Files, path: &Path, parse: &ParseOptions) -> Fetched {
    let text = match files.read_to_string(path) {
        Ok(t) => Text::from(t),
        Err(e) => {
            return Fetched {
                text: Err(e),
                early: None,
            };
        }
    };
    let early = crate::source::not_xml(&text).is_none().then(|| {
        let (doc, diags) = crate::xml::parse(&text, AHEAD, parse);
        doc.map(|doc| Early { doc, diags })
    });
    Fetched {
        text: Ok(text),
        early: early.flatten(),
    }
}

/// The path the expander will give the include `want`, when its
/// `filename` needs no evaluation: literal text and `$(find pkg)` only
/// (split by xacro's own lexer, [`lex_text`]), naming no glob. The path
/// and the package are resolved from the including file as the pass
/// resolves them ([`abs_filename_spec_in`], [`find_from`]).
fn predict(files: &dyn Files, resolver: &PackageResolver, want: &Want) -> Option<PathBuf> {
    let mut value = String::new();
    for piece in lex_text(&want.spec).ok()? {
        match piece {
            Piece::Text(t) => value.push_str(t),
            Piece::Extension(e) => {
                let mut words = e.split_whitespace();
                let (Some("find"), Some(pkg), None) = (words.next(), words.next(), words.next())
                else {
                    return None;
                };
                let from = find_from(Some(&want.from));
                let dir = files.find_package(resolver, pkg, from.as_deref())?;
                value.push_str(&dir.to_string_lossy());
            }
            Piece::Expr(_) => return None,
        }
    }
    if value.contains(['*', '[', '?']) {
        return None;
    }
    Some(abs_filename_spec_in(Some(&want.from), &value))
}

/// The `filename` of each `<xacro:include>` of `doc` that the pass always
/// reaches, in the order it meets them: under the root, through elements
/// that are not `xacro:` ones.
fn static_includes(doc: &Document) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack: Vec<NodeId> = doc.root.into_iter().collect();
    let mut top = true;
    while let Some(id) = stack.pop() {
        let Some(NodeKind::Element(e)) = doc.node(id) else {
            continue;
        };
        let name = e.name();
        if name == "xacro:include" {
            if let Some(f) = e.attr_value("filename") {
                out.push(f.to_string());
            }
            continue;
        }
        if name.starts_with("xacro:") && !top {
            continue;
        }
        top = false;
        let first = stack.len();
        stack.extend(e.children());
        if let Some(kids) = stack.get_mut(first..) {
            kids.reverse();
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::xacro::expand::MemoryFiles;

    fn doc(text: &str) -> Document {
        let text = Text::from(text.to_string());
        crate::xml::parse(&text, FileId::new(0), &ParseOptions::default())
            .0
            .unwrap()
    }

    /// Every node's span and every attribute's three spans.
    fn all_spans(d: &Document) -> Vec<String> {
        let Some(root) = d.root else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for n in d.descendants(root) {
            out.push(format!("{:?}", d.span(n)));
            if let Some(e) = d.element(n) {
                for a in e.attrs() {
                    out.push(format!(
                        "{:?} {:?} {:?}",
                        a.span(),
                        a.name_span(),
                        a.value_span()
                    ));
                }
            }
        }
        out
    }

    #[test]
    fn includes_the_pass_always_reaches_in_its_order() {
        let d = doc(r#"<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
            <xacro:include filename="a.xacro"/>
            <link name="l"><xacro:include filename="b.xacro"/></link>
            <xacro:if value="1"><xacro:include filename="no1.xacro"/></xacro:if>
            <xacro:macro name="m"><xacro:include filename="no2.xacro"/></xacro:macro>
            <xacro:include filename="$(find p)/c.xacro"/>
        </robot>"#);
        assert_eq!(
            static_includes(&d),
            ["a.xacro", "b.xacro", "$(find p)/c.xacro"]
        );
    }

    #[test]
    fn predicts_only_what_needs_no_evaluation() {
        let mut files = MemoryFiles::new();
        files.add_package("p", "/pk");
        let r = PackageResolver::default();
        let at = |spec: &str| {
            let w = Want {
                spec: spec.into(),
                from: PathBuf::from("d/top.xacro"),
            };
            predict(&files, &r, &w)
        };
        assert_eq!(at("x.xacro"), Some(PathBuf::from("d/x.xacro")));
        assert_eq!(at("/abs/x.xacro"), Some(PathBuf::from("/abs/x.xacro")));
        assert_eq!(
            at("$(find p)/u/x.xacro"),
            Some(PathBuf::from("/pk/u/x.xacro"))
        );
        assert_eq!(at("$(find q)/x.xacro"), None);
        assert_eq!(at("${d}/x.xacro"), None);
        assert_eq!(at("$(find p)/${x}.xacro"), None);
        assert_eq!(at("$(arg a)/x.xacro"), None);
        assert_eq!(at("*.xacro"), None);
        // xacro's lexer: an escaped `$(` is text, and `find` takes one word.
        assert_eq!(at("$$(x).xacro"), Some(PathBuf::from("d/$(x).xacro")));
        assert_eq!(at("$(find  p)/x.xacro"), Some(PathBuf::from("/pk/x.xacro")));
        assert_eq!(at("$(find p q)/x.xacro"), None);
        assert_eq!(at("${x"), None);
    }

    #[test]
    fn a_taken_file_is_parsed_as_under_its_own_id() {
        let mut files = MemoryFiles::new();
        files.insert(
            "d/a.xacro",
            "<a><b c='&amp;'/><!-- c --><d e='x&#10;y'/></a>",
        );
        let p = Prefetch::default();
        let top = doc(
            "<r xmlns:xacro='http://www.ros.org/wiki/xacro'><xacro:include filename='a.xacro'/></r>",
        );
        p.begin(Path::new("d/top.xacro"), &top);
        p.serve(
            &files,
            &PackageResolver::default(),
            &ParseOptions::default(),
        );
        let f = p.take(Path::new("d/a.xacro")).unwrap();
        let text = f.text.unwrap();
        let (d, diags) = f.early.unwrap().into_parts(FileId::new(3));
        let (want, want_diags) = crate::xml::parse(&text, FileId::new(3), &ParseOptions::default());
        assert_eq!(format!("{diags:?}"), format!("{want_diags:?}"));
        let want = want.unwrap();
        assert_eq!(all_spans(&d), all_spans(&want));
        assert_eq!(d.file, FileId::new(3));
        // taken once: a second include of the same file reads it again
        assert!(p.take(Path::new("d/a.xacro")).is_none());
        // never fetched: left to the expander, and not fetched after
        assert!(p.take(Path::new("d/other.xacro")).is_none());
    }

    /// Every xacro file of the repository (and PR2, whose 50 includes are
    /// what this is for) expands to the same text, diagnostics, document
    /// and source map with and without fetching ahead.
    #[test]
    fn expanding_with_and_without_fetching_ahead_agree() {
        use crate::source::SourceMap;
        use crate::xacro::expand::{ExpandOptions, expand_file};
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = crate::xml::repository_files(&["xacro"]);
        files.push(root.join("bench/pr2/share/pr2_description/robots/pr2.urdf.xacro"));
        let mut resolver = PackageResolver::new();
        resolver.add_package(
            "pr2_description",
            root.join("bench/pr2/share/pr2_description"),
        );
        let run = |path: &Path, prefetch: bool| {
            let mut sources = SourceMap::new();
            let opts = ExpandOptions {
                prefetch,
                ..ExpandOptions::default()
            };
            let x = expand_file(path, &mut sources, &resolver, &opts);
            let names: Vec<String> = (0..sources.len())
                .filter_map(|i| sources.get(FileId::new(i as u32)).map(|f| f.name.clone()))
                .collect();
            let doc = x
                .doc
                .as_ref()
                .map(|d| (crate::xml::write::to_string(d), all_spans(d)));
            (x.text, format!("{:?}", x.diags), doc, x.deps, names)
        };
        let mut included = 0;
        for f in &files {
            let on = run(f, true);
            assert_eq!(on, run(f, false), "{}", f.display());
            included += usize::from(on.4.len() > 1);
        }
        assert!(included >= 20, "only {included} files include others");
    }

    /// Reading ahead from PR2's top file, to the end, finds every file the
    /// pass includes, under the very path the pass gives it.
    #[test]
    fn every_include_of_pr2_is_predicted() {
        use crate::source::SourceMap;
        use crate::xacro::expand::{DiskFiles, ExpandOptions, expand_file};
        let share = Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/pr2/share");
        let top = share.join("pr2_description/robots/pr2.urdf.xacro");
        let mut resolver = PackageResolver::new();
        resolver.add_package("pr2_description", share.join("pr2_description"));
        let opts = ExpandOptions {
            prefetch: false,
            ..ExpandOptions::default()
        };
        let x = expand_file(&top, &mut SourceMap::new(), &resolver, &opts);
        assert!(x.text.is_some(), "{:?}", x.diags);
        let p = Prefetch::default();
        p.begin(&top, &doc(&std::fs::read_to_string(&top).unwrap()));
        p.serve(&DiskFiles::default(), &resolver, &ParseOptions::default());
        let st = lock(&p.state);
        let ready =
            |f: &PathBuf| matches!(st.slots.get(f), Some(Slot::Ready(r)) if r.early.is_some());
        let missed: Vec<_> = x.deps.iter().filter(|f| !ready(f)).collect();
        assert!(x.deps.len() >= 40, "{} includes", x.deps.len());
        assert!(missed.is_empty(), "not read ahead: {missed:?}");
    }

    /// Files whose reading panics for one name (a stand-in for a bug).
    #[derive(Debug)]
    struct Boom(MemoryFiles);

    impl Files for Boom {
        fn read_to_string(&self, path: &Path) -> io::Result<String> {
            assert!(
                !path.ends_with("boom.xacro"),
                "a bug reading {}",
                path.display()
            );
            self.0.read_to_string(path)
        }
        fn glob(&self, pattern: &Path) -> Vec<PathBuf> {
            self.0.glob(pattern)
        }
        fn find_package(&self, r: &PackageResolver, n: &str, f: Option<&Path>) -> Option<PathBuf> {
            self.0.find_package(r, n, f)
        }
    }

    /// A panic while reading ahead does not reach the caller: the pass
    /// meets the same bug and reports it as an internal error. (When the
    /// machine runs the pass first to the include, the pass meets the bug
    /// before the reading ahead does, and this passes either way.)
    #[test]
    fn a_panic_while_reading_ahead_stays_inside_the_expansion() {
        let mut files = MemoryFiles::new();
        // The thread reading ahead meets boom.xacro as soon as it has read
        // a.xacro, while the pass is still evaluating a.xacro's property.
        files.insert(
            "d/a.xacro",
            "<a xmlns:xacro='http://www.ros.org/wiki/xacro'>\
             <xacro:property name='slow' value='${len([i * i for i in range(200000)])}'/>\
             <x v='${slow}'/><xacro:include filename='boom.xacro'/></a>",
        );
        files.insert("d/boom.xacro", "<b/>");
        let top = "<r xmlns:xacro='http://www.ros.org/wiki/xacro'><xacro:include filename='a.xacro'/></r>";
        let x =
            super::super::files::expand_with(std::sync::Arc::new(Boom(files)), "d/top.xacro", top);
        assert!(x.text.is_none());
        assert!(
            x.diags.iter().any(|d| d.message.contains("internal error")),
            "{:?}",
            x.diags
        );
    }

    #[test]
    fn the_expander_ending_first_stops_the_fetching() {
        let files = MemoryFiles::new();
        let p = Prefetch::default();
        p.end();
        // returns at once, though nothing was begun
        p.serve(
            &files,
            &PackageResolver::default(),
            &ParseOptions::default(),
        );
        assert!(p.take(Path::new("x")).is_none());
    }
}
