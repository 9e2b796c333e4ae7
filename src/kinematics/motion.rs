//! The transform a joint's own values produce: joint frame at q = 0 →
//! child-link frame.

use nalgebra::Unit;

use super::math::{Iso3, UnitQuat, Vec3, z_to};
use super::{JointKind, KinError};

/// The in-plane unit directions `(u, v)` of a planar joint with unit normal
/// `n`: the images of +X and +Y under the minimal rotation taking +Z to `n`
/// (so `u × v = n`), as MuJoCo's URDF importer uses for `_TX` and `_TY`.
pub fn planar_basis(n: &Vec3) -> (Vec3, Vec3) {
    let r = z_to(n);
    (r * Vec3::x(), r * Vec3::y())
}

/// The motion of one joint for its values `q` (a slice of `kind.nq()`
/// values). `axis` is the unit axis (ignored for fixed and floating).
/// `joint` is only used in errors.
pub fn joint_motion(
    kind: JointKind,
    axis: Option<Vec3>,
    q: &[f64],
    joint: usize,
) -> Result<Iso3, KinError> {
    let wrong = || KinError::WrongQLength {
        expected: kind.nq(),
        got: q.len(),
    };
    let unit_axis = || {
        axis.map(Unit::new_unchecked)
            .ok_or(KinError::ZeroAxis { joint })
    };
    match (kind, q) {
        (JointKind::Fixed, []) => Ok(Iso3::identity()),
        (JointKind::Revolute | JointKind::Continuous, &[angle]) => Ok(Iso3::from_parts(
            Vec3::zeros().into(),
            UnitQuat::from_axis_angle(&unit_axis()?, angle),
        )),
        (JointKind::Prismatic, &[d]) => Ok(translate(*unit_axis()? * d)),
        (JointKind::Planar, &[tx, ty, rz]) => {
            let n = unit_axis()?;
            let (u, v) = planar_basis(&n);
            Ok(Iso3::from_parts(
                (u * tx + v * ty).into(),
                UnitQuat::from_axis_angle(&n, rz),
            ))
        }
        (JointKind::Floating, &[x, y, z, w, qx, qy, qz]) => {
            let quat = nalgebra::Quaternion::new(w, qx, qy, qz);
            if quat.norm_squared() < 1e-24 {
                return Err(KinError::ZeroQuaternion { joint });
            }
            Ok(Iso3::from_parts(
                Vec3::new(x, y, z).into(),
                UnitQuat::from_quaternion(quat),
            ))
        }
        _ => Err(wrong()),
    }
}

fn translate(t: Vec3) -> Iso3 {
    Iso3::translation(t.x, t.y, t.z)
}
