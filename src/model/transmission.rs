//! ROS 1 `<transmission>` and ros2_control `<ros2_control>` blocks.

use super::{Num, Spanned};
use crate::source::Span;
use crate::xml::NodeId;

/// A ROS 1 `<transmission>` (transmission_interface format).
#[derive(Clone, Debug, PartialEq)]
pub struct Transmission {
    pub span: Span,
    pub node: NodeId,
    pub name: Option<Spanned<String>>,
    /// `<type>` text.
    pub kind: Option<Spanned<String>>,
    pub joints: Vec<TransmissionJoint>,
    pub actuators: Vec<TransmissionActuator>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TransmissionJoint {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub hardware_interfaces: Vec<Spanned<String>>,
    pub role: Option<Spanned<String>>,
    pub mechanical_reduction: Num,
    pub offset: Num,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TransmissionActuator {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub hardware_interfaces: Vec<Spanned<String>>,
    pub role: Option<Spanned<String>>,
    pub mechanical_reduction: Num,
}

/// A `<ros2_control>` block.
#[derive(Clone, Debug, PartialEq)]
pub struct Ros2Control {
    pub span: Span,
    pub node: NodeId,
    pub name: Option<Spanned<String>>,
    /// `system`, `actuator` or `sensor`.
    pub kind: Option<Spanned<String>>,
    pub hardware_plugin: Option<Spanned<String>>,
    pub joints: Vec<Ros2Joint>,
    pub transmissions: Vec<Ros2Transmission>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Ros2Joint {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    /// The `mimic` attribute (`true`/`false`), when given.
    pub mimic: Option<Spanned<String>>,
    pub command_interfaces: Vec<Spanned<String>>,
    pub state_interfaces: Vec<Spanned<String>>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Ros2Transmission {
    pub span: Span,
    pub node: NodeId,
    pub name: Option<Spanned<String>>,
    pub plugin: Option<Spanned<String>>,
    pub joints: Vec<Ros2TransmissionItem>,
    pub actuators: Vec<Ros2TransmissionItem>,
}

/// A `<joint>` or `<actuator>` of a ros2_control transmission.
#[derive(Clone, Debug, PartialEq)]
pub struct Ros2TransmissionItem {
    pub span: Span,
    pub name: Option<Spanned<String>>,
    pub role: Option<Spanned<String>>,
    /// `<mechanical_reduction>`, default 1.
    pub mechanical_reduction: Num,
    /// `<offset>`, default 0.
    pub offset: Num,
}
