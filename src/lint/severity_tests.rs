//! Every finding has the severity its code declares: each rule's doc example,
//! every file of `tests/bad/`, and the findings a code declares a second
//! severity for.

use crate::diag::{Code, Diagnostic, Severity, codes};
use crate::driver::session::Session;
use std::path::{Path, PathBuf};

fn lint_text(text: &str) -> Vec<Diagnostic> {
    let mut s = Session::default();
    let loaded = s.load_bytes("example.urdf".into(), None, text.as_bytes());
    s.lint(&loaded)
}

fn lint_file(path: &Path) -> Vec<Diagnostic> {
    let mut s = Session::default();
    let loaded = s.load_file(path);
    s.lint(&loaded)
}

/// Whether `d`'s severity is one its code declares.
fn declared(d: &Diagnostic) -> bool {
    d.severity == d.code.severity() || Some(d.severity) == d.code.also()
}

fn bad_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad");
    let mut out = Vec::new();
    let mut dirs = vec![root];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "urdf" || x == "xacro") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_rule_example_emits_its_declared_severity() {
    for r in super::all_rules() {
        let Some(example) = r.example() else { continue };
        let diags = lint_text(&example);
        let own: Vec<&Diagnostic> = diags.iter().filter(|d| d.code == r.code).collect();
        assert!(!own.is_empty(), "{} example does not trigger it", r.code);
        for d in &diags {
            assert!(
                declared(d),
                "{} example: {} `{}` is a {}, declared {}",
                r.code,
                d.code,
                d.message,
                d.severity.as_str(),
                d.code.severity().as_str()
            );
        }
        assert!(
            own.iter().any(|d| d.severity == r.severity()),
            "{} example: none of its findings is a {}",
            r.code,
            r.severity().as_str()
        );
    }
}

#[test]
fn every_bad_file_emits_declared_severities() {
    let files = bad_files();
    assert!(files.len() > 50, "tests/bad has {} files", files.len());
    for f in files {
        for d in lint_file(&f) {
            assert!(
                declared(&d),
                "{}: {} `{}` is a {}, declared {}",
                f.display(),
                d.code,
                d.message,
                d.severity.as_str(),
                d.code.severity().as_str()
            );
        }
    }
}

fn severities(text: &str, code: Code) -> Vec<Severity> {
    let diags = lint_text(text);
    assert!(diags.iter().all(declared), "{diags:#?}");
    diags
        .iter()
        .filter(|d| d.code == code)
        .map(|d| d.severity)
        .collect()
}

#[test]
fn a_mimic_on_a_fixed_joint_is_a_u023_warning_like_every_u023() {
    let fixed = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
<joint name="f" type="fixed"><parent link="b"/><child link="c"/><mimic joint="j"/></joint></robot>"#;
    assert_eq!(
        severities(fixed, codes::MIMIC_TYPE_MISMATCH),
        [Severity::Warning]
    );
    assert_eq!(codes::MIMIC_TYPE_MISMATCH.severity(), Severity::Warning);
}

#[test]
fn the_second_severities_are_the_declared_ones() {
    let two_shapes = r#"<robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/><sphere radius="1"/></geometry></visual></link></robot>"#;
    assert_eq!(
        severities(two_shapes, codes::INVALID_GEOMETRY),
        [Severity::Warning]
    );
    let messages = r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a${xacro.message('m')}${xacro.error('e')}"/></robot>"#;
    let mut got = severities(messages, codes::XACRO_MESSAGE);
    got.sort();
    assert_eq!(got, [Severity::Warning, Severity::Info]);
}
