//! Geometry aliases and small helpers of the kinematics module.
//!
//! The fixed-size 3-D types of `kinematics/` (and of the MJCF writer's body
//! placement) are named by these aliases. nalgebra is not hidden behind
//! them: its other types (`Rotation3`, `Unit`, `Quaternion`) are named
//! directly where they are needed, and the matrices of the coupling
//! analysis, the transmissions and the writers are nalgebra's `DMatrix`.

use nalgebra as na;

/// A free vector in 3-space (metres, or unitless for directions).
pub type Vec3 = na::Vector3<f64>;
/// A point in 3-space.
pub type Point3 = na::Point3<f64>;
/// A 3×3 matrix (rotation matrices among others).
pub type Mat3 = na::Matrix3<f64>;
/// A rigid transform: rotation followed by translation.
pub type Iso3 = na::Isometry3<f64>;
/// A unit quaternion (rotation).
pub type UnitQuat = na::UnitQuaternion<f64>;

/// Squared norms below this are treated as zero when normalising.
const TINY_SQ: f64 = 1e-24;

/// Rotation from URDF `rpy` (fixed axes: roll about X, then pitch about Y,
/// then yaw about Z), i.e. `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub fn rpy_to_quat(rpy: [f64; 3]) -> UnitQuat {
    let [roll, pitch, yaw] = rpy;
    UnitQuat::from_axis_angle(&Vec3::z_axis(), yaw)
        * UnitQuat::from_axis_angle(&Vec3::y_axis(), pitch)
        * UnitQuat::from_axis_angle(&Vec3::x_axis(), roll)
}

/// Inverse of [`rpy_to_quat`]: `[roll, pitch, yaw]` with pitch in
/// `[-π/2, π/2]`. At gimbal lock (|pitch| = π/2) one valid triple is returned.
pub fn quat_to_rpy(q: &UnitQuat) -> [f64; 3] {
    let (roll, pitch, yaw) = q.euler_angles();
    [roll, pitch, yaw]
}

/// A rigid transform from URDF `<origin xyz rpy>`.
pub fn iso_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Iso3 {
    Iso3::from_parts(Vec3::from(xyz).into(), rpy_to_quat(rpy))
}

/// `v / |v|`, or `None` when `v` is (numerically) zero or not finite.
pub fn normalize(v: &Vec3) -> Option<Vec3> {
    let n2 = v.norm_squared();
    if n2.is_finite() && n2 > TINY_SQ {
        Some(v / n2.sqrt())
    } else {
        None
    }
}

/// A deterministic unit vector perpendicular to the unit vector `n`.
pub fn any_perpendicular(n: &Vec3) -> Vec3 {
    // Cross with the world axis least aligned with n.
    let a = n.abs();
    let helper = if a.x <= a.y && a.x <= a.z {
        Vec3::x()
    } else if a.y <= a.z {
        Vec3::y()
    } else {
        Vec3::z()
    };
    normalize(&n.cross(&helper)).unwrap_or_else(Vec3::x)
}

/// The minimal rotation taking +Z onto the unit vector `n` (a rotation of π
/// about +X when `n = -Z`). This is the frame MuJoCo's URDF importer builds
/// for planar joints (`mjuu_z2quat`).
pub fn z_to(n: &Vec3) -> UnitQuat {
    let z = Vec3::z();
    let c = z.cross(n);
    let s = c.norm();
    let angle = s.atan2(n.z);
    match normalize(&c) {
        Some(axis) => UnitQuat::from_axis_angle(&na::Unit::new_unchecked(axis), angle),
        None => UnitQuat::from_axis_angle(&Vec3::x_axis(), angle),
    }
}

/// An oriented line in space: the points `point + t·dir`, `dir` of unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// A point on the line (for joint axes: the joint frame origin).
    pub point: Point3,
    /// Unit direction.
    pub dir: Vec3,
}

impl Line {
    /// A line through `point` along `dir` (normalised); `None` if `dir` is
    /// zero or not finite, or `point` is not finite.
    pub fn new(point: Point3, dir: Vec3) -> Option<Line> {
        let dir = normalize(&dir)?;
        point
            .coords
            .iter()
            .all(|c| c.is_finite())
            .then_some(Line { point, dir })
    }

    /// The foot of the perpendicular from `p` onto the line.
    pub fn project(&self, p: &Point3) -> Point3 {
        self.point + self.dir * (p - self.point).dot(&self.dir)
    }

    /// Distance from `p` to the line.
    pub fn distance_to_point(&self, p: &Point3) -> f64 {
        (p - self.project(p)).norm()
    }

    /// The line mapped by a rigid transform.
    pub fn transformed(&self, iso: &Iso3) -> Line {
        Line {
            point: iso * self.point,
            dir: iso.rotation * self.dir,
        }
    }

    /// The same line with opposite orientation.
    pub fn reversed(&self) -> Line {
        Line {
            point: self.point,
            dir: -self.dir,
        }
    }
}

/// A 6×N matrix: Jacobians with linear rows 0..3 and angular rows 3..6.
pub type Mat6xN = na::Matrix6xX<f64>;
