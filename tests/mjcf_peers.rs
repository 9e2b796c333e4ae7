//! `capstan convert --to mjcf` judged by MuJoCo: every example-robot-data
//! URDF converts and compiles; MuJoCo's FK of the output matches capstan's
//! own; where MuJoCo's own URDF importer loads the file, both models agree;
//! mimic equalities hold under load. The MuJoCo side is
//! tools/peers/mjcf_check.py (one process for all files).

mod common;

use capstan::session::Session;
use common::mjcf::{Judge, Rng, TOL, check_with_mujoco, configs, judge_file, num};
use common::peers::*;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Files that are not converted, with the reason.
const EXCEPTIONS: &[(&str, &str)] = &[(
    "ur_description/urdf/ur3.urdf",
    "an empty <robot> with no name and no links (check_urdf rejects it too)",
)];

/// Flags for the whole corpus: 21 files have inertias or massless moving bodies MuJoCo refuses,
/// romeo_laas_small.urdf names 20 .mesh files that do not exist.
const FLAGS: &[&str] = &["--fix-inertia", "--skip-bad-meshes"];

/// Largest mimic residual in the example-robot-data grippers (rad or m),
/// measured while no limit is active: MuJoCo's equality constraints are
/// soft (solref 0.02 s, solimp 0.9..0.95), and these fingers carry the
/// gravity load of repaired (1 g) bodies through chains of mimics.
/// Measured: 1.0e-4 (baxter), 1.6e-4 (panda), 8.5e-3 (pr2), 1.0e-2 (talos).
const MIMIC_TOL: f64 = 2e-2;
/// The same on the two-link test robot swinging under gravity (±1.5 rad):
/// measured 7.6e-3 with MuJoCo's default solref 0.02 s, 4.8e-4 with
/// solref 0.004 s — the residual scales with the constraint's time
/// constant squared, so it is softness, not a wrong relation (an
/// inverted polycoef leaves residuals of the order of the motion).
const MIMIC_TOL_SMALL: f64 = 1e-2;

/// How many files MuJoCo 4.0.1's own importer loads, without ur3.urdf
/// (tools/peers/README.md: 11 of 69, one of them the empty ur3).
const IMPORTER_LOADS: usize = 10;

fn erd(py: &Path) -> (Vec<PathBuf>, String) {
    let out = run(py, [peer_script("erd_urdfs.py")]);
    assert!(out.status.success(), "{}", describe(&out));
    let files: Vec<PathBuf> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(PathBuf::from)
        .collect();
    let out = run(
        py,
        [
            peer_script("erd_urdfs.py").into_os_string(),
            "--prefix".into(),
        ],
    );
    assert!(out.status.success(), "{}", describe(&out));
    let prefix = String::from_utf8_lossy(&out.stdout).trim().to_string();
    (files, prefix)
}

/// `robots/<rest>` of an example-robot-data path, e.g. `ur_description/urdf/ur3.urdf`.
fn short(p: &Path) -> String {
    let s = p.to_string_lossy();
    s.rsplit_once("/robots/")
        .map_or(s.to_string(), |(_, r)| r.to_string())
}

fn convert(urdf: &Path, out: &Path, prefix: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("convert")
        .arg(urdf)
        .args(["--to", "mjcf", "--color", "never"])
        .args(FLAGS)
        .arg("-o")
        .arg(out)
        .env("AMENT_PREFIX_PATH", prefix)
        .output()
        .expect("run capstan")
}

const MIMIC_URDF: &str = r#"<robot name="mimic2">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.2 0 0"/><mass value="0.5"/>
    <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/></inertial></link>
  <joint name="leader" type="continuous"><parent link="base"/><child link="a"/>
    <axis xyz="0 1 0"/></joint>
  <joint name="follower" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <mimic joint="leader" multiplier="-0.5" offset="0.1"/></joint>
</robot>"#;

#[test]
fn mimic_equality_holds_under_gravity() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_mimic");
    let urdf = dir.join("mimic2.urdf");
    std::fs::write(&urdf, MIMIC_URDF).expect("write urdf");
    let out_path = dir.join("mimic2.xml");
    let out = convert(&urdf, &out_path, "");
    assert!(out.status.success(), "{}", describe(&out));
    let text = std::fs::read_to_string(&out_path).expect("read mjcf");
    assert!(
        text.contains(r#"joint1="follower" joint2="leader" polycoef="0.1 -0.5 0 0 0""#),
        "{text}"
    );
    let mut session = Session::default();
    let robot = session.load_file(&urdf).robot.expect("robot");
    let jobs = vec![json!({"name": "mimic2", "mjcf": out_path, "urdf": urdf,
        "configs": configs(&robot, &mut Rng(7))})];
    let res = check_with_mujoco(&py, &dir, jobs);
    let f = &res["files"][0];
    assert_eq!(f["ok"], json!(true), "{f}");
    let r = num(&f["mimic"]["residual"]);
    assert!(
        r <= MIMIC_TOL_SMALL && f["mimic"]["samples"].as_u64() > Some(100),
        "{f}"
    );
    assert!(
        num(&f["fk"]["pos"]) <= TOL && num(&f["fk"]["rot"]) <= TOL,
        "{f}"
    );
}

#[test]
fn erd_urdfs_convert_and_compile_and_agree_with_mujoco() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let (files, prefix) = erd(&py);
    assert_eq!(files.len(), 69);
    let dir = scratch_dir("mjcf_erd");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut jobs = Vec::new();
    let mut failures = Vec::new();
    for f in &files {
        let name = short(f);
        let out_path = dir.join(format!("{}.xml", name.replace('/', "__")));
        let out = convert(f, &out_path, &prefix);
        if let Some((_, why)) = EXCEPTIONS.iter().find(|(n, _)| *n == name) {
            assert!(!out.status.success(), "{name} ({why}) now converts");
            continue;
        }
        if !out.status.success() {
            failures.push(format!("{name}: {}", describe(&out)));
            continue;
        }
        let mut session = Session::default();
        let loaded = session.load_file(f);
        let robot = loaded.robot.expect("robot");
        jobs.push(json!({
            "name": name, "mjcf": out_path, "urdf": f,
            "configs": configs(&robot, &mut rng),
        }));
    }
    assert!(
        failures.is_empty(),
        "conversions failed:\n{}",
        failures.join("\n")
    );
    assert_eq!(jobs.len(), 69 - EXCEPTIONS.len());
    let res = check_with_mujoco(&py, &dir, jobs);
    judge(&res);
}

fn judge(res: &Value) {
    let files = res["files"].as_array().expect("files");
    let mut bad = Vec::new();
    let mut importer_loaded = 0;
    let mut mimic_models = 0;
    let j = Judge {
        mimic_tol: Some(MIMIC_TOL),
        compare_mass: true,
    };
    for f in files {
        let (b, loaded) = judge_file(f, &j);
        bad.extend(b);
        importer_loaded += usize::from(loaded);
        mimic_models += usize::from(f["mimic"].is_object() && f["ok"] == json!(true));
    }
    assert!(
        bad.is_empty(),
        "MuJoCo {}:\n{}",
        res["mujoco"],
        bad.join("\n")
    );
    assert_eq!(
        importer_loaded, IMPORTER_LOADS,
        "files MuJoCo's importer loads"
    );
    assert!(
        mimic_models >= 3,
        "models with mimic equalities: {mimic_models}"
    );
}
