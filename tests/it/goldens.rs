//! In → out goldens: the exact bytes every command prints for every example
//! (`examples/`, `examples/plain/`), every URDF in `tests/fixtures/`, every
//! tendon file in `tests/bad/tendon/` and the 16 top-level ros2_control demo
//! robots of `../shared/corpus` (skipped with the standard message when the
//! shared folder is absent).
//!
//! `tests/golden/GROUP/INPUT/` holds one file per command that printed
//! something on stdout (`analyze-json.json`, `convert-mjcf.xml`, …) and
//! `status.txt`: for each command, in order, its command line, exit status,
//! whether it printed to stdout and its stderr verbatim. Paths of the checkout
//! and of the shared folder are written as `<repo>` and `<shared>`, in the
//! goldens and in what is compared with them, so the goldens hold on any
//! machine and at any path.
//!
//! `CAPSTAN_UPDATE_GOLDENS=1` rewrites them (review the diff like code).
//! `CAPSTAN_GOLDEN_BIN=PATH` checks another capstan binary against them
//! (for example the build of `main` before a refactor).

use crate::common;
use common::peers::{repo_dir, require_peer, shared_dir};
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One command run on every input: its golden name, arguments before the
/// input, the extension of its stdout file, and whether only xacro inputs get it.
struct Cmd {
    name: &'static str,
    args: &'static [&'static str],
    ext: &'static str,
    xacro_only: bool,
}

const fn cmd(name: &'static str, args: &'static [&'static str], ext: &'static str) -> Cmd {
    Cmd {
        name,
        args,
        ext,
        xacro_only: false,
    }
}

const COMMANDS: &[Cmd] = &[
    cmd("analyze-text", &["analyze", "--format", "text"], "txt"),
    cmd("analyze-json", &["analyze", "--format", "json"], "json"),
    cmd("analyze-yaml", &["analyze", "--format", "yaml"], "yaml"),
    cmd("analyze-html", &["analyze", "--format", "html"], "html"),
    cmd("graph-dot", &["graph", "--format", "dot"], "dot"),
    cmd("graph-svg", &["graph", "--format", "svg"], "svg"),
    cmd(
        "convert-mjcf",
        &["convert", "--color", "never", "--to", "mjcf"],
        "xml",
    ),
    cmd(
        "convert-urdf",
        &["convert", "--color", "never", "--to", "urdf"],
        "urdf",
    ),
    cmd(
        "convert-yaml",
        &["convert", "--color", "never", "--to", "yaml"],
        "yaml",
    ),
    cmd(
        "convert-json",
        &["convert", "--color", "never", "--to", "json"],
        "json",
    ),
    cmd(
        "lint-human",
        &["lint", "--color", "never", "--format", "human"],
        "txt",
    ),
    cmd(
        "lint-json",
        &["lint", "--color", "never", "--format", "json"],
        "json",
    ),
    Cmd {
        name: "expand",
        args: &["expand"],
        ext: "urdf",
        xacro_only: true,
    },
];

const STATUS: &str = "status.txt";

/// One input file: its golden folder name and the path given to capstan
/// (relative to the checkout, or absolute for the shared corpus).
struct Input {
    name: String,
    path: PathBuf,
}

impl Input {
    fn is_xacro(&self) -> bool {
        self.path.extension().is_some_and(|e| e == "xacro")
    }
}

/// The input's name without `.urdf`, `.xacro` or `.urdf.xacro`.
fn stem(file: &Path) -> String {
    let name = file.file_name().unwrap().to_string_lossy();
    let name = name.strip_suffix(".xacro").unwrap_or(&name);
    name.strip_suffix(".urdf").unwrap_or(name).to_string()
}

/// Every `.urdf`/`.xacro` file under `REPO/rel` (recursively, sorted), named
/// by its path below `rel` with `/` as `-`.
fn repo_inputs(rel: &str) -> Vec<Input> {
    let root = repo_dir().join(rel);
    let mut files = Vec::new();
    collect(&root, &mut files);
    files.sort();
    files
        .into_iter()
        .map(|f| {
            let below = f.strip_prefix(&root).unwrap();
            let mut parts: Vec<String> = below
                .parent()
                .into_iter()
                .flat_map(Path::iter)
                .map(|p| p.to_string_lossy().into_owned())
                .collect();
            parts.push(stem(&f));
            Input {
                name: parts.join("-"),
                path: Path::new(rel).join(below),
            }
        })
        .collect()
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            collect(&p, out);
        } else if p.extension().is_some_and(|x| x == "urdf" || x == "xacro") {
            out.push(p);
        }
    }
}

/// The top-level robots of the ros2_control demos (`PKG/urdf/*.urdf.xacro`),
/// named `PKG-STEM`.
fn demo_inputs(corpus: &Path) -> Vec<Input> {
    let mut out = Vec::new();
    for pkg in fs::read_dir(corpus).unwrap() {
        let pkg = pkg.unwrap().path();
        let Ok(entries) = fs::read_dir(pkg.join("urdf")) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.to_string_lossy().ends_with(".urdf.xacro") {
                let pkg_name = pkg.file_name().unwrap().to_string_lossy();
                out.push(Input {
                    name: format!("{pkg_name}-{}", stem(&p)),
                    path: p,
                });
            }
        }
    }
    out.sort_by(|a, b| a.path.cmp(&b.path));
    out
}

/// Machine-specific strings and their placeholders, longest first so that a
/// path inside another is replaced after it.
struct Placeholders(Vec<(Vec<u8>, &'static str)>);

impl Placeholders {
    fn new() -> Self {
        let mut v = Vec::new();
        let mut add = |p: PathBuf, name: &'static str| {
            let canon = p.canonicalize().unwrap_or_else(|_| p.clone());
            for form in [p, canon] {
                let bytes = form.to_string_lossy().into_owned().into_bytes();
                if bytes.len() > 1 && !v.iter().any(|(b, _)| *b == bytes) {
                    v.push((bytes, name));
                }
            }
        };
        add(repo_dir(), "<repo>");
        if let Some(s) = shared_dir() {
            add(s, "<shared>");
        }
        v.sort_by_key(|b| std::cmp::Reverse(b.0.len()));
        Placeholders(v)
    }

    fn apply(&self, bytes: &[u8]) -> Vec<u8> {
        let mut out = bytes.to_vec();
        for (from, to) in &self.0 {
            out = replace(&out, from, to.as_bytes());
        }
        out
    }
}

fn replace(hay: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(hay.len());
    let mut i = 0;
    while i < hay.len() {
        if hay[i..].starts_with(from) {
            out.extend_from_slice(to);
            i += from.len();
        } else {
            out.push(hay[i]);
            i += 1;
        }
    }
    out
}

/// The binary whose output is recorded or checked.
fn binary() -> PathBuf {
    std::env::var_os("CAPSTAN_GOLDEN_BIN")
        .filter(|v| !v.is_empty())
        .map_or_else(
            || PathBuf::from(env!("CARGO_BIN_EXE_capstan")),
            PathBuf::from,
        )
}

/// Runs every command on `input`: the golden files of the input, by file name.
fn record(input: &Input, ph: &Placeholders) -> BTreeMap<String, Vec<u8>> {
    let mut files = BTreeMap::new();
    let mut status = Vec::new();
    for c in COMMANDS
        .iter()
        .filter(|c| !c.xacro_only || input.is_xacro())
    {
        let out = Command::new(binary())
            .current_dir(repo_dir())
            .args(c.args)
            .arg(&input.path)
            .env_remove("NO_COLOR")
            .env_remove("ROS_PACKAGE_PATH")
            .env_remove("AMENT_PREFIX_PATH")
            .output()
            .unwrap_or_else(|e| panic!("cannot run {}: {e}", binary().display()));
        let line = format!("capstan {} {}", c.args.join(" "), input.path.display());
        let file = format!("{}.{}", c.name, c.ext);
        let exit = out
            .status
            .code()
            .map_or("killed by a signal".to_string(), |c| c.to_string());
        let stdout = if out.stdout.is_empty() {
            "empty".to_string()
        } else {
            files.insert(file.clone(), ph.apply(&out.stdout));
            file
        };
        let head = format!("## {}: {line}\nexit: {exit}\nstdout: {stdout}\n", c.name);
        status.extend(ph.apply(head.as_bytes()));
        status.extend(stderr_section(&ph.apply(&out.stderr)));
    }
    files.insert(STATUS.to_string(), status);
    files
}

fn stderr_section(err: &[u8]) -> Vec<u8> {
    if err.is_empty() {
        return b"stderr: empty\n".to_vec();
    }
    let mut s = b"stderr:\n".to_vec();
    s.extend_from_slice(err);
    if !err.ends_with(b"\n") {
        s.extend_from_slice(b"\n\\ no newline at end of stderr\n");
    }
    s
}

/// The files of `dir/*/*` by `INPUT/FILE`.
fn read_goldens(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    let Ok(inputs) = fs::read_dir(dir) else {
        return out;
    };
    for input in inputs {
        let input = input.unwrap().path();
        let name = input.file_name().unwrap().to_string_lossy().into_owned();
        for f in fs::read_dir(&input).unwrap() {
            let f = f.unwrap().path();
            let file = f.file_name().unwrap().to_string_lossy().into_owned();
            out.insert(format!("{name}/{file}"), fs::read(&f).unwrap());
        }
    }
    out
}

fn write_goldens(dir: &Path, files: &BTreeMap<String, Vec<u8>>) {
    let _ = fs::remove_dir_all(dir);
    for (rel, bytes) in files {
        let path = dir.join(rel);
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(&path, bytes).unwrap();
    }
}

/// Where `want` and `got` first differ, with up to three lines of each.
fn first_difference(want: &[u8], got: &[u8]) -> String {
    let w: Vec<&[u8]> = want.split(|&b| b == b'\n').collect();
    let g: Vec<&[u8]> = got.split(|&b| b == b'\n').collect();
    let at = (0..w.len().max(g.len()))
        .find(|&i| w.get(i) != g.get(i))
        .unwrap_or(0);
    let show = |lines: &[&[u8]]| {
        let shown: Vec<String> = lines
            .iter()
            .skip(at)
            .take(3)
            .map(|l| format!("    |{}", String::from_utf8_lossy(l)))
            .collect();
        if shown.is_empty() {
            "    (end of output)".to_string()
        } else {
            shown.join("\n")
        }
    };
    format!(
        "first difference at line {}:\n  golden:\n{}\n  now:\n{}",
        at + 1,
        show(&w),
        show(&g)
    )
}

/// The sections of a status file by command name.
fn sections(status: &[u8]) -> BTreeMap<String, Vec<u8>> {
    let mut out: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    let mut current = String::new();
    for line in status.split_inclusive(|&b| b == b'\n') {
        if let Some(head) = line.strip_prefix(b"## ") {
            let head = String::from_utf8_lossy(head);
            current = head.split(':').next().unwrap_or("").to_string();
        }
        out.entry(current.clone())
            .or_default()
            .extend_from_slice(line);
    }
    out
}

/// What differs in one golden file, one message per case.
fn file_mismatches(case: &str, want: &[u8], got: &[u8]) -> Vec<String> {
    if want == got {
        return Vec::new();
    }
    if !case.ends_with(STATUS) {
        return vec![format!("{case} (stdout): {}", first_difference(want, got))];
    }
    let input = case.trim_end_matches(STATUS);
    let (w, g) = (sections(want), sections(got));
    let names: BTreeSet<&String> = w.keys().chain(g.keys()).collect();
    let mut out = Vec::new();
    for name in names {
        let (a, b) = (w.get(name), g.get(name));
        if a != b {
            let (a, b) = (
                a.map_or(&[][..], Vec::as_slice),
                b.map_or(&[][..], Vec::as_slice),
            );
            out.push(format!(
                "{input}{name} (exit status, stderr): {}",
                first_difference(a, b)
            ));
        }
    }
    out
}

/// Every difference between the recorded goldens and this run.
fn mismatches(
    group: &str,
    want: &BTreeMap<String, Vec<u8>>,
    got: &BTreeMap<String, Vec<u8>>,
) -> Vec<String> {
    let mut out = Vec::new();
    for (rel, bytes) in got {
        let case = format!("{group}/{rel}");
        match want.get(rel) {
            None => out.push(format!("{case}: no golden (new output)")),
            Some(w) => out.extend(file_mismatches(&case, w, bytes)),
        }
    }
    for rel in want.keys().filter(|r| !got.contains_key(*r)) {
        out.push(format!(
            "{group}/{rel}: golden exists but nothing was printed"
        ));
    }
    out
}

/// A capstan.toml above the inputs would change what lint reports.
fn assert_no_config_above(dir: &Path) {
    for d in dir.ancestors().skip(1) {
        let c = d.join("capstan.toml");
        assert!(
            !c.exists(),
            "{} changes the lint results the goldens record; move it away",
            c.display()
        );
    }
}

/// Records `inputs` into `tests/golden/GROUP` (CAPSTAN_UPDATE_GOLDENS=1) or
/// checks them against it.
fn check_group(group: &str, inputs: &[Input]) {
    assert!(!inputs.is_empty(), "{group}: no inputs");
    assert_no_config_above(&repo_dir());
    let ph = Placeholders::new();
    let mut got = BTreeMap::new();
    for input in inputs {
        for (file, bytes) in record(input, &ph) {
            got.insert(format!("{}/{file}", input.name), bytes);
        }
    }
    let dir = repo_dir().join("tests").join("golden").join(group);
    if std::env::var_os("CAPSTAN_UPDATE_GOLDENS").is_some_and(|v| v == "1") {
        write_goldens(&dir, &got);
        return;
    }
    let bad = mismatches(group, &read_goldens(&dir), &got);
    assert!(
        bad.is_empty(),
        "{} of the {group} goldens differ from {} (CAPSTAN_UPDATE_GOLDENS=1 rewrites them; review the diff):\n\n{}{}",
        bad.len(),
        binary().display(),
        bad.iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n\n"),
        if bad.len() > 20 { "\n\n…" } else { "" }
    );
}

#[test]
fn examples() {
    check_group("examples", &repo_inputs("examples"));
}

#[test]
fn fixtures() {
    check_group("fixtures", &repo_inputs("tests/fixtures"));
}

#[test]
fn tendon_files() {
    check_group("tendon", &repo_inputs("tests/bad/tendon"));
}

#[test]
fn ros2_control_demos() {
    let Some(shared) = require_peer("shared dir", shared_dir()) else {
        return;
    };
    let corpus = shared.join("corpus").join("ros2_control_demos");
    assert_no_config_above(&corpus);
    let inputs = demo_inputs(&corpus);
    assert_eq!(inputs.len(), 16, "top-level demo robots");
    check_group("demos", &inputs);
}

#[test]
fn a_changed_byte_or_line_is_reported_with_its_case_and_line() {
    let want = b"## analyze-text: x\nexit: 0\nstdout: empty\nstderr: empty\n".to_vec();
    let got = b"## analyze-text: x\nexit: 1\nstdout: empty\nstderr: empty\n".to_vec();
    let m = file_mismatches("g/in/status.txt", &want, &got);
    assert_eq!(m.len(), 1, "{m:?}");
    assert!(m[0].starts_with("g/in/analyze-text (exit status"), "{m:?}");
    assert!(
        m[0].contains("line 2") && m[0].contains("|exit: 1"),
        "{m:?}"
    );
    let m = file_mismatches("g/in/graph-dot.dot", b"a\nb\n", b"a\nc\n");
    assert!(m[0].contains("g/in/graph-dot.dot (stdout)") && m[0].contains("line 2"));
    let ph = Placeholders(vec![(b"/a/b".to_vec(), "<repo>")]);
    assert_eq!(ph.apply(b"x /a/b/c /a/b"), b"x <repo>/c <repo>".to_vec());
}
