//! `capstan convert --to mjcf` judged by MuJoCo: every example-robot-data
//! URDF converts and compiles; MuJoCo's FK of the output matches capstan's
//! own; where MuJoCo's own URDF importer loads the file, both models agree;
//! mimic equalities hold under load. The MuJoCo side is
//! tools/peers/mjcf_check.py (one process for all files).

use crate::common;

use capstan::kinematics::{self, JointKind as K, KinJoint, KinTree};
use capstan::model::{JointKind, Robot};
use capstan::session::Session;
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

/// Configurations per file.
const CONFIGS: usize = 4;
/// Pose agreement (metres, rotation-matrix entries).
const TOL: f64 = 1e-9;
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

struct Rng(u64);

impl Rng {
    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn kin_kind(k: JointKind) -> K {
    match k {
        JointKind::Revolute => K::Revolute,
        JointKind::Continuous => K::Continuous,
        JointKind::Prismatic => K::Prismatic,
        JointKind::Fixed => K::Fixed,
        JointKind::Floating => K::Floating,
        JointKind::Planar => K::Planar,
    }
}

/// capstan's FK at random configurations, as mjcf_check.py wants them.
fn configs(robot: &Robot, rng: &mut Rng) -> Vec<Value> {
    let mut tree = KinTree {
        links: robot.links.len(),
        joints: Vec::new(),
    };
    let mut scalars = Vec::new();
    for j in robot.joints.values() {
        let (Some(p), Some(c), Some(k)) = (j.parent, j.child, j.kind) else {
            panic!("joint {} incomplete", j.name.value)
        };
        tree.joints.push(
            KinJoint::new(j.name.value.clone(), p.index(), c.index(), kin_kind(k))
                .with_origin(j.origin.xyz, j.origin.rpy)
                .with_axis(j.axis),
        );
        scalars.push(k.is_scalar().then(|| {
            let lim = j.limit.as_ref().filter(|_| k != JointKind::Continuous);
            let lo = lim.and_then(|l| l.lower.as_ref()).map_or(-1.5, |n| n.value);
            let hi = lim.and_then(|l| l.upper.as_ref()).map_or(1.5, |n| n.value);
            if lo < hi { (lo, hi) } else { (-1.5, 1.5) }
        }));
    }
    let model = kinematics::KinModel::new(tree).expect("kinematic tree");
    (0..CONFIGS)
        .map(|_| {
            let mut q = model.layout().neutral();
            let mut named = serde_json::Map::new();
            for (i, range) in scalars.iter().enumerate() {
                let Some((lo, hi)) = range else { continue };
                let v = rng.uniform(*lo, *hi);
                let at = model.layout().q_index(i).expect("q index");
                q[at] = v;
                named.insert(model.tree().joints[i].name.clone(), json!(v));
            }
            let poses = model.forward(&q).expect("fk");
            let mut links = serde_json::Map::new();
            for (h, l) in robot.links.iter() {
                let x = &poses[h.index()];
                let r = x.rotation.to_rotation_matrix();
                let mut v = vec![x.translation.x, x.translation.y, x.translation.z];
                for a in 0..3 {
                    for b in 0..3 {
                        v.push(r[(a, b)]);
                    }
                }
                links.insert(l.name.value.clone(), json!(v));
            }
            json!({"q": named, "links": links})
        })
        .collect()
}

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

/// Runs mjcf_check.py on converted files.
fn check_with_mujoco(py: &Path, dir: &Path, jobs: Vec<Value>) -> Value {
    let job_path = dir.join("job.json");
    std::fs::write(
        &job_path,
        serde_json::to_vec(&json!({"files": jobs})).expect("json"),
    )
    .expect("write job");
    let out = Command::new(py)
        .arg(peer_script("mjcf_check.py"))
        .arg(&job_path)
        .current_dir(dir)
        .output()
        .expect("run mjcf_check.py");
    assert!(out.status.success(), "{}", describe(&out));
    serde_json::from_slice(&out.stdout).expect("result json")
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

/// `x <= tol`, false for NaN (a missing number).
fn within(x: f64, tol: f64) -> bool {
    x <= tol
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn judge(res: &Value) {
    let files = res["files"].as_array().expect("files");
    let mut bad = Vec::new();
    let mut importer_loaded = 0;
    let mut mimic_models = 0;
    for f in files {
        let name = f["name"].as_str().unwrap_or("?");
        if f["ok"] != json!(true) {
            bad.push(format!("{name}: MuJoCo refuses it: {}", f["error"]));
            continue;
        }
        let fk = &f["fk"];
        if !(num(&fk["pos"]) <= TOL && num(&fk["rot"]) <= TOL) {
            bad.push(format!("{name}: FK differs from capstan's: {fk}"));
        }
        if fk["bodies_without_link"]
            .as_array()
            .is_none_or(|a| !a.is_empty())
        {
            bad.push(format!("{name}: bodies that are not links: {fk}"));
        }
        let imp = &f["importer"];
        if imp["loaded"] == json!(true) {
            importer_loaded += 1;
            let agree = imp["joints_equal"] == json!(true)
                && imp["bodies_missing"].as_array().is_some_and(Vec::is_empty)
                && num(&imp["pos"]) <= TOL
                && num(&imp["rot"]) <= TOL
                && (num(&imp["moving_mass"]) - num(&imp["our_moving_mass"])).abs()
                    <= 1e-9 * num(&imp["moving_mass"]).max(1.0);
            if !agree {
                bad.push(format!("{name}: differs from MuJoCo's importer: {imp}"));
            }
        }
        if f["mimic"].is_object() {
            mimic_models += 1;
            let r = num(&f["mimic"]["residual"]);
            if !within(r, MIMIC_TOL) || f["mimic"]["unstable"] != json!(false) {
                bad.push(format!("{name}: mimic constraint violated: {}", f["mimic"]));
            }
        }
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
