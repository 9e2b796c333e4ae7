//! `capstan graph` and `capstan analyze` on the command line: DOT styles,
//! YAML equal to JSON, exit statuses, and malformed extensions that must be
//! reported, never panic.

use crate::common;

use common::{capstan, example};

use common::peers::{describe, python, repo_dir, require_peer, scratch_dir};
use std::process::Command;

#[test]
fn graph_uses_the_papers_edge_styles() {
    let out = capstan(&["graph", &example("tsai-lee-finger.urdf")]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    let dot = String::from_utf8_lossy(&out.stdout);
    assert!(
        dot.contains("\"base\" -- \"link1\" [label=\"j1\"]"),
        "{dot}"
    );
    assert!(
        dot.contains("\"p4\" -- \"link2\" [color=\"black:invis:black\""),
        "{dot}"
    );
    assert!(dot.contains("\"p5\" -- \"link2\" [penwidth=3"), "{dot}");
    assert!(
        dot.contains("\"link1\" [peripheries=2, xlabel=\"transfer\"]"),
        "{dot}"
    );
    assert!(dot.contains("\"p8\" [shape=box]"), "{dot}");
}

#[test]
fn analyze_exit_statuses() {
    let ok = capstan(&["analyze", &example("tsai-lee-finger.urdf")]);
    assert_eq!(ok.status.code(), Some(0));
    let bad = repo_dir().join("tests/bad/tendon/T009-tendon-no-carrier.urdf");
    let out = capstan(&["analyze", &bad.display().to_string(), "--format", "json"]);
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["complete"], false);
    assert_eq!(v["diagnostics"][0]["code"], "T009");
    let missing = capstan(&["analyze", "/nonexistent/x.urdf"]);
    assert_eq!(missing.status.code(), Some(2));
    let usage = capstan(&[
        "analyze",
        &example("tsai-lee-finger.urdf"),
        "--torque",
        "nope=1",
    ]);
    assert_eq!(usage.status.code(), Some(2));
    let plain = repo_dir().join("tests/bad/tendon/../../../Cargo.toml");
    assert_ne!(
        capstan(&["analyze", &plain.display().to_string()])
            .status
            .code(),
        Some(0)
    );
}

#[test]
fn json_keys_of_the_spec() {
    let out = capstan(&[
        "analyze",
        &example("tsai-lee-finger.urdf"),
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["joints"], serde_json::json!(["j1", "j2", "j3"]));
    assert_eq!(
        v["tendons"][0],
        serde_json::json!({"name": "t1", "kind": "open"})
    );
    let row: Vec<f64> = v["A"][2]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (a, b) in row.iter().zip([-0.01, 0.008, 0.006]) {
        assert!((a - b).abs() < 1e-15, "{row:?}");
    }
    assert_eq!(v["dof"], 3);
    assert_eq!(v["controllable"], true);
    assert_eq!(v["tensions"], serde_json::json!([1.0, 1.0, 1.0, 1.0]));
    assert_eq!(v["constraints"], serde_json::json!([]));
}

#[test]
fn yaml_reads_back_as_the_json() {
    let has_yaml = |p: &std::path::Path| {
        Command::new(p)
            .args(["-c", "import yaml"])
            .status()
            .is_ok_and(|s| s.success())
    };
    let Some(py) = require_peer("python with yaml", python().filter(|p| has_yaml(p))) else {
        return;
    };
    let dir = scratch_dir("yaml-json");
    for name in ["tsai-lee-finger.urdf", "tsai-lee-example3.urdf"] {
        let f = example(name);
        let j = capstan(&["analyze", &f, "--format", "json"]).stdout;
        let y = capstan(&["analyze", &f, "--format", "yaml"]).stdout;
        let (jp, yp) = (
            dir.join(format!("{name}.json")),
            dir.join(format!("{name}.yaml")),
        );
        std::fs::write(&jp, j).unwrap();
        std::fs::write(&yp, y).unwrap();
        let script = "import json,sys,yaml\nj=json.load(open(sys.argv[1]))\ny=yaml.safe_load(open(sys.argv[2]))\nsys.exit(0 if j==y else 1)";
        let out = Command::new(&py)
            .args(["-c", script])
            .arg(&jp)
            .arg(&yp)
            .output()
            .unwrap();
        assert!(out.status.success(), "{name}: {}", describe(&out));
    }
}

const MALFORMED: &[&str] = &[
    r#"<capstan:pulley/>"#,
    r#"<capstan:pulley name="p" joint="j1" link="l1" radius="nan"/>"#,
    r#"<capstan:pulley name="p" radius="-1e999"/>"#,
    r#"<capstan:tendon/>"#,
    r#"<capstan:tendon name="t" type="x"><capstan:actuator name="a"/><capstan:wrap/><capstan:actuator/></capstan:tendon>"#,
    r#"<capstan:tendon name="t" type="open"><capstan:wrap pulley="q" sense="+"/><other/></capstan:tendon>"#,
    r#"<capstan:drive/><capstan:drive joint="j1" name="d"/><capstan:drive joint="j1" name="d"/>"#,
    r#"<capstan:pulley name="w" link="base" radius="0.01"/><capstan:pulley name="w" link="l1" radius="0.01" fixed_to="base"/>"#,
    r#"<capstan:pulley name="p" joint="j1" radius="0.01" fixed_to="nope" offset="x" width="0"/><capstan:bogus/>"#,
    r#"<capstan:pulley name="p" joint="j1" radius="0.01"/><capstan:tendon name="t" type="endless"><capstan:wrap pulley="p" sense="+"/><capstan:wrap pulley="p" sense="-"/><capstan:actuator name="a" reduction="0" max_torque="-1"/></capstan:tendon>"#,
];

#[test]
fn malformed_extensions_are_reported_not_panicked() {
    let dir = scratch_dir("malformed");
    for (k, ext) in MALFORMED.iter().enumerate() {
        let text = format!(
            r#"<robot name="r" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/><link name="l1"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/></joint>
  {ext}
</robot>
"#
        );
        let path = dir.join(format!("{k}.urdf"));
        std::fs::write(&path, text).unwrap();
        let p = path.display().to_string();
        for args in [
            vec!["lint", &p],
            vec!["analyze", &p, "--format", "json"],
            vec!["graph", &p],
        ] {
            let out = capstan(&args);
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert!(!stderr.contains("panicked"), "{k} {args:?}: {stderr}");
            assert_eq!(
                out.status.code(),
                Some(1),
                "{k} {args:?}: {}",
                describe(&out)
            );
        }
    }
}

/// The analysis files the streamed-document test runs on: the examples and
/// every malformed extension (some stop before the graph, some after it).
fn analysis_files() -> Vec<std::path::PathBuf> {
    let mut files: Vec<std::path::PathBuf> = [
        "tsai-lee-fig4.urdf",
        "tsai-lee-example1.urdf",
        "tsai-lee-finger.urdf",
        "tsai-lee-example3.urdf",
    ]
    .iter()
    .map(|n| repo_dir().join("examples").join(n))
    .collect();
    let bad = repo_dir().join("tests").join("bad").join("tendon");
    for f in std::fs::read_dir(&bad).unwrap() {
        files.push(f.unwrap().path());
    }
    files.sort();
    files
}

/// The graph section's own JSON writer (`GraphSection::write_json`, spliced
/// into the document) escapes names as serde_json does: a pulley and a link
/// named with a quote, a backslash, a tab and a non-ASCII letter.
#[test]
fn streamed_graph_escapes_names_like_serde() {
    use capstan::emit::analysis::{Document, Input, to_json};
    let text = std::fs::read_to_string(repo_dir().join("examples").join("tsai-lee-fig4.urdf"))
        .unwrap()
        .replace(r#""pj""#, r#""p&quot;j\&#9;é""#)
        .replace(r#""link1""#, r#""li\nk&quot;1""#);
    let path = scratch_dir("escaped-names").join("fig4-escaped.urdf");
    std::fs::write(&path, text).unwrap();
    let mut session = capstan::driver::session::Session::new(
        capstan::source::PackageResolver::new(),
        capstan::driver::session::Limits::default(),
    );
    let loaded = session.load_file(&path);
    let robot = loaded.robot.as_ref().unwrap();
    let report = session.analysis(&loaded).unwrap();
    let diags = session.lint_with(&loaded, Some(&report));
    let file = path.display().to_string();
    let input = Input {
        file: &file,
        robot,
        analysis: &report,
        diags: &diags,
        sources: &session.sources,
        request: None,
        equilibrium: None,
    };
    let value = to_json(&input);
    assert!(!value["graph"].is_null());
    let mut streamed = Vec::new();
    Document::of(&input).write_json(&mut streamed).unwrap();
    let shown = String::from_utf8_lossy(&streamed).into_owned();
    assert!(shown.contains(r#""p\"j\\\té""#), "{shown}");
    assert!(shown.contains(r#""li\\nk\"1""#), "{shown}");
    assert!(streamed == serde_json::to_vec(&value).unwrap(), "{shown}");
}

/// `analyze --format json|yaml|text|html` and `convert --to json` write the
/// graph section one edge at a time (`Document`); the bytes must equal those
/// written from the collected value of `to_json`, the one `serde_json::Value`
/// of the whole document, with and without a torque request, on files with
/// and without a graph.
#[test]
fn streamed_documents_equal_the_collected_value() {
    use capstan::emit::analysis::{Document, Input, TensionRequest, to_json};
    let (mut with_graph, mut without) = (0, 0);
    for path in analysis_files() {
        let mut session = capstan::driver::session::Session::new(
            capstan::source::PackageResolver::new(),
            capstan::driver::session::Limits::default(),
        );
        let loaded = session.load_file(&path);
        let (Some(robot), Some(report)) = (&loaded.robot, session.analysis(&loaded)) else {
            continue;
        };
        let diags = session.lint_with(&loaded, Some(&report));
        let file = path.display().to_string();
        let request = report.coupling().map(|c| TensionRequest {
            torque: (0..c.joints.len()).map(|k| 0.1 * k as f64 - 0.05).collect(),
            min_tension: 0.5,
        });
        for request in [None, request.as_ref()] {
            let input = Input {
                file: &file,
                robot,
                analysis: &report,
                diags: &diags,
                sources: &session.sources,
                request,
                equilibrium: None,
            };
            let value = to_json(&input);
            let doc = Document::of(&input);
            let mut streamed = Vec::new();
            doc.write_json(&mut streamed).unwrap();
            assert!(
                streamed == serde_json::to_vec(&value).unwrap(),
                "{file}: streamed JSON differs from the collected value"
            );
            assert!(
                doc.to_pretty_string() == serde_json::to_string_pretty(&value).unwrap() + "\n",
                "{file}: streamed pretty JSON differs"
            );
            assert!(
                capstan::emit::yaml::document_to_yaml(&doc) == capstan::emit::yaml::to_yaml(&value),
                "{file}: streamed YAML differs"
            );
            if request.is_none() {
                // The command line writes the same bytes.
                let cli = capstan(&["analyze", &file, "--format", "json"]);
                assert_eq!(cli.stdout, [streamed, b"\n".to_vec()].concat(), "{file}");
                if value["graph"].is_null() {
                    without += 1;
                } else {
                    with_graph += 1;
                }
            }
        }
    }
    assert!(
        with_graph >= 10 && without >= 1,
        "{with_graph} files with a graph, {without} without"
    );
}
