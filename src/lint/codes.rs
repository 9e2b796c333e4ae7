//! Stable diagnostic codes. A code never changes meaning; a retired code
//! stays reserved. S: suppressions and configuration, T: the tendon
//! extension and its analysis, U: URDF, X: XML.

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
pub const INVALID_SUPPRESSION: &str = "S001";
pub const TENDON_UNKNOWN_NAME: &str = "T001";
pub const PULLEY_BAD_RADIUS: &str = "T002";
pub const TENDON_BAD_ATTRIBUTE: &str = "T003";
pub const TENDON_DUPLICATE_NAME: &str = "T004";
pub const TENDON_JOINT_NOT_REVOLUTE: &str = "T005";
pub const PULLEY_FIXED_TO_NOT_ON_JOINT: &str = "T006";
pub const TENDON_EMPTY_ROUTE: &str = "T007";
pub const TENDON_SINGLE_WRAP_NOT_FIXED: &str = "T008";
pub const TENDON_NO_CARRIER: &str = "T009";
pub const TENDON_END_NOT_ANCHORED: &str = "T010";
pub const PASSIVE_TENDON_WITH_ACTUATOR: &str = "T011";
pub const TENDON_OPPOSITE_ROUTING: &str = "T012";
pub const LINK_PULLEY_NOT_COAXIAL: &str = "T013";
pub const NOT_CONTROLLABLE: &str = "T014";
pub const TENDON_CHAIN_NOT_TREE: &str = "T015";
pub const DEGENERATE_PULLEY_PAIR: &str = "T016";
pub const DEPENDENT_PULLEY_PAIRS: &str = "T017";

/// A file could not be read (not a rule: I/O errors exit with status 2).
pub const IO_ERROR: &str = "E001";
