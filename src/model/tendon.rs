//! The tendon-routing extension's IR (`urn:capstan:tendon:1`): pulleys,
//! tendons with their wraps and actuators, and direct joint drives.
//!
//! Every item keeps its spans; names are resolved once by
//! [`crate::extension::read`] into handles of the robot's arenas.

use super::{Arena, Handle, Joint, Link, Name, Num, Spanned};
use crate::source::Span;
use crate::xml::NodeId;

/// The namespace URI of the extension, version 1.
pub const TENDON_NS: &str = "urn:capstan:tendon:1";

/// Everything the extension elements of one robot say.
#[derive(Debug, Clone, Default)]
pub struct Extension {
    pub pulleys: Arena<Pulley>,
    pub tendons: Arena<Tendon>,
    pub drives: Arena<Drive>,
    /// Return springs (1.1), in document order.
    pub springs: Vec<Spring>,
    /// Tendons and drives in document order.
    pub elements: Vec<ExtElement>,
}

/// A tendon or a drive, in document order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtElement {
    Tendon(Handle<Tendon>),
    Drive(Handle<Drive>),
}

/// How a pulley is mounted.
#[derive(Debug, Clone, PartialEq)]
pub enum Mount {
    /// `joint="…"`: turns about this joint's axis.
    Joint {
        name: Spanned<Name>,
        joint: Option<Handle<Joint>>,
    },
    /// `link="…"`: the pulley is this URDF link; the arm joint is found by coaxiality.
    Link {
        name: Spanned<Name>,
        link: Option<Handle<Link>>,
    },
    /// Neither or both given (reported).
    Invalid,
}

/// `<capstan:pulley>`. The attributes most pulleys leave out are boxed: a
/// 1000-joint chain has 500,000 pulleys, 1,000 of them fixed, none with an
/// offset or width (224 bytes a pulley inline, 152 boxed).
#[derive(Debug, Clone, PartialEq)]
pub struct Pulley {
    pub name: Spanned<Name>,
    /// The start tag.
    pub span: Span,
    pub node: NodeId,
    pub mount: Mount,
    /// Pitch radius (metres); `None` when missing or not a number (reported).
    pub radius: Num,
    /// `fixed_to` link name and its handle.
    pub fixed_to: Option<Box<FixedTo>>,
    pub offset: Option<Box<Spanned<f64>>>,
    pub width: Option<Box<Spanned<f64>>>,
}

/// A pulley's `fixed_to` link: its name and, once resolved, its handle.
pub type FixedTo = (Spanned<Name>, Option<Handle<Link>>);

/// `type="open|endless"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TendonType {
    Open,
    Endless,
}

/// `<capstan:tendon>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Tendon {
    pub name: Spanned<String>,
    pub span: Span,
    pub node: NodeId,
    /// `None` when missing or unknown (reported).
    pub kind: Option<TendonType>,
    pub wraps: Vec<Wrap>,
    pub actuator: Option<Actuator>,
    /// `stiffness` (1.1, N/m): elasticity in series with the actuator;
    /// `None` when absent (inextensible) or malformed (reported).
    pub stiffness: Num,
    /// `<capstan:via>` points (1.1) between the wraps, in document order:
    /// geometry only, the explicit path of a spatial tendon (docs/mjcf.md).
    pub vias: Vec<Via>,
}

/// `<capstan:via link="L" xyz="x y z"/>` (1.1): a point the tendon passes,
/// fixed in link L, between wrap `after` and wrap `after + 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct Via {
    pub span: Span,
    /// Index of the wrap it follows.
    pub after: usize,
    pub link_name: Option<Spanned<String>>,
    pub link: Option<Handle<Link>>,
    /// The point in the link's frame (metres); `None` when missing or bad
    /// (reported).
    pub xyz: Option<Spanned<[f64; 3]>>,
}

/// `<capstan:wrap pulley sense>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Wrap {
    pub span: Span,
    pub pulley_name: Option<Spanned<Name>>,
    pub pulley: Option<Handle<Pulley>>,
    /// +1 or -1; `None` when missing or invalid (reported).
    pub sense: Option<Spanned<i8>>,
}

/// `<capstan:actuator>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub reduction: Num,
    pub max_tension: Num,
    pub max_torque: Num,
    /// `control` (1.1); `None` when absent (force) or malformed (reported).
    pub control: Option<Spanned<Control>>,
}

/// `control="force|position"` on an actuator (1.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Sets the tension (open) or torque (endless): the default.
    Force,
    /// Sets the drawn-out length through the tendon's stiffness.
    Position,
}

/// `<capstan:spring joint stiffness rest>` (1.1): torque −K (θ − rest).
#[derive(Debug, Clone, PartialEq)]
pub struct Spring {
    /// The start tag.
    pub span: Span,
    pub node: NodeId,
    pub joint_name: Option<Spanned<String>>,
    pub joint: Option<Handle<Joint>>,
    /// N·m/rad (N/m); `None` when missing or bad (reported).
    pub stiffness: Num,
    /// rad (m), default 0; `None` when absent or malformed.
    pub rest: Num,
}

/// `<capstan:drive joint name>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Drive {
    pub span: Span,
    pub node: NodeId,
    pub name: Option<Spanned<String>>,
    pub joint_name: Option<Spanned<String>>,
    pub joint: Option<Handle<Joint>>,
}

impl Extension {
    /// The pulley called `name` (its first definition). A search of the
    /// list: the reader resolves every wrap once, through an index of its
    /// own that borrows the names (a 1000-joint chain has 500,000 pulleys,
    /// and an owned copy of each name cost 24 MB), so the model keeps none.
    pub fn pulley(&self, name: &str) -> Option<Handle<Pulley>> {
        self.pulleys
            .iter()
            .find(|(_, p)| p.name.value == name)
            .map(|(h, _)| h)
    }

    /// True when the file uses a version 1.1 item: a spring, a tendon
    /// stiffness or an actuator `control` (the analysis then reports the
    /// 1.1 verdicts and maps; a version 1 file's output is unchanged).
    pub fn is_v11(&self) -> bool {
        !self.springs.is_empty()
            || self.tendons.values().any(|t| {
                t.stiffness.is_some() || t.actuator.as_ref().is_some_and(|a| a.control.is_some())
            })
    }

    /// True when the robot has no extension element at all.
    pub fn is_empty(&self) -> bool {
        self.pulleys.is_empty() && self.elements.is_empty() && self.springs.is_empty()
    }
}

impl Drive {
    /// The actuator name, or the joint name when absent.
    pub fn display_name(&self) -> &str {
        self.name
            .as_ref()
            .or(self.joint_name.as_ref())
            .map_or("?", |n| n.value.as_str())
    }
}
