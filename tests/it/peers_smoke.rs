//! Smoke tests for the peer tools themselves: each runs one peer on a tiny
//! inline robot, so a broken install shows up here rather than as a
//! confusing failure in a product test. Peers that are missing skip the test
//! (or fail it under CAPSTAN_REQUIRE_PEERS=1).

use crate::common;

use common::peers::*;
use std::fs;
use std::path::{Path, PathBuf};

const TINY_URDF: &str = r#"<?xml version="1.0"?>
<robot name="tiny">
  <link name="base_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0 0 0.25"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.02" length="0.5"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="arm"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>
  </joint>
</robot>
"#;

fn write_tiny(test: &str) -> PathBuf {
    let path = scratch_dir(test).join("tiny.urdf");
    fs::write(&path, TINY_URDF).expect("write tiny.urdf");
    path
}

fn json_line(stdout: &[u8]) -> serde_json::Value {
    let text = String::from_utf8_lossy(stdout);
    let line = text.lines().last().unwrap_or_default();
    serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

#[test]
fn require_peer_passes_found_peers_through() {
    assert_eq!(require_peer_with("thing", Some(3), true), Some(3));
    assert_eq!(require_peer_with("thing", Some(3), false), Some(3));
    assert_eq!(require_peer_with::<u8>("thing", None, false), None);
}

#[test]
#[should_panic(expected = "peer thing required but missing")]
fn require_peer_panics_when_peers_are_required() {
    require_peer_with::<u8>("thing", None, true);
}

#[test]
fn check_urdf_accepts_tiny_robot() {
    let Some(check) = require_peer("check_urdf", tool("check_urdf")) else {
        return;
    };
    let urdf = write_tiny("check_urdf");
    let out = run(&check, [&urdf]);
    assert!(out.status.success(), "{}", describe(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("robot name is: tiny"), "{stdout}");
    assert!(
        stdout.contains("root Link: base_link has 1 child(ren)"),
        "{stdout}"
    );
}

#[test]
fn xmllint_accepts_tiny_robot() {
    let Some(xmllint) = require_peer("xmllint", tool("xmllint")) else {
        return;
    };
    let urdf = write_tiny("xmllint");
    let out = run(&xmllint, [Path::new("--noout"), &urdf]);
    assert!(out.status.success(), "{}", describe(&out));
}

#[test]
fn urdfdom_tree_reads_links_and_joints() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    if require_peer("check_urdf", tool("check_urdf")).is_none() {
        return;
    }
    let urdf = write_tiny("urdfdom_tree");
    let out = run(&py, [peer_script("urdfdom_tree.py"), urdf]);
    assert!(out.status.success(), "{}", describe(&out));
    let v = json_line(&out.stdout);
    assert_eq!(v["ok"], true, "{v}");
    assert_eq!(v["robot"], "tiny");
    assert_eq!(v["links"], serde_json::json!(["arm", "base_link"]));
    assert_eq!(
        v["joints"],
        serde_json::json!([{"name": "shoulder", "parent": "base_link", "child": "arm"}])
    );
}

#[test]
fn urdfdom_tree_reports_rejection() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    if require_peer("check_urdf", tool("check_urdf")).is_none() {
        return;
    }
    let path = scratch_dir("urdfdom_tree_reject").join("two_roots.urdf");
    fs::write(
        &path,
        r#"<robot name="r"><link name="a"/><link name="b"/></robot>"#,
    )
    .unwrap();
    let out = run(&py, [peer_script("urdfdom_tree.py"), path]);
    assert!(out.status.success(), "{}", describe(&out));
    let v = json_line(&out.stdout);
    assert_eq!(v["ok"], false, "{v}");
    assert!(v["error"].as_str().unwrap_or("").contains("root"), "{v}");
}

#[test]
fn mujoco_loads_tiny_robot() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let urdf = write_tiny("mujoco_load");
    let out = run(&py, [peer_script("mujoco_load.py"), urdf]);
    assert!(out.status.success(), "{}", describe(&out));
    let v = json_line(&out.stdout);
    assert_eq!(v["ok"], true, "{v}");
    // MuJoCo's URDF import fuses the fixed base link into the world body.
    assert_eq!(v["nbody"], 2, "{v}");
    assert_eq!(v["njnt"], 1, "{v}");
    assert_eq!(v["ntendon"], 0, "{v}");
    let mass = v["mass"].as_f64().expect("mass");
    assert!((mass - 0.5).abs() < 1e-9, "{v}");
}

#[test]
fn reference_xacro_resolves_find_through_the_shim() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("xacro_shim");
    let pkg = dir.join("src").join("tiny_pkg");
    fs::create_dir_all(pkg.join("urdf")).unwrap();
    fs::write(
        pkg.join("package.xml"),
        "<?xml version=\"1.0\"?>\n<package format=\"3\"><name>tiny_description</name></package>\n",
    )
    .unwrap();
    fs::write(
        pkg.join("urdf").join("arm.xacro"),
        r#"<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="len"><link name="arm_${len}"/></xacro:macro>
</robot>
"#,
    )
    .unwrap();
    let top = dir.join("top.urdf.xacro");
    fs::write(
        &top,
        r#"<robot name="shim" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="len" default="1"/>
  <xacro:include filename="$(find tiny_description)/urdf/arm.xacro"/>
  <xacro:arm len="$(arg len)"/>
  <mesh_uri value="$(find tiny_description)/meshes/a.stl"/>
</robot>
"#,
    )
    .unwrap();
    let out_path = dir.join("top.urdf");
    let out = std::process::Command::new(&py)
        .arg(peer_script("xacro.py"))
        .arg(&top)
        .arg("len:=7")
        .arg("-o")
        .arg(&out_path)
        .env("CAPSTAN_PACKAGE_PATH", dir.join("src"))
        .output()
        .expect("run xacro.py");
    assert!(out.status.success(), "{}", describe(&out));
    let text = fs::read_to_string(&out_path).unwrap();
    assert!(text.contains(r#"<link name="arm_7"/>"#), "{text}");
    let share = pkg.canonicalize().unwrap();
    assert!(
        text.contains(&format!("{}/meshes/a.stl", share.display())),
        "{text}"
    );
}
