//! Packages found without ROS (issue 12 item 6), on a fixture laid out as
//! the pip install of example-robot-data (tests/fixtures/pip_layout): the
//! folder `share/example-robot-data/` holds a package.xml that names
//! `example_robot_descriptions`, and the URDF says
//! `package://example-robot-data/…` and `package:///example-robot-data/…`.
//! With no ROS environment, the first resolves by folder name and the
//! second is read with a warning that ROS's resource_retriever refuses it.
//! (tests/it/corpus_erd.rs and tests/it/mjcf_peers.rs do the same on the real
//! installed example-robot-data.)

use crate::common;
use common::peers::{describe, repo_dir, scratch_dir};
use std::process::{Command, Output};

fn fixture() -> String {
    repo_dir()
        .join("tests/fixtures/pip_layout/share/example-robot-data/robots/box_description/urdf/box.urdf")
        .display()
        .to_string()
}

fn capstan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args)
        .env_remove("ROS_PACKAGE_PATH")
        .env_remove("AMENT_PREFIX_PATH")
        .output()
        .expect("run capstan")
}

#[test]
fn lint_finds_the_package_by_folder_name_and_warns_of_the_empty_authority() {
    let out = capstan(&["lint", "--format", "json", "--no-config", &fixture()]);
    assert!(out.status.success(), "{}", describe(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let diags = v["diagnostics"].as_array().expect("diagnostics");
    assert_eq!(v["summary"]["errors"], 0, "{v}");
    assert_eq!(diags.len(), 1, "{v}");
    let d = &diags[0];
    assert_eq!(
        (d["code"].as_str(), d["severity"].as_str()),
        (Some("U028"), Some("warning"))
    );
    assert_eq!(d["location"]["line"], 21, "{d}");
    let note = d["notes"].to_string();
    assert!(
        note.contains("resource_retriever") && note.contains("Pinocchio"),
        "{d}"
    );
}

#[test]
fn convert_resolves_both_uris_with_no_environment() {
    let dir = scratch_dir("packages_without_ros");
    let out_path = dir.join("box.xml");
    let out = capstan(&[
        "convert",
        &fixture(),
        "--to",
        "mjcf",
        "--color",
        "never",
        "-o",
        &out_path.to_string_lossy(),
    ]);
    assert!(out.status.success(), "{}", describe(&out));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("warning[M010]"), "{stderr}");
    assert!(!stderr.contains("error"), "{stderr}");
    let mjcf = std::fs::read_to_string(&out_path).expect("mjcf");
    let mesh = repo_dir().join(
        "tests/fixtures/pip_layout/share/example-robot-data/robots/box_description/meshes/box.stl",
    );
    let mesh = std::fs::canonicalize(mesh).expect("mesh");
    // both URIs name the fixture's mesh (one asset per URI), and both geoms
    // are written
    let file = format!("file=\"{}\"", mesh.display());
    assert_eq!(mjcf.matches(&file).count(), 2, "{mjcf}");
    assert_eq!(mjcf.matches("type=\"mesh\"").count(), 2, "{mjcf}");
}
