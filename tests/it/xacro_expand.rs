//! Differential tests of `capstan expand` against the reference xacro 2.1.1.
//!
//! * `tests/xacro/NAME.xacro` (one feature or corner case each, optional
//!   `NAME.args` with `NAME:=VALUE` lines) has a golden `NAME.urdf` (the
//!   reference's output) or `NAME.err` (the reference rejected it), made by
//!   `tools/peers/xacro_goldens.py`. capstan must produce the same output
//!   (byte for byte; the canonical comparison gives the readable diff), or
//!   fail with a located error diagnostic.
//! * Every `*.urdf.xacro` of the shared ros2_control_demos corpus is
//!   expanded by both tools and compared (needs the peer venv).
//! * With the peer venv, the goldens are re-checked against the live oracle.

use crate::common;

use common::peers::*;
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use capstan::source::SourceMap;
use capstan::xml::{self, Document, NodeId, NodeKind, ParseOptions};

fn cases() -> Vec<PathBuf> {
    let dir = repo_dir().join("tests").join("xacro");
    let mut v: Vec<PathBuf> = fs::read_dir(&dir)
        .expect("tests/xacro")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "xacro"))
        .collect();
    v.sort();
    v
}

fn rel(p: &Path) -> String {
    p.strip_prefix(repo_dir())
        .unwrap_or(p)
        .to_string_lossy()
        .into_owned()
}

fn args_of(case: &Path) -> Vec<String> {
    fs::read_to_string(case.with_extension("args"))
        .map(|s| {
            s.lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .map(String::from)
                .collect()
        })
        .unwrap_or_default()
}

fn capstan(case: &Path, extra: &[String]) -> Output {
    let pkg = repo_dir().join("tests/xacro/inc/capstan_xt_pkg");
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .current_dir(repo_dir())
        .arg("expand")
        .arg(rel(case))
        .args(extra)
        .arg("--package")
        .arg(format!("capstan_xt_pkg={}", pkg.display()))
        .arg("--color=never")
        .env("CAPSTAN_XT_VAR", "envval")
        .env_remove("CAPSTAN_XT_NOPE")
        .stdin(Stdio::null())
        .output()
        .expect("run capstan")
}

/// The canonical form: element names, sorted attributes, trimmed
/// non-empty text and comments, with numbers compared to 1e-9; the
/// banner (the first four top-level comments) is left out.
#[derive(Debug)]
enum Canon {
    Elem(String, BTreeMap<String, String>, Vec<Canon>),
    Text(String),
    Comment(String),
}

fn canon(text: &str) -> Vec<Canon> {
    let mut sm = SourceMap::new();
    let t = capstan::source::Text::from(text);
    let id = sm.add("out", None, t.clone());
    let (doc, diags) = xml::parse(&t, id, &ParseOptions::default());
    let doc = doc.unwrap_or_else(|| panic!("output does not parse: {diags:?}\n{text}"));
    let mut top: Vec<Canon> = doc
        .top
        .iter()
        .filter_map(|&n| canon_node(&doc, n))
        .collect();
    let banner = top
        .iter()
        .take(4)
        .take_while(|c| matches!(c, Canon::Comment(_)))
        .count();
    top.drain(..banner);
    top
}

fn canon_node(doc: &Document, id: NodeId) -> Option<Canon> {
    match doc.node(id)? {
        NodeKind::Element(e) => Some(Canon::Elem(
            e.name().to_string(),
            e.attrs()
                .map(|a| (a.name().to_string(), a.value().to_string()))
                .collect(),
            e.children().filter_map(|c| canon_node(doc, c)).collect(),
        )),
        NodeKind::Text { value, .. } if !value.trim().is_empty() => Some(Canon::Text(
            value.split_whitespace().collect::<Vec<_>>().join(" "),
        )),
        NodeKind::Comment(c) => Some(Canon::Comment(c.trim().to_string())),
        _ => None,
    }
}

fn same_words(a: &str, b: &str) -> bool {
    let (wa, wb): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    wa.len() == wb.len()
        && wa.iter().zip(&wb).all(|(x, y)| {
            x == y
                || match (x.parse::<f64>(), y.parse::<f64>()) {
                    (Ok(p), Ok(q)) => (p - q).abs() <= 1e-9 * p.abs().max(q.abs()).max(1.0),
                    _ => false,
                }
        })
}

fn diff(a: &[Canon], b: &[Canon], path: &str, out: &mut Vec<String>) {
    if a.len() != b.len() {
        out.push(format!("{path}: {} vs {} children", a.len(), b.len()));
    }
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        let here = format!("{path}/{i}");
        match (x, y) {
            (Canon::Elem(n1, a1, c1), Canon::Elem(n2, a2, c2)) => {
                if n1 != n2 {
                    out.push(format!("{here}: <{n1}> vs <{n2}>"));
                    continue;
                }
                let keys1: Vec<_> = a1.keys().collect();
                let keys2: Vec<_> = a2.keys().collect();
                if keys1 != keys2 {
                    out.push(format!("{here} <{n1}>: attributes {keys1:?} vs {keys2:?}"));
                }
                for (k, v) in a1 {
                    if let Some(w) = a2.get(k) {
                        if !same_words(v, w) {
                            out.push(format!("{here} <{n1}> @{k}: {v:?} vs {w:?}"));
                        }
                    }
                }
                diff(c1, c2, &format!("{here}<{n1}>"), out);
            }
            (Canon::Text(t1), Canon::Text(t2)) if same_words(t1, t2) => {}
            (Canon::Comment(t1), Canon::Comment(t2)) if t1 == t2 => {}
            _ => out.push(format!("{here}: {x:?} vs {y:?}")),
        }
    }
}

fn canon_diff(ours: &str, theirs: &str) -> Vec<String> {
    let mut out = Vec::new();
    diff(&canon(ours), &canon(theirs), "", &mut out);
    out
}

fn normalize(s: &str) -> String {
    s.replace(&repo_dir().to_string_lossy().into_owned(), "<REPO>")
}

#[test]
fn feature_cases_match_the_reference_goldens() {
    let cases = cases();
    assert!(cases.len() >= 80, "only {} cases", cases.len());
    let mut failures = Vec::new();
    let mut exact = 0;
    for case in &cases {
        let out = capstan(case, &args_of(case));
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        let name = rel(case);
        if let Ok(golden) = fs::read_to_string(case.with_extension("urdf")) {
            if !out.status.success() {
                failures.push(format!("{name}: capstan failed\n{stderr}"));
                continue;
            }
            let (ours, theirs) = (normalize(&stdout), normalize(&golden));
            if ours == theirs {
                exact += 1;
                continue;
            }
            let d = canon_diff(&ours, &theirs);
            if !d.is_empty() {
                failures.push(format!("{name}:\n  {}", d.join("\n  ")));
            } else {
                failures.push(format!("{name}: canonically equal but not byte-identical"));
            }
        } else {
            let golden = fs::read_to_string(case.with_extension("err")).expect("golden .err");
            if out.status.success() {
                failures.push(format!(
                    "{name}: reference rejects it ({}) but capstan accepted",
                    golden.lines().nth(1).unwrap_or("")
                ));
                continue;
            }
            if let Some(key) = reference_error_key(&golden) {
                if !REWORDED.contains(&case_name(case).as_str()) && !stderr.contains(&key) {
                    failures.push(format!(
                        "{name}: reference says {key:?}, capstan:\n{stderr}"
                    ));
                }
            }
            let located = stderr.contains(&format!("{name}:"))
                || stderr.contains(".xml:")
                || stderr.contains(".xacro:");
            if !stderr.contains("error[") || !located {
                failures.push(format!(
                    "{name}: error without a located diagnostic:\n{stderr}"
                ));
            }
        }
    }
    eprintln!(
        "{exact} of {} cases byte-identical to the reference",
        cases.len()
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Error cases where capstan words the error differently on purpose
/// (documented in docs/xacro.md): a limit instead of Python's
/// RecursionError, a clear message instead of a crash, or the parser's
/// and the evaluator's own wording for syntax errors.
const REWORDED: [&str; 7] = [
    "attribute_basic",
    "include_recursive",
    "macro_runaway",
    "prop_scope_parent_top",
    "expr_syntax",
    "include_broken_xml",
    "xml_broken",
];

fn case_name(case: &Path) -> String {
    case.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The first 25 characters of the reference's error message.
fn reference_error_key(golden: &str) -> Option<String> {
    let line = golden
        .lines()
        .find(|l| l.starts_with("error: ") || l.starts_with("XML parsing error: "))?;
    let msg = line.strip_prefix("error: ").unwrap_or(line);
    let msg = match msg.find(">: ") {
        Some(i) if msg.starts_with("<class") => &msg[i + 3..],
        _ => msg,
    };
    let msg = msg.strip_prefix("XML parsing error: ").unwrap_or(msg);
    let msg = msg.split(':').next().unwrap_or(msg).trim();
    let key: String = msg.chars().take(25).collect();
    (!key.is_empty()).then_some(key)
}

fn oracle(py: &Path, file: &Path, args: &[String], pkg_path: &Path, cwd: &Path) -> Output {
    Command::new(py)
        .current_dir(cwd)
        .arg(peer_script("xacro.py"))
        .arg(file)
        .args(args)
        .env("CAPSTAN_PACKAGE_PATH", pkg_path)
        .env("CAPSTAN_XT_VAR", "envval")
        .env_remove("CAPSTAN_XT_NOPE")
        .stdin(Stdio::null())
        .output()
        .expect("run the reference xacro")
}

fn peer_python() -> Option<PathBuf> {
    let p = env::var_os("CAPSTAN_PYTHON").map(PathBuf::from);
    python().or(p.filter(|p| p.is_file()))
}
use std::env;

#[test]
fn goldens_are_current_with_the_live_oracle() {
    let Some(py) = require_peer("python with the reference xacro", peer_python()) else {
        return;
    };
    let inc = PathBuf::from("tests/xacro/inc");
    let mut stale = Vec::new();
    for case in cases() {
        let out = oracle(
            &py,
            Path::new(&rel(&case)),
            &args_of(&case),
            &inc,
            &repo_dir(),
        );
        let urdf = fs::read_to_string(case.with_extension("urdf")).ok();
        match (out.status.success(), urdf) {
            (true, Some(g)) if normalize(&String::from_utf8_lossy(&out.stdout)) == g => {}
            (false, None) => {}
            _ => stale.push(rel(&case)),
        }
    }
    assert!(
        stale.is_empty(),
        "stale goldens (run tools/peers/xacro_goldens.py): {stale:?}"
    );
}

fn corpus_xacros(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            corpus_xacros(&p, out);
        } else if p.to_string_lossy().ends_with(".urdf.xacro") {
            out.push(p);
        }
    }
}

#[test]
fn ros2_control_demos_match_the_reference() {
    let Some(shared) = require_peer("../shared", shared_dir()) else {
        return;
    };
    let Some(py) = require_peer("python with the reference xacro", peer_python()) else {
        return;
    };
    let corpus = shared.join("corpus").join("ros2_control_demos");
    let mut files = Vec::new();
    corpus_xacros(&corpus, &mut files);
    files.sort();
    assert!(
        files.len() >= 17,
        "corpus has {} .urdf.xacro files",
        files.len()
    );
    let mut failures = Vec::new();
    let mut exact = 0;
    for f in &files {
        let relf = f.strip_prefix(&corpus).expect("in corpus");
        let theirs = oracle(&py, relf, &[], &corpus, &corpus);
        let ours = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .current_dir(&corpus)
            .arg("expand")
            .arg(relf)
            .stdin(Stdio::null())
            .output()
            .expect("run capstan");
        assert!(
            theirs.status.success(),
            "reference failed on {}: {}",
            relf.display(),
            describe(&theirs)
        );
        if !ours.status.success() {
            failures.push(format!("{}: {}", relf.display(), describe(&ours)));
            continue;
        }
        let (a, b) = (
            String::from_utf8_lossy(&ours.stdout),
            String::from_utf8_lossy(&theirs.stdout),
        );
        if a == b {
            exact += 1;
        } else {
            failures.push(format!(
                "{}:\n  {}",
                relf.display(),
                canon_diff(&a, &b).join("\n  ")
            ));
        }
    }
    eprintln!("{exact} of {} corpus files byte-identical", files.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `tests/xacro/shadow/cases.txt`: (name, file under `share/`, args).
fn shadow_cases() -> Vec<(String, String, Vec<String>)> {
    let text = fs::read_to_string(repo_dir().join("tests/xacro/shadow/cases.txt"))
        .expect("tests/xacro/shadow/cases.txt");
    text.lines()
        .map(|l| l.split_whitespace().map(String::from).collect::<Vec<_>>())
        .filter(|w| w.first().is_some_and(|n| !n.starts_with('#')))
        .map(|w| (w[0].clone(), w[1].clone(), w[2..].to_vec()))
        .collect()
}

fn shadow_golden(name: &str) -> String {
    let p = repo_dir().join(format!("tests/xacro/shadow/expected/{name}.urdf"));
    fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The Shadow Hand (Shadow Robot's sr_description, which builds
/// `python.set`s of finger and version names and subtracts them): every
/// case of `cases.txt` expands byte-identically to the reference's output.
/// `$(find sr_description)` is resolved by capstan's own upward
/// `package.xml` search: no `--package`, no ROS environment.
#[test]
fn shadow_hand_matches_the_reference_goldens() {
    let share = repo_dir().join("tests/xacro/shadow/share");
    let cases = shadow_cases();
    assert!(cases.len() >= 10, "only {} Shadow cases", cases.len());
    let mut failures = Vec::new();
    for (name, file, args) in &cases {
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .current_dir(&share)
            .arg("expand")
            .arg(file)
            .args(args)
            .arg("--color=never")
            .env_remove("ROS_PACKAGE_PATH")
            .env_remove("AMENT_PREFIX_PATH")
            .stdin(Stdio::null())
            .output()
            .expect("run capstan");
        let ours = String::from_utf8_lossy(&out.stdout);
        let golden = shadow_golden(name);
        if !out.status.success() {
            failures.push(format!("{name}: {}", describe(&out)));
        } else if ours != golden {
            failures.push(format!(
                "{name}:\n  {}",
                canon_diff(&ours, &golden).join("\n  ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The Shadow goldens are what the live reference prints (with
/// `PYTHONHASHSEED=0`, the seed capstan's set order matches).
#[test]
fn shadow_goldens_are_current_with_the_live_oracle() {
    let Some(py) = require_peer("python with the reference xacro", peer_python()) else {
        return;
    };
    let share = repo_dir().join("tests/xacro/shadow/share");
    let mut stale = Vec::new();
    for (name, file, args) in shadow_cases() {
        let out = Command::new(&py)
            .current_dir(&share)
            .arg(peer_script("xacro.py"))
            .arg(&file)
            .args(&args)
            .env("CAPSTAN_PACKAGE_PATH", ".")
            .env("PYTHONHASHSEED", "0")
            .stdin(Stdio::null())
            .output()
            .expect("run the reference xacro");
        if !out.status.success() || String::from_utf8_lossy(&out.stdout) != shadow_golden(&name) {
            stale.push(name);
        }
    }
    assert!(
        stale.is_empty(),
        "stale Shadow goldens (run tools/peers/xacro_goldens.py): {stale:?}"
    );
}

/// Whatever the expander writes is well-formed XML: every feature case the
/// reference accepts, the Shadow Hand and PR2 are re-parsed with capstan's
/// XML reader; names built by `xacro:element` / `xacro:attribute` that are
/// not XML Names, and comments that would end up holding `--`, are XA001
/// errors instead of output that no XML reader accepts (the reference
/// writes them as they are: `<x><script/>`).
#[test]
fn expander_output_always_parses() {
    let mut outputs: Vec<(String, String)> = Vec::new();
    for case in cases() {
        let out = capstan(&case, &args_of(&case));
        if out.status.success() {
            outputs.push((rel(&case), String::from_utf8_lossy(&out.stdout).into()));
        }
    }
    for (dir, file) in [
        (
            "tests/xacro/shadow/share",
            "sr_description/robots/sr_hand_bimanual.urdf.xacro",
        ),
        ("bench/pr2/share", "pr2_description/robots/pr2.urdf.xacro"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .current_dir(repo_dir().join(dir))
            .args(["expand", file])
            .output()
            .expect("run capstan");
        assert!(out.status.success(), "{file}: {}", describe(&out));
        outputs.push((file.into(), String::from_utf8_lossy(&out.stdout).into()));
    }
    assert!(outputs.len() > 100, "only {} outputs", outputs.len());
    for (name, text) in &outputs {
        let text = capstan::source::Text::from(text.as_str());
        let (doc, diags) = xml::parse(&text, Default::default(), &ParseOptions::default());
        let errors: Vec<_> = diags.iter().filter(|d| d.is_error()).collect();
        assert!(doc.is_some() && errors.is_empty(), "{name}: {errors:?}");
    }

    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("xacro_names");
    fs::create_dir_all(&dir).expect("tmp dir");
    for (name, body, want) in [
        (
            "element",
            "<xacro:element xacro:name=\"${'x><script'}\"/>",
            "not a valid XML element name",
        ),
        (
            "element_space",
            "<xacro:element xacro:name=\"a b\"/>",
            "not a valid XML element name",
        ),
        (
            "attribute",
            "<link name=\"a\"><xacro:attribute name=\"x y\" value=\"1\"/></link>",
            "not a valid XML attribute name",
        ),
        (
            "attribute_gt",
            "<link name=\"a\"><xacro:attribute name=\"${'x>'}\" value=\"1\"/></link>",
            "not a valid XML attribute name",
        ),
        (
            "comment",
            "<!-- xacro:eval-comments -->\n<!-- a ${'-'+'-'} b -->",
            "'--' is not allowed in a comment",
        ),
        (
            "comment_end",
            "<!-- xacro:eval-comments -->\n<!-- a ${'-'}-->",
            "'--' is not allowed in a comment",
        ),
    ] {
        let f = dir.join(format!("{name}.xacro"));
        let text = format!(
            "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n{body}\n<link name=\"b\"/>\n</robot>\n"
        );
        fs::write(&f, text).expect("write case");
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .args(["expand", "--color=never"])
            .arg(&f)
            .output()
            .expect("run capstan");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(
            err.contains("error[XA001]") && err.contains(want),
            "{name}: {err}"
        );
        assert!(out.stdout.is_empty(), "{name}");
    }
}
