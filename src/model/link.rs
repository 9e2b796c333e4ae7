//! Links, their inertial, visual and collision elements, and materials.

use super::{Name, Named, Num, Pose, Spanned};
use crate::source::Span;
use crate::xml::NodeId;

#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    pub name: Spanned<Name>,
    pub span: Span,
    pub node: NodeId,
    pub inertial: Option<Inertial>,
    /// Boxed slices, not `Vec`s: the reader knows how many there are,
    /// and a link is 8 bytes smaller for each.
    pub visuals: Box<[Visual]>,
    pub collisions: Box<[Collision]>,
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
    /// A boxed `str`: 8 bytes less than a `String` in every visual.
    pub name: Option<Box<str>>,
    pub origin: Pose,
    pub geometry: Option<Geometry>,
    pub material: Option<MaterialRef>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    pub span: Span,
    pub name: Option<Box<str>>,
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
    /// Boxed: every geometry is the size of the largest shape, and a
    /// mesh's name and scale inline made each 56 bytes, not 48 (a
    /// cylinder's visual and collision paid for a mesh they do not have).
    Mesh(Box<MeshFile>),
}

/// A `<mesh filename scale>`.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshFile {
    pub filename: Spanned<String>,
    /// `[1, 1, 1]` when absent.
    pub scale: [f64; 3],
}

/// A `<material>` inside a `<visual>`: a reference to a global material,
/// an inline definition, or both.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialRef {
    pub span: Span,
    pub name: Option<Spanned<Name>>,
    /// Boxed: a visual that names a global material has none, and it was
    /// 40 bytes in each one inline (8 boxed); read it with
    /// [`MaterialRef::color`].
    pub color: Option<Box<[f64; 4]>>,
    /// Boxed: rare in a visual, and 40 bytes in each one inline.
    pub texture: Option<Box<Spanned<String>>>,
}

impl MaterialRef {
    /// The inline `<color rgba>`.
    pub fn color(&self) -> Option<[f64; 4]> {
        self.color.as_deref().copied()
    }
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
    fn name_bytes(&self) -> &[u8] {
        self.name.value.as_bytes()
    }
}

impl Named for Material {
    fn name(&self) -> &str {
        &self.name.value
    }
}
