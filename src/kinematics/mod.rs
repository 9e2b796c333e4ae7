//! Kinematics of robot descriptions, independent of any file format.
//!
//! Input is a plain [`KinTree`] (links as indices, joints with URDF origin,
//! axis and type). [`KinModel::new`] validates it once; then
//! [`KinModel::forward`] gives world link poses, [`KinModel::joint_axes`]
//! world joint axes as [`Line`]s, [`KinModel::dh_branches`] modified-DH
//! tables of every root→leaf chain, and [`coaxial`] matches axes.
//! Conventions are in `docs/kinematics.md`.

mod coaxial;
mod dh;
mod error;
mod fk;
mod jacobian;
pub mod math;
mod model;
mod motion;
mod topology;
mod tree;

#[cfg(test)]
mod tests;

pub use coaxial::{CoaxialTol, Sense, coaxial};
pub use dh::{DH_DISTANCE_EPS, DH_PARALLEL_EPS, DhChain, DhRow};
pub use error::KinError;
pub use fk::{forward, zero_pose};
pub use math::Line;
pub use model::{KinModel, QLayout};
pub use motion::{joint_motion, planar_basis};
pub use topology::{LinkPath, Topology};
pub use tree::{JointKind, KinJoint, KinTree};
