//! Jacobian of a point fixed in a link with respect to the joint velocities.

use super::math::{Iso3, Mat6xN, Point3, Vec3};
use super::motion::planar_basis;
use super::{JointKind, KinError, KinModel};

impl KinModel {
    /// The 6×nv Jacobian at `q` of the point `point` (in `link`'s frame)
    /// fixed in `link`: rows 0..3 map joint velocities to the point's world
    /// linear velocity, rows 3..6 to the link's world angular velocity
    /// (MuJoCo's `jacp` / `jacr`). Columns follow
    /// [`QLayout::v_range`](super::QLayout::v_range).
    pub fn point_jacobian(
        &self,
        q: &[f64],
        link: usize,
        point: &Point3,
    ) -> Result<Mat6xN, KinError> {
        let poses = self.forward(q)?;
        let pose = poses.get(link).ok_or(KinError::NoSuchLink {
            link,
            links: poses.len(),
        })?;
        let p = pose * point;
        let mut jac = Mat6xN::zeros(self.layout().nv());
        for j in self.topology().chain_to(link)? {
            let cols = self.joint_columns(&poses, j, &p)?;
            let start = self.layout().v_range(j)?.start;
            for (k, (lin, ang)) in cols.into_iter().enumerate() {
                let mut col = jac.column_mut(start + k);
                col.fixed_rows_mut::<3>(0).copy_from(&lin);
                col.fixed_rows_mut::<3>(3).copy_from(&ang);
            }
        }
        Ok(jac)
    }

    /// `(linear, angular)` columns of one joint for the world point `p`.
    fn joint_columns(
        &self,
        poses: &[Iso3],
        j: usize,
        p: &Point3,
    ) -> Result<Vec<(Vec3, Vec3)>, KinError> {
        let frame = self.joint_frame(poses, j)?;
        let (_, child) = self.topology().joint_links(j)?;
        let child_pose = poses.get(child).ok_or(KinError::NoSuchLink {
            link: child,
            links: poses.len(),
        })?;
        let child_origin: Point3 = child_pose.translation.vector.into();
        let axis = self.axis(j)?.map(|a| frame.rotation * a);
        let spin = |w: Vec3, about: &Point3| (w.cross(&(p - about)), w);
        let slide = |v: Vec3| (v, Vec3::zeros());
        let need_axis = || axis.ok_or(KinError::ZeroAxis { joint: j });
        Ok(match self.kind(j)? {
            JointKind::Fixed => vec![],
            JointKind::Revolute | JointKind::Continuous => {
                vec![spin(need_axis()?, &frame.translation.vector.into())]
            }
            JointKind::Prismatic => vec![slide(need_axis()?)],
            JointKind::Planar => {
                let local_n = self.axis(j)?.ok_or(KinError::ZeroAxis { joint: j })?;
                let (u, v) = planar_basis(&local_n);
                let r = frame.rotation;
                vec![
                    slide(r * u),
                    slide(r * v),
                    spin(need_axis()?, &child_origin),
                ]
            }
            JointKind::Floating => {
                let (r, rc) = (frame.rotation, child_pose.rotation);
                let lin = [Vec3::x(), Vec3::y(), Vec3::z()].map(|e| slide(r * e));
                let ang = [Vec3::x(), Vec3::y(), Vec3::z()].map(|e| spin(rc * e, &child_origin));
                lin.into_iter().chain(ang).collect()
            }
        })
    }
}
