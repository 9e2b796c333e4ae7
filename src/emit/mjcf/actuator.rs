//! ROS transmissions → MJCF actuators.

use super::xml::El;
use crate::diag::Diagnostic;
use crate::model::Robot;

/// `<actuator>` for the robot's transmissions (empty for now).
pub fn actuators(_robot: &Robot, _diags: &mut Vec<Diagnostic>) -> El {
    El::new("actuator")
}
