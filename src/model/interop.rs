//! The IR to and from [`urdf_rs::Robot`] (cargo feature `urdf-rs`, on by
//! default), for the Rust robotics code built on urdf-rs (k, urdf-viz,
//! openrr).
//!
//! [`to_urdf_rs`] hands a robot capstan read (xacro expanded, linted,
//! analysed) to those crates; [`from_urdf_rs`] brings theirs into the IR
//! so the lint rules and the analysis can run on it. Every field urdf-rs
//! models is converted: the robot's name and version, links with their
//! inertial, visuals and collisions (box, cylinder, capsule, sphere and
//! mesh with its scale) and visual materials, global materials (colour,
//! texture), joints with type, origin, parent, child, axis, limit,
//! dynamics, mimic, safety controller and calibration.
//!
//! # What urdf-rs does not keep
//!
//! `from_urdf_rs(&to_urdf_rs(r)?)` equals `r` except for what urdf-rs has
//! no place for (the round-trip tests over example-robot-data and the
//! real-robot corpus check exactly this list):
//!
//! - **the tendon extension** and every other top-level element capstan
//!   keeps as an opaque node (`Robot::other`: `<gazebo>`, other
//!   namespaces), ROS 1 `<transmission>`s and `<ros2_control>` blocks;
//! - **provenance**: spans and XML node ids (a robot from urdf-rs came from
//!   no file: its spans are empty and its nodes name no document node, so
//!   diagnostics on it carry no position);
//! - **absence where urdf-rs stores a default**: a link without
//!   `<inertial>` becomes urdf-rs's zero inertial, which comes back as no
//!   inertial (so does an inertial written as all zeros); a joint without
//!   `<limit>` becomes urdf-rs's zero limit, which comes back as a limit on
//!   revolute and prismatic joints (URDF requires it there) and as none on
//!   the others; omitted limit, dynamics and safety-controller numbers
//!   become urdf-rs's defaults (0, or for a URDF 1.2 limit ±∞, which comes
//!   back as omitted); a mesh scale of 1 1 1 is urdf-rs's `None`; an
//!   unnamed visual material is urdf-rs's empty name;
//! - **`<calibration reference_position>`**, which urdf-rs does not model;
//!   and in the other direction URDF 1.2's `acceleration`, `deceleration`
//!   and `jerk`, which capstan's IR does not model (urdf-rs's "no limit",
//!   ∞, is written for them).
//!
//! Neither direction panics. A value the IR cannot hold (a non-finite
//! number, urdf-rs's `spherical` joint) and a hole the reader left in the
//! IR that urdf-rs must fill (a joint without a type or a parent, a visual
//! without geometry, a mass without a value) are [`Problem`]s, all of them
//! returned together in an [`InteropError`]. A defect the IR represents as
//! the URDF reader does — a joint naming a link or a mimic naming a joint
//! that does not exist (the handle is `None`, the name kept), a name used
//! twice (the first definition is in the name maps) — converts, and is
//! listed in [`Converted::defects`] (the lint rules report it too: U009,
//! U020, U004–U006).
//!
//! ```
//! use capstan::model::interop::{from_urdf_rs, to_urdf_rs};
//!
//! let text = r#"<robot name="arm">
//!   <link name="base"/>
//!   <link name="upper"><inertial><mass value="1.5"/>
//!     <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/></inertial></link>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
//!     <limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>
//!   </joint>
//! </robot>"#;
//! let mut session = capstan::driver::session::Session::default();
//! let loaded = session.load_text("arm.urdf".into(), None, text.into(), false);
//! assert!(loaded.diags.is_empty());
//! let robot = loaded.robot.expect("a robot");
//!
//! // capstan → urdf-rs: what k or urdf-viz take.
//! let theirs = to_urdf_rs(&robot).expect("a complete robot");
//! assert_eq!(theirs.joints[0].limit.upper, 1.5);
//! assert_eq!(theirs.links[1].inertial.mass.value, 1.5);
//!
//! // urdf-rs → capstan, and the name maps are rebuilt.
//! let back = from_urdf_rs(&theirs).expect("finite values").robot;
//! let shoulder = back.joint("shoulder").expect("the joint");
//! assert_eq!(back.joints[shoulder].axis, [0.0, 0.0, 1.0]);
//! assert_eq!(back.link_name(back.joints[shoulder].child.expect("resolved")), "upper");
//!
//! // A value the IR cannot hold is an error, never a panic.
//! let mut bad = theirs.clone();
//! bad.joints[0].origin.xyz.0[2] = f64::NAN;
//! bad.joints[0].axis.xyz.0[0] = f64::INFINITY;
//! let err = from_urdf_rs(&bad).unwrap_err();
//! assert_eq!(err.problems.len(), 2, "{err}");
//!
//! // A dangling name converts as the URDF reader keeps it, and is listed.
//! let mut dangling = theirs.clone();
//! dangling.joints[0].parent.link = "nowhere".into();
//! let converted = from_urdf_rs(&dangling).expect("finite values");
//! assert_eq!(converted.defects.len(), 1);
//! assert_eq!(converted.robot.joints[shoulder].parent, None);
//! ```

use super::{
    Arena, Calibration, Collision, Dynamics, Geometry, Handle, Inertia, Inertial, Joint, JointKind,
    Limit, Link, Material, MaterialRef, MeshFile, Mimic, Name, NameIndex, Named, Num, Pose, Robot,
    SafetyController, Shape, Spanned, Visual,
};
use crate::source::Span;
use crate::xml::NodeId;
use std::collections::BTreeSet;
use std::fmt;

/// The node id of items that came from no document (from urdf-rs).
pub const NO_NODE: NodeId = NodeId(u32::MAX);

/// Why a conversion was refused: every problem found, in document order.
#[derive(Clone, Debug, PartialEq)]
pub struct InteropError {
    /// Never empty.
    pub problems: Vec<Problem>,
}

/// What [`from_urdf_rs`] made: the robot, and the defects it carries as
/// the URDF reader would (dangling names, duplicates), each also a lint
/// finding on the robot.
#[derive(Clone, Debug)]
pub struct Converted {
    /// The IR, spans empty, nodes [`NO_NODE`].
    pub robot: Robot,
    /// `UnknownLink`, `UnknownMimicJoint` and `DuplicateName` problems.
    pub defects: Vec<Problem>,
}

/// One value a conversion cannot carry over, or (in
/// [`Converted::defects`]) one defect it carried over.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// A NaN or infinite number where the IR needs a finite one (`item`
    /// names the link, joint or material; `field` the value).
    NotFinite {
        item: String,
        field: String,
        value: f64,
    },
    /// urdf-rs's `spherical` joint, which URDF and capstan do not have.
    UnsupportedJointType { joint: String, kind: String },
    /// A joint's `parent` or `child` names no link.
    UnknownLink {
        joint: String,
        role: &'static str,
        link: String,
    },
    /// A `<mimic>` names no joint.
    UnknownMimicJoint { joint: String, target: String },
    /// Two links, joints or materials with one name.
    DuplicateName { what: &'static str, name: String },
    /// A hole in the IR (the reader reported it) that urdf-rs has no way to
    /// leave empty: a joint's type, parent or child, a visual's or
    /// collision's geometry, a mass, an inertia, a limit's velocity
    /// (before URDF 1.2), a safety controller's `k_velocity`, a mimic's
    /// joint.
    Missing { item: String, field: &'static str },
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::NotFinite { item, field, value } => {
                write!(f, "{item}: {field} is {value}, not a finite number")
            }
            Problem::UnsupportedJointType { joint, kind } => {
                write!(f, "joint `{joint}`: type `{kind}` is not a URDF joint type")
            }
            Problem::UnknownLink { joint, role, link } => {
                write!(f, "joint `{joint}`: {role} link `{link}` does not exist")
            }
            Problem::UnknownMimicJoint { joint, target } => {
                write!(
                    f,
                    "joint `{joint}`: mimics `{target}`, which does not exist"
                )
            }
            Problem::DuplicateName { what, name } => write!(f, "{what} `{name}` is defined twice"),
            Problem::Missing { item, field } => write!(f, "{item}: no {field}"),
        }
    }
}

impl fmt::Display for InteropError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                f.write_str("; ")?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for InteropError {}

fn finish<T>(value: T, problems: Vec<Problem>) -> Result<T, InteropError> {
    if problems.is_empty() {
        Ok(value)
    } else {
        Err(InteropError { problems })
    }
}

// ---------------------------------------------------------------- to urdf-rs

/// The IR as a [`urdf_rs::Robot`], in document order. Refused (with every
/// hole listed) when the reader left a value urdf-rs needs empty; what
/// urdf-rs cannot hold at all is left out (the module docs list it).
pub fn to_urdf_rs(robot: &Robot) -> Result<urdf_rs::Robot, InteropError> {
    let mut cx = ToCx {
        problems: Vec::new(),
        v1_2: version_at_least_1_2(robot.version.as_ref().map(|v| v.value.as_str())),
    };
    let links = robot.links.values().map(|l| cx.link(l)).collect();
    let joints = robot.joints.values().map(|j| cx.joint(j)).collect();
    let materials = robot
        .materials
        .values()
        .map(|m| urdf_rs::Material {
            name: m.name.value.clone(),
            color: m.color.map(color),
            texture: m.texture.as_ref().map(texture),
        })
        .collect();
    let out = urdf_rs::Robot {
        name: robot
            .name
            .as_ref()
            .map(|n| n.value.clone())
            .unwrap_or_default(),
        version: robot.version.as_ref().map(|v| v.value.clone()),
        links,
        joints,
        materials,
    };
    finish(out, cx.problems)
}

/// Whether a `<robot version>` is 1.2 or later (as urdf-rs reads it: a
/// missing or malformed version is 1.0), where omitted limits are ±∞.
fn version_at_least_1_2(version: Option<&str>) -> bool {
    let parsed = version.and_then(|v| {
        let (major, minor) = v.trim().split_once('.')?;
        Some((major.parse::<u32>().ok()?, minor.parse::<u32>().ok()?))
    });
    parsed.is_some_and(|v| v >= (1, 2))
}

struct ToCx {
    problems: Vec<Problem>,
    v1_2: bool,
}

fn color(c: [f64; 4]) -> urdf_rs::Color {
    urdf_rs::Color {
        rgba: urdf_rs::Vec4(c),
    }
}

fn texture(t: &Spanned<String>) -> urdf_rs::Texture {
    urdf_rs::Texture {
        filename: t.value.clone(),
    }
}

fn pose(p: &Pose) -> urdf_rs::Pose {
    urdf_rs::Pose {
        xyz: urdf_rs::Vec3(p.xyz),
        rpy: urdf_rs::Vec3(p.rpy),
    }
}

fn value(n: &Num) -> Option<f64> {
    n.as_ref().map(|n| n.value)
}

impl ToCx {
    fn missing(&mut self, item: impl FnOnce() -> String, field: &'static str) {
        self.problems.push(Problem::Missing {
            item: item(),
            field,
        });
    }

    fn link(&mut self, l: &Link) -> urdf_rs::Link {
        let name = l.name.value.as_str();
        let inertial = match &l.inertial {
            None => urdf_rs::Inertial::default(),
            Some(i) => self.inertial(name, i),
        };
        let mut geometry = |g: &Option<Geometry>, what: &'static str| match g {
            Some(g) => shape(&g.shape),
            None => {
                self.missing(|| format!("link `{name}`: a {what}"), "geometry");
                urdf_rs::Geometry::default()
            }
        };
        let visual = l
            .visuals
            .iter()
            .map(|v| urdf_rs::Visual {
                name: v.name.as_deref().map(str::to_string),
                origin: pose(&v.origin),
                geometry: geometry(&v.geometry, "visual"),
                material: v.material.as_ref().map(|m| urdf_rs::Material {
                    name: m
                        .name
                        .as_ref()
                        .map(|n| n.value.to_string())
                        .unwrap_or_default(),
                    color: m.color().map(color),
                    texture: m.texture.as_deref().map(texture),
                }),
            })
            .collect();
        let collision = l
            .collisions
            .iter()
            .map(|c| urdf_rs::Collision {
                name: c.name.as_deref().map(str::to_string),
                origin: pose(&c.origin),
                geometry: geometry(&c.geometry, "collision"),
            })
            .collect();
        urdf_rs::Link {
            name: name.to_string(),
            inertial,
            visual,
            collision,
        }
    }

    fn inertial(&mut self, link: &str, i: &Inertial) -> urdf_rs::Inertial {
        let item = || format!("link `{link}`: the inertial");
        let mass = value(&i.mass).unwrap_or_else(|| {
            self.missing(item, "mass value");
            0.0
        });
        let inertia = match &i.inertia {
            Some(t) => urdf_rs::Inertia {
                ixx: t.ixx,
                ixy: t.ixy,
                ixz: t.ixz,
                iyy: t.iyy,
                iyz: t.iyz,
                izz: t.izz,
            },
            None => {
                self.missing(item, "inertia");
                urdf_rs::Inertia::default()
            }
        };
        urdf_rs::Inertial {
            origin: pose(&i.origin),
            mass: urdf_rs::Mass { value: mass },
            inertia,
        }
    }

    fn joint(&mut self, j: &Joint) -> urdf_rs::Joint {
        let name = j.name.value.to_string();
        let item = || format!("joint `{}`", j.name.value);
        let joint_type = match j.kind {
            Some(k) => joint_type(k),
            None => {
                self.missing(item, "type");
                urdf_rs::JointType::Fixed
            }
        };
        let mut link = |n: &Option<Spanned<Name>>, field: &'static str| match n {
            Some(n) => urdf_rs::LinkName {
                link: n.value.to_string(),
            },
            None => {
                self.missing(item, field);
                urdf_rs::LinkName::default()
            }
        };
        let parent = link(&j.parent_name, "parent link");
        let child = link(&j.child_name, "child link");
        let limit = match &j.limit {
            Some(l) => self.limit(&name, l),
            None => urdf_rs::JointLimit::default(),
        };
        let mimic = j.mimic.as_ref().map(|m| urdf_rs::Mimic {
            joint: match &m.joint_name {
                Some(n) => n.value.clone(),
                None => {
                    self.missing(item, "mimic joint");
                    String::new()
                }
            },
            multiplier: value(&m.multiplier),
            offset: value(&m.offset),
        });
        let safety_controller = j.safety.as_ref().map(|s| urdf_rs::SafetyController {
            soft_lower_limit: value(&s.soft_lower_limit).unwrap_or(0.0),
            soft_upper_limit: value(&s.soft_upper_limit).unwrap_or(0.0),
            k_position: value(&s.k_position).unwrap_or(0.0),
            k_velocity: value(&s.k_velocity).unwrap_or_else(|| {
                self.missing(item, "safety controller k_velocity");
                0.0
            }),
        });
        urdf_rs::Joint {
            name,
            joint_type,
            origin: pose(&j.origin),
            parent,
            child,
            axis: urdf_rs::Axis {
                xyz: urdf_rs::Vec3(j.axis),
            },
            limit,
            calibration: j.calibration.as_ref().map(|c| urdf_rs::Calibration {
                rising: value(&c.rising),
                falling: value(&c.falling),
            }),
            dynamics: j.dynamics.as_ref().map(|d| urdf_rs::Dynamics {
                damping: value(&d.damping).unwrap_or(0.0),
                friction: value(&d.friction).unwrap_or(0.0),
            }),
            mimic,
            safety_controller,
        }
    }

    /// urdf-rs's defaults for what the `<limit>` omits: 0 before URDF 1.2
    /// (its velocity is required there), ±∞ from 1.2.
    fn limit(&mut self, joint: &str, l: &Limit) -> urdf_rs::JointLimit {
        let (low, high) = if self.v1_2 {
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            (0.0, 0.0)
        };
        let velocity = value(&l.velocity).unwrap_or_else(|| {
            if !self.v1_2 {
                self.missing(|| format!("joint `{joint}`: the limit"), "velocity");
            }
            high
        });
        urdf_rs::JointLimit {
            lower: value(&l.lower).unwrap_or(low),
            upper: value(&l.upper).unwrap_or(high),
            effort: value(&l.effort).unwrap_or(high),
            velocity,
            ..urdf_rs::JointLimit::default()
        }
    }
}

fn joint_type(k: JointKind) -> urdf_rs::JointType {
    match k {
        JointKind::Revolute => urdf_rs::JointType::Revolute,
        JointKind::Continuous => urdf_rs::JointType::Continuous,
        JointKind::Prismatic => urdf_rs::JointType::Prismatic,
        JointKind::Fixed => urdf_rs::JointType::Fixed,
        JointKind::Floating => urdf_rs::JointType::Floating,
        JointKind::Planar => urdf_rs::JointType::Planar,
    }
}

fn shape(s: &Shape) -> urdf_rs::Geometry {
    match s {
        Shape::Box { size } => urdf_rs::Geometry::Box {
            size: urdf_rs::Vec3(*size),
        },
        Shape::Cylinder { radius, length } => urdf_rs::Geometry::Cylinder {
            radius: *radius,
            length: *length,
        },
        Shape::Sphere { radius } => urdf_rs::Geometry::Sphere { radius: *radius },
        Shape::Capsule { radius, length } => urdf_rs::Geometry::Capsule {
            radius: *radius,
            length: *length,
        },
        Shape::Mesh(m) => urdf_rs::Geometry::Mesh {
            filename: m.filename.value.clone(),
            scale: (m.scale != [1.0; 3]).then_some(urdf_rs::Vec3(m.scale)),
        },
    }
}

// -------------------------------------------------------------- from urdf-rs

/// A [`urdf_rs::Robot`] as the IR: arenas in urdf-rs's order, names
/// resolved to handles. Refused, with every problem listed, when a value
/// does not fit the IR (module docs); never panics.
pub fn from_urdf_rs(robot: &urdf_rs::Robot) -> Result<Converted, InteropError> {
    let mut cx = FromCx {
        problems: Vec::new(),
        defects: Vec::new(),
    };
    let mut out = Robot {
        name: (!robot.name.is_empty()).then(|| spanned(robot.name.clone())),
        version: robot.version.clone().map(spanned),
        ..Robot::default()
    };
    for m in &robot.materials {
        let color = cx.color(|| format!("material `{}`", m.name), m.color.as_ref());
        out.materials.push(Material {
            span: Span::default(),
            name: spanned(m.name.clone()),
            color,
            texture: m.texture.as_ref().map(|t| spanned(t.filename.clone())),
        });
    }
    for l in &robot.links {
        let link = cx.link(l);
        out.links.push(link);
    }
    for j in &robot.joints {
        let joint = cx.joint(j);
        out.joints.push(joint);
    }
    out.link_names = cx.names(&out.links, "link");
    out.joint_names = cx.names(&out.joints, "joint");
    out.material_names = cx.names(&out.materials, "material");
    cx.resolve(&mut out);
    let converted = Converted {
        robot: out,
        defects: cx.defects,
    };
    finish(converted, cx.problems)
}

fn spanned<T>(value: T) -> Spanned<T> {
    Spanned::new(value, Span::default())
}

fn num(v: f64) -> Num {
    Some(spanned(v))
}

struct FromCx {
    problems: Vec<Problem>,
    defects: Vec<Problem>,
}

impl FromCx {
    /// `v`, with a problem when it is not finite.
    fn finite(&mut self, item: &dyn Fn() -> String, field: &str, v: f64) -> f64 {
        if !v.is_finite() {
            self.problems.push(Problem::NotFinite {
                item: item(),
                field: field.to_string(),
                value: v,
            });
        }
        v
    }

    fn all_finite<const N: usize>(
        &mut self,
        item: &dyn Fn() -> String,
        field: &str,
        v: [f64; N],
    ) -> [f64; N] {
        for x in v {
            if !x.is_finite() {
                self.finite(item, field, x);
                break;
            }
        }
        v
    }

    fn pose(&mut self, item: &dyn Fn() -> String, what: &str, p: &urdf_rs::Pose) -> Pose {
        Pose {
            xyz: self.all_finite(item, &format!("{what} xyz"), p.xyz.0),
            rpy: self.all_finite(item, &format!("{what} rpy"), p.rpy.0),
            span: None,
        }
    }

    fn color(&mut self, item: impl Fn() -> String, c: Option<&urdf_rs::Color>) -> Option<[f64; 4]> {
        c.map(|c| self.all_finite(&item, "color rgba", c.rgba.0))
    }

    fn link(&mut self, l: &urdf_rs::Link) -> Link {
        let item = || format!("link `{}`", l.name);
        let visuals = l
            .visual
            .iter()
            .map(|v| Visual {
                span: Span::default(),
                node: NO_NODE,
                name: v.name.as_deref().map(Box::from),
                origin: self.pose(&item, "visual origin", &v.origin),
                geometry: Some(self.geometry(&item, &v.geometry)),
                material: v.material.as_ref().map(|m| MaterialRef {
                    span: Span::default(),
                    name: (!m.name.is_empty()).then(|| spanned(Name::from(m.name.as_str()))),
                    color: self.color(item, m.color.as_ref()).map(Box::new),
                    texture: m
                        .texture
                        .as_ref()
                        .map(|t| Box::new(spanned(t.filename.clone()))),
                }),
            })
            .collect();
        let collisions = l
            .collision
            .iter()
            .map(|c| Collision {
                span: Span::default(),
                name: c.name.as_deref().map(Box::from),
                origin: self.pose(&item, "collision origin", &c.origin),
                geometry: Some(self.geometry(&item, &c.geometry)),
            })
            .collect();
        Link {
            name: spanned(Name::from(l.name.as_str())),
            span: Span::default(),
            node: NO_NODE,
            inertial: self.inertial(&item, &l.inertial),
            visuals,
            collisions,
        }
    }

    /// urdf-rs's default inertial (all zeros) is what it gives for a link
    /// without one, so it comes back as none.
    fn inertial(&mut self, item: &dyn Fn() -> String, i: &urdf_rs::Inertial) -> Option<Inertial> {
        let t = &i.inertia;
        let tensor = [t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz];
        // urdf-rs's default is +0.0 everywhere; a -0.0 was written.
        let zero = [i.mass.value]
            .iter()
            .chain(&tensor)
            .chain(&i.origin.xyz.0)
            .chain(&i.origin.rpy.0)
            .all(|x| x.to_bits() == 0);
        if zero {
            return None;
        }
        let [ixx, ixy, ixz, iyy, iyz, izz] = self.all_finite(item, "inertia", tensor);
        Some(Inertial {
            span: Span::default(),
            origin: self.pose(item, "inertial origin", &i.origin),
            mass: num(self.finite(item, "mass", i.mass.value)),
            mass_span: None,
            inertia: Some(Inertia {
                span: Span::default(),
                ixx,
                ixy,
                ixz,
                iyy,
                iyz,
                izz,
            }),
        })
    }

    fn geometry(&mut self, item: &dyn Fn() -> String, g: &urdf_rs::Geometry) -> Geometry {
        let shape = match g {
            urdf_rs::Geometry::Box { size } => Shape::Box {
                size: self.all_finite(item, "box size", size.0),
            },
            urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
                radius: self.finite(item, "cylinder radius", *radius),
                length: self.finite(item, "cylinder length", *length),
            },
            urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
                radius: self.finite(item, "capsule radius", *radius),
                length: self.finite(item, "capsule length", *length),
            },
            urdf_rs::Geometry::Sphere { radius } => Shape::Sphere {
                radius: self.finite(item, "sphere radius", *radius),
            },
            urdf_rs::Geometry::Mesh { filename, scale } => Shape::Mesh(Box::new(MeshFile {
                filename: spanned(filename.clone()),
                scale: match scale {
                    Some(s) => self.all_finite(item, "mesh scale", s.0),
                    None => [1.0; 3],
                },
            })),
        };
        Geometry {
            span: Span::default(),
            shape,
        }
    }

    fn joint(&mut self, j: &urdf_rs::Joint) -> Joint {
        let item = || format!("joint `{}`", j.name);
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute => Some(JointKind::Revolute),
            urdf_rs::JointType::Continuous => Some(JointKind::Continuous),
            urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
            urdf_rs::JointType::Fixed => Some(JointKind::Fixed),
            urdf_rs::JointType::Floating => Some(JointKind::Floating),
            urdf_rs::JointType::Planar => Some(JointKind::Planar),
            urdf_rs::JointType::Spherical => {
                self.problems.push(Problem::UnsupportedJointType {
                    joint: j.name.clone(),
                    kind: "spherical".into(),
                });
                None
            }
        };
        let limit = self.limit(&item, kind, &j.limit);
        let mut opt =
            |field: &str, v: Option<f64>| v.and_then(|v| num(self.finite(&item, field, v)));
        let mimic = j.mimic.as_ref().map(|m| Mimic {
            span: Span::default(),
            joint_name: Some(spanned(m.joint.clone())),
            joint: None,
            multiplier: opt("mimic multiplier", m.multiplier),
            offset: opt("mimic offset", m.offset),
        });
        let calibration = j.calibration.as_ref().map(|c| Calibration {
            span: Span::default(),
            rising: opt("calibration rising", c.rising),
            falling: opt("calibration falling", c.falling),
            reference_position: None,
        });
        let dynamics = j.dynamics.as_ref().map(|d| Dynamics {
            span: Span::default(),
            damping: opt("dynamics damping", Some(d.damping)),
            friction: opt("dynamics friction", Some(d.friction)),
        });
        let safety = j.safety_controller.as_ref().map(|s| SafetyController {
            span: Span::default(),
            soft_lower_limit: opt("soft_lower_limit", Some(s.soft_lower_limit)),
            soft_upper_limit: opt("soft_upper_limit", Some(s.soft_upper_limit)),
            k_position: opt("k_position", Some(s.k_position)),
            k_velocity: opt("k_velocity", Some(s.k_velocity)),
        });
        Joint {
            name: spanned(Name::from(j.name.as_str())),
            span: Span::default(),
            node: NO_NODE,
            kind,
            kind_span: None,
            origin: self.pose(&item, "origin", &j.origin),
            axis: self.all_finite(&item, "axis xyz", j.axis.xyz.0),
            axis_span: None,
            parent: None,
            parent_name: Some(spanned(Name::from(j.parent.link.as_str()))),
            child: None,
            child_name: Some(spanned(Name::from(j.child.link.as_str()))),
            limit,
            dynamics: dynamics.map(Box::new),
            mimic: mimic.map(Box::new),
            safety: safety.map(Box::new),
            calibration: calibration.map(Box::new),
        }
    }

    /// urdf-rs always has a limit: on revolute and prismatic joints (where
    /// URDF requires one) it is kept; elsewhere its default (zeros) is no
    /// limit. ±∞ is urdf-rs's omitted bound (URDF 1.2); NaN is refused.
    fn limit(
        &mut self,
        item: &dyn Fn() -> String,
        kind: Option<JointKind>,
        l: &urdf_rs::JointLimit,
    ) -> Option<Limit> {
        let required = matches!(kind, Some(JointKind::Revolute | JointKind::Prismatic));
        let zero = [l.lower, l.upper, l.effort, l.velocity]
            .iter()
            .all(|x| x.to_bits() == 0);
        if !required && zero {
            return None;
        }
        let mut bound = |field: &str, v: f64| {
            if v.is_nan() {
                self.finite(item, field, v);
            }
            v.is_finite().then(|| spanned(v))
        };
        Some(Limit {
            span: Span::default(),
            lower: bound("limit lower", l.lower),
            upper: bound("limit upper", l.upper),
            effort: bound("limit effort", l.effort),
            velocity: bound("limit velocity", l.velocity),
            // urdf-rs always holds both numbers.
            effort_written: true,
            velocity_written: true,
        })
    }

    fn names<T: Named>(&mut self, arena: &Arena<T>, what: &'static str) -> NameIndex<T> {
        let mut seen = BTreeSet::new();
        let mut firsts = Vec::new();
        for (h, item) in arena.iter() {
            let n = item.name();
            if seen.insert(n) {
                firsts.push(h);
            } else {
                self.defects.push(Problem::DuplicateName {
                    what,
                    name: n.to_string(),
                });
            }
        }
        NameIndex::new(arena, firsts)
    }

    /// Parent, child and mimic names to handles; a name that resolves to
    /// nothing is a problem.
    fn resolve(&mut self, robot: &mut Robot) {
        // Mimic targets first: the index looks names up in the arena the
        // loop writes.
        let targets: Vec<Option<Handle<Joint>>> = robot
            .joints
            .values()
            .map(|j| {
                let n = j.mimic.as_ref()?.joint_name.as_ref()?;
                robot.joint(&n.value)
            })
            .collect();
        let Robot {
            links,
            link_names,
            joints,
            ..
        } = robot;
        for (j, target) in joints.values_mut().zip(targets) {
            for (role, name, slot) in [
                ("parent", &j.parent_name, &mut j.parent),
                ("child", &j.child_name, &mut j.child),
            ] {
                let Some(name) = name else { continue };
                *slot = link_names.get(links, &name.value);
                if slot.is_none() {
                    self.defects.push(Problem::UnknownLink {
                        joint: j.name.value.to_string(),
                        role,
                        link: name.value.to_string(),
                    });
                }
            }
            if let Some(m) = j.mimic.as_mut() {
                let target_name = m.joint_name.as_ref().map(|n| n.value.clone());
                m.joint = target;
                if let (Some(target), None) = (target_name, m.joint) {
                    self.defects.push(Problem::UnknownMimicJoint {
                        joint: j.name.value.to_string(),
                        target,
                    });
                }
            }
        }
    }
}
