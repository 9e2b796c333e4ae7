//! `capstan convert --to urdf`: lossless output, mimic joints from passive
//! tendons, transmissions that reproduce the coupling, recognition of the
//! standard forms, and a model round trip.

use crate::common;

use capstan::driver::session::{Loaded, Session};
use capstan::model::Robot;
use common::peers::{describe, repo_dir, require_peer, run, scratch_dir, tool};
use nalgebra::{DMatrix, DVector};
use std::path::{Path, PathBuf};
use std::process::Command;

fn capstan() -> Command {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
}

/// Runs `capstan convert FILE --to urdf ARGS…`; (status, stdout, stderr).
fn convert(file: &Path, args: &[&str]) -> (i32, String, String) {
    let out = capstan()
        .arg("convert")
        .arg(file)
        .args(["--to", "urdf"])
        .args(args)
        .output()
        .expect("run capstan");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn load_text(text: &str) -> (Session, Loaded) {
    let mut s = Session::default();
    let l = s.load_bytes("out.urdf".into(), None, text.as_bytes());
    (s, l)
}

/// Debug text without spans and node ids (they move when the text does).
fn normalise(debug: &str) -> String {
    let mut out = String::new();
    let mut rest = debug;
    loop {
        let span = rest.find("Span { file: FileId(");
        let node = rest.find("NodeId(");
        let next = match (span, node) {
            (Some(a), Some(b)) => a.min(b),
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => break,
        };
        out.push_str(&rest[..next]);
        let tail = &rest[next..];
        let close = if tail.starts_with("Span") { '}' } else { ')' };
        let end = tail.find(close).map_or(tail.len(), |e| e + 1);
        out.push('_');
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// Compares two robots link by link and joint by joint (names, geometry,
/// inertials, origins, axes, limits…; not spans). `mimic_added` joints may
/// have gained a `<mimic>`; `dropped` links and joints may be missing.
fn compare_models(a: &Robot, b: &Robot, mimic_added: &[&str], dropped: &[&str]) -> Vec<String> {
    let mut diffs = Vec::new();
    if a.name.as_ref().map(|n| &n.value) != b.name.as_ref().map(|n| &n.value) {
        diffs.push("robot name".to_string());
    }
    for (_, l) in a.links.iter() {
        let name = &l.name.value;
        match b.link(name).and_then(|h| b.links.get(h)) {
            Some(m) if normalise(&format!("{l:?}")) == normalise(&format!("{m:?}")) => {}
            Some(_) => diffs.push(format!("link {name} differs")),
            None if dropped.contains(&name.as_str()) => {}
            None => diffs.push(format!("link {name} missing")),
        }
    }
    for (_, j) in a.joints.iter() {
        let name = &j.name.value;
        let Some(m) = b.joint(name).and_then(|h| b.joints.get(h)) else {
            if !dropped.contains(&name.as_str()) {
                diffs.push(format!("joint {name} missing"));
            }
            continue;
        };
        let mut m = m.clone();
        if mimic_added.contains(&name.as_str()) && j.mimic.is_none() {
            m.mimic = None;
        }
        let (x, y) = (normalise(&format!("{j:?}")), normalise(&format!("{m:?}")));
        if x != y {
            diffs.push(format!("joint {name} differs:\n{x}\n{y}"));
        }
    }
    let count = |r: &Robot| r.links.len() + r.joints.len() + r.materials.len();
    if count(a) != count(b) + dropped.len() {
        diffs.push(format!("item counts {} vs {}", count(a), count(b)));
    }
    diffs
}

fn examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(repo_dir().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    v.sort();
    v
}

/// The output parses with check_urdf (when installed), lints clean and
/// keeps the input's model.
fn check_output(input: &Path, text: &str, mimic_added: &[&str], dropped: &[&str]) {
    if let Some(c) = tool("check_urdf") {
        let stem = input.file_stem().unwrap().to_string_lossy().to_string();
        let p = scratch_dir(&format!("convert-urdf-check-{stem}")).join("out.urdf");
        std::fs::write(&p, text).unwrap();
        let r = run(&c, [&p]);
        assert!(
            r.status.success(),
            "check_urdf {}: {}",
            input.display(),
            describe(&r)
        );
    }
    let (s, out) = load_text(text);
    let errors: Vec<String> = s
        .lint(&out)
        .iter()
        .filter(|d| d.is_error() || d.code.as_str().starts_with('R'))
        .map(|d| format!("{} {}", d.code, d.message))
        .collect();
    assert!(errors.is_empty(), "{}: {errors:?}\n{text}", input.display());
    let mut s2 = Session::default();
    let orig = s2.load_file(input);
    let diffs = compare_models(
        orig.robot.as_ref().unwrap(),
        out.robot.as_ref().unwrap(),
        mimic_added,
        dropped,
    );
    assert!(diffs.is_empty(), "{}: {diffs:?}", input.display());
}

#[test]
fn plain_urdf_is_copied_byte_for_byte() {
    let dir = repo_dir().join("examples/plain");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "urdf") {
            continue;
        }
        let (code, out, err) = convert(&p, &[]);
        assert_eq!(code, 0, "{}: {err}", p.display());
        assert_eq!(
            out.as_bytes(),
            std::fs::read(&p).unwrap(),
            "{}",
            p.display()
        );
    }
}

#[test]
fn paper_examples_convert_lint_clean_and_keep_their_model() {
    let check = tool("check_urdf");
    let dir = scratch_dir("convert-urdf-examples");
    for f in examples() {
        for args in [&[][..], &["--ros", "1"], &["--strip-extension"]] {
            let (code, out, err) = convert(&f, args);
            assert_eq!(code, 0, "{} {args:?}: {err}", f.display());
            check_output(&f, &out, &[], &[]);
            if let Some(c) = &check {
                let p = dir.join(f.file_name().unwrap());
                std::fs::write(&p, &out).unwrap();
                let r = run(c, [&p]);
                assert!(
                    r.status.success(),
                    "check_urdf {}: {}",
                    f.display(),
                    describe(&r)
                );
            }
            if args.contains(&"--strip-extension") {
                assert!(!out.contains("capstan:pulley"), "{}", f.display());
            }
        }
    }
    require_peer("check_urdf", check);
}

/// One ros2_control transmission read back: plugin, actuator and joint
/// names with reductions and offsets (document order), params.
#[derive(Debug)]
struct Trans {
    plugin: String,
    actuators: Vec<(String, f64)>,
    joints: Vec<(String, f64, f64)>,
    params: Vec<(String, String)>,
}

fn transmissions(robot: &Robot, doc: &capstan::xml::Document) -> Vec<Trans> {
    let mut out = Vec::new();
    for rc in &robot.ros2_control {
        for (tid, t) in doc.child_elements(rc.node) {
            if t.name() != "transmission" {
                continue;
            }
            let mut tr = Trans {
                plugin: String::new(),
                actuators: vec![],
                joints: vec![],
                params: vec![],
            };
            for (cid, c) in doc.child_elements(tid) {
                let child = |n: &str, d: f64| {
                    doc.child_elements(cid)
                        .find(|(_, e)| e.name() == n)
                        .map_or(d, |(i, _)| doc.text(i).trim().parse().unwrap())
                };
                let name = c.attr_value("name").unwrap_or("").to_string();
                match c.name() {
                    "plugin" => tr.plugin = doc.text(cid).trim().to_string(),
                    "actuator" => tr
                        .actuators
                        .push((name, child("mechanical_reduction", 1.0))),
                    "joint" => tr.joints.push((
                        name,
                        child("mechanical_reduction", 1.0),
                        child("offset", 0.0),
                    )),
                    "param" => tr.params.push((name, doc.text(cid))),
                    _ => {}
                }
            }
            out.push(tr);
        }
    }
    out
}

fn param(t: &Trans, n: &str) -> Vec<f64> {
    let v = &t.params.iter().find(|(k, _)| k == n).unwrap().1;
    v.split_whitespace().map(|x| x.parse().unwrap()).collect()
}

/// Joint positions from actuator positions with the ros2_control formulas
/// (formats.md §3.7) or the general form's inverse.
fn actuator_to_joint(t: &Trans, xa: &[f64]) -> Vec<f64> {
    let ar: Vec<f64> = t.actuators.iter().map(|a| a.1).collect();
    let jr: Vec<f64> = t.joints.iter().map(|j| j.1).collect();
    let off: Vec<f64> = t.joints.iter().map(|j| j.2).collect();
    match t.plugin.as_str() {
        "transmission_interface/SimpleTransmission" => vec![xa[0] / jr[0] + off[0]],
        "transmission_interface/DifferentialTransmission" => vec![
            (xa[0] / ar[0] + xa[1] / ar[1]) / (2.0 * jr[0]) + off[0],
            (xa[0] / ar[0] - xa[1] / ar[1]) / (2.0 * jr[1]) + off[1],
        ],
        "transmission_interface/FourBarLinkageTransmission" => {
            let j1 = xa[0] / (jr[0] * ar[0]);
            vec![j1 + off[0], (xa[1] / ar[1] - j1) / jr[1] + off[1]]
        }
        "capstan/CoupledTransmission" => {
            let (r, c) = (t.actuators.len(), t.joints.len());
            let inv = DMatrix::from_row_slice(c, r, &param(t, "inverse"));
            (inv * DVector::from_column_slice(xa))
                .iter()
                .copied()
                .collect()
        }
        p => panic!("unknown plugin {p}"),
    }
}

/// A small deterministic generator (no rand dependency).
fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// Random θ (free joints; followers from the constraints) → actuator
/// positions through A_rot and the reductions → joint positions through
/// the written transmissions and mimics; they must give θ back.
fn transmissions_reproduce_coupling(file: &Path, text: &str) {
    let mut s = Session::default();
    let input = s.load_file(file);
    let rep = s.analysis(&input).unwrap();
    let robot = input.robot.as_ref().unwrap();
    let c = rep.coupling().unwrap();
    let plan = rep.complete().unwrap().plan(robot);
    let names: Vec<String> = c
        .joints
        .iter()
        .map(|&j| robot.joint_name(rep.built().chain.joints[j]).to_string())
        .collect();
    let (_, out) = load_text(text);
    let orobot = out.robot.as_ref().unwrap();
    let trs = transmissions(orobot, out.doc.as_ref().unwrap());
    assert!(!trs.is_empty(), "{}", file.display());
    let mut motions = c
        .motions
        .clone()
        .unwrap_or_else(|| DMatrix::identity(names.len(), names.len()));
    // An underactuated mechanism (version 1.1): the transmissions invert
    // the inputs only on the motions they set (the row space of A_rot
    // within the allowed motions); the springs set the rest, which no
    // transmission can say (C006, checked by the caller).
    if rep
        .statics()
        .is_some_and(|s| s.restraint.underactuation > 0)
    {
        let set = &motions * (&c.a_rot * &motions).transpose();
        motions = set;
    }
    let mut seed = 7u64;
    for _ in 0..20 {
        let z = DVector::from_fn(motions.ncols(), |_, _| lcg(&mut seed));
        let theta = &motions * z;
        let phi = &c.a_rot * &theta;
        let xa: Vec<f64> = plan
            .actuators
            .iter()
            .zip(phi.iter())
            .map(|(a, p)| a.reduction * p)
            .collect();
        let mut got: Vec<Option<f64>> = vec![None; names.len()];
        for t in &trs {
            let x: Vec<f64> = t
                .actuators
                .iter()
                .map(|(n, _)| xa[plan.actuators.iter().position(|a| &a.name == n).unwrap()])
                .collect();
            for ((n, _, _), v) in t.joints.iter().zip(actuator_to_joint(t, &x)) {
                got[names.iter().position(|m| m == n).unwrap()] = Some(v);
            }
        }
        for (k, n) in names.iter().enumerate() {
            let j = orobot.joints.get(orobot.joint(n).unwrap()).unwrap();
            if let Some(m) = &j.mimic {
                let leader = orobot.joint_name(m.joint.unwrap());
                let l = names.iter().position(|x| x == leader).unwrap();
                got[k] = Some(m.multiplier() * got[l].unwrap() + m.offset());
            }
        }
        for (k, n) in names.iter().enumerate() {
            let g = got[k].unwrap_or_else(|| panic!("{}: joint {n} not driven", file.display()));
            assert!(
                (g - theta[k]).abs() < 1e-9,
                "{}: joint {n}: {g} vs {}",
                file.display(),
                theta[k]
            );
        }
    }
}

#[test]
fn paper_examples_transmissions_reproduce_a_rot() {
    for f in examples() {
        let (code, out, err) = convert(&f, &[]);
        assert_eq!(code, 0, "{err}");
        let text = std::fs::read_to_string(&f).unwrap();
        let underactuated = ["underactuated-finger", "gripper-finger", "coupled-distal"]
            .iter()
            .any(|n| f.ends_with(format!("{n}.urdf")));
        assert_eq!(
            err.contains("warning[C006]"),
            underactuated,
            "{}: {err}",
            f.display()
        );
        if text.contains("urn:capstan:tendon:1") {
            transmissions_reproduce_coupling(&f, &out);
        }
    }
}

const ARM: &str = r#"<?xml version="1.0"?>
<robot name="arm" xmlns:capstan="urn:capstan:tendon:1">
  <!-- a comment that must survive -->
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="l3"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
EXT
</robot>
"#;

fn robot_file(name: &str, ext: &str) -> PathBuf {
    let dir = scratch_dir(&format!("convert-urdf-{name}"));
    let p = dir.join(format!("{name}.urdf"));
    std::fs::write(&p, ARM.replace("EXT", ext)).unwrap();
    p
}

/// Simple on j1 (reduction 50), Differential on j2/j3 (reductions 3, 5).
const MIXED: &str = r#"  <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
  <capstan:pulley name="pa" joint="j2" radius="0.01"/>
  <capstan:pulley name="pb" joint="j2" radius="0.01"/>
  <capstan:pulley name="q3" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:pulley name="r3" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:tendon name="t1" type="endless">
    <capstan:wrap pulley="p1" sense="+"/>
    <capstan:actuator name="m1" reduction="50"/>
  </capstan:tendon>
  <capstan:tendon name="t2" type="endless">
    <capstan:wrap pulley="pa" sense="+"/><capstan:wrap pulley="q3" sense="+"/>
    <capstan:actuator name="m2" reduction="3"/>
  </capstan:tendon>
  <capstan:tendon name="t3" type="endless">
    <capstan:wrap pulley="pb" sense="+"/><capstan:wrap pulley="r3" sense="-"/>
    <capstan:actuator name="m3" reduction="5"/>
  </capstan:tendon>"#;

/// FourBar on j2/j3: a drive on j2 and a tendon over j2 and j3.
const FOURBAR: &str = r#"  <capstan:drive joint="j2" name="d2"/>
  <capstan:pulley name="pa" joint="j2" radius="0.01"/>
  <capstan:pulley name="q3" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:tendon name="t2" type="endless">
    <capstan:wrap pulley="pa" sense="+"/><capstan:wrap pulley="q3" sense="+"/>
    <capstan:actuator name="m2" reduction="4"/>
  </capstan:tendon>"#;

/// A passive tendon ties j3 to j2; drives on j1 and j2.
const PASSIVE: &str = r#"  <capstan:drive joint="j1" name="d1"/>
  <capstan:drive joint="j2" name="d2"/>
  <capstan:pulley name="pf" joint="j2" radius="0.01" fixed_to="l1"/>
  <capstan:pulley name="pg" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:tendon name="couple" type="endless">
    <capstan:wrap pulley="pf" sense="+"/><capstan:wrap pulley="pg" sense="+"/>
  </capstan:tendon>"#;

fn plugins(text: &str) -> Vec<String> {
    let (_, out) = load_text(text);
    transmissions(out.robot.as_ref().unwrap(), out.doc.as_ref().unwrap())
        .into_iter()
        .map(|t| t.plugin)
        .collect()
}

#[test]
fn simple_differential_and_fourbar_are_recognised() {
    for (name, ext, want) in [
        (
            "mixed",
            MIXED,
            &[
                "transmission_interface/SimpleTransmission",
                "transmission_interface/DifferentialTransmission",
            ][..],
        ),
        (
            "fourbar",
            FOURBAR,
            &["transmission_interface/FourBarLinkageTransmission"],
        ),
    ] {
        let f = robot_file(name, ext);
        let (code, out, err) = convert(&f, &[]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(plugins(&out), want, "{out}");
        check_output(&f, &out, &[], &[]);
        transmissions_reproduce_coupling(&f, &out);
        assert!(out.contains("<!-- a comment that must survive -->"));
    }
}

/// A passive tendon between the driven joint j2 (`capstan:drive d2`) and
/// j3 makes j3 the `<mimic>` follower: the driven joint stays the leader
/// and keeps its actuator, unreduced (issue 12 item 7; before, j2 became
/// the mimic of j3 and d2 moved onto j3 with a reduction of −0.5).
#[test]
fn passive_tendon_becomes_a_mimic_of_the_driven_joint() {
    let f = robot_file("passive", PASSIVE);
    let (code, out, err) = convert(&f, &[]);
    assert_eq!(code, 0, "{err}");
    // R_f θ2 + R_g θ3 = 0 → θ3 = −0.5 θ2.
    assert!(
        out.contains(r#"<mimic joint="j2" multiplier="-0.5" offset="0"/>"#),
        "{out}"
    );
    assert_eq!(out.matches("<mimic").count(), 1, "{out}");
    let (_, l) = load_text(&out);
    let robot = l.robot.as_ref().unwrap();
    let joint = |n: &str| robot.joints.get(robot.joint(n).unwrap()).unwrap();
    assert!(
        joint("j2").mimic.is_none(),
        "the driven joint leads:\n{out}"
    );
    let ts = transmissions(robot, l.doc.as_ref().unwrap());
    let on = |j: &str| -> Vec<&Trans> {
        ts.iter()
            .filter(|t| t.joints.iter().any(|x| x.0 == j))
            .collect()
    };
    assert!(on("j3").is_empty(), "the follower has no actuator: {ts:?}");
    let t2 = on("j2");
    assert_eq!(t2.len(), 1, "{ts:?}");
    assert_eq!(t2[0].plugin, "transmission_interface/SimpleTransmission");
    assert_eq!(t2[0].joints, vec![("j2".to_string(), 1.0, 0.0)], "{ts:?}");
    check_output(&f, &out, &["j3"], &[]);
    transmissions_reproduce_coupling(&f, &out);
}

/// The same with the drive given as a ROS 1 transmission of the input
/// (a transmission actuator makes a joint driven too).
#[test]
fn a_transmission_actuator_makes_its_joint_the_leader() {
    let ext = PASSIVE.replace(
        r#"  <capstan:drive joint="j2" name="d2"/>
"#,
        "",
    ) + r#"
  <transmission name="t2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="m2"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>"#;
    let f = robot_file("passive_trans", &ext);
    let (code, out, err) = convert(&f, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(r#"<mimic joint="j2" multiplier="-0.5" offset="0"/>"#),
        "{err}\n{out}"
    );
    assert_eq!(out.matches("<mimic").count(), 1, "{out}");
}

#[test]
fn ros1_transmissions_have_hardware_interfaces() {
    let f = robot_file("mixed1", MIXED);
    let (code, out, err) = convert(&f, &["--ros", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("<ros2_control"));
    assert!(out.contains("<type>transmission_interface/DifferentialTransmission</type>"));
    assert!(out.contains("<hardwareInterface>hardware_interface/PositionJointInterface"));
    check_output(&f, &out, &[], &[]);
}

#[test]
fn output_path_is_written_atomically_and_never_the_input() {
    let f = robot_file("outpath", MIXED);
    let o = f.with_extension("out.urdf");
    let (code, _, err) = convert(&f, &["-o", o.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(&o)
            .unwrap()
            .contains("<ros2_control")
    );
    let (code, _, err) = convert(&f, &["-o", f.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("C004"), "{err}");
}

/// `--to urdf` of a file without the extension through the library: the
/// text must be the input's, byte for byte.
fn identical_through_library(
    p: &Path,
    resolver: capstan::source::PackageResolver,
) -> Option<String> {
    let mut s = Session::new(resolver, Default::default());
    let l = s.load_file(p);
    let (doc, robot) = (l.doc.as_ref()?, l.robot.as_ref()?);
    let opts = capstan::emit::urdf::Options::default();
    let out = match capstan::emit::urdf::emit(doc, robot, s.analysis(&l).as_ref(), &opts) {
        Ok(o) => o,
        Err(d) => return Some(format!("{}: refused {d:?}", p.display())),
    };
    let orig = std::fs::read(p).ok()?;
    (out.text.as_bytes() != orig.as_slice()).then(|| format!("{}: output differs", p.display()))
}

#[test]
fn example_robot_data_round_trips_byte_for_byte() {
    let Some(py) = require_peer("python", common::peers::python()) else {
        return;
    };
    let out = run(&py, [common::peers::peer_script("erd_urdfs.py")]);
    assert!(out.status.success(), "{}", describe(&out));
    let files: Vec<PathBuf> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(PathBuf::from)
        .collect();
    assert_eq!(files.len(), 69);
    let bad: Vec<String> = files
        .iter()
        .filter_map(|f| identical_through_library(f, Default::default()))
        .collect();
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn ros2_control_demos_round_trip_byte_for_byte() {
    let Some(py) = require_peer("python", common::peers::python()) else {
        return;
    };
    let Some(shared) = require_peer("shared dir", common::peers::shared_dir()) else {
        return;
    };
    let corpus = shared.join("corpus").join("ros2_control_demos");
    let dir = scratch_dir("convert-urdf-demos");
    let mut n = 0;
    let mut bad = Vec::new();
    for pkg in std::fs::read_dir(&corpus).unwrap() {
        let Ok(entries) = std::fs::read_dir(pkg.unwrap().path().join("urdf")) else {
            continue;
        };
        for e in entries {
            let x = e.unwrap().path();
            if !x.to_string_lossy().ends_with(".urdf.xacro") {
                continue;
            }
            let o = dir.join(format!("{n:02}.urdf"));
            n += 1;
            let r = Command::new(&py)
                .arg(common::peers::peer_script("xacro.py"))
                .arg(&x)
                .arg("-o")
                .arg(&o)
                .env("CAPSTAN_PACKAGE_PATH", &corpus)
                .output()
                .unwrap();
            assert!(r.status.success(), "{}", describe(&r));
            let mut res = capstan::source::PackageResolver::new();
            res.set_ros_package_path(&corpus.to_string_lossy());
            bad.extend(identical_through_library(&o, res));
        }
    }
    assert_eq!(n, 16);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn tampered_transmissions_disagree_with_the_coupling() {
    let f = robot_file("tampered", MIXED);
    for (args, from, to) in [
        (
            &[][..],
            "<mechanical_reduction>50<",
            "<mechanical_reduction>40<",
        ),
        (
            &["--ros", "1"][..],
            "<mechanicalReduction>50<",
            "<mechanicalReduction>40<",
        ),
    ] {
        let (code, out, err) = convert(&f, args);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains(from), "{out}");
        let (s, l) = load_text(&out.replace(from, to));
        let msgs: Vec<String> = s
            .lint(&l)
            .iter()
            .filter(|d| d.code.as_str() == "R009")
            .map(|d| d.message.clone())
            .collect();
        assert_eq!(msgs.len(), 1, "{msgs:?}");
        assert!(
            msgs[0].contains("[[40]]") && msgs[0].contains("[[50]]"),
            "{msgs:?}"
        );
    }
}

/// A pulley modelled as a link (`wheel`, coaxial with j2, axis reversed)
/// with a drive on j2: the link and its joint leave the output, the pulley
/// is remounted on j2 with its senses flipped.
const LINK_PULLEY: &str = r#"  <link name="wheel"><inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
  <joint name="wheel_joint" type="continuous">
    <parent link="l1"/>
    <child link="wheel"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <capstan:drive joint="j2" name="d2"/>
  <capstan:pulley name="pw" link="wheel" radius="0.01"/>
  <capstan:pulley name="q3" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:tendon name="t" type="endless">
    <capstan:wrap pulley="pw" sense="+"/><capstan:wrap pulley="q3" sense="+"/>
    <capstan:actuator name="m"/>
  </capstan:tendon>"#;

#[test]
fn link_pulleys_leave_the_chain() {
    let f = robot_file("linkpulley", LINK_PULLEY);
    for args in [&[][..], &["--strip-extension"]] {
        let (code, out, err) = convert(&f, args);
        assert_eq!(code, 0, "{err}");
        assert!(!out.contains("name=\"wheel"), "{out}");
        check_output(&f, &out, &[], &["wheel", "wheel_joint"]);
        transmissions_reproduce_coupling(&f, &out);
        if args.is_empty() {
            assert!(
                out.contains(r#"<capstan:pulley name="pw" joint="j2" radius="0.01"/>"#),
                "{out}"
            );
            assert!(
                out.contains(r#"<capstan:wrap pulley="pw" sense="-"/>"#),
                "{out}"
            );
        }
    }
}

/// A passive tendon over three axes ties j1 to j2 and j3: no mimic (C002).
const PASSIVE3: &str = r#"  <capstan:drive joint="j1" name="d1"/>
  <capstan:drive joint="j2" name="d2"/>
  <capstan:pulley name="pf" joint="j1" radius="0.01" fixed_to="base"/>
  <capstan:pulley name="pi" joint="j2" radius="0.01"/>
  <capstan:pulley name="pg" joint="j3" radius="0.02" fixed_to="l3"/>
  <capstan:tendon name="couple" type="endless">
    <capstan:wrap pulley="pf" sense="+"/><capstan:wrap pulley="pi" sense="+"/>
    <capstan:wrap pulley="pg" sense="+"/>
  </capstan:tendon>"#;

#[test]
fn a_constraint_on_three_joints_is_reported_not_mimicked() {
    let f = robot_file("passive3", PASSIVE3);
    let (code, out, err) = convert(&f, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("C002") && err.contains("2 joints"), "{err}");
    assert!(!out.contains("<mimic"), "{out}");
    check_output(&f, &out, &[], &[]);
}

#[test]
fn a_joint_offset_disagrees_with_the_coupling() {
    let f = robot_file("offset", MIXED);
    let (code, out, err) = convert(&f, &[]);
    assert_eq!(code, 0, "{err}");
    let from = "<mechanical_reduction>50</mechanical_reduction>";
    let tampered = out.replace(from, &format!("{from}<offset>0.1</offset>"));
    let (s, l) = load_text(&tampered);
    let d: Vec<_> = s
        .lint(&l)
        .into_iter()
        .filter(|d| d.code.as_str() == "R009")
        .collect();
    assert_eq!(d.len(), 1, "{d:?}");
    assert!(d[0].notes.iter().any(|n| n.contains("offset")), "{d:?}");
}

/// The `<gazebo reference=J>` blocks of a URDF text: (joint, springStiffness,
/// springReference), document order.
fn gazebo_springs(text: &str) -> Vec<(String, f64, f64)> {
    let (_, l) = load_text(text);
    let doc = l.doc.as_ref().unwrap();
    let root = doc.root.unwrap();
    let mut out = Vec::new();
    for (id, e) in doc.child_elements(root) {
        if e.name() != "gazebo" {
            continue;
        }
        let joint = e.attr_value("reference").unwrap_or("").to_string();
        let value = |tag: &str| {
            let c = doc
                .child_elements(id)
                .find(|(_, c)| c.name() == tag)
                .unwrap_or_else(|| panic!("<gazebo reference={joint}> without <{tag}>"));
            doc.text(c.0).trim().parse::<f64>().unwrap()
        };
        out.push((
            joint.clone(),
            value("springStiffness"),
            value("springReference"),
        ));
    }
    out
}

/// A spring as the file declares it: joint, stiffness, rest.
type Tag = (&'static str, f64, f64);

/// Issue 13 item 5 (Gazebo): each `capstan:spring` is written as the joint
/// tags sdformat's URDF parser reads into the joint's axis dynamics
/// (`<gazebo reference="J"><springStiffness>K</springStiffness>
/// <springReference>Q0</springReference></gazebo>`), with the spring's own
/// values, also with `--strip-extension` (where they are all that is left
/// of the springs); check_urdf accepts the output, a joint without a spring
/// gets none, and converting the output again changes nothing.
#[test]
fn springs_become_gazebo_spring_tags() {
    let check = tool("check_urdf");
    let dir = scratch_dir("convert-urdf-gazebo-springs");
    let cases: &[(&str, &[Tag])] = &[
        (
            "gripper-finger.urdf",
            &[("j1", 0.08, 0.0), ("j2", 0.05, 0.0), ("j3", 0.03, 0.2)],
        ),
        (
            "coupled-distal.urdf",
            &[("j2", 0.04, 0.1), ("j3", 0.02, 0.1)],
        ),
        (
            "underactuated-finger.urdf",
            &[("j1", 0.06, 0.0), ("j2", 0.03, 0.0)],
        ),
        ("jpl-elastic.urdf", &[]),
    ];
    for (file, want) in cases {
        let f = repo_dir().join("examples").join(file);
        let want: Vec<(String, f64, f64)> = want
            .iter()
            .map(|(j, k, q)| (j.to_string(), *k, *q))
            .collect();
        for args in [&[][..], &["--strip-extension"]] {
            let (code, out, err) = convert(&f, args);
            assert_eq!(code, 0, "{file} {args:?}: {err}");
            assert_eq!(gazebo_springs(&out), want, "{file} {args:?}");
            let p = dir.join(format!("{file}{}", args.len()));
            std::fs::write(&p, &out).unwrap();
            if let Some(c) = &check {
                let r = run(c, [&p]);
                assert!(r.status.success(), "check_urdf {file}: {}", describe(&r));
            }
            let (code, again, err) = convert(&p, args);
            assert_eq!(code, 0, "{file} {args:?} again: {err}");
            assert_eq!(
                again, out,
                "{file} {args:?}: a second run changed the output"
            );
        }
    }
    require_peer("check_urdf", check);
}
