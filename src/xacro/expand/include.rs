//! `<xacro:include>` (`process_include`, `get_include_files`) and
//! namespace lifting (`import_xml_namespaces`).

use super::dom::{DAttr, Id};
use super::error::{XError, XResult};
use super::table::{Entry, TableRef, eval_in, new_table, set_item};
use super::{Expander, MEntry, MTableRef, codes, new_mtable};
use crate::diag::Limit;
use crate::xacro::eval::{Value, get_boolean_value, py_str};
use std::path::{Path, PathBuf};

impl Expander<'_> {
    pub(super) fn process_include(
        &mut self,
        elt: Id,
        macros: &MTableRef,
        symbols: &TableRef,
    ) -> XResult<()> {
        let [spec] = self.check_attrs(elt, ["filename"], ["ns", "optional"])?;
        let ns = self.dom.attr(elt, "ns").map(str::to_string);
        let optional = self.dom.attr(elt, "optional").map(str::to_string);
        let (ns_macros, ns_symbols) = match ns.filter(|s| !s.is_empty()) {
            Some(ns) => {
                let name = self.eval_attr_str(elt, "ns", ns, symbols)?;
                let m = new_mtable(None);
                self.ns_macro_tables.push(m.clone());
                macros
                    .borrow_mut()
                    .map
                    .insert(name.clone(), MEntry::Ns(m.clone()));
                let s = new_table(Some(symbols.clone()), true);
                self.ns_symbol_tables.push(s.clone());
                set_item(symbols, name.as_str(), Entry::Ns(s.clone()), true, &self.sh);
                (m, s)
            }
            None => (macros.clone(), symbols.clone()),
        };
        let optional = match &optional {
            Some(o) => get_boolean_value(&Value::str(o), o)
                .map_err(|e| self.eval_error(e, self.dom.attr_span(elt, "optional")))?,
            None => false,
        };
        if self.dom.first_child_element(elt).is_some() {
            self.warn_at(
                codes::XACRO_WARNING,
                elt,
                "Child elements of a <xacro:include> tag are ignored",
            );
        }
        let mut included = Vec::new();
        for file in self.include_files(elt, &spec, symbols)? {
            if self.sh.filestack.borrow().len() > self.opts.max_include_depth {
                return Err(self.limit(
                    elt,
                    Limit::MaxIncludeDepth,
                    format!(
                        "includes nested deeper than {} (recursive include?)",
                        self.opts.max_include_depth
                    ),
                ));
            }
            let root = match self.load_include(elt, &file)? {
                Some(r) => r,
                None if optional => continue,
                None => {
                    return Err(self.err(
                        elt,
                        format!("No such file or directory: {}", file.display()),
                    ));
                }
            };
            self.sh.filestack.borrow_mut().push(file.clone());
            let r = self.eval_all(root, &ns_macros, &ns_symbols);
            self.sh.filestack.borrow_mut().pop();
            r?;
            included.push(root);
            if let Some(p) = self.dom.parent(elt) {
                let attrs = self.dom.attrs(root).to_vec();
                self.import_xml_namespaces(p, &attrs);
            }
        }
        self.remove_previous_comments(elt);
        self.dom.replace_node(elt, &included, true);
        Ok(())
    }

    fn include_files(&self, elt: Id, spec: &str, symbols: &TableRef) -> XResult<Vec<PathBuf>> {
        let v = eval_in(spec, symbols, &self.sh)
            .map_err(|e| self.eval_error(e, self.dom.attr_span(elt, "filename")))?;
        let path = self.sh.abs_filename_spec(&py_str(&v));
        let s = path.to_string_lossy();
        if s.contains(['*', '[', '?']) {
            let max = self.opts.max_glob_entries;
            let mut found = self.sh.files.glob_bounded(&path, max).map_err(|n| {
                self.limit(
                    elt,
                    Limit::MaxGlobEntries,
                    format!("the include pattern \"{s}\" visits more than {n} directory entries"),
                )
            })?;
            found.sort();
            if found.is_empty() {
                self.sh.warn(format!(
                    "Include tag's filename spec \"{s}\" matched no files."
                ));
            }
            return Ok(found);
        }
        Ok(vec![path])
    }

    /// Read and parse an included file; `Ok(None)` if it does not exist.
    fn load_include(&mut self, elt: Id, file: &Path) -> XResult<Option<Id>> {
        let (read, early) = match self.prefetch.and_then(|p| p.take(file)) {
            Some(f) => (f.text, f.early),
            None => (self.sh.files.read_to_string(file).map(Into::into), None),
        };
        let text = match read {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => {
                return Err(
                    match crate::source::ReadError::from_io(&e).and_then(|r| r.too_large(file)) {
                        Some(what) => self.limit(elt, crate::diag::Limit::MaxFileSize, what),
                        None => self.err(elt, format!("{}: {e}", file.display())),
                    },
                );
            }
        };
        self.sh.deps.borrow_mut().push(file.to_path_buf());
        let chain = self.dom.chain(elt);
        match self.parse_file(file, text, early, chain) {
            Ok(root) => Ok(Some(root)),
            Err(mut e) => {
                e.notes.push(format!(
                    "included from {}",
                    self.describe_span(self.dom.span(elt))
                ));
                // An error with no place of its own (the file is not XML)
                // points at the include.
                e.span = e.span.or(Some(self.dom.span(elt)));
                Err(e)
            }
        }
    }

    /// `import_xml_namespaces(parent, attributes)`.
    pub(super) fn import_xml_namespaces(&mut self, parent: Id, attrs: &[DAttr]) {
        for a in attrs {
            let (name, value) = (self.dom.s(a.name), self.dom.s(a.value));
            if !name.starts_with("xmlns:") {
                continue;
            }
            match self.dom.attr(parent, name) {
                Some(old) if old != value => {
                    let msg = format!(
                        "inconsistent namespace redefinitions for {name}:\n old: {old}\n new: {value}"
                    );
                    self.warn_at(codes::XACRO_WARNING, parent, msg);
                }
                _ => self.dom.set_attr_named(parent, a.name, a.value, a.span),
            }
        }
    }
}

/// Python `glob.glob` for `*`, `?` and `[…]` (hidden files need an explicit
/// dot). `Err(n)` when it would visit more than `max_entries` directory
/// entries or candidate paths (`/*/*/*/*/*/*/*/*` walks the whole disk).
pub fn glob(pattern: &Path, max_entries: usize) -> Result<Vec<PathBuf>, usize> {
    let mut visited = 0usize;
    let mut bases = vec![PathBuf::new()];
    for comp in pattern.components() {
        let c = comp.as_os_str().to_string_lossy().into_owned();
        let magic = c.contains(['*', '?', '[']);
        let pat: Vec<char> = c.chars().collect();
        let mut next = Vec::new();
        for b in &bases {
            if !magic {
                next.push(b.join(&c));
                continue;
            }
            let dir = if b.as_os_str().is_empty() {
                Path::new(".")
            } else {
                b.as_path()
            };
            let Ok(rd) = std::fs::read_dir(dir) else {
                continue;
            };
            for e in rd.flatten() {
                visited += 1;
                if visited > max_entries {
                    return Err(max_entries);
                }
                let n = e.file_name().to_string_lossy().into_owned();
                if n.starts_with('.') && !c.starts_with('.') {
                    continue;
                }
                if fnmatch(&n.chars().collect::<Vec<_>>(), &pat) {
                    next.push(b.join(&n));
                }
            }
        }
        bases = next;
    }
    Ok(bases.into_iter().filter(|p| p.exists()).collect())
}

/// Shell-style matching of one path component, in time proportional to
/// the product of the lengths (a pattern like `*a*a*a*a*b` would otherwise
/// backtrack exponentially).
pub(super) fn fnmatch(name: &[char], pat: &[char]) -> bool {
    let mut memo = vec![None; (name.len() + 1) * (pat.len() + 1)];
    fnmatch_at(name, pat, 0, 0, &mut memo)
}

fn fnmatch_at(name: &[char], pat: &[char], i: usize, j: usize, memo: &mut [Option<bool>]) -> bool {
    let slot = i * (pat.len() + 1) + j;
    if let Some(Some(r)) = memo.get(slot) {
        return *r;
    }
    let r = fnmatch_step(name, pat, i, j, memo);
    if let Some(m) = memo.get_mut(slot) {
        *m = Some(r);
    }
    r
}

/// One step of [`fnmatch`] at `name[i..]`, `pat[j..]`.
fn fnmatch_step(
    name: &[char],
    pat: &[char],
    i: usize,
    j: usize,
    memo: &mut [Option<bool>],
) -> bool {
    let rest = name.get(i..).unwrap_or(&[]);
    match pat.get(j) {
        None => rest.is_empty(),
        Some('*') => (i..=name.len()).any(|k| fnmatch_at(name, pat, k, j + 1, memo)),
        Some('?') => !rest.is_empty() && fnmatch_at(name, pat, i + 1, j + 1, memo),
        Some('[') => {
            let p = pat.get(j..).unwrap_or(&[]);
            let Some(close) = p.iter().skip(2).position(|&c| c == ']').map(|q| q + 2) else {
                return rest.first() == Some(&'[') && fnmatch_at(name, pat, i + 1, j + 1, memo);
            };
            let Some(&ch) = rest.first() else {
                return false;
            };
            let set = p.get(1..close).unwrap_or(&[]);
            let (neg, set) = match set.first() {
                Some('!') => (true, set.get(1..).unwrap_or(&[])),
                _ => (false, set),
            };
            let mut hit = false;
            let mut k = 0;
            while let Some(&a) = set.get(k) {
                if set.get(k + 1) == Some(&'-') && set.get(k + 2).is_some() {
                    let b = set.get(k + 2).copied().unwrap_or(a);
                    hit |= a <= ch && ch <= b;
                    k += 3;
                } else {
                    hit |= a == ch;
                    k += 1;
                }
            }
            hit != neg && fnmatch_at(name, pat, i + 1, j + close + 1, memo)
        }
        Some(&c) => rest.first() == Some(&c) && fnmatch_at(name, pat, i + 1, j + 1, memo),
    }
}

#[allow(dead_code)]
fn _types(_: XError) {}
