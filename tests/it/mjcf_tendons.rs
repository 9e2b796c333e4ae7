//! Tendon extension and 2×2 ROS transmissions → MJCF, judged by MuJoCo
//! (tools/peers/mjcf_tendon_check.py, one process for every file): the
//! fixed tendons' Jacobians are capstan's rows of A, a unit control on
//! each tendon motor gives qfrc_actuator = g·Aᵀe, drives are unit joint
//! motors, the passive constraints hold under load, and the Differential
//! and FourBar actuators' moment rows are ∂x_a/∂x_j of the ros2_control
//! maps. The finger's MJCF text is checked without peers.

use crate::common;

use capstan::coupling::InputKind;
use capstan::driver::session::Session;
use capstan::graph::Element;
use common::mjcf::run_job;
use common::peers::*;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The paper's examples with the extension.
const EXAMPLES: &[&str] = &[
    "tsai-lee-fig4.urdf",
    "tsai-lee-example1.urdf",
    "tsai-lee-finger.urdf",
    "tsai-lee-example3.urdf",
];
/// Jacobian and moment agreement: both sides are the same doubles up to
/// one multiplication.
const TOL: f64 = 1e-12;
/// Largest |L − L0| of the held tendon (θ2 + (2/3)·θ3, rad) in the
/// passive robot swinging under gravity plus 0.05 N·m on every joint:
/// MuJoCo equalities are soft (default solref 0.02 s). Measured 1.46e-3
/// while the joints moved about 1 rad; a wrong coefficient leaves
/// residuals of the order of the motion.
const EQ_TOL: f64 = 5e-3;

type Row = BTreeMap<String, f64>;

/// What capstan says each MJCF actuator must be: name → (moment row, is
/// the tendon's own Jacobian row expected under the same name).
struct Expect {
    /// Actuator name → moment row by joint.
    moments: BTreeMap<String, Row>,
    /// Tendon name → Jacobian row by joint.
    tendons: BTreeMap<String, Row>,
}

fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn convert(urdf: &Path, out: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("convert")
        .arg(urdf)
        .args(["--to", "mjcf", "--color", "never", "--pulley-geoms", "-o"])
        .arg(out)
        .output()
        .expect("run capstan")
}

/// capstan's A, gears and drives for one example.
fn expect_tendons(path: &Path) -> Expect {
    let mut s = Session::default();
    let loaded = s.load_file(path);
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    let c = report.coupling().expect("coupling");
    let mech = &report.built().mech;
    let joint = |j: usize| {
        let h = report.built().chain.joints[j];
        robot.joints.get(h).expect("joint").name.value.to_string()
    };
    let cols: Vec<String> = c.joints.iter().map(|&j| joint(j)).collect();
    let mut e = Expect {
        moments: BTreeMap::new(),
        tendons: BTreeMap::new(),
    };
    let mut r = 0;
    for input in &c.inputs {
        match (&mech.elements[input.element], input.kind) {
            (Element::Drive { name, joint: j }, InputKind::Drive) => {
                e.moments
                    .insert(name.clone(), Row::from([(joint(*j), 1.0)]));
            }
            (Element::Tendon(t), _) => {
                let row: Row = cols
                    .iter()
                    .zip(c.a.row(r).iter())
                    .filter(|(_, v)| **v != 0.0)
                    .map(|(j, v)| (j.clone(), *v))
                    .collect();
                r += 1;
                let radius = mech.pulleys[t.wraps[0].pulley].radius;
                let a = t.actuator.as_ref();
                let g = a.map_or(1.0, |a| a.reduction) / radius;
                let name = a.map_or(t.name.clone(), |a| a.name.clone());
                e.moments
                    .insert(name, row.iter().map(|(j, v)| (j.clone(), g * v)).collect());
                e.tendons.insert(t.name.clone(), row);
            }
            _ => panic!("unexpected input"),
        }
    }
    e
}

/// The ros2_control maps' ∂x_a/∂x_j for the test robots.
fn expect_ros(four_bar: bool) -> Expect {
    let row = |v: &[(&str, f64)]| -> Row { v.iter().map(|(j, x)| (j.to_string(), *x)).collect() };
    // ros2_control: ar = (10, -3), jr = (2, 0.5); ROS 1: ar = (4, 7), jr = (1.5, -2).
    let moments = if four_bar {
        [
            ("a1", row(&[("j1", 10.0 * 2.0)])),
            ("a2", row(&[("j1", -3.0), ("j2", -3.0 * 0.5)])),
            ("a3", row(&[("j3", 4.0 * 1.5)])),
            ("a4", row(&[("j3", 7.0), ("j4", 7.0 * -2.0)])),
        ]
    } else {
        [
            ("a1", row(&[("j1", 10.0 * 2.0), ("j2", 10.0 * 0.5)])),
            ("a2", row(&[("j1", -3.0 * 2.0), ("j2", -3.0 * -0.5)])),
            ("a3", row(&[("j3", 4.0 * 1.5), ("j4", 4.0 * -2.0)])),
            ("a4", row(&[("j3", 7.0 * 1.5), ("j4", 7.0 * 2.0)])),
        ]
    };
    Expect {
        moments: moments
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
        tendons: BTreeMap::new(),
    }
}

fn row_of(v: &Value) -> Row {
    v.as_object()
        .expect("row")
        .iter()
        .filter(|(_, x)| x.as_f64() != Some(0.0))
        .map(|(k, x)| (k.clone(), x.as_f64().expect("number")))
        .collect()
}

fn same(a: &Row, b: &Row) -> bool {
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    keys.into_iter().all(|k| {
        let (x, y) = (
            a.get(k).copied().unwrap_or(0.0),
            b.get(k).copied().unwrap_or(0.0),
        );
        (x - y).abs() <= TOL * (1.0 + x.abs().max(y.abs()))
    })
}

fn judge(name: &str, res: &Value, e: &Expect) {
    assert_eq!(res["ok"], true, "{name}: {}", res["error"]);
    for (t, want) in &e.tendons {
        for key in ["tendons0", "tendons"] {
            let got = row_of(&res[key][t]["J"]);
            assert!(
                same(&got, want),
                "{name}: ten_J of {t} ({key}) {got:?} != A row {want:?}"
            );
        }
    }
    let acts = res["actuators"].as_array().expect("actuators");
    assert_eq!(acts.len(), e.moments.len(), "{name}: actuator count");
    for a in acts {
        let an = a["name"].as_str().expect("name");
        let want = e
            .moments
            .get(an)
            .unwrap_or_else(|| panic!("{name}: unexpected actuator {an}"));
        let got = row_of(&a["moment"]);
        assert!(
            same(&got, want),
            "{name}: moment of {an} {got:?} != {want:?}"
        );
        let f = a["force"].as_f64().expect("force");
        assert!(f > 0.0, "{name}: {an}: positive control gave force {f}");
        let qfrc = row_of(&a["qfrc"]);
        let scaled: Row = want.iter().map(|(j, v)| (j.clone(), v * f)).collect();
        assert!(
            same(&qfrc, &scaled),
            "{name}: qfrc of {an} {qfrc:?} != {scaled:?}"
        );
    }
}

#[test]
fn tendons_and_transmissions_agree_with_mujoco() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_tendons");
    let mut cases: Vec<(String, PathBuf, Expect)> = Vec::new();
    for ex in EXAMPLES {
        let p = repo("examples").join(ex);
        cases.push((ex.to_string(), p.clone(), expect_tendons(&p)));
    }
    let data = repo("tests/data/mjcf");
    let passive = data.join("passive.urdf");
    cases.push((
        "passive.urdf".into(),
        passive.clone(),
        expect_tendons(&passive),
    ));
    cases.push((
        "differential.urdf".into(),
        data.join("differential.urdf"),
        expect_ros(false),
    ));
    cases.push((
        "fourbar.urdf".into(),
        data.join("fourbar.urdf"),
        expect_ros(true),
    ));
    let mut jobs = Vec::new();
    for (name, urdf, _) in &cases {
        let out = dir.join(name.replace(".urdf", ".xml"));
        let run = convert(urdf, &out);
        assert!(run.status.success(), "{name}: {}", describe(&run));
        let q: serde_json::Map<String, Value> = (1..=6)
            .map(|i| (format!("j{i}"), json!(0.1 * i as f64 - 0.25)))
            .collect();
        let pulleys = if name == "passive.urdf" {
            json!({"pulley_pa": {"joint": "j2", "offset": 0.0}, "pulley_pb": {"joint": "j3", "offset": 0.01}})
        } else {
            json!({})
        };
        jobs.push(json!({"name": name, "mjcf": out, "q": q, "pulleys": pulleys}));
    }
    let res = run_job(&py, "mjcf_tendon_check.py", &dir, jobs);
    let files = res["files"].as_array().expect("files");
    for ((name, _, e), r) in cases.iter().zip(files) {
        judge(name, r, e);
    }
    let geoms = files[EXAMPLES.len()]["pulleys"]
        .as_object()
        .expect("pulleys");
    assert_eq!(geoms.len(), 2);
    for (g, v) in geoms {
        let (p, a) = (v["pos"].as_f64(), v["axis"].as_f64());
        assert!(
            p.is_some_and(|p| p < TOL) && a.is_some_and(|a| a < TOL),
            "{g}: {v}"
        );
    }
    let eq = &files[EXAMPLES.len()]["equality"];
    assert_eq!(eq["n"], 1, "{eq}");
    assert_eq!(eq["unstable"], false, "{eq}");
    let residual = eq["residual"].as_f64().expect("residual");
    assert!(residual < EQ_TOL, "passive constraint residual {residual}");
    assert!(eq["moved"].as_f64().expect("moved") > 0.05, "{eq}");
    eprintln!(
        "MuJoCo {}: passive residual {residual:.3e}, moved {}",
        res["mujoco"], eq["moved"]
    );
}

#[test]
fn finger_mjcf_text() {
    let dir = scratch_dir("mjcf_finger_text");
    let out = dir.join("finger.xml");
    let run = convert(&repo("examples/tsai-lee-finger.urdf"), &out);
    assert!(run.status.success(), "{}", describe(&run));
    let text = std::fs::read_to_string(&out).expect("read");
    let tendon = text.find("<tendon>").expect("tendon section");
    let actuator = text.find("<actuator>").expect("actuator section");
    assert!(tendon < actuator);
    // t1 over p4 (+, R 0.010 on j1) and p2 (+, R 0.008 on j2).
    for want in [
        "<fixed name=\"t1\">\n      <joint joint=\"j1\" coef=\"0.01\"/>\n      <joint joint=\"j2\" coef=\"0.008\"/>\n    </fixed>",
        "<motor name=\"m1\" tendon=\"t1\" gear=\"100\" ctrlrange=\"0 0.4\" forcerange=\"0 0.4\"/>",
        "<motor name=\"m4\" tendon=\"t4\" gear=\"100\"",
        "type=\"cylinder\"",
    ] {
        assert!(text.contains(want), "missing {want:?} in\n{text}");
    }
    assert_eq!(text.matches("<fixed ").count(), 4, "{text}");
    assert_eq!(text.matches("<motor ").count(), 4, "{text}");
    assert!(!text.contains("<equality>"), "{text}");
}
