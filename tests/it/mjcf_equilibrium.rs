//! MuJoCo as the judge of spec §6's equilibria (docs/mjcf-equilibrium.md):
//! MJCF written in the prescribed form — hand-written files in
//! tests/data/mjcf/equilibrium/ and generated mechanisms
//! (tests/it/common/mech11.rs) — is stepped to rest by
//! tools/peers/mjcf_equilibrium.py with the commands held, and the posture,
//! tendon lengths and actuator forces must equal the test-only reference
//! (tests/it/common/equilibrium.rs): joint angles within 1e-6 rad. This
//! pins the MuJoCo semantics capstan's writer relies on (springs as
//! stiffness/springref, force actuators as tendon motors, position
//! actuators with kp = tendon stiffness, open tendons that never push,
//! slack through forcerange, stiffened passive equalities). The 1.1
//! examples of examples/ (issue 13 item 6), converted by capstan, rest
//! where `capstan analyze --tension/--length` says.

use crate::common;

use common::equilibrium::{Command, Equilibrium, Problem, solve};
use common::mech11::Mech;
use common::peers::*;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The tolerance on joint angles (rad).
const TOL_THETA: f64 = 1e-6;
/// Generated mechanisms sent to MuJoCo (those with a unique equilibrium
/// under their commands: 100 of the first 180 seeds).
const GENERATED: u64 = 180;
/// Timestep for models with equality constraints: MuJoCo's equalities are
/// soft, their rest residual grows with timestep² (docs/mjcf-equilibrium.md).
const EQ_TIMESTEP: f64 = 2e-4;

/// How an input's actuator reports its force: a tendon motor's force times
/// its gear is the tension; a position actuator's force is the tension; a
/// drive's force is its torque.
struct Actuator {
    name: String,
    tendon: Option<String>,
    gear: f64,
}

/// One MuJoCo run and what it must give.
struct Case {
    name: String,
    mjcf: PathBuf,
    /// θ joint names, in the problem's column order.
    joints: Vec<String>,
    actuators: Vec<Actuator>,
    problem: Problem,
    settings: Value,
    /// Spatial tendons (`--tendons spatial`) → their length at `qpos0`
    /// (capstan's L0): MuJoCo's length is then L0 − s, not s.
    length0: BTreeMap<String, f64>,
}

impl Case {
    fn controls(&self) -> Value {
        let mut ctrl = serde_json::Map::new();
        for (a, inp) in self.actuators.iter().zip(&self.problem.inputs) {
            let v = match inp.command {
                Command::Force(f) => f / a.gear,
                Command::Elastic { s, .. } | Command::Length(s) => s,
            };
            ctrl.insert(a.name.clone(), json!(v));
        }
        Value::Object(ctrl)
    }
}

fn data(name: &str) -> PathBuf {
    repo_dir().join("tests/data/mjcf/equilibrium").join(name)
}

fn act(name: &str, tendon: Option<&str>, gear: f64) -> Actuator {
    Actuator {
        name: name.into(),
        tendon: tendon.map(Into::into),
        gear,
    }
}

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// finger2.xml: flexor (force, gear 100) and an elastic extensor (500 N/m).
fn finger2(tag: &str, f: f64, s: f64) -> Case {
    Case {
        name: format!("finger2 {tag}"),
        mjcf: data("finger2.xml"),
        joints: names(&["j1", "j2"]),
        actuators: vec![
            act("flex", Some("flexor"), 100.0),
            act("ext", Some("extensor"), 1.0),
        ],
        problem: Problem::new(&[0.05, 0.02], &[0.0, 0.1])
            .input(&[0.01, 0.008], true, Command::Force(f))
            .input(
                &[-0.01, -0.008],
                true,
                Command::Elastic {
                    s,
                    stiffness: 500.0,
                },
            ),
        settings: json!({}),
        length0: BTreeMap::new(),
    }
}

/// pulley1.xml: one continuous joint, a force tendon and an endless
/// elastic one under a position actuator.
fn pulley1(tag: &str, f: f64, s: f64) -> Case {
    Case {
        name: format!("pulley1 {tag}"),
        mjcf: data("pulley1.xml"),
        joints: names(&["j1"]),
        actuators: vec![
            act("pull", Some("pull"), 100.0),
            act("loop", Some("loop"), 1.0),
        ],
        problem: Problem::new(&[0.5], &[0.2])
            .input(&[0.01], true, Command::Force(f))
            .input(
                &[-0.01],
                false,
                Command::Elastic {
                    s,
                    stiffness: 1000.0,
                },
            ),
        settings: json!({}),
        length0: BTreeMap::new(),
    }
}

/// jpl_elastic.xml: the Stanford/JPL finger, four elastic tendons on
/// position actuators, no springs.
fn jpl(tag: &str, s: [f64; 4]) -> Case {
    let rows = [
        [0.01, 0.008, 0.0],
        [0.01, -0.008, 0.0],
        [-0.01, 0.008, 0.006],
        [-0.01, -0.008, -0.006],
    ];
    let k = [2000.0, 2000.0, 1000.0, 1000.0];
    let mut problem = Problem::new(&[0.0; 3], &[0.0; 3]);
    for i in 0..4 {
        problem = problem.input(
            &rows[i],
            true,
            Command::Elastic {
                s: s[i],
                stiffness: k[i],
            },
        );
    }
    Case {
        name: format!("jpl {tag}"),
        mjcf: data("jpl_elastic.xml"),
        joints: names(&["j1", "j2", "j3"]),
        actuators: (1..=4)
            .map(|i| act(&format!("m{i}"), Some(&format!("t{i}")), 1.0))
            .collect(),
        problem,
        settings: json!({}),
        length0: BTreeMap::new(),
    }
}

/// hand_branch.xml: a drive, an open and an endless force tendon, a
/// passive constraint, a joint with no spring.
fn hand(tag: &str, torque: f64, flex: f64, thumb: f64) -> Case {
    Case {
        name: format!("hand_branch {tag}"),
        mjcf: data("hand_branch.xml"),
        joints: names(&["j0", "j1", "j2", "j3"]),
        actuators: vec![
            act("m0", None, 1.0),
            act("flex", Some("flexor"), 100.0),
            act("thumb", Some("thumb"), 1.0 / 0.012),
        ],
        problem: Problem::new(&[0.2, 0.03, 0.0, 0.05], &[0.0, -0.1, 0.0, 0.2])
            .constraint(&[0.0, 0.009, -0.006, 0.0])
            .input(&[1.0, 0.0, 0.0, 0.0], false, Command::Force(torque))
            .input(&[0.0, 0.01, 0.007, 0.0], true, Command::Force(flex))
            .input(&[0.012, 0.0, 0.0, -0.01], false, Command::Force(thumb)),
        settings: json!({"timestep": EQ_TIMESTEP}),
        length0: BTreeMap::new(),
    }
}

fn hand_cases() -> Vec<Case> {
    vec![
        finger2("flexor only, extensor slack", 2.0, -0.02),
        finger2("both taut", 2.0, 0.0),
        finger2("extensor pulls", 0.0, 0.002),
        pulley1("pull and loop", 10.0, 0.001),
        pulley1("loop pushes", 0.0, -0.002),
        jpl("all taut", [0.001, 0.002, 0.001, 0.003]),
        jpl("uneven", [0.003, 0.0, 0.002, -0.001]),
        hand("drive, flexor, thumb", 0.02, 1.0, -1.5),
        hand("reversed", -0.03, 0.5, 2.0),
    ]
}

/// The generated mechanisms with a unique equilibrium under their
/// commands, written as MJCF into `dir` by the generator's own writer.
fn generated_cases(dir: &std::path::Path) -> Vec<Case> {
    generated_cases_by(dir, |m, path| {
        std::fs::write(path, m.mjcf()).expect("write mjcf");
    })
}

/// `capstan convert --to mjcf` of the generator's 1.1 URDF: it converts
/// every mechanism (no controllability verdict blocks it), and one that is
/// not restrained gets T014 as a warning.
fn convert_with_capstan(m: &Mech, path: &std::path::Path) {
    let urdf = path.with_extension("urdf");
    std::fs::write(&urdf, m.urdf()).expect("write urdf");
    let out = common::capstan(&[
        "convert",
        urdf.to_str().unwrap(),
        "--to",
        "mjcf",
        "-o",
        path.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{}: {stderr}", m.name);
    assert!(!stderr.contains("error["), "{}: {stderr}", m.name);
}

/// The generated mechanisms with a unique equilibrium, written to
/// `dir/NAME.xml` by `write`.
fn generated_cases_by(dir: &std::path::Path, write: impl Fn(&Mech, &std::path::Path)) -> Vec<Case> {
    let mut out = Vec::new();
    for seed in 0..GENERATED {
        let m = Mech::generate(seed);
        let Some(cmds) = m.commands(seed) else {
            continue;
        };
        let path = dir.join(format!("{}.xml", m.name));
        write(&m, &path);
        let settings = if m.c().nrows() > 0 {
            json!({"timestep": EQ_TIMESTEP})
        } else {
            json!({})
        };
        out.push(Case {
            name: m.name.clone(),
            mjcf: path,
            joints: m.column_names(),
            actuators: m
                .inputs()
                .iter()
                .map(|i| act(&i.actuator, i.tendon.as_deref(), i.gear))
                .collect(),
            problem: m.problem(&cmds),
            settings,
            length0: BTreeMap::new(),
        });
    }
    out
}

/// Runs the peer script on every case (one process, damping "auto" unless
/// a case's settings say otherwise) and returns its per-file results.
fn run(py: &std::path::Path, dir: &std::path::Path, cases: &[Case]) -> Vec<Value> {
    let files: Vec<Value> = cases
        .iter()
        .map(|c| {
            let mut settings = json!({"damping": "auto"});
            for (k, v) in c.settings.as_object().into_iter().flatten() {
                settings[k] = v.clone();
            }
            json!({"name": c.name, "mjcf": c.mjcf, "ctrl": c.controls(), "settings": settings})
        })
        .collect();
    let res = common::mjcf::run_job(py, "mjcf_equilibrium.py", dir, files);
    res["files"].as_array().expect("files").clone()
}

/// Largest errors over all cases: θ (rad) with and without passive
/// constraints (MuJoCo's soft equalities), tendon length (m), force (N).
#[derive(Default, Debug)]
struct Worst {
    theta: f64,
    theta_constrained: f64,
    length: f64,
    force: f64,
}

fn num(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("{what}: not a number: {v}"))
}

/// MuJoCo's rest against the reference for one case.
fn judge(c: &Case, eq: &Equilibrium, r: &Value, worst: &mut Worst) {
    let n = &c.name;
    assert!(
        r["ok"].as_bool() == Some(true),
        "{n}: MuJoCo refused the file: {}",
        r["error"]
    );
    assert_eq!(r["unknown_actuators"], json!([]), "{n}");
    assert!(
        r["converged"].as_bool() == Some(true),
        "{n}: not at rest after {} steps: {r}",
        r["steps"]
    );
    assert_eq!(r["limited"], json!([]), "{n}: a joint limit is active");
    for (j, want) in c.joints.iter().zip(eq.theta.iter()) {
        let got = num(&r["qpos"][j], &format!("{n} qpos {j}"));
        let slot = if c.problem.constraints.nrows() > 0 {
            &mut worst.theta_constrained
        } else {
            &mut worst.theta
        };
        *slot = slot.max((got - want).abs());
        assert!(
            (got - want).abs() <= TOL_THETA,
            "{n}: {j} = {got}, reference {want}"
        );
    }
    // A joint in no tendon and no drive is not in θ: nothing holds it (it
    // drifts with the others' reactions) and nothing in θ depends on it.
    for (i, a) in c.actuators.iter().enumerate() {
        let ar = &r["actuators"][&a.name];
        let (tension, length, taut) = (eq.tension[i], eq.length[i], eq.taut[i]);
        let got = num(&ar["force"], &format!("{n} force {}", a.name)) * a.gear;
        let row = c.problem.inputs[i].row.amax();
        // A force error of the position actuators is k·|a|·Δθ.
        let tol = match c.problem.inputs[i].command {
            Command::Elastic { stiffness, .. } => {
                stiffness * row * TOL_THETA * c.joints.len() as f64
            }
            _ => 1e-12 * (1.0 + tension.abs()),
        };
        worst.force = worst.force.max((got - tension).abs());
        assert!(
            (got - tension).abs() <= tol,
            "{n}: {} tension {got}, reference {tension}",
            a.name
        );
        if !taut && eq.consistent_splits == 1 {
            assert_eq!(
                got, 0.0,
                "{n}: {} is slack: MuJoCo's force must be exactly 0",
                a.name
            );
        }
        if let Some(t) = &a.tendon {
            let mut l = num(&r["tendons"][t], &format!("{n} tendon {t}"));
            if let Some(l0) = c.length0.get(t) {
                l = l0 - l;
            }
            worst.length = worst.length.max((l - length).abs());
            assert!(
                (l - length).abs() <= row * TOL_THETA * c.joints.len() as f64,
                "{n}: {t} length {l}, s = {length}"
            );
        }
    }
}

#[test]
fn mujoco_rests_where_the_reference_equilibrium_is() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_equilibrium");
    let mut cases = hand_cases();
    let hand = cases.len();
    cases.extend(generated_cases(&dir));
    let eqs: Vec<Equilibrium> = cases
        .iter()
        .map(|c| solve(&c.problem).unwrap_or_else(|e| panic!("{}: {e}", c.name)))
        .collect();
    // The hand cases cover what they claim.
    let slack = |i: usize| eqs[i].taut.iter().filter(|t| !**t).count();
    // (The JPL finger's tendons all carry one pretension, Aᵀ(1,1,1,1) = 0:
    // without springs one slack tendon leaves the others unloaded.)
    assert_eq!(
        (slack(0), slack(1), slack(5), slack(6)),
        (1, 0, 0, 0),
        "slack tendons of finger2 and jpl"
    );
    let results = run(&py, &dir, &cases);
    assert_eq!(results.len(), cases.len());
    let mut worst = Worst::default();
    for ((c, eq), r) in cases.iter().zip(&eqs).zip(&results) {
        judge(c, eq, r, &mut worst);
    }
    let gen_slack = (hand..cases.len()).filter(|&i| slack(i) > 0).count();
    let gen_eq = cases[hand..]
        .iter()
        .filter(|c| c.problem.constraints.nrows() > 0)
        .count();
    let gen_pos = cases[hand..]
        .iter()
        .filter(|c| {
            c.problem
                .inputs
                .iter()
                .any(|i| matches!(i.command, Command::Elastic { .. }))
        })
        .count();
    eprintln!(
        "{} hand + {} generated cases ({gen_slack} with a slack tendon, {gen_pos} position-controlled, {gen_eq} with constraints); worst {worst:?}",
        hand,
        cases.len() - hand
    );
    assert!(
        cases.len() - hand >= 100 && gen_slack >= 10 && gen_pos >= 40 && gen_eq >= 10,
        "coverage"
    );
}

/// Issue 13 item 4: capstan's own MJCF of the generated 1.1 mechanisms
/// (springs as stiffness/springref, force actuators as tendon motors,
/// position actuators as tendon `<position>` with kp = stiffness, open
/// tendons that never push) rests where the reference equilibrium is, to
/// 1e-6 rad, slack tendons at exactly 0 N. Every generated mechanism
/// converts, restrained or not.
#[test]
fn capstan_mjcf_rests_where_the_equilibrium_is() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_equilibrium_capstan");
    let mut t014 = 0;
    for seed in 0..GENERATED {
        let m = Mech::generate(seed);
        if m.commands(seed).is_none() {
            let path = dir.join(format!("{}.xml", m.name));
            convert_with_capstan(&m, &path);
            let mjcf = std::fs::read_to_string(&path).unwrap();
            assert!(mjcf.contains("<actuator>"), "{}: no actuators", m.name);
            t014 += 1;
        }
    }
    let cases = generated_cases_by(&dir, convert_with_capstan);
    let eqs: Vec<Equilibrium> = cases
        .iter()
        .map(|c| solve(&c.problem).unwrap_or_else(|e| panic!("{}: {e}", c.name)))
        .collect();
    let results = run(&py, &dir, &cases);
    assert_eq!(results.len(), cases.len());
    let mut worst = Worst::default();
    for ((c, eq), r) in cases.iter().zip(&eqs).zip(&results) {
        judge(c, eq, r, &mut worst);
    }
    let slack = eqs.iter().filter(|e| e.taut.iter().any(|t| !t)).count();
    eprintln!(
        "{} capstan-converted cases ({slack} with a slack tendon, {t014} more converted without a unique rest); worst {worst:?}",
        cases.len()
    );
    assert!(cases.len() >= 100 && slack >= 10, "coverage");
}

/// How one input of an example is declared in its file (not computed):
/// its actuator, its tendon, the MJCF motor gear (reduction / R_first; 1
/// for a position actuator) and, under a position actuator, the tendon's
/// stiffness.
struct Declared {
    actuator: &'static str,
    tendon: &'static str,
    gear: f64,
    stiffness: Option<f64>,
}

const fn force(actuator: &'static str, tendon: &'static str, gear: f64) -> Declared {
    Declared {
        actuator,
        tendon,
        gear,
        stiffness: None,
    }
}

const fn position(actuator: &'static str, tendon: &'static str, stiffness: f64) -> Declared {
    Declared {
        actuator,
        tendon,
        gear: 1.0,
        stiffness: Some(stiffness),
    }
}

/// One command held on one example of examples/ (issue 13 item 6): the
/// `capstan analyze` arguments that give its equilibrium.
struct ExampleCommand {
    file: &'static str,
    tag: &'static str,
    args: &'static [&'static str],
    inputs: &'static [Declared],
    /// Open tendons that must be slack at rest.
    slack: usize,
}

const FLEXOR_A: &[Declared] = &[force("flexor_motor", "flexor", 1.0 / 0.009)];
const FLEXOR_B: &[Declared] = &[force("gripper_motor", "flexor", 1.0 / 0.010)];
const COUPLED: &[Declared] = &[
    position("knuckle_motor", "knuckle_loop", 4000.0),
    position("j0_motor", "j0_flexor", 2000.0),
];
const JPL: &[Declared] = &[
    position("m1", "t1", 2000.0),
    position("m2", "t2", 2000.0),
    position("m3", "t3", 1000.0),
    position("m4", "t4", 1000.0),
];

/// The commands, chosen so that every rest is inside the joint limits and
/// the actuators' force ranges; the coupled finger's second command is
/// shorter than the flexor at the springs' rest, so the flexor is slack.
const EXAMPLE_COMMANDS: &[ExampleCommand] = &[
    ExampleCommand {
        file: "underactuated-finger.urdf",
        tag: "5 N",
        args: &["--tension", "flexor=5"],
        inputs: FLEXOR_A,
        slack: 0,
    },
    ExampleCommand {
        file: "underactuated-finger.urdf",
        tag: "2.2 N",
        args: &["--tension", "flexor=2.2"],
        inputs: FLEXOR_A,
        slack: 0,
    },
    ExampleCommand {
        file: "gripper-finger.urdf",
        tag: "6 N",
        args: &["--tension", "flexor=6"],
        inputs: FLEXOR_B,
        slack: 0,
    },
    ExampleCommand {
        file: "gripper-finger.urdf",
        tag: "1.5 N",
        args: &["--tension", "flexor=1.5"],
        inputs: FLEXOR_B,
        slack: 0,
    },
    ExampleCommand {
        file: "coupled-distal.urdf",
        tag: "both pull",
        args: &["--length", "knuckle_loop=0.006", "j0_flexor=0.015"],
        inputs: COUPLED,
        slack: 0,
    },
    ExampleCommand {
        file: "coupled-distal.urdf",
        tag: "flexor slack",
        args: &["--length", "knuckle_loop=0.008", "j0_flexor=0.001"],
        inputs: COUPLED,
        slack: 1,
    },
    ExampleCommand {
        file: "jpl-elastic.urdf",
        tag: "flexed",
        args: &["--length", "t1=0.008", "t2=0.001", "t3=0.006", "t4=0.002"],
        inputs: JPL,
        slack: 0,
    },
    ExampleCommand {
        file: "jpl-elastic.urdf",
        tag: "turned back",
        args: &["--length", "t1=0.001", "t2=0.006", "t3=0.002", "t4=0.007"],
        inputs: JPL,
        slack: 0,
    },
];

fn floats(v: &Value, what: &str) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("{what}: not an array: {v}"))
        .iter()
        .map(|x| num(x, what))
        .collect()
}

/// capstan's own analysis of one example under one command: the case
/// MuJoCo is run on (its MJCF written by `capstan convert`) and capstan's
/// equilibrium, which MuJoCo's rest must equal.
fn example_case(c: &ExampleCommand, dir: &std::path::Path) -> (Case, Equilibrium) {
    example_case_in(c, dir, &common::example(c.file), "fixed")
}

/// [`example_case`] for the robot in `file` (an example, or one routed
/// with via points), its tendons written as `tendons` (`fixed` or
/// `spatial`; spatial: every tendon must route, and the case knows each
/// one's L0 from capstan's routes).
fn example_case_in(
    c: &ExampleCommand,
    dir: &std::path::Path,
    file: &str,
    tendons: &str,
) -> (Case, Equilibrium) {
    let file = file.to_string();
    let name = format!("{} {} ({tendons})", c.file, c.tag);
    let stem = c.file.trim_end_matches(".urdf");
    let mjcf = dir.join(format!("{stem}-{tendons}.xml"));
    let out = common::capstan(&[
        "convert",
        &file,
        "--to",
        "mjcf",
        "--tendons",
        tendons,
        "-o",
        mjcf.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{name}: {stderr}");
    assert!(!stderr.contains("error["), "{name}: {stderr}");
    assert!(!stderr.contains("[M013]"), "{name}: {stderr}");
    let length0 = if tendons == "spatial" {
        spatial_length0(Path::new(&file))
    } else {
        BTreeMap::new()
    };
    let mut args = vec!["analyze", file.as_str(), "--format", "json"];
    args.extend(c.args);
    let out = common::capstan(&args);
    assert_eq!(out.status.code(), Some(0), "{name}: {}", describe(&out));
    let j: Value = serde_json::from_slice(&out.stdout).expect("analyze json");
    let joints: Vec<String> = j["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    let springs = j["springs"].as_array().expect("springs");
    let stiffness: Vec<f64> = springs.iter().map(|s| num(&s["stiffness"], "k")).collect();
    let rest: Vec<f64> = springs.iter().map(|s| num(&s["rest"], "rest")).collect();
    let mut problem = Problem::new(&stiffness, &rest);
    for row in j["constraints"].as_array().unwrap() {
        problem = problem.constraint(&floats(row, "constraint"));
    }
    let tendons = j["tendons"].as_array().unwrap();
    let eq = &j["equilibrium"];
    let values = floats(
        &Value::Array(
            eq["commands"]
                .as_array()
                .unwrap_or_else(|| panic!("{name}: no equilibrium: {eq}"))
                .iter()
                .map(|c| c["value"].clone())
                .collect(),
        ),
        "command",
    );
    assert_eq!(tendons.len(), c.inputs.len(), "{name}: inputs");
    for (i, (t, d)) in tendons.iter().zip(c.inputs).enumerate() {
        assert_eq!(t["name"], json!(d.tendon), "{name}");
        assert_eq!(eq["commands"][i]["input"], json!(d.tendon), "{name}");
        let command = match d.stiffness {
            None => Command::Force(values[i]),
            Some(stiffness) => Command::Elastic {
                s: values[i],
                stiffness,
            },
        };
        problem = problem.input(&floats(&j["M"][i], "M"), t["kind"] == "open", command);
    }
    let capstan_eq = Equilibrium {
        theta: floats(&eq["theta"], "theta").into(),
        tension: floats(&eq["tensions"], "tensions"),
        length: floats(&eq["lengths"], "lengths"),
        taut: eq["taut"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t.as_bool().unwrap())
            .collect(),
        consistent_splits: 1,
    };
    let case = Case {
        name,
        mjcf,
        joints,
        actuators: c
            .inputs
            .iter()
            .map(|d| act(d.actuator, Some(d.tendon), d.gear))
            .collect(),
        problem,
        settings: json!({}),
        length0,
    };
    (case, capstan_eq)
}

/// Issue 13 item 6: every example of examples/ that uses extension 1.1,
/// converted by capstan and held at its commands in MuJoCo (gravity off,
/// joint damping), rests where `capstan analyze --tension/--length` says:
/// joint angles within 1e-6 rad, tensions and tendon lengths to the
/// judge's tolerances, the slack flexor at exactly 0 N. capstan's
/// equilibrium is also held against the independent reference
/// (`common/equilibrium.rs`, 1e-10), so the two cannot agree on a wrong
/// posture the file's data do not give.
#[test]
fn examples_rest_where_capstan_says() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_equilibrium_examples");
    let mut covered: Vec<&str> = EXAMPLE_COMMANDS.iter().map(|c| c.file).collect();
    covered.dedup();
    let mut with_11: Vec<String> = std::fs::read_dir(repo_dir().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .filter(|p| {
            let t = std::fs::read_to_string(p).unwrap();
            ["<capstan:spring", "stiffness=", "control="]
                .iter()
                .any(|k| t.contains(k))
        })
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    with_11.sort();
    let mut sorted = covered.clone();
    sorted.sort();
    assert_eq!(sorted, with_11, "every 1.1 example has commands here");
    let (cases, eqs): (Vec<Case>, Vec<Equilibrium>) = EXAMPLE_COMMANDS
        .iter()
        .map(|c| example_case(c, &dir))
        .unzip();
    for ((c, eq), cmd) in cases.iter().zip(&eqs).zip(EXAMPLE_COMMANDS) {
        let reference = solve(&c.problem).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let d = (&reference.theta - &eq.theta).amax();
        assert!(
            d <= 1e-10,
            "{}: capstan {} vs reference {}",
            c.name,
            eq.theta,
            reference.theta
        );
        assert_eq!(reference.taut, eq.taut, "{}", c.name);
        let slack = eq.taut.iter().filter(|t| !**t).count();
        assert_eq!(slack, cmd.slack, "{}: slack tendons", c.name);
        assert!(
            eq.theta.iter().any(|t| t.abs() > 0.3),
            "{}: a command that moves the finger visibly",
            c.name
        );
    }
    let results = run(&py, &dir, &cases);
    assert_eq!(results.len(), cases.len());
    let mut worst = Worst::default();
    for ((c, eq), r) in cases.iter().zip(&eqs).zip(&results) {
        judge(c, eq, r, &mut worst);
    }
    eprintln!("{} example cases; worst {worst:?}", cases.len());
}

/// Every tendon of `file` routed, with its length at the zero
/// configuration as capstan computes it (`Route::length0`).
fn spatial_length0(file: &Path) -> BTreeMap<String, f64> {
    let mut s = capstan::driver::session::Session::default();
    let loaded = s.load_file(file);
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    capstan::analysis::route::routes(robot, &report)
        .tendons
        .iter()
        .map(|tr| {
            let t = &report
                .ext()
                .tendons
                .get(tr.tendon)
                .expect("tendon")
                .name
                .value;
            let r = tr
                .route
                .as_ref()
                .unwrap_or_else(|e| panic!("{}: {t} not routed: {e:?}", file.display()));
            (t.clone(), r.length0)
        })
        .collect()
}

/// The robots whose position actuators become `<general>` actuators on
/// spatial tendons: the coupled-distal finger as written (its axes are
/// parallel) and the Stanford/JPL finger of jpl-elastic.urdf routed with
/// via points (tests/data/mjcf/spatial/jpl-elastic-routed.urdf).
const SPATIAL_POSITION: &[(&str, &str)] = &[
    ("coupled-distal.urdf", "examples/coupled-distal.urdf"),
    (
        "jpl-elastic.urdf",
        "tests/data/mjcf/spatial/jpl-elastic-routed.urdf",
    ),
];

/// Issue 16 part 1: position actuators on spatial tendons. The same
/// commands as [`examples_rest_where_capstan_says`], held on the MJCF of
/// `--tendons spatial` (a `<general>` actuator whose bias subtracts the
/// tendon's length at `qpos0`, L0, which capstan computes and writes) and
/// of `--tendons fixed`: MuJoCo rests where `capstan analyze` says (1e-6
/// rad) in both, the two rests agree, and the spatial tendons' drawn-out
/// length L0 − L is s. Every rest is inside the routes' contact ranges
/// (checked: outside them a spatial tendon no longer follows A).
#[test]
fn spatial_position_actuators_rest_where_capstan_says() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mjcf_equilibrium_spatial");
    let mut cases = Vec::new();
    let mut eqs = Vec::new();
    for c in EXAMPLE_COMMANDS {
        let Some((_, file)) = SPATIAL_POSITION.iter().find(|(e, _)| *e == c.file) else {
            continue;
        };
        let file = repo_dir().join(file);
        let file = file.to_str().unwrap();
        for tendons in ["spatial", "fixed"] {
            let (case, eq) = example_case_in(c, &dir, file, tendons);
            if tendons == "spatial" {
                assert!(
                    case.length0.len() == c.inputs.len(),
                    "{}: {:?}",
                    case.name,
                    case.length0
                );
                inside_contact_ranges(Path::new(file), &case, &eq);
            }
            cases.push(case);
            eqs.push(eq);
        }
    }
    assert_eq!(cases.len(), 8, "four commands, two tendon forms each");
    let mjcf = std::fs::read_to_string(&cases[0].mjcf).unwrap();
    assert!(
        mjcf.contains("<general ") && mjcf.contains("<spatial"),
        "{mjcf}"
    );
    let results = run(&py, &dir, &cases);
    let mut worst = Worst::default();
    for ((c, eq), r) in cases.iter().zip(&eqs).zip(&results) {
        judge(c, eq, r, &mut worst);
    }
    let mut apart: f64 = 0.0;
    for (pair, res) in cases.chunks(2).zip(results.chunks(2)) {
        for j in &pair[0].joints {
            let (a, b) = (num(&res[0]["qpos"][j], j), num(&res[1]["qpos"][j], j));
            apart = apart.max((a - b).abs());
            assert!(
                (a - b).abs() <= TOL_THETA,
                "{}: {j} = {a} spatial, {b} fixed",
                pair[0].name
            );
        }
    }
    eprintln!(
        "{} spatial/fixed cases; worst {worst:?}; spatial vs fixed rest {apart:e} rad",
        cases.len()
    );
}

/// The equilibrium θ of `case` is inside every contact range of the
/// routes of `file`, so the spatial tendons follow A there.
fn inside_contact_ranges(file: &Path, case: &Case, eq: &Equilibrium) {
    let mut s = capstan::driver::session::Session::default();
    let loaded = s.load_file(file);
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    for tr in capstan::analysis::route::routes(robot, &report).tendons {
        let r = tr.route.expect("routed");
        for c in &r.contact {
            let j = &robot.joints.get(c.joint).expect("joint").name.value;
            let k = case.joints.iter().position(|x| x == j).expect("joint in θ");
            let th = eq.theta[k];
            assert!(
                c.range.0 < th && th < c.range.1,
                "{}: {j} = {th} at rest, outside the contact range {:?}",
                case.name,
                c.range
            );
        }
    }
}
