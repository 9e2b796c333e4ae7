//! What the MuJoCo judges of `capstan convert --to mjcf` share
//! (`mjcf_peers.rs` on example-robot-data, `corpus_real.rs` on the
//! real-robot corpus): capstan's FK at random joint values, one run of
//! tools/peers/mjcf_check.py over many files, and the verdict on one file's
//! result.
#![allow(dead_code)]

use super::peers::{describe, peer_script};
use capstan::kinematics::{self, JointKind as K, KinJoint, KinTree};
use capstan::model::{JointKind, Robot};
use serde_json::{Value, json};
use std::path::Path;
use std::process::Command;

/// Configurations per file.
pub const CONFIGS: usize = 4;
/// Pose agreement (metres, rotation-matrix entries).
pub const TOL: f64 = 1e-9;

/// A xorshift generator: the same joint values on every run.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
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
pub fn configs(robot: &Robot, rng: &mut Rng) -> Vec<Value> {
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
                links.insert(l.name.value.to_string(), json!(v));
            }
            json!({"q": named, "links": links})
        })
        .collect()
}

/// Runs mjcf_check.py on converted files.
pub fn check_with_mujoco(py: &Path, dir: &Path, jobs: Vec<Value>) -> Value {
    run_job(py, "mjcf_check.py", dir, jobs)
}

/// Runs a MuJoCo peer script of tools/peers (mjcf_check.py,
/// mjcf_tendon_check.py) on `{"files": jobs}` in `dir` (MuJoCo appends
/// warnings to MUJOCO_LOG.TXT in its cwd) and returns its JSON result.
pub fn run_job(py: &Path, script: &str, dir: &Path, jobs: Vec<Value>) -> Value {
    let job_path = dir.join("job.json");
    std::fs::write(
        &job_path,
        serde_json::to_vec(&json!({"files": jobs})).expect("json"),
    )
    .expect("write job");
    let out = Command::new(py)
        .arg(peer_script(script))
        .arg(&job_path)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("run {script}: {e}"));
    assert!(out.status.success(), "{}", describe(&out));
    serde_json::from_slice(&out.stdout).expect("result json")
}

/// A number of the result, NaN when missing.
pub fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// What to hold one file's result to.
pub struct Judge {
    /// Largest mimic residual accepted; `None`: only that the held model
    /// stays finite.
    pub mimic_tol: Option<f64>,
    /// Whether the moving mass must equal the importer's (not when the
    /// geometry MuJoCo computes masses from is a placeholder).
    pub compare_mass: bool,
}

/// What is wrong with one file's mjcf_check.py result (empty: nothing), and
/// whether MuJoCo's own importer loaded the URDF.
pub fn judge_file(f: &Value, j: &Judge) -> (Vec<String>, bool) {
    let name = f["name"].as_str().unwrap_or("?");
    let mut bad = Vec::new();
    if f["ok"] != json!(true) {
        bad.push(format!("{name}: MuJoCo refuses it: {}", f["error"]));
        return (bad, false);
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
    let loaded = imp["loaded"] == json!(true);
    if loaded {
        let mass = !j.compare_mass
            || (num(&imp["moving_mass"]) - num(&imp["our_moving_mass"])).abs()
                <= 1e-9 * num(&imp["moving_mass"]).max(1.0);
        let agree = imp["joints_equal"] == json!(true)
            && imp["bodies_missing"].as_array().is_some_and(Vec::is_empty)
            && num(&imp["pos"]) <= TOL
            && num(&imp["rot"]) <= TOL
            && mass;
        if !agree {
            bad.push(format!("{name}: differs from MuJoCo's importer: {imp}"));
        }
    }
    if f["mimic"].is_object() {
        let r = num(&f["mimic"]["residual"]);
        // `r <= tol` is false for NaN (a missing number)
        let held = j.mimic_tol.is_none_or(|tol| r <= tol);
        if !held || f["mimic"]["unstable"] != json!(false) {
            bad.push(format!("{name}: mimic constraint violated: {}", f["mimic"]));
        }
    }
    (bad, loaded)
}
