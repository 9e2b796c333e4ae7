//! Stable diagnostic codes. A code never changes meaning; a retired code
//! stays reserved. R: transmissions, S: suppressions and configuration, T: the tendon
//! extension and its analysis, U: URDF, X: XML; C (URDF writer), M (MJCF writer) and
//! P (report writers) are not lint rules.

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
// R: transmissions (ROS 1 `<transmission>`, ros2_control).
pub const TRANSMISSION_NO_HARDWARE_INTERFACE: &str = "R001";
pub const TRANSMISSION_ZERO_REDUCTION: &str = "R002";
pub const TRANSMISSION_DUPLICATE_ACTUATOR: &str = "R003";
pub const TRANSMISSION_UNKNOWN_ACTUATOR: &str = "R004";
pub const TRANSMISSION_UNKNOWN_PLUGIN: &str = "R005";
pub const TRANSMISSION_BAD_ROLES: &str = "R006";
pub const TRANSMISSION_JOINT_NOT_DECLARED: &str = "R007";
pub const MIMIC_JOINT_COMMANDED: &str = "R008";
pub const TRANSMISSION_DISAGREES: &str = "R009";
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
/// A path the folder walk had to skip (a folder it cannot read, a path too
/// long to open, a robot file whose name is not UTF-8): a warning, counted
/// in the summary, never a silent omission.
pub const PATH_SKIPPED: &str = "E002";

// M: the MJCF writer (`capstan convert --to mjcf`). Not lint rules: they
// come from the writer's own checks and repairs.
/// The writer refuses: the robot has errors that would make bad MJCF.
pub const MJCF_REFUSED: &str = "M001";
/// `--fix-inertia` repaired an impossible inertia tensor.
pub const MJCF_INERTIA_FIXED: &str = "M002";
/// `--fix-inertia` gave a massless moving body a small mass and inertia.
pub const MJCF_MASS_FIXED: &str = "M003";
/// A moving body has mass but no rotational inertia.
pub const MJCF_NO_INERTIA: &str = "M004";
/// A mesh file is missing, unreadable, or in a format MuJoCo cannot read
/// and capstan cannot convert.
pub const MJCF_MESH: &str = "M005";
/// A geom was left out (`--drop-missing-meshes`).
pub const MJCF_MESH_DROPPED: &str = "M006";
/// A URDF `<mimic>` has no MJCF equality (bad target or joint kind).
pub const MJCF_MIMIC_SKIPPED: &str = "M007";
/// A transmission has no MJCF actuator.
pub const MJCF_TRANSMISSION_SKIPPED: &str = "M008";
/// A URDF construct MJCF can only approximate (a non-root floating joint).
pub const MJCF_APPROXIMATED: &str = "M009";
/// A `package:///NAME/…` URI (empty package name) read as `package://NAME/…`.
pub const MJCF_EMPTY_PACKAGE: &str = "M010";
/// The output path is the input file.
pub const MJCF_OUTPUT_IS_INPUT: &str = "M011";
/// The tendon extension could not be analysed: no MJCF tendons written.
pub const MJCF_TENDONS_SKIPPED: &str = "M012";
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

// C: the URDF writer (`capstan convert --to urdf|yaml|json`). Not lint rules.
/// The writer refuses: the tendon extension has errors.
pub const URDF_REFUSED: &str = "C001";
/// A passive constraint ties a joint to several joints (or locks it):
/// `<mimic>` cannot say it.
pub const URDF_CONSTRAINT_NOT_MIMIC: &str = "C002";
/// A joint already has a `<mimic>` that the passive tendons contradict.
pub const URDF_MIMIC_KEPT: &str = "C003";
/// The output path is the input file.
pub const URDF_OUTPUT_IS_INPUT: &str = "C004";
/// `--in-place` on a file that is not plain URDF (xacro).
pub const URDF_IN_PLACE_NOT_URDF: &str = "C005";

// P: the report writers (`capstan analyze -o`, `capstan graph -o`). Not lint rules.
/// The output path is the input file.
pub const REPORT_OUTPUT_IS_INPUT: &str = "P001";
