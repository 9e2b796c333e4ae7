//! The error type of the kinematics module.

use std::fmt;

/// Everything that can go wrong with a [`KinTree`](super::KinTree) or a call
/// on it. Joint and link values are indices into the tree.
#[derive(Debug, Clone, PartialEq)]
pub enum KinError {
    /// A joint names a parent or child link index `>= links`.
    LinkOutOfRange {
        joint: usize,
        link: usize,
        links: usize,
    },
    /// A link index passed to a query is `>= links`.
    NoSuchLink { link: usize, links: usize },
    /// A joint index passed to a query is `>= joints.len()`.
    NoSuchJoint { joint: usize, joints: usize },
    /// A joint has the same link as parent and child.
    SelfLoop { joint: usize },
    /// A link is the child of two joints (`first` and `second`).
    MultipleParents {
        link: usize,
        first: usize,
        second: usize,
    },
    /// The joints form a cycle; `link` is one link on it (not reachable from
    /// any root).
    Cycle { link: usize },
    /// A joint whose motion needs an axis has a zero (or non-finite) axis.
    ZeroAxis { joint: usize },
    /// A joint origin has a NaN or infinite component.
    NonFiniteOrigin { joint: usize },
    /// The configuration vector has the wrong length.
    WrongQLength { expected: usize, got: usize },
    /// A configuration value is NaN or infinite.
    NonFiniteQ { index: usize },
    /// A floating joint's quaternion is zero.
    ZeroQuaternion { joint: usize },
    /// The two links are in different trees of a forest.
    NoPath { from: usize, to: usize },
}

impl fmt::Display for KinError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use KinError::*;
        match self {
            LinkOutOfRange { joint, link, links } => write!(
                f,
                "joint {joint} refers to link {link}, but there are only {links} links"
            ),
            NoSuchLink { link, links } => write!(f, "no link {link} (there are {links})"),
            NoSuchJoint { joint, joints } => write!(f, "no joint {joint} (there are {joints})"),
            SelfLoop { joint } => write!(f, "joint {joint} connects a link to itself"),
            MultipleParents {
                link,
                first,
                second,
            } => write!(
                f,
                "link {link} is the child of both joint {first} and joint {second}"
            ),
            Cycle { link } => write!(f, "the joints form a cycle through link {link}"),
            ZeroAxis { joint } => write!(f, "joint {joint} has a zero or non-finite axis"),
            NonFiniteOrigin { joint } => write!(f, "joint {joint} has a non-finite origin"),
            WrongQLength { expected, got } => {
                write!(f, "configuration has {got} values, expected {expected}")
            }
            NonFiniteQ { index } => write!(f, "configuration value q[{index}] is not finite"),
            ZeroQuaternion { joint } => write!(f, "floating joint {joint} has a zero quaternion"),
            NoPath { from, to } => write!(f, "links {from} and {to} are not in the same tree"),
        }
    }
}

impl std::error::Error for KinError {}
