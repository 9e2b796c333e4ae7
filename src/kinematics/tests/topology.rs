//! Topology helpers and tree validation errors.

use super::joint;
use crate::kinematics::{JointKind, KinError, KinJoint, KinModel, KinTree, Topology};

fn j(parent: usize, child: usize) -> KinJoint {
    KinJoint::new("j", parent, child, JointKind::Revolute)
}

/// 0 ─j0→ 1 ─j1→ 2, 0 ─j2→ 3, and an isolated link 4.
fn small_forest() -> KinTree {
    KinTree {
        links: 5,
        joints: vec![j(0, 1), j(1, 2), j(0, 3)],
    }
}

#[test]
fn parents_children_roots_order() {
    let t = Topology::new(&small_forest()).expect("valid");
    assert_eq!(t.roots(), &[0, 4]);
    assert_eq!(t.parent_joint(2), Ok(Some(1)));
    assert_eq!(t.parent_joint(0), Ok(None));
    assert_eq!(t.child_joints(0), Ok(&[0usize, 2][..]));
    assert_eq!(t.link_order(), &[0, 1, 2, 3, 4]);
    assert_eq!(t.joint_order(), &[0, 1, 2]);
    assert_eq!(t.depth(2), Ok(2));
    assert_eq!(t.leaves(), vec![2, 3, 4]);
    assert_eq!(t.root_of(3), Ok(0));
    assert_eq!(t.chain_to(2), Ok(vec![0, 1]));
}

#[test]
fn order_puts_parents_first_whatever_the_declaration_order() {
    let tree = KinTree {
        links: 4,
        joints: vec![j(2, 3), j(1, 2), j(0, 1)],
    };
    let t = Topology::new(&tree).expect("valid");
    assert_eq!(t.link_order(), &[0, 1, 2, 3]);
    assert_eq!(t.joint_order(), &[2, 1, 0]);
}

#[test]
fn path_between_links() {
    let t = Topology::new(&small_forest()).expect("valid");
    let p = t.path(2, 3).expect("path");
    assert_eq!((p.up, p.ancestor, p.down), (vec![1, 0], 0, vec![2]));
    let p = t.path(0, 2).expect("path");
    assert_eq!((p.up, p.ancestor, p.down), (vec![], 0, vec![0, 1]));
    let p = t.path(1, 1).expect("path");
    assert_eq!((p.up.len(), p.ancestor, p.down.len()), (0, 1, 0));
    assert_eq!(t.path(2, 4), Err(KinError::NoPath { from: 2, to: 4 }));
    assert_eq!(
        t.path(2, 9),
        Err(KinError::NoSuchLink { link: 9, links: 5 })
    );
}

#[test]
fn bad_trees_are_errors_not_panics() {
    let bad = |links, joints| Topology::new(&KinTree { links, joints }).err();
    assert_eq!(
        bad(2, vec![j(0, 5)]),
        Some(KinError::LinkOutOfRange {
            joint: 0,
            link: 5,
            links: 2
        })
    );
    assert_eq!(bad(2, vec![j(1, 1)]), Some(KinError::SelfLoop { joint: 0 }));
    assert_eq!(
        bad(3, vec![j(0, 2), j(1, 2)]),
        Some(KinError::MultipleParents {
            link: 2,
            first: 0,
            second: 1
        })
    );
    assert_eq!(
        bad(3, vec![j(1, 2), j(2, 1)]),
        Some(KinError::Cycle { link: 1 })
    );
    assert_eq!(
        bad(2, vec![j(0, 1), j(1, 0)]).map(|e| matches!(e, KinError::Cycle { .. })),
        Some(true)
    );
    assert_eq!(bad(0, vec![]), None);
}

#[test]
fn model_rejects_zero_axis_and_bad_origin() {
    let tree = |kind, axis, xyz| KinTree {
        links: 2,
        joints: vec![joint(kind, xyz, [0.0; 3], axis).with_links(0, 1)],
    };
    let err = |t| KinModel::new(t).err();
    assert_eq!(
        err(tree(JointKind::Revolute, [0.0; 3], [0.0; 3])),
        Some(KinError::ZeroAxis { joint: 0 })
    );
    assert_eq!(
        err(tree(JointKind::Planar, [0.0; 3], [0.0; 3])),
        Some(KinError::ZeroAxis { joint: 0 })
    );
    assert_eq!(
        err(tree(JointKind::Prismatic, [f64::NAN, 0.0, 0.0], [0.0; 3])),
        Some(KinError::ZeroAxis { joint: 0 })
    );
    assert_eq!(err(tree(JointKind::Fixed, [0.0; 3], [0.0; 3])), None);
    assert_eq!(err(tree(JointKind::Floating, [0.0; 3], [0.0; 3])), None);
    assert_eq!(
        err(tree(JointKind::Fixed, [0.0; 3], [f64::INFINITY, 0.0, 0.0])),
        Some(KinError::NonFiniteOrigin { joint: 0 })
    );
}
