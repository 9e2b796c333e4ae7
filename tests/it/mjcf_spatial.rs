//! `convert --to mjcf --tendons spatial` (issue 16 part 1), judged by
//! MuJoCo (tools/peers/mjcf_spatial_check.py, one process for all files):
//! for the examples routed with via points (tests/data/mjcf/spatial/), the
//! passive robot and seeded random planar mechanisms, at the zero
//! configuration and at random joint values inside the limits where every
//! wrap keeps contact (the ranges capstan's routes report), each spatial
//! tendon's Jacobian is −(its row of A, from `capstan analyze --format
//! json`) to 1e-9, its length change −A·θ, it wraps every pulley, the
//! passive tendons' equalities hold rows spanning C, and every actuator
//! gives the same `qfrc_actuator` as with `--tendons fixed`; capstan's L0
//! (`Route::length0`) is MuJoCo's length at `qpos0`. The files include
//! the 1.1 examples whose axes are parallel (springs, elastic tendons,
//! position actuators) and the finger with its idler as a `link` pulley.
//! The tsai-lee examples as they are (first two axes perpendicular) stay
//! fixed tendons with M013 naming the pair.

use crate::common;

use capstan::analysis::route::{self, NotRouted};
use capstan::driver::session::Session;
use common::mjcf::{Rng, run_job};
use common::peers::*;
use nalgebra::DMatrix;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// MuJoCo's Jacobian and lengths against capstan's A (issue 16: 1e-9).
const TOL: f64 = 1e-9;
/// Samples stay this far (rad) inside the contact ranges and limits.
const MARGIN: f64 = 0.05;
/// Random configurations per file.
const SAMPLES: usize = 6;
/// Seeds of the generated planar mechanisms.
const SEEDS: std::ops::Range<u64> = 1..13;

/// The examples whose consecutive axes are all parallel: every tendon
/// routes as written.
const ROUTED_EXAMPLES: &[&str] = &[
    "coupled-distal.urdf",
    "gripper-finger.urdf",
    "underactuated-finger.urdf",
];

const EXAMPLES: &[&str] = &[
    "tsai-lee-fig4.urdf",
    "tsai-lee-example1.urdf",
    "tsai-lee-finger.urdf",
    "tsai-lee-example3.urdf",
];

fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("mjcf_spatial")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch");
    d
}

fn capstan(args: &[&str], file: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args)
        .arg(file)
        .output()
        .expect("run capstan")
}

fn convert(urdf: &Path, out: &Path, tendons: &str) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("convert")
        .arg(urdf)
        .args([
            "--to",
            "mjcf",
            "--color",
            "never",
            "--tendons",
            tendons,
            "-o",
        ])
        .arg(out)
        .output()
        .expect("run capstan");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{}: {stderr}", urdf.display());
    stderr
}

/// A seeded planar mechanism: a chain of 2 to 5 hinges about ±z (some
/// axes flipped) with links 0.05–0.12 m long, every tendon on its own
/// pulleys from the first joint to a pulley fixed to a later link (idlers
/// between, random senses, radii 4–15 mm, some pulleys 5 mm off the chain's
/// plane), and sometimes a passive tendon (first pulley fixed to its
/// joint's parent).
pub fn planar(seed: u64) -> String {
    let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let n = 2 + (r.uniform(0.0, 4.0) as usize).min(3);
    let mut s = format!(
        "<robot name=\"planar{seed}\" xmlns:capstan=\"urn:capstan:tendon:1\">\n  <link name=\"base\"/>\n"
    );
    let inertial = "<inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial>";
    for k in 1..=n {
        let len = if k == 1 { 0.0 } else { r.uniform(0.05, 0.12) };
        let z = if r.uniform(0.0, 1.0) < 0.3 { -1 } else { 1 };
        let (lo, hi) = (-r.uniform(0.3, 1.2), r.uniform(0.3, 1.2));
        let parent = if k == 1 {
            "base".to_string()
        } else {
            format!("l{}", k - 1)
        };
        s += &format!(
            "  <link name=\"l{k}\">{inertial}</link>\n  <joint name=\"j{k}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"l{k}\"/><origin xyz=\"{len} 0 0\"/><axis xyz=\"0 0 {z}\"/><limit lower=\"{lo}\" upper=\"{hi}\" effort=\"10\" velocity=\"1\"/></joint>\n"
        );
    }
    let mut tendons = String::new();
    let count = n + 1;
    for t in 0..=count {
        let passive = t == count;
        if passive && r.uniform(0.0, 1.0) < 0.5 {
            continue;
        }
        let first = if passive { 2.min(n) } else { 1 };
        let last = if passive {
            n
        } else {
            first + (r.uniform(0.0, (n - first + 1) as f64) as usize).min(n - first)
        };
        if passive && last == first {
            continue;
        }
        tendons += &format!(
            "  <capstan:tendon name=\"t{t}\" type=\"{}\">\n",
            if t % 3 == 2 { "endless" } else { "open" }
        );
        for k in first..=last {
            let name = format!("p{t}_{k}");
            let radius = r.uniform(0.004, 0.015);
            let offset = if r.uniform(0.0, 1.0) < 0.2 {
                " offset=\"0.005\""
            } else {
                ""
            };
            let fixed = if k == last {
                format!(" fixed_to=\"l{k}\"")
            } else if passive && k == first {
                let parent = if k == 1 {
                    "base".to_string()
                } else {
                    format!("l{}", k - 1)
                };
                format!(" fixed_to=\"{parent}\"")
            } else {
                String::new()
            };
            s += &format!(
                "  <capstan:pulley name=\"{name}\" joint=\"j{k}\" radius=\"{radius:.4}\"{fixed}{offset}/>\n"
            );
            let sense = if r.uniform(0.0, 1.0) < 0.5 { "+" } else { "-" };
            tendons += &format!("    <capstan:wrap pulley=\"{name}\" sense=\"{sense}\"/>\n");
        }
        if !passive {
            tendons += &format!(
                "    <capstan:actuator name=\"m{t}\" max_tension=\"50\" max_torque=\"2\"/>\n"
            );
        }
        tendons += "  </capstan:tendon>\n";
    }
    s + &tendons + "</robot>\n"
}

/// capstan's analysis (`analyze --format json`) of one file.
struct Analysis {
    joints: Vec<String>,
    /// Actuated tendon name → row of A.
    a: BTreeMap<String, Vec<f64>>,
    constraints: Vec<Vec<f64>>,
}

fn analysis(path: &Path) -> Analysis {
    let o = capstan(&["analyze", "--format", "json"], path);
    let v: Value = serde_json::from_slice(&o.stdout).expect("analysis json");
    let joints: Vec<String> = v["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .map(|j| j.as_str().expect("name").to_string())
        .collect();
    let rows = |k: &str| -> Vec<Vec<f64>> {
        v[k].as_array()
            .expect(k)
            .iter()
            .map(|r| {
                r.as_array()
                    .expect("row")
                    .iter()
                    .map(|x| x.as_f64().expect("num"))
                    .collect()
            })
            .collect()
    };
    let names: Vec<String> = v["tendons"]
        .as_array()
        .expect("tendons")
        .iter()
        .filter(|t| t["kind"] != "drive")
        .map(|t| t["name"].as_str().expect("name").to_string())
        .collect();
    let a = names.into_iter().zip(rows("A")).collect();
    Analysis {
        joints,
        a,
        constraints: rows("constraints"),
    }
}

/// The routed tendons with their lengths at zero (capstan's L0), and the
/// box of joint values (by name) where every routed wrap keeps contact,
/// inside the limits.
fn contact_box(path: &Path) -> (BTreeMap<String, f64>, BTreeMap<String, (f64, f64)>) {
    let mut s = Session::default();
    let loaded = s.load_file(path);
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    let routes = route::routes(robot, &report);
    let mut routed = BTreeMap::new();
    let mut bounds: BTreeMap<String, (f64, f64)> = BTreeMap::new();
    for j in robot.joints.values() {
        if let Some(l) = &j.limit {
            let lo = l.lower.as_ref().map_or(0.0, |v| v.value);
            let hi = l.upper.as_ref().map_or(0.0, |v| v.value);
            bounds.insert(j.name.value.to_string(), (lo + MARGIN, hi - MARGIN));
        }
    }
    for tr in &routes.tendons {
        let t = report.ext().tendons.get(tr.tendon).expect("tendon");
        let Ok(r) = &tr.route else { continue };
        routed.insert(t.name.value.clone(), r.length0);
        for c in &r.contact {
            let name = &robot.joints.get(c.joint).expect("joint").name.value;
            let b = bounds.entry(name.to_string()).or_insert((-1.0, 1.0));
            b.0 = b.0.max(c.range.0 + MARGIN);
            b.1 = b.1.min(c.range.1 - MARGIN);
        }
    }
    (routed, bounds)
}

fn configs(bounds: &BTreeMap<String, (f64, f64)>, seed: u64) -> Vec<Value> {
    let mut rng = Rng(seed | 1);
    let mut out = vec![json!({})];
    for _ in 0..SAMPLES {
        let q: BTreeMap<&String, f64> = bounds
            .iter()
            .map(|(j, &(lo, hi))| (j, if lo < hi { rng.uniform(lo, hi) } else { 0.0 }))
            .collect();
        out.push(json!(q));
    }
    out
}

/// One file to check: its paths and what capstan says.
struct Case {
    name: String,
    urdf: PathBuf,
    spatial: PathBuf,
    fixed: PathBuf,
    configs: Vec<Value>,
    /// Routed tendon → capstan's length at zero.
    routed: BTreeMap<String, f64>,
    analysis: Analysis,
}

fn case(dir: &Path, name: &str, urdf: &Path, seed: u64) -> Case {
    let spatial = dir.join(format!("{name}.spatial.xml"));
    let fixed = dir.join(format!("{name}.fixed.xml"));
    convert(urdf, &fixed, "fixed");
    convert(urdf, &spatial, "spatial");
    let (routed, bounds) = contact_box(urdf);
    Case {
        name: name.to_string(),
        urdf: urdf.to_path_buf(),
        spatial,
        fixed,
        configs: configs(&bounds, seed),
        routed,
        analysis: analysis(urdf),
    }
}

fn row(v: &Value, joints: &[String]) -> Vec<f64> {
    joints
        .iter()
        .map(|j| v.get(j).and_then(Value::as_f64).unwrap_or(0.0))
        .collect()
}

fn rank(m: &DMatrix<f64>) -> usize {
    if m.nrows() == 0 {
        return 0;
    }
    m.clone()
        .svd(false, false)
        .singular_values
        .iter()
        .filter(|s| **s > 1e-9)
        .count()
}

/// Checks one file's MuJoCo results against capstan; returns the number of
/// (tendon, configuration) Jacobians compared.
fn judge(c: &Case, res: &Value) -> usize {
    let sp = &res["spatial"];
    let fx = &res["fixed"];
    assert!(
        sp["ok"] == true && fx["ok"] == true,
        "{}: MuJoCo refused: {res}",
        c.name
    );
    let joints = &c.analysis.joints;
    let mut compared = 0;
    for (k, q) in c.configs.iter().enumerate() {
        let (s, f) = (&sp["configs"][k], &fx["configs"][k]);
        let theta = row(q, joints);
        for (t, a) in &c.analysis.a {
            let ten = &s["tendons"][t];
            let j = row(&ten["J"], joints);
            let routed = c.routed.contains_key(t);
            let want: Vec<f64> = a.iter().map(|x| if routed { -x } else { *x }).collect();
            for (i, (got, w)) in j.iter().zip(&want).enumerate() {
                assert!(
                    (got - w).abs() <= TOL,
                    "{}: tendon {t} at {q}: d/d{} = {got}, A says {w}",
                    c.name,
                    joints[i]
                );
            }
            if let (0, Some(l0)) = (k, c.routed.get(t)) {
                // capstan's L0 is MuJoCo's length at qpos0.
                for key in ["length0", "length"] {
                    let got = ten[key].as_f64().unwrap();
                    assert!(
                        (got - l0).abs() <= TOL,
                        "{}: tendon {t}: MuJoCo's {key} at qpos0 is {got}, capstan's L0 {l0}",
                        c.name
                    );
                }
            }
            if routed {
                // Joints outside θ (a `link` pulley's own hinge) are not
                // moved by the tendon.
                for (dof, x) in ten["J"].as_object().unwrap() {
                    if !joints.contains(dof) {
                        assert!(
                            x.as_f64().unwrap().abs() <= TOL,
                            "{}: tendon {t} at {q}: d/d{dof} = {x}, not in θ",
                            c.name
                        );
                    }
                }
                let dl = ten["length"].as_f64().unwrap() - ten["length0"].as_f64().unwrap();
                let s_drawn: f64 = a.iter().zip(&theta).map(|(x, t)| x * t).sum();
                assert!(
                    (dl + s_drawn).abs() <= TOL,
                    "{}: tendon {t} at {q}: ΔL = {dl}, −A·θ = {}",
                    c.name,
                    -s_drawn
                );
                let wraps = c.urdf_wraps(t);
                assert_eq!(
                    ten["wraps"].as_u64(),
                    Some(wraps),
                    "{}: tendon {t} at {q} lifted off a pulley",
                    c.name
                );
            }
            compared += 1;
        }
        let (sa, fa) = (
            s["actuators"].as_object().unwrap(),
            f["actuators"].as_object().unwrap(),
        );
        assert_eq!(
            sa.keys().collect::<Vec<_>>(),
            fa.keys().collect::<Vec<_>>(),
            "{}: actuators",
            c.name
        );
        for (name, qs) in sa {
            for (i, (x, y)) in row(qs, joints)
                .iter()
                .zip(row(&fa[name], joints))
                .enumerate()
            {
                assert!(
                    (x - y).abs() <= TOL,
                    "{}: actuator {name} at {q}: qfrc {} = {x} (spatial), {y} (fixed)",
                    c.name,
                    joints[i]
                );
            }
        }
        held_span_c(c, s, &sp["held"]);
    }
    compared
}

impl Case {
    /// The number of wraps of tendon `t` in the URDF.
    fn urdf_wraps(&self, t: &str) -> u64 {
        let mut s = Session::default();
        let loaded = s.load_file(&self.urdf);
        let report = s.analysis(&loaded).expect("extension");
        let n = report
            .ext()
            .tendons
            .values()
            .find(|x| x.name.value == t)
            .map_or(0, |x| x.wraps.len());
        n as u64
    }
}

/// The tendons the spatial model's equalities hold span exactly C's rows.
fn held_span_c(c: &Case, s: &Value, held: &Value) {
    let joints = &c.analysis.joints;
    let rows: Vec<Vec<f64>> = held
        .as_array()
        .unwrap()
        .iter()
        .map(|t| row(&s["tendons"][t.as_str().unwrap()]["J"], joints))
        .collect();
    let cm = &c.analysis.constraints;
    let mat = |rs: &[Vec<f64>]| DMatrix::from_fn(rs.len(), joints.len(), |i, j| rs[i][j]);
    let both: Vec<Vec<f64>> = rows.iter().chain(cm.iter()).cloned().collect();
    let (rh, rc, rb) = (rank(&mat(&rows)), rank(&mat(cm)), rank(&mat(&both)));
    assert!(
        rh == rc && rb == rc,
        "{}: held tendons rank {rh}, C rank {rc}, together {rb}",
        c.name
    );
}

#[test]
fn spatial_tendons_follow_a_in_mujoco() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch("follow");
    let mut cases = Vec::new();
    for f in std::fs::read_dir(repo("tests/data/mjcf/spatial")).expect("routed examples") {
        let p = f.expect("entry").path();
        let name = p.file_stem().unwrap().to_string_lossy().into_owned();
        cases.push(case(&dir, &name, &p, 7));
    }
    cases.push(case(
        &dir,
        "passive",
        &repo("tests/data/mjcf/passive.urdf"),
        11,
    ));
    // The examples whose axes are parallel route as written (springs,
    // elastic tendons, position actuators).
    for (k, e) in ROUTED_EXAMPLES.iter().enumerate() {
        let name = e.trim_end_matches(".urdf");
        cases.push(case(
            &dir,
            name,
            &repo(&format!("examples/{e}")),
            17 + k as u64,
        ));
    }
    for seed in SEEDS {
        let p = dir.join(format!("planar{seed}.urdf"));
        std::fs::write(&p, planar(seed)).expect("write");
        cases.push(case(&dir, &format!("planar{seed}"), &p, seed));
    }
    let jobs = cases
        .iter()
        .map(|c| json!({"name": c.name, "spatial": c.spatial, "fixed": c.fixed, "configs": c.configs}))
        .collect();
    let res = run_job(&py, "mjcf_spatial_check.py", &dir, jobs);
    let mut compared = 0;
    let mut routed = 0;
    for (c, r) in cases.iter().zip(res["files"].as_array().expect("files")) {
        compared += judge(c, r);
        routed += c.routed.len();
    }
    // Every tendon of the routed examples and of the `link` pulley files
    // is spatial.
    for c in &cases {
        let routes_all =
            ROUTED_EXAMPLES.iter().any(|e| c.urdf.ends_with(e)) || c.name.contains("link-pulley");
        if routes_all {
            for t in c.analysis.a.keys() {
                assert!(c.routed.contains_key(t), "{}: {t} not routed", c.name);
            }
        }
    }
    // Every routed example's tendons and most generated ones are spatial.
    assert!(routed >= 30, "only {routed} spatial tendons");
    assert!(compared >= 200, "only {compared} Jacobians compared");
    eprintln!("{routed} spatial tendons, {compared} Jacobians compared");
}

/// The examples as written: their first two axes are perpendicular, so
/// every tendon stays fixed with M013 naming the pair, and the route
/// module says why.
#[test]
fn examples_without_vias_stay_fixed_naming_the_pair() {
    let dir = scratch("examples");
    for e in EXAMPLES {
        let p = repo(&format!("examples/{e}"));
        let stderr = convert(&p, &dir.join("out.xml"), "spatial");
        let text = std::fs::read_to_string(dir.join("out.xml")).expect("mjcf");
        assert!(!text.contains("<spatial"), "{e}: {text}");
        let mut s = Session::default();
        let loaded = s.load_file(&p);
        let robot = loaded.robot.as_ref().expect("robot");
        let report = s.analysis(&loaded).expect("extension");
        for tr in route::routes(robot, &report).tendons {
            let t = report.ext().tendons.get(tr.tendon).expect("tendon");
            let Err(NotRouted::NotParallel(a, b)) = tr.route else {
                panic!("{e}: {} routed as {:?}", t.name.value, tr.route)
            };
            let pa = &report.ext().pulleys.get(a).unwrap().name.value;
            let pb = &report.ext().pulleys.get(b).unwrap().name.value;
            let want = format!(
                "tendon `{}` is written as a fixed tendon, not a spatial one: the axes of pulleys `{pa}` and `{pb}` are not parallel",
                t.name.value
            );
            assert!(
                stderr.contains("warning[M013]") && stderr.contains(&want),
                "{e}: {stderr}"
            );
        }
    }
}

/// Bad via points: each is a coded diagnostic at the value's line and
/// column (the reader's T001/T003), or, for a geometry the route cannot
/// use, M013 saying why while the tendon stays fixed.
#[test]
fn bad_via_points_are_coded_diagnostics() {
    let dir = scratch("bad_vias");
    let good =
        std::fs::read_to_string(repo("tests/bad/tendon/T023-tendon-lifts-off.urdf")).expect("read");
    let via = r#"<capstan:via link="l1" xyz="0.05 0.03 0"/>"#;
    let wrap1 = r#"<capstan:wrap pulley="p1" sense="+"/>"#;
    let cases: [(&str, String, &str, &str); 6] = [
        (
            "xyz",
            good.replace(via, r#"<capstan:via link="l1" xyz="0.05 zero 0"/>"#),
            "lint",
            "[T003]",
        ),
        (
            "short",
            good.replace(via, r#"<capstan:via link="l1" xyz="0.05 0"/>"#),
            "lint",
            "[T003]",
        ),
        (
            "link",
            good.replace(via, r#"<capstan:via link="nope" xyz="0.05 0.03 0"/>"#),
            "lint",
            "[T001]",
        ),
        (
            "before",
            good.replace(via, "")
                .replace(wrap1, &format!("{via}{wrap1}")),
            "lint",
            "[T003]",
        ),
        (
            "carrier",
            good.replace(via, r#"<capstan:via link="l2" xyz="-0.05 0.03 0"/>"#),
            "spatial",
            "not on the carrier",
        ),
        (
            "plane",
            good.replace(via, r#"<capstan:via link="l1" xyz="0.05 0.03 0.001"/>"#),
            "spatial",
            "off the plane of pulley `p1`",
        ),
    ];
    for (name, text, how, want) in cases {
        let f = dir.join(format!("{name}.urdf"));
        std::fs::write(&f, &text).expect("write");
        let out = if how == "lint" {
            capstan(&["lint", "--color", "never"], &f)
        } else {
            Command::new(env!("CARGO_BIN_EXE_capstan"))
                .arg("convert")
                .arg(&f)
                .args([
                    "--to",
                    "mjcf",
                    "--tendons",
                    "spatial",
                    "--color",
                    "never",
                    "-o",
                ])
                .arg(dir.join(format!("{name}.xml")))
                .output()
                .expect("run")
        };
        let all = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!all.contains("panicked"), "{name}: {all}");
        let at = all
            .find(want)
            .unwrap_or_else(|| panic!("{name}: no `{want}` in {all}"));
        // The diagnostic points at a line and column of the file.
        let rest = &all[at..];
        let pos = rest.lines().find(|l| l.contains("-->")).unwrap_or("");
        let loc: Vec<&str> = pos.rsplit(':').take(2).collect();
        assert!(
            loc.len() == 2 && loc.iter().all(|p| p.trim().parse::<u32>().is_ok()),
            "{name}: no line:col in {all}"
        );
        if how == "spatial" {
            assert!(all.contains("warning[M013]"), "{name}: {all}");
            let xml = std::fs::read_to_string(dir.join(format!("{name}.xml"))).expect("mjcf");
            assert!(
                xml.contains("<fixed name=\"t\"") && !xml.contains("<spatial"),
                "{name}: {xml}"
            );
        }
    }
}

/// `link` pulleys (issue 16 part 1): the idler p8 of the routed finger
/// modelled as a CAD body, hung from j2's parent on its axis reversed
/// (senses flipped) or from its child on the same axis. Every tendon is
/// spatial, p8's cylinder is in the pulley link's own body (which keeps
/// its own hinge), and it is where the `joint` pulley's cylinder is.
/// MuJoCo's verdict on these files is `spatial_tendons_follow_a_in_mujoco`
/// (they are in tests/data/mjcf/spatial/).
#[test]
fn link_pulleys_are_cylinders_in_their_own_bodies() {
    let dir = scratch("link_pulleys");
    let joint = repo("tests/data/mjcf/spatial/tsai-lee-finger-routed.urdf");
    let want = routes_of(&joint);
    for file in [
        "tsai-lee-finger-link-pulley-routed.urdf",
        "tsai-lee-finger-link-pulley-child-routed.urdf",
    ] {
        let p = repo(&format!("tests/data/mjcf/spatial/{file}"));
        let out = dir.join(format!("{file}.xml"));
        let stderr = convert(&p, &out, "spatial");
        assert!(!stderr.contains("M013"), "{file}: {stderr}");
        let text = std::fs::read_to_string(&out).expect("mjcf");
        assert_eq!(text.matches("<spatial").count(), 4, "{file}: {text}");
        let body = text.find("<body name=\"p8_body\"").expect("p8_body");
        let rest = &text[body..];
        let end = rest.find("</body>").expect("end of p8_body");
        let inner = &rest[..end];
        assert!(
            inner.contains("<joint name=\"p8_joint\"") && inner.contains("name=\"pulley_p8\""),
            "{file}: {inner}"
        );
        // Same path as the `joint` pulley's: every site and tangent point
        // and L0 (the route is the same shape).
        let got = routes_of(&p);
        assert_eq!(got.len(), want.len(), "{file}");
        for ((t, l0, pts), (t2, l02, pts2)) in got.iter().zip(&want) {
            assert_eq!(t, t2);
            assert!((l0 - l02).abs() <= TOL, "{file}: {t}: L0 {l0} vs {l02}");
            for (a, b) in pts.iter().zip(pts2) {
                assert!((a - b).norm() <= TOL, "{file}: {t}: {a} vs {b}");
            }
        }
    }
}

/// Each tendon's name, L0 and the world positions of its segments' ends.
fn routes_of(path: &Path) -> Vec<(String, f64, Vec<nalgebra::Vector3<f64>>)> {
    let mut s = Session::default();
    let loaded = s.load_file(path);
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    let kin = capstan::analysis::kin::robot_kin(robot, &[], &[]).expect("kin");
    let poses = kin.model.zero_pose().expect("poses");
    route::routes(robot, &report)
        .tendons
        .iter()
        .map(|tr| {
            let t = &report.ext().tendons.get(tr.tendon).unwrap().name.value;
            let r = tr.route.as_ref().unwrap_or_else(|e| panic!("{t}: {e:?}"));
            let pts = r
                .segments
                .iter()
                .flat_map(|s| {
                    let (a, b) = s.in_world(&poses).expect("world");
                    [a, b]
                })
                .collect();
            (t.clone(), r.length0, pts)
        })
        .collect()
}
