//! A run's state: the source map, the package resolver and the limits,
//! and the steps every command shares (read a file, parse it, read the
//! robot, lint it).

use crate::analysis::Analysed;
use crate::diag::codes;
use crate::diag::{Diagnostic, Limit};
use crate::lint::{self, LintContext};
use crate::model::Robot;
use crate::source::{FileId, PackageResolver, Reader, SourceMap, Span, decode, decode_owned};
use crate::xacro::expand::DiskFiles;
use crate::xml::{self, Document, ParseOptions};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Resource limits (each has a CLI flag).
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Largest input file in bytes (`--max-file-size`).
    pub max_file_size: u64,
    pub xml: ParseOptions,
    /// Pulleys, wraps and analysis time of the tendon extension.
    pub tendon: crate::extension::TendonLimits,
    /// Random configurations the tendon clearance rule (T024) checks
    /// (`--clearance-samples`, at most `tendon_clearance::MAX_SAMPLES`).
    pub clearance_samples: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_file_size: crate::source::DEFAULT_MAX_FILE_SIZE,
            xml: ParseOptions::default(),
            tendon: crate::extension::TendonLimits::default(),
            clearance_samples: crate::lint::rules::tendon_clearance::SAMPLES,
        }
    }
}

/// What reading one file produced.
#[derive(Debug)]
pub struct Loaded {
    pub file: Option<FileId>,
    pub path: PathBuf,
    pub doc: Option<Document>,
    pub robot: Option<Robot>,
    /// Diagnostics from decoding, parsing and reading.
    pub diags: Vec<Diagnostic>,
    /// The file could not be read at all (missing, unreadable, too large).
    pub io_error: bool,
    /// For xacro input: the macro call chains of the expanded nodes.
    pub xacro: Option<XacroInfo>,
}

/// What the xacro expansion of a loaded file left for later diagnostics.
#[derive(Debug, Default)]
pub struct XacroInfo {
    /// Call chains (index 0 = top level).
    pub chains: Vec<crate::xacro::expand::Chain>,
    /// The chain of each node of the expanded document, by node index.
    pub node_chain: Vec<u32>,
}

/// Whether a file is xacro: a `.xacro` name, or an `xmlns:xacro` root in a
/// file that uses xacro (an `xacro:` element, `${…}` or `$(…)`). URDF
/// files that xacro generated keep the declaration but use nothing; they
/// are read as URDF, so `convert --to urdf` gives them back byte for byte.
pub fn is_xacro(path: Option<&Path>, text: &str) -> bool {
    if path.is_some_and(|p| p.extension().is_some_and(|e| e == "xacro")) {
        return true;
    }
    let declared = root_start_tag(text).is_some_and(|t| t.contains("xmlns:xacro"));
    declared && uses_xacro(text)
}

/// Whether text outside comments has an `xacro:` element, `${…}` or `$(…)`.
fn uses_xacro(text: &str) -> bool {
    let mut rest = text;
    loop {
        let (body, next) = match rest.find("<!--") {
            Some(i) => (
                &rest[..i],
                rest[i..].find("-->").map(|j| &rest[i + j + 3..]),
            ),
            None => (rest, None),
        };
        if body.contains("<xacro:") || body.contains("${") || body.contains("$(") {
            return true;
        }
        match next {
            Some(n) => rest = n,
            None => return false,
        }
    }
}

/// The text of the first start tag that is not a declaration, comment or PI.
fn root_start_tag(text: &str) -> Option<&str> {
    let mut rest = text;
    loop {
        let i = rest.find('<')?;
        rest = rest.get(i..)?;
        if rest.starts_with("<?") {
            rest = rest.get(rest.find("?>")? + 2..)?;
        } else if rest.starts_with("<!--") {
            rest = rest.get(rest.find("-->")? + 3..)?;
        } else if rest.starts_with("<!") {
            rest = rest.get(rest.find('>')? + 1..)?;
        } else {
            return rest.get(..rest.find('>')? + 1);
        }
    }
}

/// E001: a file that cannot be read at all.
fn io_error(msg: String) -> Diagnostic {
    Diagnostic::new(codes::IO_ERROR, msg)
}

#[derive(Debug, Default)]
pub struct Session {
    pub sources: SourceMap,
    pub resolver: Arc<PackageResolver>,
    pub limits: Limits,
    /// Options (`--arg NAME:=VALUE`, limits) for xacro input; its files
    /// are read through [`Session::reader`] ([`Session::set_expand`]).
    pub expand: crate::xacro::expand::ExpandOptions,
    /// Reads every file of the session (the size limit, regular files
    /// only) and records them, so a writer can refuse to overwrite one.
    pub reader: Reader,
    /// Whether each link and joint of a parsed URDF is forgotten once it
    /// is read into the model ([`Session::lint_only`]).
    forget_read: bool,
    /// Whether a large URDF may be read in two halves at once.
    parallel_read: bool,
}

impl Session {
    pub fn new(resolver: PackageResolver, limits: Limits) -> Session {
        Session::with_shared(Arc::new(resolver), limits)
    }

    /// A session sharing a resolver (and its package scan cache) with others,
    /// e.g. one session per file on worker threads.
    pub fn with_shared(resolver: Arc<PackageResolver>, limits: Limits) -> Session {
        Session::with_reader(resolver, limits, Reader::new(limits.max_file_size))
    }

    /// A session reading through `reader` (shared with the rest of a run,
    /// e.g. the configuration files).
    pub fn with_reader(resolver: Arc<PackageResolver>, limits: Limits, reader: Reader) -> Session {
        let expand = crate::xacro::expand::ExpandOptions {
            files: Arc::new(DiskFiles::new(reader.clone())),
            ..Default::default()
        };
        Session {
            sources: SourceMap::new(),
            resolver,
            limits,
            expand,
            reader,
            forget_read: false,
            parallel_read: false,
        }
    }

    /// The session of a command that never writes a tree it reads back:
    /// its files are parsed without the indentation between tags
    /// ([`ParseOptions::blank_text`]), one node fewer per tag.
    pub fn read_only(mut self) -> Session {
        self.limits.xml.blank_text = false;
        self
    }

    /// The session of lint, which uses the document for the model, the
    /// suppressions, the tendon extension and the transmissions only:
    /// [`Session::read_only`], and each link and joint of a parsed URDF is
    /// forgotten from the tree once it is read into the model
    /// ([`crate::urdf::parse_and_read`]), so a large file's tree and model
    /// are not held at once. The robot's nodes inside links and joints (a
    /// visual's `node`) then name nothing in the document. `parallel`: a
    /// large file may be read in two halves at once, on this thread and
    /// one more (when the run has a core to spare).
    pub fn lint_only(mut self, parallel: bool) -> Session {
        self.forget_read = true;
        self.parallel_read = parallel;
        self.read_only()
    }

    /// Sets the xacro options (`--arg`, limits); included and `load_yaml`
    /// files are still read from disk through the session's reader.
    pub fn set_expand(&mut self, opts: crate::xacro::expand::ExpandOptions) {
        let files = self.expand.files.clone();
        self.expand = crate::xacro::expand::ExpandOptions { files, ..opts };
    }

    /// Reads, decodes, parses and reads the robot of a file on disk.
    pub fn load_file(&mut self, path: &Path) -> Loaded {
        let name = path.display().to_string();
        // A file over the size limit is a finding (exit 1) like every other
        // limit; one that cannot be read at all is an I/O error (exit 2).
        let fail = |d: Diagnostic| {
            let io_error = d.code == codes::IO_ERROR;
            Loaded {
                file: None,
                path: path.to_path_buf(),
                doc: None,
                robot: None,
                diags: vec![d.in_file(name.clone())],
                io_error,
                xacro: None,
            }
        };
        match self.reader.read(path) {
            // The text takes over the bytes' buffer: a large file is held
            // once as its tree's source, not three times.
            Ok(bytes) => match decode_owned(bytes) {
                Ok((text, bom)) => self.load_text(name, Some(path.to_path_buf()), text, bom),
                Err(bytes) => self.load_bytes(name, Some(path.to_path_buf()), &bytes),
            },
            Err(e) => match e.limit_message(path) {
                Some(msg) => fail(Limit::diagnostic(msg)),
                None => fail(io_error(format!("{name}: {e}"))),
            },
        }
    }

    /// Same as [`Session::load_file`] for bytes already in memory.
    pub fn load_bytes(&mut self, name: String, path: Option<PathBuf>, bytes: &[u8]) -> Loaded {
        let shown = path.clone().unwrap_or_else(|| PathBuf::from(&name));
        match decode(bytes) {
            Ok((text, bom)) => self.load_text(name, path, text, bom),
            Err(e) if e.binary => self.not_xml(name, shown, codes::NOT_UTF8, e.message),
            Err(e) => {
                // Keep the valid prefix so the diagnostic can show a position.
                let prefix =
                    String::from_utf8_lossy(bytes.get(..e.offset).unwrap_or(&[])).into_owned();
                let id = self.sources.add(name, path, prefix);
                let span = Span::point(
                    id,
                    e.offset
                        .min(self.sources.get(id).map_or(0, |f| f.text.len())),
                );
                Loaded {
                    file: Some(id),
                    path: shown,
                    doc: None,
                    robot: None,
                    diags: vec![Diagnostic::new(codes::NOT_UTF8, e.message).at(span)],
                    io_error: false,
                    xacro: None,
                }
            }
        }
    }

    /// Parses text and reads the robot.
    pub fn load_text(
        &mut self,
        name: String,
        path: Option<PathBuf>,
        text: String,
        bom: bool,
    ) -> Loaded {
        let shown = path.clone().unwrap_or_else(|| PathBuf::from(&name));
        if let Some(n) = crate::source::not_xml(&text) {
            let code = if n.binary {
                codes::NOT_UTF8
            } else {
                codes::XML_SYNTAX
            };
            return self.not_xml(name, shown, code, n.message);
        }
        if is_xacro(path.as_deref(), &text) {
            let by_name = path
                .as_deref()
                .is_some_and(|p| p.extension().is_some_and(|e| e == "xacro"));
            let top = FileId::new(u32::try_from(self.sources.len()).unwrap_or(u32::MAX));
            let mut loaded = self.load_xacro(shown.clone(), text);
            let same = self
                .sources
                .get(top)
                .is_some_and(|f| f.path.as_deref() == Some(shown.as_path()));
            if !by_name && same {
                loaded.diags.extend(self.unexpanded(top));
            }
            return loaded;
        }
        let text = crate::source::Text::from(text);
        let id = self.sources.add(name, path, text.clone());
        let (doc, robot, diags) = if self.forget_read {
            crate::urdf::parse_and_read(&text, id, &self.limits.xml, self.parallel_read)
        } else {
            let (doc, mut diags) = xml::parse(&text, id, &self.limits.xml);
            let robot = doc.as_ref().map(|d| {
                let (robot, rd) = crate::urdf::read(d);
                diags.extend(rd);
                robot
            });
            (doc, robot, diags)
        };
        let doc = doc.map(|mut d| {
            d.bom = bom;
            d
        });
        Loaded {
            file: Some(id),
            path: shown,
            doc,
            robot,
            diags,
            io_error: false,
            xacro: None,
        }
    }

    /// A file that is not XML (binary, or text not starting with `<`): one
    /// diagnostic at its start, and none of its content kept (the source
    /// map holds it empty), so no snippet can quote it.
    fn not_xml(
        &mut self,
        name: String,
        path: PathBuf,
        code: crate::diag::Code,
        why: String,
    ) -> Loaded {
        let id = self.sources.add(name, Some(path.clone()), "");
        Loaded {
            file: Some(id),
            path,
            doc: None,
            robot: None,
            diags: vec![Diagnostic::new(code, why).at(Span::point(id, 0))],
            io_error: false,
            xacro: None,
        }
    }

    /// U034: what urdfdom and MuJoCo refuse in a `.urdf` that is xacro only
    /// by use, read as it is (`top`: its id in the source map).
    fn unexpanded(&self, top: FileId) -> Vec<Diagnostic> {
        let Some(f) = self.sources.get(top) else {
            return Vec::new();
        };
        let (raw, _) = xml::parse(&f.text, top, &self.limits.xml);
        raw.map_or_else(Vec::new, |d| crate::urdf::unexpanded::check(&d))
    }

    /// Expands xacro text (read from `path`) and reads the robot.
    fn load_xacro(&mut self, path: PathBuf, text: String) -> Loaded {
        let x = crate::xacro::expand::expand_text(
            &path,
            text,
            &mut self.sources,
            &self.resolver,
            &self.expand,
        );
        let mut diags = x.diags;
        let robot = x.doc.as_ref().map(|d| {
            let (robot, rd) = crate::urdf::read(d);
            diags.extend(rd);
            robot
        });
        Loaded {
            file: x.doc.as_ref().map(|d| d.file),
            path,
            doc: x.doc,
            robot,
            diags,
            io_error: false,
            xacro: Some(XacroInfo {
                chains: x.chains,
                node_chain: x.node_chain,
            }),
        }
    }

    /// All diagnostics for a loaded file: reading plus every lint rule,
    /// in stable order.
    pub fn lint(&self, loaded: &Loaded) -> Vec<Diagnostic> {
        let analysis = self.analysis(loaded);
        self.lint_with(loaded, analysis.as_ref())
    }

    /// Reads and analyses the tendon extension of a loaded file, if it has one.
    pub fn analysis(&self, loaded: &Loaded) -> Option<Analysed> {
        match (&loaded.doc, &loaded.robot) {
            (Some(doc), Some(robot)) => crate::analysis::check(doc, robot, &self.limits.tendon),
            _ => None,
        }
    }

    /// [`Session::lint`] with the tendon extension already analysed.
    pub fn lint_with(&self, loaded: &Loaded, analysis: Option<&Analysed>) -> Vec<Diagnostic> {
        let mut out = loaded.diags.clone();
        if let Some(a) = analysis {
            out.extend(a.diagnostics().iter().cloned());
        }
        if let (Some(doc), Some(robot)) = (&loaded.doc, &loaded.robot) {
            let base = loaded
                .file
                .and_then(|f| self.sources.get(f))
                .and_then(|f| f.dir());
            let mut cx =
                LintContext::new(robot, doc, &self.sources, &self.resolver, base, analysis);
            cx.reader = Some(&self.reader);
            cx.clearance_samples = self.limits.clearance_samples;
            cx.parallel = self.parallel_read;
            let found = lint::check(&cx);
            match &loaded.xacro {
                Some(info) => out.extend(
                    found
                        .into_iter()
                        .map(|d| self.with_macro_notes(d, doc, info)),
                ),
                None => out.extend(found),
            }
            // A document read from one file is a part of its text.
            let source = loaded
                .xacro
                .is_none()
                .then(|| self.sources.get(doc.file))
                .flatten()
                .map(|f| &*f.text);
            out = lint::suppress::apply(doc, source, out);
        }
        crate::diag::sort(&mut out);
        out
    }

    /// Add "expanded from macro …" notes to a finding on an expanded node.
    fn with_macro_notes(&self, mut d: Diagnostic, doc: &Document, info: &XacroInfo) -> Diagnostic {
        let Some(span) = d.span else {
            return d;
        };
        let Some(root) = doc.root else {
            return d;
        };
        let mut best: Option<(usize, Vec<u32>)> = None;
        for id in std::iter::once(root).chain(doc.descendants(root)) {
            let Some(s) = doc.span(id) else { continue };
            if s.file != span.file || s.start > span.start || s.end < span.end {
                continue;
            }
            let chain = info.node_chain.get(id.0 as usize).copied().unwrap_or(0);
            match &mut best {
                Some((len, chains)) if *len == s.len() => {
                    if !chains.contains(&chain) {
                        chains.push(chain);
                    }
                }
                Some((len, _)) if *len < s.len() => {}
                _ => best = Some((s.len(), vec![chain])),
            }
        }
        let Some((_, chains)) = best else {
            return d;
        };
        for c in chains.into_iter().filter(|&c| c != 0).take(3) {
            d.notes.push(self.describe_chain(info, c));
        }
        d
    }

    fn describe_chain(&self, info: &XacroInfo, mut c: u32) -> String {
        let mut parts = Vec::new();
        while c != 0 {
            let Some(ch) = info.chains.get(c as usize) else {
                break;
            };
            parts.push(format!(
                "macro `{}` called at {}",
                ch.macro_name,
                self.describe(ch.call_span)
            ));
            c = ch.parent;
        }
        format!("expanded from {}", parts.join(", inside "))
    }

    fn describe(&self, s: Span) -> String {
        match self.sources.get(s.file) {
            Some(f) => {
                let lc = f.line_col(s.start as usize);
                format!("{}:{}:{}", f.name, lc.line, lc.col)
            }
            None => "?".into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::is_xacro;
    use std::path::Path;

    #[test]
    fn xacro_by_name_or_by_use() {
        let decl = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">";
        assert!(is_xacro(Some(Path::new("a.urdf.xacro")), "<robot/>"));
        assert!(is_xacro(
            None,
            &format!("{decl}<xacro:property name=\"a\" value=\"1\"/></robot>")
        ));
        assert!(is_xacro(
            None,
            &format!("{decl}<link name=\"${{p}}\"/></robot>")
        ));
        // generated by xacro: the declaration stays, nothing uses it
        assert!(!is_xacro(
            None,
            &format!("{decl}<link name=\"a\"/></robot>")
        ));
        assert!(!is_xacro(
            None,
            &format!("{decl}<!-- <xacro:property value=\"${{x}}\"/> --><link name=\"a\"/></robot>")
        ));
        assert!(!is_xacro(
            None,
            "<robot name=\"r\"><link name=\"${x}\"/></robot>"
        ));
    }
}
