//! The IR: a robot as arenas of links, joints and materials, with
//! transmissions, ros2_control blocks and every other element kept.
//!
//! Every item carries the [`Span`] it was read from. Names are resolved
//! to [`Handle`]s once, by the reader.

mod arena;
mod inertia;
pub use inertia::MIN_MASS;
#[cfg(feature = "urdf-rs")]
pub mod interop;
mod link;
mod name;
mod tendon;
mod transmission;

pub use arena::{Arena, ByName, Handle, NameIndex, Named};
pub use link::*;
pub use name::Name;
pub use tendon::*;
pub use transmission::*;

use crate::source::{FileId, Span};
use crate::xml::NodeId;

/// A value with the span it was read from.
#[derive(Clone, Debug, PartialEq)]
pub struct Spanned<T> {
    pub value: T,
    pub span: Span,
}

impl<T> Spanned<T> {
    pub fn new(value: T, span: Span) -> Spanned<T> {
        Spanned { value, span }
    }
}

impl Spanned<String> {
    /// The same text as a [`Name`].
    pub fn into_name(self) -> Spanned<Name> {
        Spanned::new(Name::from(self.value), self.span)
    }
}

/// A number read from an attribute (`None` when it was missing or bad;
/// the reader reported that).
pub type Num = Option<Spanned<f64>>;

/// `<origin xyz rpy>`; identity when absent.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pose {
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
    pub span: Option<Span>,
}

/// A whole URDF robot.
#[derive(Debug, Clone, Default)]
pub struct Robot {
    pub file: FileId,
    /// The `<robot>` element's start tag.
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub version: Option<Spanned<String>>,
    pub links: Arena<Link>,
    pub joints: Arena<Joint>,
    /// Global `<material>` definitions.
    pub materials: Arena<Material>,
    pub transmissions: Vec<Transmission>,
    pub ros2_control: Vec<Ros2Control>,
    /// Top-level elements the URDF reader does not model (`<gazebo>`,
    /// other namespaces, the tendon extension before its reader runs).
    pub other: Vec<NodeId>,
    /// Names resolved once; the first definition of a name wins. Each
    /// index looks names up in its own arena: [`Robot::link`],
    /// [`Robot::joint`], [`Robot::material`].
    pub link_names: NameIndex<Link>,
    pub joint_names: NameIndex<Joint>,
    pub material_names: NameIndex<Material>,
}

impl Robot {
    pub fn link(&self, name: &str) -> Option<Handle<Link>> {
        self.link_names.get(&self.links, name)
    }
    pub fn joint(&self, name: &str) -> Option<Handle<Joint>> {
        self.joint_names.get(&self.joints, name)
    }
    pub fn material(&self, name: &str) -> Option<Handle<Material>> {
        self.material_names.get(&self.materials, name)
    }
    pub fn link_name(&self, h: Handle<Link>) -> &str {
        self.links.get(h).map_or("?", |l| l.name.value.as_str())
    }
    pub fn joint_name(&self, h: Handle<Joint>) -> &str {
        self.joints.get(h).map_or("?", |j| j.name.value.as_str())
    }
}

/// The six URDF joint types (`<joint type=…>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis by `q` radians, limited.
    Revolute,
    /// Rotation about the axis by `q` radians, unlimited.
    Continuous,
    /// Translation along the axis by `q` metres.
    Prismatic,
    /// No motion; the axis is ignored.
    Fixed,
    /// Free motion, 7 values `x y z qw qx qy qz`; the axis is ignored.
    Floating,
    /// Motion in the plane normal to the axis, 3 values `tx ty rz`.
    Planar,
}

impl JointKind {
    pub fn parse(s: &str) -> Option<JointKind> {
        Some(match s {
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            "prismatic" => JointKind::Prismatic,
            "fixed" => JointKind::Fixed,
            "floating" => JointKind::Floating,
            "planar" => JointKind::Planar,
            _ => return None,
        })
    }
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
            JointKind::Floating => "floating",
            JointKind::Planar => "planar",
        }
    }
    /// Joints with one coordinate (the ones mimic and transmissions take).
    pub fn is_scalar(self) -> bool {
        matches!(
            self,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        )
    }
    /// Whether the single degree of freedom is a rotation.
    pub fn is_rotational(self) -> bool {
        matches!(self, JointKind::Revolute | JointKind::Continuous)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: Spanned<Name>,
    /// The `<joint>` start tag.
    pub span: Span,
    pub node: NodeId,
    /// `None` when the type was missing or unknown (reported).
    pub kind: Option<JointKind>,
    pub kind_span: Option<Span>,
    pub origin: Pose,
    /// `<axis xyz>`, default (1, 0, 0); the span is the `xyz` attribute's.
    pub axis: [f64; 3],
    pub axis_span: Option<Span>,
    pub parent: Option<Handle<Link>>,
    pub parent_name: Option<Spanned<Name>>,
    pub child: Option<Handle<Link>>,
    pub child_name: Option<Spanned<Name>>,
    pub limit: Option<Limit>,
    /// The rarely present parts are boxed: a joint without them is 8
    /// bytes a part, not the 80–144 of each record (the 20,000-joint
    /// chain's arena was 888 bytes a joint).
    pub dynamics: Option<Box<Dynamics>>,
    pub mimic: Option<Box<Mimic>>,
    pub safety: Option<Box<SafetyController>>,
    pub calibration: Option<Box<Calibration>>,
}

impl Named for Joint {
    fn name(&self) -> &str {
        &self.name.value
    }
    fn name_bytes(&self) -> &[u8] {
        self.name.value.as_bytes()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Limit {
    pub span: Span,
    pub lower: Num,
    pub upper: Num,
    pub effort: Num,
    pub velocity: Num,
    /// Whether `effort` and `velocity` were written at all (a malformed
    /// value is `None` but written), so lint's U010 does not walk the XML.
    pub effort_written: bool,
    pub velocity_written: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Dynamics {
    pub span: Span,
    pub damping: Num,
    pub friction: Num,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    pub span: Span,
    pub joint_name: Option<Spanned<String>>,
    pub joint: Option<Handle<Joint>>,
    pub multiplier: Num,
    pub offset: Num,
}

impl Mimic {
    pub fn multiplier(&self) -> f64 {
        self.multiplier.as_ref().map_or(1.0, |m| m.value)
    }
    pub fn offset(&self) -> f64 {
        self.offset.as_ref().map_or(0.0, |m| m.value)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct SafetyController {
    pub span: Span,
    pub soft_lower_limit: Num,
    pub soft_upper_limit: Num,
    pub k_position: Num,
    pub k_velocity: Num,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Calibration {
    pub span: Span,
    pub rising: Num,
    pub falling: Num,
    pub reference_position: Num,
}

/// The records a 20,000-link chain holds 20,000 of each: they do not grow
/// back silently (lint's peak had 448-byte joints, 304-byte links,
/// 264-byte visuals and 160-byte collisions before the spans' niche and
/// the boxed rare parts).
#[cfg(test)]
mod sizes {
    use super::*;
    use std::mem::size_of;

    #[test]
    fn the_per_link_records_stay_small() {
        assert_eq!(size_of::<Option<Span>>(), 12);
        assert_eq!(size_of::<Num>(), 24);
        assert!(size_of::<Name>() <= 24);
        assert!(size_of::<Pose>() <= 64);
        assert!(size_of::<Limit>() <= 112);
        assert!(size_of::<Joint>() <= 408);
        assert!(size_of::<Link>() <= 264);
        assert!(size_of::<Inertial>() <= 176);
        assert!(size_of::<Visual>() <= 216);
        assert!(size_of::<Collision>() <= 144);
        assert!(size_of::<Geometry>() <= 48);
        assert!(size_of::<MaterialRef>() <= 72);
    }
}
