//! Links, their inertial, visual and collision elements, and materials.

use super::{Named, Num, Pose, Spanned};
use crate::source::Span;
use crate::xml::NodeId;

#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    pub name: Spanned<String>,
    pub span: Span,
    pub node: NodeId,
    pub inertial: Option<Inertial>,
    pub visuals: Vec<Visual>,
    pub collisions: Vec<Collision>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Inertial {
    pub span: Span,
    pub origin: Pose,
    pub mass: Num,
    pub mass_span: Option<Span>,
    pub inertia: Option<Inertia>,
}

/// Inertia about the centre of mass, in the inertial frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Inertia {
    pub span: Span,
    pub ixx: f64,
    pub ixy: f64,
    pub ixz: f64,
    pub iyy: f64,
    pub iyz: f64,
    pub izz: f64,
}

impl Inertia {
    /// The symmetric 3×3 matrix, row-major.
    pub fn matrix(&self) -> [[f64; 3]; 3] {
        [
            [self.ixx, self.ixy, self.ixz],
            [self.ixy, self.iyy, self.iyz],
            [self.ixz, self.iyz, self.izz],
        ]
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    pub span: Span,
    /// The `<visual>` element (findings inside it are anchored here).
    pub node: NodeId,
    pub name: Option<String>,
    pub origin: Pose,
    pub geometry: Option<Geometry>,
    pub material: Option<MaterialRef>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    pub span: Span,
    pub name: Option<String>,
    pub origin: Pose,
    pub geometry: Option<Geometry>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    pub span: Span,
    pub shape: Shape,
}

/// Sizes as URDF states them (full box extents, cylinder length).
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Box {
        size: [f64; 3],
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// The common extension (Drake, MuJoCo, Gazebo).
    Capsule {
        radius: f64,
        length: f64,
    },
    /// The file name is boxed: every geometry is the size of the largest
    /// shape, and the name's 40 bytes made each 80 (a cylinder's visual
    /// and collision paid for a mesh they do not have).
    Mesh {
        filename: Box<Spanned<String>>,
        scale: [f64; 3],
    },
}

/// A `<material>` inside a `<visual>`: a reference to a global material,
/// an inline definition, or both.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialRef {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub color: Option<[f64; 4]>,
    /// Boxed: rare in a visual, and 40 bytes in each one inline.
    pub texture: Option<Box<Spanned<String>>>,
}

/// A global `<material>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub span: Span,
    pub name: Spanned<String>,
    pub color: Option<[f64; 4]>,
    pub texture: Option<Spanned<String>>,
}

impl Named for Link {
    fn name(&self) -> &str {
        &self.name.value
    }
}

impl Named for Material {
    fn name(&self) -> &str {
        &self.name.value
    }
}
