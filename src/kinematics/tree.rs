//! The plain input description: links are indices, joints connect them.

/// The kind of a joint: the URDF model's type, with what the kinematics
/// needs of it (configuration and velocity sizes) implemented here.
pub use crate::model::JointKind;

impl JointKind {
    /// Number of configuration values: 1, 1, 1, 0, 7, 3.
    pub fn nq(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 1,
            JointKind::Fixed => 0,
            JointKind::Floating => 7,
            JointKind::Planar => 3,
        }
    }

    /// Number of velocity values (degrees of freedom): as [`nq`](Self::nq)
    /// except floating has 6.
    pub fn nv(self) -> usize {
        match self {
            JointKind::Floating => 6,
            k => k.nq(),
        }
    }

    /// Whether the joint's motion uses its axis (all but fixed and floating).
    pub fn uses_axis(self) -> bool {
        !matches!(self, JointKind::Fixed | JointKind::Floating)
    }
}

/// One joint: moves `child` relative to `parent`.
#[derive(Debug, Clone, PartialEq)]
pub struct KinJoint {
    /// Name, for messages only.
    pub name: String,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Joint type.
    pub kind: JointKind,
    /// Origin translation: parent-link frame → joint (= child-link) frame.
    pub origin_xyz: [f64; 3],
    /// Origin rotation as URDF fixed-axis roll, pitch, yaw (radians).
    pub origin_rpy: [f64; 3],
    /// Axis in the joint frame; need not be unit length.
    pub axis: [f64; 3],
}

impl KinJoint {
    /// A joint with identity origin and axis +X (the URDF default).
    pub fn new(name: impl Into<String>, parent: usize, child: usize, kind: JointKind) -> Self {
        KinJoint {
            name: name.into(),
            parent,
            child,
            kind,
            origin_xyz: [0.0; 3],
            origin_rpy: [0.0; 3],
            axis: [1.0, 0.0, 0.0],
        }
    }

    /// Builder: set the origin.
    pub fn with_origin(mut self, xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        self.origin_xyz = xyz;
        self.origin_rpy = rpy;
        self
    }

    /// Builder: set the parent and child links.
    pub fn with_links(mut self, parent: usize, child: usize) -> Self {
        self.parent = parent;
        self.child = child;
        self
    }

    /// Builder: set the axis.
    pub fn with_axis(mut self, axis: [f64; 3]) -> Self {
        self.axis = axis;
        self
    }
}

/// A kinematic tree (or forest): `links` links numbered `0..links` and the
/// joints between them. Each link has at most one parent joint.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct KinTree {
    /// Number of links.
    pub links: usize,
    /// The joints, in declaration order (this order defines the q layout).
    pub joints: Vec<KinJoint>,
}
