//! A validated [`KinTree`] with precomputed origins, unit axes and q layout.

use std::ops::Range;

use super::math::{Iso3, Vec3, iso_from_xyz_rpy, normalize};
use super::{JointKind, KinError, KinTree, Topology};

/// Where each joint's values sit in the configuration vector `q` (and in a
/// velocity vector `v`).
///
/// Joints take consecutive slices of `q` in **declaration order** of
/// `KinTree::joints`: revolute/continuous/prismatic 1 value, planar 3
/// (`tx ty rz`), floating 7 (`x y z qw qx qy qz`), fixed 0. Velocities use the
/// same order with floating taking 6 (`vx vy vz` of the child origin in the
/// joint frame — the world frame for a root floating joint with identity
/// origin — then `wx wy wz` in the child frame, like MuJoCo's free joint).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QLayout {
    q_start: Vec<usize>,
    v_start: Vec<usize>,
    kinds: Vec<JointKind>,
    nq: usize,
    nv: usize,
}

impl QLayout {
    /// The layout of a tree's joints.
    pub fn new(tree: &KinTree) -> QLayout {
        let (mut nq, mut nv) = (0, 0);
        let (mut q_start, mut v_start) = (Vec::new(), Vec::new());
        for j in &tree.joints {
            q_start.push(nq);
            v_start.push(nv);
            nq += j.kind.nq();
            nv += j.kind.nv();
        }
        let kinds = tree.joints.iter().map(|j| j.kind).collect();
        QLayout {
            q_start,
            v_start,
            kinds,
            nq,
            nv,
        }
    }

    /// Length of `q`.
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// Length of a velocity vector (columns of a Jacobian).
    pub fn nv(&self) -> usize {
        self.nv
    }

    /// First index of `joint` in `q` (its `q_index`; for a fixed joint, the
    /// index the next joint starts at).
    pub fn q_index(&self, joint: usize) -> Result<usize, KinError> {
        self.q_range(joint).map(|r| r.start)
    }

    /// The slice of `q` that belongs to `joint`.
    pub fn q_range(&self, joint: usize) -> Result<Range<usize>, KinError> {
        let (start, kind) = self.entry(&self.q_start, joint)?;
        Ok(start..start + kind.nq())
    }

    /// The slice of a velocity vector that belongs to `joint`.
    pub fn v_range(&self, joint: usize) -> Result<Range<usize>, KinError> {
        let (start, kind) = self.entry(&self.v_start, joint)?;
        Ok(start..start + kind.nv())
    }

    /// The neutral configuration: all zeros, floating quaternions `1 0 0 0`.
    pub fn neutral(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for (&start, &kind) in self.q_start.iter().zip(&self.kinds) {
            if kind == JointKind::Floating {
                if let Some(w) = q.get_mut(start + 3) {
                    *w = 1.0;
                }
            }
        }
        q
    }

    /// Checks the length and finiteness of `q`.
    pub fn check_q(&self, q: &[f64]) -> Result<(), KinError> {
        if q.len() != self.nq {
            return Err(KinError::WrongQLength {
                expected: self.nq,
                got: q.len(),
            });
        }
        match q.iter().position(|x| !x.is_finite()) {
            Some(index) => Err(KinError::NonFiniteQ { index }),
            None => Ok(()),
        }
    }

    fn entry(&self, starts: &[usize], joint: usize) -> Result<(usize, JointKind), KinError> {
        match (starts.get(joint), self.kinds.get(joint)) {
            (Some(&s), Some(&k)) => Ok((s, k)),
            _ => Err(KinError::NoSuchJoint {
                joint,
                joints: self.kinds.len(),
            }),
        }
    }
}

/// A validated tree, ready for forward kinematics and DH extraction.
#[derive(Debug, Clone)]
pub struct KinModel {
    tree: KinTree,
    topo: Topology,
    layout: QLayout,
    origins: Vec<Iso3>,
    axes: Vec<Option<Vec3>>,
}

impl KinModel {
    /// Validates the tree (indices, single parents, no cycles, finite
    /// origins, non-zero axes where the joint kind uses one).
    pub fn new(tree: KinTree) -> Result<KinModel, KinError> {
        let topo = Topology::new(&tree)?;
        let mut origins = Vec::with_capacity(tree.joints.len());
        let mut axes = Vec::with_capacity(tree.joints.len());
        for (j, joint) in tree.joints.iter().enumerate() {
            let finite = joint
                .origin_xyz
                .iter()
                .chain(&joint.origin_rpy)
                .all(|x| x.is_finite());
            if !finite {
                return Err(KinError::NonFiniteOrigin { joint: j });
            }
            origins.push(iso_from_xyz_rpy(joint.origin_xyz, joint.origin_rpy));
            let axis = if joint.kind.uses_axis() {
                Some(normalize(&Vec3::from(joint.axis)).ok_or(KinError::ZeroAxis { joint: j })?)
            } else {
                None
            };
            axes.push(axis);
        }
        let layout = QLayout::new(&tree);
        Ok(KinModel {
            tree,
            topo,
            layout,
            origins,
            axes,
        })
    }

    /// The tree this model was built from.
    pub fn tree(&self) -> &KinTree {
        &self.tree
    }

    /// Parents, children, order and paths.
    pub fn topology(&self) -> &Topology {
        &self.topo
    }

    /// The q layout.
    pub fn layout(&self) -> &QLayout {
        &self.layout
    }

    /// Origin transform of `joint` (parent-link frame → joint frame).
    pub fn origin(&self, joint: usize) -> Result<&Iso3, KinError> {
        self.origins.get(joint).ok_or(self.no_joint(joint))
    }

    /// Unit axis of `joint` in its joint frame; `None` for fixed and floating.
    pub fn axis(&self, joint: usize) -> Result<Option<Vec3>, KinError> {
        self.axes.get(joint).copied().ok_or(self.no_joint(joint))
    }

    /// Kind of `joint`.
    pub fn kind(&self, joint: usize) -> Result<JointKind, KinError> {
        self.tree
            .joints
            .get(joint)
            .map(|j| j.kind)
            .ok_or(self.no_joint(joint))
    }

    pub(crate) fn no_joint(&self, joint: usize) -> KinError {
        KinError::NoSuchJoint {
            joint,
            joints: self.tree.joints.len(),
        }
    }
}
