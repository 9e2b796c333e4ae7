//! Stable diagnostic codes. A code never changes meaning; a retired code
//! stays reserved. X: XML, U: URDF.

pub const XML_SYNTAX: &str = "X001";
pub const NOT_UTF8: &str = "X002";
pub const RESOURCE_LIMIT: &str = "X003";
pub const UNBOUND_PREFIX: &str = "X004";
pub const NOT_A_ROBOT: &str = "U001";
pub const MISSING_ROBOT_NAME: &str = "U002";
pub const INVALID_VERSION: &str = "U003";
pub const DUPLICATE_LINK: &str = "U004";
pub const DUPLICATE_JOINT: &str = "U005";
pub const DUPLICATE_MATERIAL: &str = "U006";
pub const MISSING_ATTRIBUTE: &str = "U007";
pub const UNKNOWN_JOINT_TYPE: &str = "U008";
pub const JOINT_MISSING_LINK: &str = "U009";
pub const MULTIPLE_PARENTS: &str = "U010";
pub const KINEMATIC_CYCLE: &str = "U011";
pub const NO_ROOT: &str = "U012";
pub const MULTIPLE_ROOTS: &str = "U013";
pub const NO_LINKS: &str = "U014";
pub const ZERO_AXIS: &str = "U015";
pub const NON_UNIT_AXIS: &str = "U016";
pub const MISSING_LIMIT: &str = "U017";
pub const LIMIT_ORDER: &str = "U018";
pub const NEGATIVE_LIMIT: &str = "U019";
pub const MIMIC_UNKNOWN_JOINT: &str = "U020";
pub const MIMIC_SELF: &str = "U021";
pub const MIMIC_CYCLE: &str = "U022";
pub const MIMIC_TYPE_MISMATCH: &str = "U023";
pub const INVALID_INERTIA: &str = "U024";
pub const NONPOSITIVE_MASS: &str = "U025";
pub const INVALID_NUMBER: &str = "U026";
pub const INVALID_GEOMETRY: &str = "U027";
pub const MESH_NOT_FOUND: &str = "U028";
pub const UNDEFINED_MATERIAL: &str = "U029";
pub const TRANSMISSION_UNKNOWN_JOINT: &str = "U030";

/// A file could not be read (not a rule: I/O errors exit with status 2).
pub const IO_ERROR: &str = "E001";

/// xacro expansion failed (the reference xacro rejects the input too).
pub const XACRO_ERROR: &str = "XA001";
/// A warning the reference xacro also prints (unknown attributes, …).
pub const XACRO_WARNING: &str = "XA002";
/// An `xacro:arg` that nothing reads.
pub const XACRO_UNUSED_ARG: &str = "XA003";
/// A property in a macro hides an outer one of the same name.
pub const XACRO_SHADOWED: &str = "XA004";
/// The expansion produced a robot without links or joints.
pub const XACRO_EMPTY: &str = "XA005";
/// A message from `xacro.message()` / `xacro.warning()` / `xacro.error()`.
pub const XACRO_MESSAGE: &str = "XA006";
