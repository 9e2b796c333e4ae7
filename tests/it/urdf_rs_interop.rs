//! `model::interop` (feature `urdf-rs`): capstan → urdf-rs → capstan equals
//! capstan on what urdf-rs keeps, over the 69 example-robot-data URDFs
//! (peer: the venv's `example_robot_data`) and the real-robot corpus of
//! `tests/corpus` (xacro expanded with each robot's args); capstan's
//! conversion equals urdf-rs's own reading of each plain URDF file; and
//! hostile urdf-rs values (NaN, ∞, dangling names, `spherical`) are typed
//! errors, never panics.
#![cfg(feature = "urdf-rs")]

use crate::common;

use capstan::driver::session::Session;
use capstan::model::interop::{NO_NODE, Problem, from_urdf_rs, to_urdf_rs};
use capstan::model::{
    Collision, Geometry, Inertial, Joint, JointKind, Limit, Link, Material, MaterialRef, Num, Pose,
    Robot, Spanned, Visual,
};
use capstan::source::Span;
use common::peers::{peer_script, python, repo_dir, require_peer};
use std::path::{Path, PathBuf};
use std::process::Command;

/// What urdf-rs keeps of a robot: name, version, links, joints, materials.
type Kept = (
    Option<String>,
    Option<String>,
    Vec<Link>,
    Vec<Joint>,
    Vec<Material>,
);
/// A robot to load: its name, path and xacro args.
type Input = (String, PathBuf, Vec<(String, String)>);
/// An edit of a urdf-rs robot and the problem it must give.
type Case = (&'static str, Box<dyn Fn(&mut urdf_rs::Robot)>, Problem);

fn sp<T: Clone>(s: &Spanned<T>) -> Spanned<T> {
    Spanned::new(s.value.clone(), Span::default())
}

fn num(n: &Num) -> Num {
    n.as_ref().map(sp)
}

fn pose(p: &Pose) -> Pose {
    Pose {
        span: None,
        ..p.clone()
    }
}

fn spanned_shape(g: &Option<Geometry>) -> Option<Geometry> {
    g.as_ref().map(|g| {
        let mut shape = g.shape.clone();
        if let capstan::model::Shape::Mesh(m) = &mut shape {
            m.filename = sp(&m.filename);
        }
        Geometry {
            span: Span::default(),
            shape,
        }
    })
}

/// What urdf-rs keeps of a robot, in the form `from_urdf_rs` gives it back
/// (the list in `model::interop`'s docs, item by item).
fn kept(r: &Robot) -> Kept {
    let v1_2 = r
        .version
        .as_ref()
        .and_then(|v| v.value.trim().split_once('.'))
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .is_some_and(|v| v >= (1, 2));
    let links = r.links.values().map(link).collect();
    let joints = r.joints.values().map(|j| joint(j, v1_2)).collect();
    let materials = r
        .materials
        .values()
        .map(|m| Material {
            span: Span::default(),
            name: sp(&m.name),
            color: m.color,
            texture: m.texture.as_ref().map(sp),
        })
        .collect();
    (
        r.name
            .as_ref()
            .map(|n| n.value.clone())
            .filter(|n| !n.is_empty()),
        r.version.as_ref().map(|v| v.value.clone()),
        links,
        joints,
        materials,
    )
}

fn link(l: &Link) -> Link {
    let inertial = l.inertial.as_ref().and_then(|i| {
        let t = i.inertia.as_ref()?;
        // urdf-rs's default is +0.0 everywhere (bit for bit).
        let zero = num(&i.mass).is_some_and(|m| m.value.to_bits() == 0)
            && [t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz]
                .iter()
                .chain(&i.origin.xyz)
                .chain(&i.origin.rpy)
                .all(|x| x.to_bits() == 0);
        (!zero).then(|| Inertial {
            span: Span::default(),
            origin: pose(&i.origin),
            mass: num(&i.mass),
            mass_span: None,
            inertia: Some(capstan::model::Inertia {
                span: Span::default(),
                ..t.clone()
            }),
        })
    });
    Link {
        name: sp(&l.name),
        span: Span::default(),
        node: NO_NODE,
        inertial,
        visuals: l
            .visuals
            .iter()
            .map(|v| Visual {
                span: Span::default(),
                node: NO_NODE,
                name: v.name.clone(),
                origin: pose(&v.origin),
                geometry: spanned_shape(&v.geometry),
                material: v.material.as_ref().map(|m| MaterialRef {
                    span: Span::default(),
                    name: m.name.as_ref().map(sp).filter(|n| !n.value.is_empty()),
                    color: m.color.clone(),
                    texture: m.texture.as_deref().map(sp).map(Box::new),
                }),
            })
            .collect(),
        collisions: l
            .collisions
            .iter()
            .map(|c| Collision {
                span: Span::default(),
                name: c.name.clone(),
                origin: pose(&c.origin),
                geometry: spanned_shape(&c.geometry),
            })
            .collect(),
    }
}

/// An omitted number as urdf-rs stores it and gives it back: 0, or from
/// URDF 1.2 on (`bound`) ∞, which comes back as omitted.
fn or_zero(n: &Num) -> Num {
    Some(num(n).unwrap_or(Spanned::new(0.0, Span::default())))
}

fn joint(j: &Joint, v1_2: bool) -> Joint {
    let bound = |n: &Num| {
        let v = num(n)
            .map(|s| s.value)
            .unwrap_or(if v1_2 { f64::INFINITY } else { 0.0 });
        v.is_finite().then(|| Spanned::new(v, Span::default()))
    };
    let required = matches!(j.kind, Some(JointKind::Revolute | JointKind::Prismatic));
    let limit = match &j.limit {
        None if required => Some(Limit {
            span: Span::default(),
            lower: Some(Spanned::new(0.0, Span::default())),
            upper: Some(Spanned::new(0.0, Span::default())),
            effort: Some(Spanned::new(0.0, Span::default())),
            velocity: Some(Spanned::new(0.0, Span::default())),
            effort_written: true,
            velocity_written: true,
        }),
        None => None,
        Some(l) => {
            let l = Limit {
                span: Span::default(),
                lower: bound(&l.lower),
                upper: bound(&l.upper),
                effort: bound(&l.effort),
                velocity: bound(&l.velocity),
                effort_written: true,
                velocity_written: true,
            };
            let all_zero = [&l.lower, &l.upper, &l.effort, &l.velocity]
                .iter()
                .all(|v| v.as_ref().is_some_and(|v| v.value.to_bits() == 0));
            (required || !all_zero).then_some(l)
        }
    };
    Joint {
        name: sp(&j.name),
        span: Span::default(),
        node: NO_NODE,
        kind: j.kind,
        kind_span: None,
        origin: pose(&j.origin),
        axis: j.axis,
        axis_span: None,
        parent: j.parent,
        parent_name: j.parent_name.as_ref().map(sp),
        child: j.child,
        child_name: j.child_name.as_ref().map(sp),
        limit,
        dynamics: j
            .dynamics
            .as_ref()
            .map(|d| capstan::model::Dynamics {
                span: Span::default(),
                damping: or_zero(&d.damping),
                friction: or_zero(&d.friction),
            })
            .map(Box::new),
        mimic: j
            .mimic
            .as_ref()
            .map(|m| capstan::model::Mimic {
                span: Span::default(),
                joint_name: m.joint_name.as_ref().map(sp),
                joint: m.joint,
                multiplier: num(&m.multiplier),
                offset: num(&m.offset),
            })
            .map(Box::new),
        safety: j
            .safety
            .as_ref()
            .map(|s| capstan::model::SafetyController {
                span: Span::default(),
                soft_lower_limit: or_zero(&s.soft_lower_limit),
                soft_upper_limit: or_zero(&s.soft_upper_limit),
                k_position: or_zero(&s.k_position),
                k_velocity: num(&s.k_velocity),
            })
            .map(Box::new),
        calibration: j
            .calibration
            .as_ref()
            .map(|c| capstan::model::Calibration {
                span: Span::default(),
                rising: num(&c.rising),
                falling: num(&c.falling),
                reference_position: None,
            })
            .map(Box::new),
    }
}

/// The round trip of one loaded robot; `Err` says what differs.
fn round_trip(name: &str, robot: &Robot, lint_codes: &[&str]) -> Result<urdf_rs::Robot, String> {
    let theirs = to_urdf_rs(robot).map_err(|e| format!("{name}: to urdf-rs: {e}"))?;
    let converted = from_urdf_rs(&theirs).map_err(|e| format!("{name}: from urdf-rs: {e}"))?;
    // Every defect carried over is one capstan's own lint reports.
    for d in &converted.defects {
        let code = match d {
            Problem::UnknownLink { .. } => "U009",
            Problem::UnknownMimicJoint { .. } => "U020",
            Problem::DuplicateName { what: "link", .. } => "U004",
            Problem::DuplicateName { what: "joint", .. } => "U005",
            Problem::DuplicateName { .. } => "U006",
            other => return Err(format!("{name}: {other:?} is no defect")),
        };
        if !lint_codes.contains(&code) {
            return Err(format!(
                "{name}: defect `{d}` but capstan's lint has no {code}"
            ));
        }
    }
    let back = converted.robot;
    // `back` came from no file: its spans are already empty, so it is
    // compared as it is, not normalised.
    let want = kept(robot);
    let got = (
        back.name.as_ref().map(|n| n.value.clone()),
        back.version.as_ref().map(|v| v.value.clone()),
        back.links.values().cloned().collect::<Vec<_>>(),
        back.joints.values().cloned().collect::<Vec<_>>(),
        back.materials.values().cloned().collect::<Vec<_>>(),
    );
    if want.0 != got.0 || want.1 != got.1 {
        return Err(format!(
            "{name}: name/version {:?} became {:?}",
            (want.0, want.1),
            (got.0, got.1)
        ));
    }
    for (what, a, b) in [
        ("links", format!("{:?}", want.2), format!("{:?}", got.2)),
        ("joints", format!("{:?}", want.3), format!("{:?}", got.3)),
        ("materials", format!("{:?}", want.4), format!("{:?}", got.4)),
    ] {
        if a != b {
            let at = a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count();
            let from = at.saturating_sub(80);
            return Err(format!(
                "{name}: {what} differ at byte {at}:\n  kept: …{}\n  back: …{}",
                a.get(from..(at + 120).min(a.len())).unwrap_or(""),
                b.get(from..(at + 120).min(b.len())).unwrap_or(""),
            ));
        }
    }
    // And the conversion is a fixed point from there on.
    let again = to_urdf_rs(&back).map_err(|e| format!("{name}: second to urdf-rs: {e}"))?;
    let (a, b) = (format!("{theirs:?}"), format!("{again:?}"));
    if a != b {
        let at = a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count();
        let from = at.saturating_sub(150);
        return Err(format!(
            "{name}: urdf-rs → capstan → urdf-rs changed the robot at {at}:\n  {}\n  {}",
            a.get(from..(at + 60).min(a.len())).unwrap_or(""),
            b.get(from..(at + 60).min(b.len())).unwrap_or(""),
        ));
    }
    // Geometry kinds and links/joints are all there.
    if theirs.links.len() != robot.links.len() || theirs.joints.len() != robot.joints.len() {
        return Err(format!("{name}: link or joint count changed"));
    }
    Ok(theirs)
}

/// What urdf-rs's own reader makes of the file, with the one field capstan
/// does not model (URDF 1.2's acceleration, deceleration, jerk) and the
/// one representation choice (an explicit `scale="1 1 1"` is `None`) made
/// equal. `None` when urdf-rs refuses the file.
fn urdf_rs_reading(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut r = urdf_rs::read_from_string(&text).ok()?;
    for j in &mut r.joints {
        j.limit.acceleration = f64::INFINITY;
        j.limit.deceleration = f64::INFINITY;
        j.limit.jerk = f64::INFINITY;
    }
    for l in &mut r.links {
        let geoms = l
            .visual
            .iter_mut()
            .map(|v| &mut v.geometry)
            .chain(l.collision.iter_mut().map(|c| &mut c.geometry));
        for g in geoms {
            if let urdf_rs::Geometry::Mesh { scale, .. } = g {
                if scale.is_some_and(|s| s.0 == [1.0; 3]) {
                    *scale = None;
                }
            }
        }
    }
    Some(format!("{r:?}"))
}

struct Outcome {
    converted: usize,
    against_urdf_rs: usize,
    problems: Vec<String>,
}

fn check_files(files: &[Input]) -> Outcome {
    let mut out = Outcome {
        converted: 0,
        against_urdf_rs: 0,
        problems: Vec::new(),
    };
    for (name, path, args) in files {
        let mut session = Session::default();
        session.expand.args = args.clone();
        let loaded = session.load_file(path);
        let Some(robot) = loaded.robot.as_ref() else {
            out.problems.push(format!("{name}: not read"));
            continue;
        };
        let diags = session.lint(&loaded);
        let codes: Vec<&str> = diags.iter().map(|d| d.code.as_str()).collect();
        match round_trip(name, robot, &codes) {
            Err(e) => out.problems.push(e),
            Ok(theirs) => {
                out.converted += 1;
                let xacro = loaded.xacro.is_some();
                if let Some(reading) = urdf_rs_reading(path).filter(|_| !xacro) {
                    out.against_urdf_rs += 1;
                    if reading != format!("{theirs:?}") {
                        let ours = format!("{theirs:?}");
                        let at = ours
                            .bytes()
                            .zip(reading.bytes())
                            .take_while(|(a, b)| a == b)
                            .count();
                        let from = at.saturating_sub(100);
                        out.problems.push(format!(
                            "{name}: differs from urdf-rs's reading at byte {at}:\n  capstan: …{}\n  urdf-rs: …{}",
                            ours.get(from..(at + 100).min(ours.len())).unwrap_or(""),
                            reading.get(from..(at + 100).min(reading.len())).unwrap_or(""),
                        ));
                    }
                }
            }
        }
    }
    out
}

#[test]
fn example_robot_data_round_trips_through_urdf_rs() {
    let Some(py) = require_peer("python with example-robot-data", python()) else {
        return;
    };
    let out = Command::new(&py)
        .arg(peer_script("erd_urdfs.py"))
        .output()
        .expect("run erd_urdfs.py");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let files: Vec<Input> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            (
                l.rsplit('/').next().unwrap_or(l).to_string(),
                PathBuf::from(l),
                Vec::new(),
            )
        })
        .collect();
    assert_eq!(files.len(), 69, "example-robot-data ships 69 URDFs");
    let o = check_files(&files);
    assert!(o.problems.is_empty(), "{}", o.problems.join("\n"));
    assert_eq!(o.converted, 69);
    eprintln!(
        "{} of 69 also compared with urdf-rs's own reading",
        o.against_urdf_rs
    );
    assert!(
        o.against_urdf_rs >= 60,
        "urdf-rs read only {} files",
        o.against_urdf_rs
    );
}

#[test]
fn corpus_round_trips_through_urdf_rs() {
    let corpus = repo_dir().join("tests").join("corpus");
    let mut specs: Vec<PathBuf> = std::fs::read_dir(corpus.join("robots"))
        .expect("tests/corpus/robots")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    specs.sort();
    let files: Vec<Input> = specs
        .iter()
        .map(|p| {
            let spec: toml::Value = toml::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
            let file = spec["file"].as_str().unwrap();
            let args = spec
                .get("args")
                .and_then(|a| a.as_array())
                .into_iter()
                .flatten()
                .filter_map(|a| a.as_str()?.split_once(":="))
                .map(|(n, v)| (n.to_string(), v.to_string()))
                .collect();
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, corpus.join(file), args)
        })
        .collect();
    assert!(files.len() >= 40, "{} corpus robots", files.len());
    let o = check_files(&files);
    assert!(o.problems.is_empty(), "{}", o.problems.join("\n"));
    assert_eq!(o.converted, files.len());
    eprintln!(
        "{} of {} also compared with urdf-rs's own reading",
        o.against_urdf_rs,
        files.len()
    );
    assert!(o.against_urdf_rs > 0);
}

fn two_link_robot() -> urdf_rs::Robot {
    let text = r#"<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
        <limit lower="-1" upper="1" effort="2" velocity="3"/></joint></robot>"#;
    urdf_rs::read_from_string(text).expect("urdf-rs reads it")
}

/// Every non-finite number, an unsupported joint type, dangling names and
/// duplicates are typed problems (all of them, in order), never a panic.
#[test]
fn hostile_urdf_rs_values_are_typed_errors() {
    let ok = two_link_robot();
    assert!(from_urdf_rs(&ok).unwrap().defects.is_empty());
    let cases: Vec<Case> = vec![
        (
            "NaN origin",
            Box::new(|r| r.joints[0].origin.rpy.0[1] = f64::NAN),
            Problem::NotFinite {
                item: "joint `j`".into(),
                field: "origin rpy".into(),
                value: f64::NAN,
            },
        ),
        (
            "infinite axis",
            Box::new(|r| r.joints[0].axis.xyz.0[0] = f64::INFINITY),
            Problem::NotFinite {
                item: "joint `j`".into(),
                field: "axis xyz".into(),
                value: f64::INFINITY,
            },
        ),
        (
            "NaN limit",
            Box::new(|r| r.joints[0].limit.effort = f64::NAN),
            Problem::NotFinite {
                item: "joint `j`".into(),
                field: "limit effort".into(),
                value: f64::NAN,
            },
        ),
        (
            "infinite mass",
            Box::new(|r| r.links[1].inertial.mass.value = f64::INFINITY),
            Problem::NotFinite {
                item: "link `b`".into(),
                field: "mass".into(),
                value: f64::INFINITY,
            },
        ),
        (
            "NaN sphere",
            Box::new(|r| {
                r.links[0].collision.push(urdf_rs::Collision {
                    name: None,
                    origin: Default::default(),
                    geometry: urdf_rs::Geometry::Sphere { radius: f64::NAN },
                })
            }),
            Problem::NotFinite {
                item: "link `a`".into(),
                field: "sphere radius".into(),
                value: f64::NAN,
            },
        ),
        (
            "NaN colour",
            Box::new(|r| {
                r.materials.push(urdf_rs::Material {
                    name: "m".into(),
                    color: Some(urdf_rs::Color {
                        rgba: urdf_rs::Vec4([f64::NAN, 0.0, 0.0, 1.0]),
                    }),
                    texture: None,
                })
            }),
            Problem::NotFinite {
                item: "material `m`".into(),
                field: "color rgba".into(),
                value: f64::NAN,
            },
        ),
        (
            "spherical",
            Box::new(|r| r.joints[0].joint_type = urdf_rs::JointType::Spherical),
            Problem::UnsupportedJointType {
                joint: "j".into(),
                kind: "spherical".into(),
            },
        ),
    ];
    for (what, edit, want) in &cases {
        let mut r = ok.clone();
        edit(&mut r);
        let err = from_urdf_rs(&r).expect_err(what);
        assert_eq!(err.problems.len(), 1, "{what}: {err}");
        // NaN != NaN: compare the rendered problem.
        assert_eq!(
            format!("{:?}", err.problems[0]),
            format!("{want:?}"),
            "{what}"
        );
        assert!(!err.to_string().is_empty());
    }
    // All at once: every problem is reported, not the first.
    let mut r = ok.clone();
    for (_, edit, _) in &cases {
        edit(&mut r);
    }
    let err = from_urdf_rs(&r).expect_err("all");
    assert_eq!(err.problems.len(), cases.len(), "{err}");
    // Dangling names and duplicates convert, kept as the URDF reader keeps
    // them, and are listed as defects.
    let defects: Vec<Case> = vec![
        (
            "dangling parent",
            Box::new(|r| r.joints[0].parent.link = "nowhere".into()),
            Problem::UnknownLink {
                joint: "j".into(),
                role: "parent",
                link: "nowhere".into(),
            },
        ),
        (
            "dangling child",
            Box::new(|r| r.joints[0].child.link = String::new()),
            Problem::UnknownLink {
                joint: "j".into(),
                role: "child",
                link: String::new(),
            },
        ),
        (
            "dangling mimic",
            Box::new(|r| {
                r.joints[0].mimic = Some(urdf_rs::Mimic {
                    joint: "ghost".into(),
                    multiplier: None,
                    offset: None,
                })
            }),
            Problem::UnknownMimicJoint {
                joint: "j".into(),
                target: "ghost".into(),
            },
        ),
        (
            "duplicate link",
            Box::new(|r| {
                let a = r.links[0].clone();
                r.links.push(a)
            }),
            Problem::DuplicateName {
                what: "link",
                name: "a".into(),
            },
        ),
    ];
    for (what, edit, want) in &defects {
        let mut r = ok.clone();
        edit(&mut r);
        let c = from_urdf_rs(&r).expect(what);
        assert_eq!(c.defects, std::slice::from_ref(want), "{what}");
    }
    let mut r = ok.clone();
    r.joints[0].parent.link = "nowhere".into();
    let c = from_urdf_rs(&r).unwrap();
    let j = c.robot.joints.values().next().unwrap();
    assert_eq!((j.parent, j.child.is_some()), (None, true));
    assert_eq!(j.parent_name.as_ref().unwrap().value, "nowhere");
    // ±∞ limits are urdf-rs's URDF 1.2 "no limit": omitted, not refused.
    let mut r = ok.clone();
    r.joints[0].limit.lower = f64::NEG_INFINITY;
    r.joints[0].limit.upper = f64::INFINITY;
    let back = from_urdf_rs(&r)
        .expect("infinite bounds are omitted bounds")
        .robot;
    let l = back.joints.values().next().unwrap().limit.clone().unwrap();
    assert!(l.lower.is_none() && l.upper.is_none() && l.effort.is_some());
}

/// The IR's holes that urdf-rs cannot leave empty are refused by name.
#[test]
fn holes_in_the_ir_are_refused_by_to_urdf_rs() {
    let text = r#"<robot name="r"><link name="a"><inertial><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
      <visual><origin xyz="0 0 0"/></visual></link><link name="b"/>
      <joint name="j"><parent link="a"/><child link="b"/></joint></robot>"#;
    let mut session = Session::default();
    let loaded = session.load_text("holes.urdf".into(), None, text.into(), false);
    assert!(
        loaded.diags.iter().any(|d| d.is_error()),
        "the reader reports the holes"
    );
    let err = to_urdf_rs(loaded.robot.as_ref().unwrap()).expect_err("holes");
    let fields: Vec<&str> = err
        .problems
        .iter()
        .map(|p| match p {
            Problem::Missing { field, .. } => *field,
            other => panic!("unexpected {other:?}"),
        })
        .collect();
    assert_eq!(fields, ["mass value", "geometry", "type"], "{err}");
}
