//! Forward kinematics: world poses of links, joint frames and joint axes.

use super::math::{Iso3, Line};
use super::motion::joint_motion;
use super::{JointKind, KinError, KinModel, KinTree};

impl KinModel {
    /// World pose of every link (indexed by link) at configuration `q`
    /// (layout: [`QLayout`](super::QLayout)). Every root is at the identity.
    pub fn forward(&self, q: &[f64]) -> Result<Vec<Iso3>, KinError> {
        self.layout().check_q(q)?;
        let mut poses = vec![Iso3::identity(); self.tree().links];
        for &j in self.topology().joint_order() {
            let child_pose = self.child_pose(&poses, q, j)?;
            let (_, child) = self.topology().joint_links(j)?;
            if let Some(slot) = poses.get_mut(child) {
                *slot = child_pose;
            }
        }
        Ok(poses)
    }

    /// [`forward`](Self::forward) at the neutral configuration.
    pub fn zero_pose(&self) -> Result<Vec<Iso3>, KinError> {
        self.forward(&self.layout().neutral())
    }

    /// World joint frames at `q`, indexed by joint: `X_parent · origin`, the
    /// joint frame *before* the joint's own motion. It is fixed in the parent
    /// link and equals the child-link frame when the joint's values are zero.
    pub fn joint_frames(&self, q: &[f64]) -> Result<Vec<Iso3>, KinError> {
        let poses = self.forward(q)?;
        self.joint_frames_from(&poses)
    }

    /// Joint frames from link poses already computed by [`forward`](Self::forward).
    pub fn joint_frames_from(&self, poses: &[Iso3]) -> Result<Vec<Iso3>, KinError> {
        (0..self.tree().joints.len())
            .map(|j| self.joint_frame(poses, j))
            .collect()
    }

    /// World joint axes at `q`, indexed by joint, oriented along the joint's
    /// (normalised) axis: `None` for fixed and floating joints. Revolute,
    /// continuous and prismatic axes pass through the joint-frame origin;
    /// a planar joint's line is its `rz` rotation axis, through the
    /// child-link origin (it moves with `tx`, `ty`).
    pub fn joint_axes(&self, q: &[f64]) -> Result<Vec<Option<Line>>, KinError> {
        let poses = self.forward(q)?;
        self.joint_axes_from(&poses)
    }

    /// Joint axes from link poses already computed by [`forward`](Self::forward).
    pub fn joint_axes_from(&self, poses: &[Iso3]) -> Result<Vec<Option<Line>>, KinError> {
        (0..self.tree().joints.len())
            .map(|j| self.joint_axis(poses, j))
            .collect()
    }

    /// The world axis of one joint, given link poses.
    pub fn joint_axis(&self, poses: &[Iso3], joint: usize) -> Result<Option<Line>, KinError> {
        let Some(axis) = self.axis(joint)? else {
            return Ok(None);
        };
        let frame = self.joint_frame(poses, joint)?;
        let point = if self.kind(joint)? == JointKind::Planar {
            let (_, child) = self.topology().joint_links(joint)?;
            link_pose(poses, child)?.translation.vector.into()
        } else {
            frame.translation.vector.into()
        };
        Ok(Some(Line {
            point,
            dir: frame.rotation * axis,
        }))
    }

    /// The world joint frame of one joint, given link poses.
    pub fn joint_frame(&self, poses: &[Iso3], joint: usize) -> Result<Iso3, KinError> {
        let (parent, _) = self.topology().joint_links(joint)?;
        Ok(link_pose(poses, parent)? * self.origin(joint)?)
    }

    fn child_pose(&self, poses: &[Iso3], q: &[f64], j: usize) -> Result<Iso3, KinError> {
        let range = self.layout().q_range(j)?;
        let qj = q.get(range).ok_or(KinError::WrongQLength {
            expected: self.layout().nq(),
            got: q.len(),
        })?;
        let motion = joint_motion(self.kind(j)?, self.axis(j)?, qj, j)?;
        Ok(self.joint_frame(poses, j)? * motion)
    }
}

fn link_pose(poses: &[Iso3], link: usize) -> Result<Iso3, KinError> {
    poses.get(link).copied().ok_or(KinError::NoSuchLink {
        link,
        links: poses.len(),
    })
}

/// World pose of every link of `tree` at `q` (see [`KinModel::forward`]).
/// Builds a [`KinModel`] each call; keep one for repeated use.
pub fn forward(tree: &KinTree, q: &[f64]) -> Result<Vec<Iso3>, KinError> {
    KinModel::new(tree.clone())?.forward(q)
}

/// World pose of every link of `tree` at the neutral configuration.
pub fn zero_pose(tree: &KinTree) -> Result<Vec<Iso3>, KinError> {
    KinModel::new(tree.clone())?.zero_pose()
}
