//! The code's shape, checked (issue 15): no function in `src/` over 80 lines
//! outside the xacro port, every writer of the analysis and the lint context
//! on the typed stage (no JSON value read back by key), and ARCHITECTURE.md's
//! module table a true map of `src/`. The import graph (no arrow up, no
//! circle) is checked by `src/layers.rs`'s unit test.

use crate::common::peers::repo_dir;
use std::fs;
use std::path::{Path, PathBuf};

/// The longest a function may be (its `fn` line to its closing brace).
const MAX_LINES: usize = 80;

/// Where longer functions are allowed: the port of the reference xacro,
/// whose functions follow the Python they port.
const LONG_ALLOWED: &[&str] = &["src/xacro/"];

/// Every `.rs` file under `dir`, sorted, as paths relative to the checkout.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo = vec![repo_dir().join(dir)];
    while let Some(d) = todo.pop() {
        for e in fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p.strip_prefix(repo_dir()).unwrap().to_path_buf());
            }
        }
    }
    out.sort();
    out
}

fn slash(p: &Path) -> String {
    p.to_string_lossy().replace('\\', "/")
}

/// `src` with comments, string and character literals replaced by spaces
/// (newlines kept), so braces and `fn` are only the code's.
fn code_only(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = b.to_vec();
    let blank = |out: &mut Vec<u8>, from: usize, to: usize| {
        for c in &mut out[from..to.min(b.len())] {
            if *c != b'\n' {
                *c = b' ';
            }
        }
    };
    let mut i = 0;
    while i < b.len() {
        let ident_before = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if b[i..].starts_with(b"//") {
            let end = b[i..]
                .iter()
                .position(|&c| c == b'\n')
                .map_or(b.len(), |n| i + n);
            blank(&mut out, i, end);
            i = end;
        } else if b[i..].starts_with(b"/*") {
            let (mut depth, mut j) = (0, i);
            while j < b.len() {
                if b[j..].starts_with(b"/*") {
                    depth += 1;
                    j += 2;
                } else if b[j..].starts_with(b"*/") {
                    depth -= 1;
                    j += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    j += 1;
                }
            }
            blank(&mut out, i, j);
            i = j;
        } else if let Some(end) = (!ident_before).then(|| raw_string_end(b, i)).flatten() {
            blank(&mut out, i, end);
            i = end;
        } else if b[i] == b'"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != b'"' {
                j += if b[j] == b'\\' { 2 } else { 1 };
            }
            blank(&mut out, i, j + 1);
            i = j + 1;
        } else if b[i] == b'\'' {
            // A character literal ('x', '\n', '\u{…}', 'é'), not a lifetime.
            let close = if b.get(i + 1) == Some(&b'\\') {
                b.get(i + 3..)
                    .and_then(|rest| rest.iter().position(|&c| c == b'\''))
                    .map(|n| i + 3 + n)
            } else {
                let len = src[i + 1..].chars().next().map_or(1, char::len_utf8);
                (b.get(i + 1 + len) == Some(&b'\'')).then_some(i + 1 + len)
            };
            match close {
                Some(c) => {
                    blank(&mut out, i, c + 1);
                    i = c + 1;
                }
                None => i += 1,
            }
        } else {
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The end of a raw string (`r"…"`, `r#"…"#`, `br"…"`) starting at `i`.
fn raw_string_end(b: &[u8], i: usize) -> Option<usize> {
    let mut j = i + usize::from(b.get(i) == Some(&b'b'));
    if b.get(j) != Some(&b'r') {
        return None;
    }
    j += 1;
    let hashes = b[j..].iter().take_while(|&&c| c == b'#').count();
    j += hashes;
    if b.get(j) != Some(&b'"') {
        return None;
    }
    let mut close = vec![b'"'];
    close.extend(std::iter::repeat_n(b'#', hashes));
    let body = j + 1;
    b[body..]
        .windows(close.len())
        .position(|w| w == close.as_slice())
        .map(|n| body + n + close.len())
}

/// Every function with a body in `code`: (name, first line, line count).
fn functions(code: &str) -> Vec<(String, usize, usize)> {
    let b = code.as_bytes();
    let is_ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(n) = code[i..].find("fn ") {
        let at = i + n;
        i = at + 3;
        if at > 0 && is_ident(b[at - 1]) {
            continue;
        }
        let name_start = i + b[i..]
            .iter()
            .take_while(|c| c.is_ascii_whitespace())
            .count();
        let name_len = b[name_start..].iter().take_while(|&&c| is_ident(c)).count();
        if name_len == 0 {
            continue;
        }
        let Some(open) = body_open(b, name_start + name_len) else {
            continue;
        };
        let Some(close) = matching_brace(b, open) else {
            continue;
        };
        let line = |pos: usize| code[..pos].matches('\n').count() + 1;
        let name = code[name_start..name_start + name_len].to_string();
        out.push((name, line(at), line(close) - line(at) + 1));
    }
    out
}

/// The `{` opening the body of the function whose signature starts at `i`,
/// or `None` for a declaration without a body (`;` first).
fn body_open(b: &[u8], mut i: usize) -> Option<usize> {
    let mut depth = 0i32;
    while i < b.len() {
        match b[i] {
            b'(' | b'[' => depth += 1,
            b')' | b']' => depth -= 1,
            b';' if depth == 0 => return None,
            b'{' if depth == 0 => return Some(i),
            _ => {}
        }
        i += 1;
    }
    None
}

fn matching_brace(b: &[u8], open: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (k, &c) in b.iter().enumerate().skip(open) {
        match c {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

/// The functions of `src/` over [`MAX_LINES`], longest first.
fn long_functions() -> Vec<(usize, String)> {
    let mut long = Vec::new();
    for f in rust_files(Path::new("src")) {
        let path = slash(&f);
        if LONG_ALLOWED.iter().any(|p| path.starts_with(p)) {
            continue;
        }
        let text = fs::read_to_string(repo_dir().join(&f)).unwrap();
        for (name, line, lines) in functions(&code_only(&text)) {
            if lines > MAX_LINES {
                long.push((lines, format!("{path}:{line} fn {name} ({lines} lines)")));
            }
        }
    }
    long.sort_by(|a, b| b.cmp(a));
    long
}

#[test]
fn no_function_over_80_lines_outside_the_xacro_port() {
    let long = long_functions();
    let list: Vec<&str> = long.iter().map(|(_, s)| s.as_str()).collect();
    assert!(
        long.is_empty(),
        "functions over {MAX_LINES} lines (split each by what it does):\n{}",
        list.join("\n")
    );
}

#[test]
fn the_function_scan_sees_what_a_reader_sees() {
    let src = r####"
/// fn in_a_doc() { {
fn short() -> &'static str { "}" }
fn chars(c: char) -> bool { c == '{' || c == '\'' || c == 'é' }
fn raw() -> &'static str { r#"}}"# }
trait T { fn declared(&self); fn with_body(&self) {
    let f: fn(u8) -> u8 = |x| x;
    let _ = f;
} }
fn long<'a>(x: &'a str) -> &'a str {
    /* { nested /* } */ */
    x
}
"####;
    let got: Vec<(String, usize, usize)> = functions(&code_only(src));
    let want = [
        ("short", 3, 1),
        ("chars", 4, 1),
        ("raw", 5, 1),
        ("with_body", 6, 4),
        ("long", 10, 4),
    ];
    let want: Vec<(String, usize, usize)> = want
        .iter()
        .map(|&(n, l, c)| (n.to_string(), l, c))
        .collect();
    assert_eq!(got, want);
}

/// The files of the writers of the analysis and of the lint rules: they read
/// the typed document and [`capstan::analysis::Analysed`], never a JSON value.
/// (`emit/yaml.rs` is a serializer of any value, like serde_json's, and
/// `emit/urdf/params.rs` builds the controller's parameter file as one.)
const TYPED_READERS: &[&str] = &[
    "src/emit/text.rs",
    "src/emit/html.rs",
    "src/emit/dot.rs",
    "src/emit/svg/",
    "src/emit/mjcf/",
    "src/lint/",
];

/// What reading a `serde_json::Value` looks like.
const VALUE_READING: &[&str] = &[
    "serde_json::Value",
    "Value::",
    "json!",
    ".get(\"",
    ".pointer(",
    ".as_object(",
    ".as_array(",
    ".as_f64(",
    ".as_u64(",
    ".as_i64(",
    ".as_bool(",
];

#[test]
fn analysis_writers_and_lint_read_no_json_values() {
    let mut found = Vec::new();
    for f in rust_files(Path::new("src")) {
        let path = slash(&f);
        if !TYPED_READERS.iter().any(|p| path.starts_with(p)) {
            continue;
        }
        let text = fs::read_to_string(repo_dir().join(&f)).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            let keyed = code
                .as_bytes()
                .windows(3)
                .any(|w| (w[0].is_ascii_alphanumeric() || w[0] == b')') && &w[1..] == b"[\"");
            if keyed || VALUE_READING.iter().any(|p| code.contains(p)) {
                found.push(format!("{path}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "JSON values read in a writer of the typed analysis:\n{}",
        found.join("\n")
    );
}

/// Every writer and the lint context take the typed stage: these lines only
/// compile while they do.
#[test]
fn every_writer_and_the_lint_context_take_the_typed_analysis() {
    use capstan::analysis::{Analysed, Complete, Plan};
    use capstan::diag::Diagnostic;
    use capstan::emit::analysis::{Document, GraphSection, Input};
    use capstan::emit::svg::{Panel, Tree};
    use capstan::emit::{dot, html, mjcf, svg, text, urdf, yaml};
    use capstan::extension::{Read, TendonLimits};
    use capstan::lint::LintContext;
    use capstan::model::Robot;

    let _: fn(&Robot, Read, &TendonLimits) -> Analysed = capstan::analysis::analyze;
    fn document_of<'a>(i: &Input<'a>) -> Document<'a> {
        Document::of(i)
    }
    let _: fn(&Document<'_>) -> String = text::to_text;
    let _: fn(&Document<'_>) -> String = yaml::document_to_yaml;
    let _: fn(&Document<'_>, &Tree) -> String = html::to_html;
    let _: fn(&str, GraphSection<'_>) -> String = dot::to_dot;
    let _: fn(&str, GraphSection<'_>) -> Panel = svg::mechanism_panel_of;
    type MjcfEmit = fn(
        &mjcf::Validated<'_>,
        &mjcf::Inputs<'_>,
        &mjcf::Options,
    ) -> Result<mjcf::Mjcf, Vec<Diagnostic>>;
    let _: MjcfEmit = mjcf::emit;
    type UrdfEmit = fn(
        &capstan::xml::Document,
        &Robot,
        Option<&Analysed>,
        &urdf::Options,
    ) -> Result<urdf::UrdfOut, Vec<Diagnostic>>;
    let _: UrdfEmit = urdf::emit;
    let _: fn(&Robot, Complete<'_>, &Plan, &str) -> Option<serde_json::Value> =
        urdf::params::params;
    fn analysis_of<'a>(i: &Input<'a>) -> &'a Analysed {
        i.analysis
    }
    fn mjcf_analysis<'a>(i: &mjcf::Inputs<'a>) -> Option<&'a Analysed> {
        i.analysis
    }
    fn lint_analysis<'a>(cx: &LintContext<'a>) -> Option<&'a Analysed> {
        cx.analysis
    }
    let _ = (document_of, analysis_of, mjcf_analysis, lint_analysis);
}

/// The first column of ARCHITECTURE.md's module table: `module` or
/// `module/sub.rs` names, relative to `src/`.
fn architecture_modules() -> Vec<String> {
    let text = fs::read_to_string(repo_dir().join("ARCHITECTURE.md")).unwrap();
    let table = text
        .split("## Modules (`src/`)")
        .nth(1)
        .expect("ARCHITECTURE.md has a `## Modules (`src/`)` section")
        .split("\n## ")
        .next()
        .unwrap();
    table
        .lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split('`').next())
        .map(str::to_string)
        .collect()
}

#[test]
fn architecture_md_maps_every_module_and_nothing_else() {
    let listed = architecture_modules();
    let src = repo_dir().join("src");
    let missing: Vec<&String> = listed
        .iter()
        .filter(|m| !src.join(m.trim_end_matches('/')).exists())
        .collect();
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md lists modules that do not exist: {missing:?}"
    );
    let mut unlisted = Vec::new();
    for e in fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        let entry = if p.is_dir() { format!("{name}/") } else { name };
        if entry != "lib.rs" && !listed.contains(&entry) {
            unlisted.push(entry);
        }
    }
    // One level down too: every submodule of a module is named in its row.
    let text = fs::read_to_string(repo_dir().join("ARCHITECTURE.md")).unwrap();
    for m in listed
        .iter()
        .filter(|m| m.ends_with('/') && !m.contains("/."))
    {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| `{m}`")))
            .unwrap_or("");
        for e in fs::read_dir(src.join(m)).unwrap() {
            let p = e.unwrap().path();
            let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
            let sub = format!("{m}{}", p.file_name().unwrap().to_string_lossy());
            let sub_dir = format!("{m}{stem}/");
            if stem == "mod" || listed.contains(&sub) || listed.contains(&sub_dir) {
                continue;
            }
            if !row.contains(&format!("`{stem}")) && !row.contains(&format!("{stem}.rs")) {
                unlisted.push(sub);
            }
        }
    }
    assert!(
        unlisted.is_empty(),
        "modules ARCHITECTURE.md does not name (a row for a top-level module, \
         the submodule named in its module's row): {unlisted:?}"
    );
}
