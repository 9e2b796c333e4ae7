//! The 69 URDFs of the `example-robot-data` package, read with no ROS
//! environment: capstan sees the same link/joint tree as urdfdom for every
//! file check_urdf accepts, and every error it reports is a real defect
//! listed below with its reason.

use crate::common;

use capstan::driver::session::Session;
use capstan::source::PackageResolver;
use common::peers::{peer_script, python, require_peer};
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::process::Command;

/// Files with errors, the codes, and why each is a real defect.
const EXPECTED: &[(&str, &[&str], &str)] = &[
    (
        "alex_psyonic_hands.urdf",
        &["U020", "U024"],
        "mimics joints named without the `Left_` prefix; hand base inertias fail A+B>=C (MuJoCo refuses)",
    ),
    (
        "allegro_left_hand.urdf",
        &["U024"],
        "finger inertias fail A+B>=C (MuJoCo refuses); material `black` is defined with a colour in an earlier visual, which urdfdom registers globally (no U029)",
    ),
    (
        "allegro_right_hand.urdf",
        &["U024"],
        "finger inertias fail A+B>=C (MuJoCo refuses); material `black` is defined with a colour in an earlier visual, which urdfdom registers globally (no U029)",
    ),
    (
        "anymal-kinova.urdf",
        &["U024"],
        "base inertia has two zero principal moments (MuJoCo: 'inertia must have positive eigenvalues')",
    ),
    (
        "anymal.urdf",
        &["U024"],
        "base inertia has two zero principal moments (MuJoCo refuses)",
    ),
    (
        "anymal_c_simple_description/urdf/anymal.urdf",
        &["U024"],
        "camera inertias fail A+B>=C (MuJoCo refuses)",
    ),
    (
        "b1-z1.urdf",
        &["U024"],
        "base inertia has two zero principal moments (MuJoCo refuses)",
    ),
    (
        "b1.urdf",
        &["U024"],
        "base inertia has two zero principal moments (MuJoCo refuses)",
    ),
    (
        "finger_edu.urdf",
        &["U024"],
        "lower link inertia has a zero principal moment (MuJoCo refuses)",
    ),
    (
        "go1.urdf",
        &["U024"],
        "base inertia has two zero principal moments (MuJoCo refuses)",
    ),
    (
        "human.urdf",
        &["U025"],
        "massless virtual links on moving joints (MuJoCo: 'mass and inertia of moving bodies must be larger than mjMINVAL')",
    ),
    (
        "hyq_no_sensors.urdf",
        &["U024"],
        "base inertia has two zero principal moments",
    ),
    (
        "icub.urdf",
        &["U024", "U033"],
        "head and other inertias are ~1e-35, effectively zero, on links with mass: not positive definite (U024) and below MuJoCo's mjMINVAL on a moving mass (U033)",
    ),
    (
        "icub_reduced.urdf",
        &["U024", "U033"],
        "head and other inertias are ~1e-35, effectively zero, on links with mass: not positive definite (U024) and below MuJoCo's mjMINVAL on a moving mass (U033)",
    ),
    (
        "pr2.urdf",
        &["U024"],
        "sensor_mount_link inertia fails A+B>=C (MuJoCo refuses)",
    ),
    (
        "romeo.urdf",
        &["U025"],
        "finger links on moving joints have no mass",
    ),
    (
        "romeo_laas_small.urdf",
        &["U024", "U028"],
        "inertias with negative eigenvalues (MuJoCo refuses); the massless gripper links carry no collision geometry, so they are virtual links (U025 a warning); meshes at absolute paths of the authors' machine (/usr/Romeo/...)",
    ),
    (
        "romeo_small.urdf",
        &["U024"],
        "shoulder inertias fail A+B>=C",
    ),
    (
        "talos_left_arm.urdf",
        &["U030"],
        "transmissions for joints this arm-only model does not contain",
    ),
    (
        "talos_reduced_corrected.urdf",
        &["U029"],
        "material `FlatBlack` never defined",
    ),
    (
        "tiago.urdf",
        &["U024"],
        "antenna inertias have a negative eigenvalue",
    ),
    (
        "tiago_dual.urdf",
        &["U024"],
        "antenna inertias have a negative eigenvalue",
    ),
    (
        "tiago_no_hand.urdf",
        &["U024"],
        "antenna inertias have a negative eigenvalue",
    ),
    (
        "ur3.urdf",
        &["U002", "U014"],
        "an empty <robot> with no name (the issue's known defect)",
    ),
];

fn expected_for(path: &str) -> BTreeSet<&'static str> {
    EXPECTED
        .iter()
        .filter(|(suffix, _, _)| path.ends_with(&format!("/{suffix}")))
        .flat_map(|(_, codes, _)| codes.iter().copied())
        .collect()
}

fn erd(py: &PathBuf, arg: Option<&str>) -> String {
    let mut cmd = Command::new(py);
    cmd.arg(peer_script("erd_urdfs.py"));
    if let Some(a) = arg {
        cmd.arg(a);
    }
    let out = cmd.output().expect("run erd_urdfs.py");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[derive(Debug, PartialEq)]
struct Tree {
    links: BTreeSet<String>,
    joints: BTreeMap<String, (String, String)>,
}

fn urdfdom_tree(py: &PathBuf, file: &str) -> Option<Tree> {
    let out = Command::new(py)
        .arg(peer_script("urdfdom_tree.py"))
        .arg(file)
        .output()
        .ok()?;
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).ok()?;
    if v["ok"] != serde_json::Value::Bool(true) {
        return None;
    }
    let links = v["links"]
        .as_array()?
        .iter()
        .filter_map(|l| l.as_str().map(String::from))
        .collect();
    let joints = v["joints"]
        .as_array()?
        .iter()
        .filter_map(|j| {
            Some((
                j["name"].as_str()?.to_string(),
                (
                    j["parent"].as_str()?.to_string(),
                    j["child"].as_str()?.to_string(),
                ),
            ))
        })
        .collect();
    Some(Tree { links, joints })
}

fn capstan_tree(robot: &capstan::model::Robot) -> Tree {
    Tree {
        links: robot
            .links
            .values()
            .map(|l| l.name.value.to_string())
            .collect(),
        joints: robot
            .joints
            .values()
            .map(|j| {
                let n = |s: &Option<capstan::model::Spanned<capstan::model::Name>>| {
                    s.as_ref().map(|s| s.value.to_string()).unwrap_or_default()
                };
                (
                    j.name.value.to_string(),
                    (n(&j.parent_name), n(&j.child_name)),
                )
            })
            .collect(),
    }
}

#[test]
fn example_robot_data_matches_urdfdom_and_errors_are_real() {
    let Some(py) = require_peer("python with example-robot-data", python()) else {
        return;
    };
    let files: Vec<String> = erd(&py, None).lines().map(String::from).collect();
    assert_eq!(files.len(), 69, "example-robot-data ships 69 URDFs");
    // No ROS environment: `package://example-robot-data/…` is found by the
    // upward search, by folder name (its package.xml names
    // `example_robot_descriptions`), as on a machine without ROS (item 6).
    let mut session = Session::new(PackageResolver::new(), Default::default());
    let mut problems = Vec::new();
    let mut compared = 0;
    let mut empty_authority = 0;
    for f in &files {
        let loaded = session.load_file(std::path::Path::new(f));
        let diags = session.lint(&loaded);
        empty_authority += diags
            .iter()
            .filter(|d| d.code.as_str() == "U028" && !d.is_error())
            .filter(|d| d.notes.iter().any(|n| n.contains("resource_retriever")))
            .count();
        let got: BTreeSet<&str> = diags
            .iter()
            .filter(|d| d.is_error())
            .map(|d| d.code.as_str())
            .collect();
        let want = expected_for(f);
        if got != want {
            let msgs: Vec<String> = diags
                .iter()
                .filter(|d| d.is_error())
                .take(3)
                .map(|d| d.message.clone())
                .collect();
            problems.push(format!("{f}: errors {got:?}, expected {want:?}: {msgs:?}"));
        }
        if let (Some(ours), Some(theirs)) = (loaded.robot.as_ref(), urdfdom_tree(&py, f)) {
            compared += 1;
            if capstan_tree(ours) != theirs {
                problems.push(format!("{f}: link/joint tree differs from urdfdom"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    assert_eq!(compared, 68, "check_urdf accepts 68 of 69 (not ur3.urdf)");
    // talos_full_v2 and talos_full_v2_box: 186 `package:///example-robot-data/…`
    // URIs (tools/peers/README.md), read with a warning each.
    assert_eq!(empty_authority, 186, "package:/// URIs read with a warning");
}
