//! `capstan convert --to mjcf` judged by MuJoCo: every example-robot-data
//! URDF converts and compiles; MuJoCo's FK of the output matches capstan's
//! own; where MuJoCo's own URDF importer loads the file, both models agree;
//! mimic equalities hold under load. The MuJoCo side is
//! tools/peers/mjcf_check.py (one process for all files).

use crate::common;

use capstan::driver::session::Session;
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

/// The 69 URDFs of the installed example-robot-data.
fn erd(py: &Path) -> Vec<PathBuf> {
    let out = run(py, [peer_script("erd_urdfs.py")]);
    assert!(out.status.success(), "{}", describe(&out));
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(PathBuf::from)
        .collect()
}

/// `robots/<rest>` of an example-robot-data path, e.g. `ur_description/urdf/ur3.urdf`.
fn short(p: &Path) -> String {
    let s = p.to_string_lossy();
    s.rsplit_once("/robots/")
        .map_or(s.to_string(), |(_, r)| r.to_string())
}

/// `capstan convert --to mjcf` with no ROS environment: the pip install's
/// `package://example-robot-data/…` is found by the upward search (by folder
/// name: its package.xml names `example_robot_descriptions`, issue 12 item 6).
fn convert(urdf: &Path, out: &Path, flags: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("convert")
        .arg(urdf)
        .args(["--to", "mjcf", "--color", "never"])
        .args(flags)
        .arg("-o")
        .arg(out)
        .env_remove("AMENT_PREFIX_PATH")
        .env_remove("ROS_PACKAGE_PATH")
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
    let out = convert(&urdf, &out_path, FLAGS);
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
    let files = erd(&py);
    assert_eq!(files.len(), 69);
    let dir = scratch_dir("mjcf_erd");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut jobs = Vec::new();
    let mut failures = Vec::new();
    for f in &files {
        let name = short(f);
        let out_path = dir.join(format!("{}.xml", name.replace('/', "__")));
        let out = convert(f, &out_path, FLAGS);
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

/// How many example-robot-data files convert with no flags and no ROS
/// environment (measured; every file MuJoCo's importer loads but ur3.urdf).
const CONVERT_NO_FLAGS: usize = 47;

/// Issue 12's line for example-robot-data: with no flags and no ROS
/// environment, `capstan convert` succeeds wherever MuJoCo's own importer
/// loads the file — given its `package://` URIs resolved (mujoco_load.py
/// `--package`), the stronger reading: as the files are, it loads 11 of 69,
/// resolved 40 — except ur3.urdf, an empty `<robot>` the importer turns into
/// an empty world and capstan refuses (U014; check_urdf refuses it too).
/// Only the files capstan refuses go to MuJoCo (one child process each).
#[test]
fn erd_converts_without_flags_or_environment_wherever_mujocos_importer_loads() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let files = erd(&py);
    let dir = scratch_dir("mjcf_erd_no_flags");
    let refused: Vec<&PathBuf> = files
        .iter()
        .filter(|f| {
            let name = short(f).replace('/', "__");
            !convert(f, &dir.join(format!("{name}.xml")), &[])
                .status
                .success()
        })
        .collect();
    let out = run(
        &py,
        [
            peer_script("erd_urdfs.py").into_os_string(),
            "--packages".into(),
        ],
    );
    assert!(out.status.success(), "{}", describe(&out));
    let mut args: Vec<std::ffi::OsString> = vec![peer_script("mujoco_load.py").into()];
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        args.push("--package".into());
        args.push(line.into());
    }
    args.extend(refused.iter().map(|f| f.as_os_str().to_owned()));
    let loads = run(&py, args);
    let mut bad = Vec::new();
    let mut answered = 0;
    for line in String::from_utf8_lossy(&loads.stdout).lines() {
        let v: Value = serde_json::from_str(line).expect("mujoco_load line");
        answered += 1;
        let name = short(Path::new(v["file"].as_str().unwrap_or_default()));
        let excepted = EXCEPTIONS.iter().any(|(n, _)| *n == name);
        if v["ok"] == json!(true) && !excepted {
            bad.push(name);
        }
    }
    assert_eq!(answered, refused.len(), "{}", describe(&loads));
    let converted = files.len() - refused.len();
    eprintln!(
        "example-robot-data, no flags, no environment: capstan converts {converted} of {}",
        files.len()
    );
    assert!(
        bad.is_empty(),
        "MuJoCo's importer loads, capstan refuses: {bad:?}"
    );
    assert!(converted >= CONVERT_NO_FLAGS, "{converted} convert");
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
