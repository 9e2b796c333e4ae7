//! The schemas agree with the program: every example's extension elements
//! validate against `schema/capstan-tendon.xsd` (xmllint), files the reader
//! rejects for attribute values fail it too, and every `capstan analyze
//! --format json` output validates against `schema/analysis.schema.json`
//! (Python `jsonschema`, draft 2020-12).

use crate::common;

use capstan::driver::session::Session;
use common::peers::{describe, python, repo_dir, require_peer, run, scratch_dir, tool};
use std::path::{Path, PathBuf};
use std::process::Command;

fn urdfs(dir: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(repo_dir().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        // Only the robots with the tendon extension (examples/ also holds
        // plain URDFs such as two_link_arm.urdf).
        .filter(|p| std::fs::read_to_string(p).is_ok_and(|t| t.contains("urn:capstan:tendon:1")))
        .collect();
    v.sort();
    v
}

/// The extracted extension document of a file, written to `dir`.
fn extract(file: &Path, dir: &Path) -> PathBuf {
    let mut s = Session::default();
    let loaded = s.load_file(file);
    let doc = capstan::extension::extension_document(
        loaded.doc.as_ref().unwrap(),
        loaded.robot.as_ref().unwrap(),
    )
    .expect("has extension elements");
    let out = dir.join(file.file_name().unwrap()).with_extension("xml");
    std::fs::write(&out, doc).unwrap();
    out
}

fn xmllint_ok(xmllint: &Path, doc: &Path) -> (bool, String) {
    let xsd = repo_dir().join("schema/capstan-tendon.xsd");
    let out = run(
        xmllint,
        [
            "--noout".as_ref(),
            "--schema".as_ref(),
            xsd.as_os_str(),
            doc.as_os_str(),
        ],
    );
    (out.status.success(), describe(&out))
}

#[test]
fn examples_validate_against_the_xsd() {
    let Some(xmllint) = require_peer("xmllint", tool("xmllint")) else {
        return;
    };
    let dir = scratch_dir("xsd-examples");
    for f in urdfs("examples") {
        let doc = extract(&f, &dir);
        let (ok, why) = xmllint_ok(&xmllint, &doc);
        assert!(ok, "{}: {why}", f.display());
    }
}

/// Version 1.1 via points (issue 16): the routed examples validate, and a
/// via before the first wrap or with a bad `xyz` does not.
#[test]
fn via_points_validate_against_the_xsd() {
    let Some(xmllint) = require_peer("xmllint", tool("xmllint")) else {
        return;
    };
    let dir = scratch_dir("xsd-vias");
    let routed = urdfs("tests/data/mjcf/spatial");
    assert!(routed.len() >= 4);
    for f in routed
        .iter()
        .chain([&repo_dir().join("tests/bad/tendon/T023-tendon-lifts-off.urdf")])
    {
        let doc = extract(f, &dir);
        let (ok, why) = xmllint_ok(&xmllint, &doc);
        assert!(ok, "{}: {why}", f.display());
    }
    let good =
        std::fs::read_to_string(repo_dir().join("tests/bad/tendon/T023-tendon-lifts-off.urdf"))
            .unwrap();
    let first_via = r#"<capstan:via link="l1" xyz="0.05 0.03 0"/>"#;
    for (name, bad) in [
        (
            "before",
            good.replace(first_via, "").replace(
                r#"<capstan:wrap pulley="p1" sense="+"/>"#,
                &format!("{first_via}<capstan:wrap pulley=\"p1\" sense=\"+\"/>"),
            ),
        ),
        (
            "xyz",
            good.replace(first_via, r#"<capstan:via link="l1" xyz="0.05 nan"/>"#),
        ),
    ] {
        let f = dir.join(format!("{name}.urdf"));
        std::fs::write(&f, bad).unwrap();
        let doc = extract(&f, &dir);
        let (ok, why) = xmllint_ok(&xmllint, &doc);
        assert!(!ok, "{name} should fail the schema: {why}");
    }
}

#[test]
fn bad_attribute_values_fail_the_xsd_too() {
    let Some(xmllint) = require_peer("xmllint", tool("xmllint")) else {
        return;
    };
    let dir = scratch_dir("xsd-bad");
    for name in [
        "T002-pulley-bad-radius.urdf",
        "T003-tendon-bad-attribute.urdf",
    ] {
        let f = repo_dir().join("tests/bad/tendon").join(name);
        let doc = extract(&f, &dir);
        let (ok, why) = xmllint_ok(&xmllint, &doc);
        assert!(!ok, "{name} should fail the schema: {why}");
    }
}

fn has_jsonschema(py: &Path) -> bool {
    Command::new(py)
        .args(["-c", "import jsonschema"])
        .status()
        .is_ok_and(|s| s.success())
}

const VALIDATE: &str = r#"
import json, sys, jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
v = jsonschema.Draft202012Validator(schema)
bad = 0
for path in sys.argv[2:]:
    for e in v.iter_errors(json.load(open(path))):
        bad += 1
        print(f"{path}: {'/'.join(map(str, e.absolute_path))}: {e.message[:200]}")
sys.exit(1 if bad else 0)
"#;

#[test]
fn analysis_json_validates_against_its_schema() {
    let py = python().filter(|p| has_jsonschema(p));
    let Some(py) = require_peer("python with jsonschema", py) else {
        return;
    };
    let dir = scratch_dir("json-schema");
    let bin = env!("CARGO_BIN_EXE_capstan");
    let mut outputs = Vec::new();
    let mut files = urdfs("examples");
    files.extend(urdfs("tests/bad/tendon"));
    for (k, f) in files.iter().enumerate() {
        let mut args = vec![
            "analyze".to_string(),
            f.display().to_string(),
            "--format".into(),
            "json".into(),
        ];
        if f.ends_with("tsai-lee-finger.urdf") {
            args.extend([
                "--min-tension".into(),
                "1".into(),
                "--torque".into(),
                "j1=0.1".into(),
            ]);
        }
        let out = Command::new(bin).args(&args).output().unwrap();
        assert!(
            matches!(out.status.code(), Some(0 | 1)),
            "{}: {}",
            f.display(),
            describe(&out)
        );
        let path = dir.join(format!("{k}.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        outputs.push(path);
    }
    let schema = repo_dir().join("schema/analysis.schema.json");
    let out = Command::new(&py)
        .args(["-c", VALIDATE])
        .arg(&schema)
        .args(&outputs)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
}

const VALIDATE_CONVERT: &str = r#"
import json, sys, yaml, jsonschema
schema = json.load(open(sys.argv[1]))
params = dict(schema["$defs"]["controller_parameters"])
params["$defs"] = schema["$defs"]
bad = 0
for path in sys.argv[2:]:
    if path.endswith(".yaml"):
        doc, s = yaml.safe_load(open(path)), params
    else:
        doc, s = json.load(open(path)), schema
    for e in jsonschema.Draft202012Validator(s).iter_errors(doc):
        bad += 1
        print(f"{path}: {'/'.join(map(str, e.absolute_path))}: {e.message[:200]}")
sys.exit(1 if bad else 0)
"#;

#[test]
fn convert_yaml_and_json_validate_against_the_schema() {
    let py = python().filter(|p| {
        has_jsonschema(p)
            && Command::new(p)
                .args(["-c", "import yaml"])
                .status()
                .is_ok_and(|s| s.success())
    });
    let Some(py) = require_peer("python with jsonschema and yaml", py) else {
        return;
    };
    let dir = scratch_dir("convert-schema");
    let bin = env!("CARGO_BIN_EXE_capstan");
    let mut outputs = Vec::new();
    // The examples, and a version 1.1 file (springs: the parameters carry
    // the verdict, the springs and H).
    let mut files = urdfs("examples");
    files.push(repo_dir().join("tests/bad/tendon/T022-spring-outside-analysis.urdf"));
    for (k, f) in files.iter().enumerate() {
        for to in ["yaml", "json"] {
            let out = Command::new(bin)
                .arg("convert")
                .arg(f)
                .args(["--to", to])
                .output()
                .unwrap();
            assert_eq!(
                out.status.code(),
                Some(0),
                "{}: {}",
                f.display(),
                describe(&out)
            );
            let path = dir.join(format!("{k}.{to}"));
            std::fs::write(&path, &out.stdout).unwrap();
            outputs.push(path);
        }
    }
    let schema = repo_dir().join("schema/analysis.schema.json");
    let out = Command::new(&py)
        .args(["-c", VALIDATE_CONVERT])
        .arg(&schema)
        .args(&outputs)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
}
