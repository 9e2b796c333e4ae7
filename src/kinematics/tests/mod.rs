//! Tests of the kinematics module.
