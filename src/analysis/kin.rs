//! The robot as a [`KinTree`]: world joint axes at the zero configuration
//! (for `link` pulleys) and the DH table of the equivalent open-loop chain.

use crate::kinematics::{DhChain, KinError, KinJoint, KinModel, KinTree, Line};
use crate::model::{Joint, JointKind, Robot};

/// A kinematic tree built from some of the robot's links and joints.
pub struct RobotKin {
    pub model: KinModel,
    /// Robot joint index of each tree joint.
    pub joints: Vec<usize>,
    /// Tree joint of each robot joint (`None` when left out).
    pub tree_joint: Vec<Option<usize>>,
}

fn kin_joint(j: &Joint, parent: usize, child: usize, kind: JointKind) -> KinJoint {
    KinJoint::new(j.name.value.clone(), parent, child, kind)
        .with_origin(j.origin.xyz, j.origin.rpy)
        .with_axis(j.axis)
}

/// The tree of the robot without the links `drop_link` and joints `drop_joint`
/// marks (indexed by robot link / joint). Links keep their indices (a dropped
/// link is an isolated root), so a dropped subtree must not hang below kept links.
pub fn robot_kin(
    robot: &Robot,
    drop_link: &[bool],
    drop_joint: &[bool],
) -> Result<RobotKin, KinError> {
    let mut tree = KinTree {
        links: robot.links.len(),
        joints: Vec::new(),
    };
    let mut joints = Vec::new();
    let mut tree_joint = vec![None; robot.joints.len()];
    for (h, j) in robot.joints.iter() {
        let (Some(p), Some(c), Some(kind)) = (j.parent, j.child, j.kind) else {
            continue;
        };
        let dropped = |v: &[bool], i: usize| v.get(i).copied().unwrap_or(false);
        if dropped(drop_joint, h.index())
            || dropped(drop_link, p.index())
            || dropped(drop_link, c.index())
        {
            continue;
        }
        if let Some(slot) = tree_joint.get_mut(h.index()) {
            *slot = Some(tree.joints.len());
        }
        tree.joints.push(kin_joint(j, p.index(), c.index(), kind));
        joints.push(h.index());
    }
    Ok(RobotKin {
        model: KinModel::new(tree)?,
        joints,
        tree_joint,
    })
}

impl RobotKin {
    /// World axes at the zero configuration, per robot joint.
    pub fn world_axes(&self) -> Result<Vec<Option<Line>>, KinError> {
        let q = self.model.layout().neutral();
        let axes = self.model.joint_axes(&q)?;
        Ok(self
            .tree_joint
            .iter()
            .map(|t| t.and_then(|t| axes.get(t).copied().flatten()))
            .collect())
    }

    /// DH chains of every root → leaf path at the zero configuration.
    pub fn dh(&self) -> Result<Vec<DhChain>, KinError> {
        self.model.dh_branches(&self.model.layout().neutral())
    }

    /// Robot joint index of a tree joint.
    pub fn robot_joint(&self, tree_joint: usize) -> Option<usize> {
        self.joints.get(tree_joint).copied()
    }
}
