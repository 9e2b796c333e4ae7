//! The registry of stable diagnostic codes. A code never changes meaning; a
//! retired code stays reserved. R: transmissions, S: suppressions and
//! configuration, T: the tendon extension and its analysis, U: URDF, X: XML,
//! XA: xacro; C (URDF writer), M (MJCF writer), P (report writers) and E (I/O)
//! are not lint rules.
//!
//! Each code declares, once, its [`Severity`], its [`Status`] and what a
//! finding with it does to each output ([`Effect`] per [`Output`]). A
//! [`Diagnostic`](super::Diagnostic) is built from its code
//! ([`Diagnostic::new`](super::Diagnostic::new)), so its severity is the
//! declared one; the writers ask the code whether a finding blocks them.
//! Changing what one rule does to an output is an edit of its line here.

use super::Severity;
use std::fmt;

/// Whether a code is settled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Preview,
    Stable,
    Deprecated,
}

impl Status {
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Preview => "preview",
            Status::Stable => "stable",
            Status::Deprecated => "deprecated",
        }
    }
}

/// An output a finding can affect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    /// `convert --to mjcf`.
    Mjcf,
    /// `convert --to urdf`.
    Urdf,
    /// `convert --to yaml` (the controller parameter file).
    Yaml,
}

/// A `convert` flag that repairs a finding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flag {
    /// `--fix-inertia`: impossible inertias and massless moving bodies.
    FixInertia,
    /// `--skip-bad-meshes`: leave out geoms whose mesh cannot be read.
    SkipBadMeshes,
}

impl Flag {
    /// The flag as typed on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Flag::FixInertia => "--fix-inertia",
            Flag::SkipBadMeshes => "--skip-bad-meshes",
        }
    }
}

/// A part of an output that a writer can leave out for a finding.
///
/// Parts other than [`Part::RobotName`] and [`Part::LaterMaterials`] are
/// found through the finding's [`Anchor`](super::Anchor): the element it is
/// about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Part {
    /// The actuator of the transmission the finding is about, or of every
    /// transmission on the joint it is about.
    Actuator,
    /// The `<visual>` the finding is in.
    Visual,
    /// The colour of the visual the finding is about.
    Colour,
    /// The `<limit>` of the joint the finding is about: no `range`, no
    /// `actuatorfrcrange` (the joint is written unlimited).
    Limit,
    /// The equality constraint of the mimic joint the finding is about.
    Equality,
    /// The robot's name (the model is named after the file).
    RobotName,
    /// The later definitions of a material defined twice (the first is used).
    LaterMaterials,
    /// A passive constraint no `<mimic>` can say (URDF).
    Constraint,
    /// A visual's `<material>` elements after its first (the first is used).
    ExtraMaterials,
}

impl Part {
    /// What is left out, as the docs and warnings say it.
    pub fn describe(self) -> &'static str {
        match self {
            Part::Actuator => "the actuator of that transmission (or of that joint)",
            Part::Visual => "that visual",
            Part::Colour => "that visual's colour",
            Part::Limit => "that joint's limit (written unlimited)",
            Part::Equality => "that mimic's equality constraint",
            Part::RobotName => "the robot's name (the model is named after the file)",
            Part::LaterMaterials => "the later definitions of the material",
            Part::Constraint => "that passive constraint",
            Part::ExtraMaterials => "the visual's later `<material>` elements (the first is used)",
        }
    }

    /// Whether the part is found through the finding's anchor (else it is
    /// one of the whole document).
    pub fn anchored(self) -> bool {
        !matches!(
            self,
            Part::RobotName | Part::LaterMaterials | Part::Constraint | Part::ExtraMaterials
        )
    }
}

/// What an error with a code does to one output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// The output would be refused by its consumer or wrong: not written.
    Blocks,
    /// Blocks unless the flag is given, which repairs it (with a warning).
    Repairable(Flag),
    /// Written, leaving out the part (of one of these kinds) that the
    /// finding is about; the finding is shown as a warning naming it. A
    /// finding about no such part (a bad number in a joint's origin rather
    /// than in a transmission) blocks.
    Degrades(&'static [Part]),
    /// No effect on the output.
    None,
}

impl Effect {
    /// Whether an error with this effect stops the output whatever it is
    /// about, given whether each repair flag is on (a [`Effect::Degrades`]
    /// finding stops it only when the writer finds no part to leave out).
    pub fn blocks(self, flag_on: impl Fn(Flag) -> bool) -> bool {
        match self {
            Effect::Blocks => true,
            Effect::Repairable(f) => !flag_on(f),
            Effect::Degrades(_) | Effect::None => false,
        }
    }

    /// The effect as docs/rules.md states it.
    pub fn describe(self) -> String {
        match self {
            Effect::Blocks => "blocks (not written)".into(),
            Effect::Repairable(f) => format!("blocks unless `{}` repairs it", f.as_str()),
            Effect::Degrades(parts) => {
                let what: Vec<&str> = parts.iter().map(|p| p.describe()).collect();
                let mut s = format!("degrades: leaves out {}", what.join(", or "));
                if parts.iter().any(|p| p.anchored()) {
                    s.push_str("; a finding elsewhere blocks");
                }
                s
            }
            Effect::None => "none".into(),
        }
    }
}

/// What the registry holds for one code.
#[derive(Debug)]
pub struct Info {
    id: &'static str,
    severity: Severity,
    /// A second severity some findings of the code are emitted at (named in
    /// the declaration's comment).
    also: Option<Severity>,
    status: Status,
    mjcf: Effect,
    urdf: Effect,
    yaml: Effect,
}

/// A stable diagnostic code: one entry of the registry.
#[derive(Clone, Copy)]
pub struct Code(&'static Info);

impl Code {
    /// The code as printed (`U024`).
    pub fn as_str(self) -> &'static str {
        self.0.id
    }

    /// The declared severity.
    pub fn severity(self) -> Severity {
        self.0.severity
    }

    /// The second severity some of its findings have, if any.
    pub fn also(self) -> Option<Severity> {
        self.0.also
    }

    pub fn status(self) -> Status {
        self.0.status
    }

    /// What an error with this code does to `out`.
    pub fn effect(self, out: Output) -> Effect {
        match out {
            Output::Mjcf => self.0.mjcf,
            Output::Urdf => self.0.urdf,
            Output::Yaml => self.0.yaml,
        }
    }

    /// Whether `code` starts with `prefix` (a selector such as `U` or `T01`).
    pub fn starts_with(self, prefix: &str) -> bool {
        self.0.id.starts_with(prefix)
    }

    /// The code of `id` (exact, case-insensitive).
    pub fn find(id: &str) -> Option<Code> {
        ALL.iter()
            .copied()
            .find(|c| c.0.id.eq_ignore_ascii_case(id))
    }

    /// Every code, in registry order.
    pub fn all() -> &'static [Code] {
        ALL
    }
}

impl PartialEq for Code {
    fn eq(&self, other: &Code) -> bool {
        self.0.id == other.0.id
    }
}

impl Eq for Code {}

impl PartialOrd for Code {
    fn partial_cmp(&self, other: &Code) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Code {
    fn cmp(&self, other: &Code) -> std::cmp::Ordering {
        self.0.id.cmp(other.0.id)
    }
}

impl std::hash::Hash for Code {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.0.id.hash(h);
    }
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.0.id)
    }
}

impl fmt::Debug for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0.id)
    }
}

impl serde::Serialize for Code {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.0.id)
    }
}

/// An error blocks MJCF unless declared otherwise; lesser findings never do.
const fn mjcf_default(s: Severity) -> Effect {
    match s {
        Severity::Error => Effect::Blocks,
        Severity::Warning | Severity::Info => Effect::None,
    }
}

macro_rules! pick {
    ($v:expr ; $d:expr) => {
        $v
    };
    (; $d:expr) => {
        $d
    };
}

/// Declares the codes: `NAME = "ID", Severity [, also: Severity]
/// [, mjcf: Effect] [, urdf: Effect] [, yaml: Effect];`. Unstated effects:
/// MJCF blocks on an error, URDF and YAML are not affected.
macro_rules! codes {
    ($(
        $(#[doc = $doc:literal])*
        $name:ident = $id:literal, $sev:ident
        $(, also: $also:ident)?
        $(, mjcf: $mjcf:expr)?
        $(, urdf: $urdf:expr)?
        $(, yaml: $yaml:expr)?
        ;
    )*) => {
        $(
            $(#[doc = $doc])*
            pub const $name: Code = Code(&Info {
                id: $id,
                severity: Severity::$sev,
                also: pick!($(Some(Severity::$also))? ; None),
                status: Status::Stable,
                mjcf: pick!($($mjcf)? ; mjcf_default(Severity::$sev)),
                urdf: pick!($($urdf)? ; Effect::None),
                yaml: pick!($($yaml)? ; Effect::None),
            });
        )*
        static ALL: &[Code] = &[$($name),*];
    };
}

use Effect::{Blocks, Degrades, Repairable};
use Flag::{FixInertia, SkipBadMeshes};

/// A joint limit MJCF cannot use: the joint is written without it.
const NO_RANGE: Effect = Degrades(&[Part::Limit]);
/// A mimic MJCF cannot write: no equality for it.
const NO_EQUALITY: Effect = Degrades(&[Part::Equality]);
/// A transmission or ros2_control finding: MJCF has no ros2_control, so at
/// most that actuator is left out.
const NO_ACTUATOR: Effect = Degrades(&[Part::Actuator]);
/// A defect inside a transmission or a visual leaves that out; elsewhere it
/// blocks.
const IN_PART: Effect = Degrades(&[Part::Actuator, Part::Visual]);
/// An error that stops the tendon analysis stops every output built on it.
const NO_ANALYSIS: Effect = Blocks;

codes! {
    /// The file is not well-formed XML.
    XML_SYNTAX = "X001", Error, urdf: Blocks, yaml: Blocks;
    /// The file is not UTF-8 text.
    NOT_UTF8 = "X002", Error, urdf: Blocks, yaml: Blocks;
    /// A resource limit was hit (`docs/limits.md`).
    RESOURCE_LIMIT = "X003", Error, urdf: Blocks, yaml: Blocks;
    /// A namespace prefix is not declared.
    UNBOUND_PREFIX = "X004", Warning;
    /// A check was not run because its input is past the bound that keeps
    /// its work finite (`docs/limits.md`): every output is written.
    CHECK_NOT_RUN = "X005", Warning;
    /// The root is not `<robot>`.
    NOT_A_ROBOT = "U001", Error, urdf: Blocks, yaml: Blocks;
    /// The model is named after the file.
    MISSING_ROBOT_NAME = "U002", Error, mjcf: Degrades(&[Part::RobotName]);
    INVALID_VERSION = "U003", Error;
    DUPLICATE_LINK = "U004", Error;
    DUPLICATE_JOINT = "U005", Error;
    /// The first definition is used. Also a warning: a `<visual>`'s
    /// material that redefines a registered name with another colour
    /// (urdfdom draws the first, MuJoCo the visual's own).
    DUPLICATE_MATERIAL = "U006", Error, also: Warning, mjcf: Degrades(&[Part::LaterMaterials]);
    MISSING_ATTRIBUTE = "U007", Error, mjcf: IN_PART;
    UNKNOWN_JOINT_TYPE = "U008", Error;
    JOINT_MISSING_LINK = "U009", Error;
    MULTIPLE_PARENTS = "U010", Error;
    KINEMATIC_CYCLE = "U011", Error;
    NO_ROOT = "U012", Error;
    /// Each root becomes a top-level body.
    MULTIPLE_ROOTS = "U013", Error, mjcf: Effect::None;
    NO_LINKS = "U014", Error;
    ZERO_AXIS = "U015", Error;
    /// The writer normalises the axis.
    NON_UNIT_AXIS = "U016", Warning, mjcf: Effect::None;
    MISSING_LIMIT = "U017", Error, mjcf: NO_RANGE;
    LIMIT_ORDER = "U018", Error, mjcf: NO_RANGE;
    NEGATIVE_LIMIT = "U019", Error, mjcf: NO_RANGE;
    MIMIC_UNKNOWN_JOINT = "U020", Error, mjcf: NO_EQUALITY;
    MIMIC_SELF = "U021", Error, mjcf: NO_EQUALITY;
    MIMIC_CYCLE = "U022", Error, mjcf: NO_EQUALITY;
    /// A warning: the equality is written as the mimic says (the writer's
    /// own M007 skips one on a fixed, planar or floating joint).
    MIMIC_TYPE_MISMATCH = "U023", Warning, mjcf: Effect::None;
    INVALID_INERTIA = "U024", Error, mjcf: Repairable(FixInertia);
    /// Also a warning: a virtual link (no mass and no collision geometry at
    /// or below it). Its warnings still need `--fix-inertia` for MJCF:
    /// MuJoCo refuses a massless moving body.
    NONPOSITIVE_MASS = "U025", Error, also: Warning, mjcf: Repairable(FixInertia);
    INVALID_NUMBER = "U026", Error, mjcf: IN_PART;
    /// Also a warning: a `<geometry>` with a second shape (it is ignored).
    INVALID_GEOMETRY = "U027", Error, also: Warning, mjcf: Degrades(&[Part::Visual]);
    /// The MJCF writer resolves meshes itself (M005, M006).
    /// Also a warning: `package:///NAME/…` (empty authority), read as
    /// `package://NAME/…` as Pinocchio does.
    MESH_NOT_FOUND = "U028", Error, also: Warning, mjcf: Effect::None;
    UNDEFINED_MATERIAL = "U029", Error, mjcf: Degrades(&[Part::Colour]);
    TRANSMISSION_UNKNOWN_JOINT = "U030", Error, mjcf: NO_ACTUATOR;
    /// The MJCF writer uses the visual's inline colour (MuJoCo needs no name
    /// when there is one).
    MATERIAL_WITHOUT_NAME = "U031", Error, mjcf: Effect::None;
    /// The MJCF writer uses the first, as urdfdom does.
    REPEATED_MATERIAL = "U032", Error, mjcf: Degrades(&[Part::ExtraMaterials]);
    MASS_WITHOUT_INERTIA = "U033", Error, mjcf: Repairable(FixInertia);
    /// The MJCF (and URDF) output is written from the expansion.
    UNEXPANDED_XACRO = "U034", Error, mjcf: Effect::None;
    /// MJCF has capsules.
    CAPSULE_GEOMETRY = "U035", Warning;
    // R: transmissions (ROS 1 `<transmission>`, ros2_control).
    TRANSMISSION_NO_HARDWARE_INTERFACE = "R001", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_ZERO_REDUCTION = "R002", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_DUPLICATE_ACTUATOR = "R003", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_UNKNOWN_ACTUATOR = "R004", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_UNKNOWN_PLUGIN = "R005", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_BAD_ROLES = "R006", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_JOINT_NOT_DECLARED = "R007", Error, mjcf: NO_ACTUATOR;
    MIMIC_JOINT_COMMANDED = "R008", Error, mjcf: NO_ACTUATOR;
    TRANSMISSION_DISAGREES = "R009", Error, mjcf: NO_ACTUATOR;
    INVALID_SUPPRESSION = "S001", Error;
    // T: the tendon extension. Reader errors leave the analysis incomplete,
    // so nothing built on it (URDF, parameters) is written.
    TENDON_UNKNOWN_NAME = "T001", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    PULLEY_BAD_RADIUS = "T002", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_BAD_ATTRIBUTE = "T003", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_DUPLICATE_NAME = "T004", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_JOINT_NOT_REVOLUTE = "T005", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    PULLEY_FIXED_TO_NOT_ON_JOINT = "T006", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_EMPTY_ROUTE = "T007", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_SINGLE_WRAP_NOT_FIXED = "T008", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_NO_CARRIER = "T009", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_END_NOT_ANCHORED = "T010", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    PASSIVE_TENDON_WITH_ACTUATOR = "T011", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    TENDON_OPPOSITE_ROUTING = "T012", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    LINK_PULLEY_NOT_COAXIAL = "T013", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    /// A verdict, not a defect of the description: every output is written
    /// (the warning names the unresisted direction).
    NOT_CONTROLLABLE = "T014", Error, mjcf: Effect::None;
    TENDON_CHAIN_NOT_TREE = "T015", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    DEGENERATE_PULLEY_PAIR = "T016", Warning;
    DEPENDENT_PULLEY_PAIRS = "T017", Warning;
    // T018-T022: version 1.1 (springs, elastic tendons, position control).
    BAD_STIFFNESS = "T018", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    SPRING_BAD_JOINT = "T019", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    DUPLICATE_SPRING = "T020", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    POSITION_WITHOUT_STIFFNESS = "T021", Error, urdf: NO_ANALYSIS, yaml: NO_ANALYSIS;
    /// The spring is written to MJCF; the analysis has no column for it.
    SPRING_OUTSIDE_ANALYSIS = "T022", Warning;
    /// A spatial route that lifts off a pulley inside the joint limits: the
    /// MJCF is written, the tendon follows A only over the contact range.
    TENDON_LIFTS_OFF = "T023", Warning;
    /// A straight tendon segment passes through the collision geometry of a
    /// link other than its carrier and its pulleys' links, at some sampled
    /// configuration within the limits: every output is written.
    TENDON_CLEARANCE = "T024", Warning;

    /// A file could not be read (not a rule: I/O errors exit with status 2).
    IO_ERROR = "E001", Error, urdf: Blocks, yaml: Blocks;
    /// A path the folder walk had to skip (a folder it cannot read, a path
    /// too long to open, a robot file whose name is not UTF-8): a warning,
    /// counted in the summary, never a silent omission.
    PATH_SKIPPED = "E002", Warning;

    // M: the MJCF writer (`capstan convert --to mjcf`). Not lint rules: they
    // come from the writer's own checks and repairs.
    /// The writer refuses: the robot has errors that would make bad MJCF.
    MJCF_REFUSED = "M001", Error;
    /// `--fix-inertia` repaired an impossible inertia tensor.
    MJCF_INERTIA_FIXED = "M002", Warning;
    /// `--fix-inertia` gave a massless moving body a small mass and inertia.
    MJCF_MASS_FIXED = "M003", Warning;
    /// A moving body has mass but no rotational inertia.
    MJCF_NO_INERTIA = "M004", Error, mjcf: Repairable(FixInertia);
    /// A mesh file is missing, unreadable, or in a format MuJoCo cannot read
    /// and capstan cannot convert.
    MJCF_MESH = "M005", Error, mjcf: Repairable(SkipBadMeshes);
    /// A geom was left out (`--drop-missing-meshes`).
    MJCF_MESH_DROPPED = "M006", Warning;
    /// A URDF `<mimic>` has no MJCF equality (bad target or joint kind).
    MJCF_MIMIC_SKIPPED = "M007", Warning;
    /// A transmission has no MJCF actuator.
    MJCF_TRANSMISSION_SKIPPED = "M008", Warning;
    /// A URDF construct MJCF can only approximate (a non-root floating joint).
    MJCF_APPROXIMATED = "M009", Warning;
    /// A `package:///NAME/…` URI (empty package name) read as `package://NAME/…`.
    MJCF_EMPTY_PACKAGE = "M010", Warning;
    /// The output path is the input file.
    MJCF_OUTPUT_IS_INPUT = "M011", Error;
    /// The tendon extension could not be analysed: no MJCF tendons written.
    MJCF_TENDONS_SKIPPED = "M012", Warning;
    /// `--tendons spatial`: a tendon without a route stays a fixed tendon.
    MJCF_TENDON_NOT_ROUTED = "M013", Warning;
    /// xacro expansion failed (the reference xacro rejects the input too).
    XACRO_ERROR = "XA001", Error, urdf: Blocks, yaml: Blocks;
    /// A warning the reference xacro also prints (unknown attributes, …).
    XACRO_WARNING = "XA002", Warning;
    /// An `xacro:arg` that nothing reads.
    XACRO_UNUSED_ARG = "XA003", Warning;
    /// A property in a macro hides an outer one of the same name.
    XACRO_SHADOWED = "XA004", Warning;
    /// The expansion produced a robot without links or joints.
    XACRO_EMPTY = "XA005", Warning;
    /// A message from `xacro.message()` (info) / `xacro.error()` (a warning:
    /// it does not stop the expansion).
    XACRO_MESSAGE = "XA006", Info, also: Warning;

    // C: the URDF writer (`capstan convert --to urdf|yaml|json`). Not lint rules.
    /// The writer refuses: the tendon extension has errors.
    URDF_REFUSED = "C001", Error, urdf: Blocks, yaml: Blocks;
    /// A passive constraint ties a joint to several joints (or locks it):
    /// `<mimic>` cannot say it.
    URDF_CONSTRAINT_NOT_MIMIC = "C002", Warning, urdf: Degrades(&[Part::Constraint]);
    /// A joint already has a `<mimic>` that the passive tendons contradict.
    URDF_MIMIC_KEPT = "C003", Warning, urdf: Degrades(&[Part::Constraint]);
    /// The output path is the input file.
    URDF_OUTPUT_IS_INPUT = "C004", Error;
    /// `--in-place` on a file that is not plain URDF (xacro).
    URDF_IN_PLACE_NOT_URDF = "C005", Error;
    /// An underactuated coupling (motions set by springs, not by the
    /// inputs) is no fixed ratio: no `<mimic>` says it; the controller
    /// parameters (`--to yaml`) carry G and H.
    URDF_UNDERACTUATED_NOT_MIMIC = "C006", Warning, urdf: Degrades(&[Part::Constraint]);

    // P: the report writers (`capstan analyze -o`, `capstan graph -o`). Not lint rules.
    /// The output path is the input file.
    REPORT_OUTPUT_IS_INPUT = "P001", Error;
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn codes_are_unique_and_found_by_id() {
        let mut seen = BTreeSet::new();
        for c in Code::all() {
            assert!(seen.insert(c.as_str()), "duplicate code {c}");
            assert_eq!(Code::find(&c.as_str().to_ascii_lowercase()), Some(*c));
            assert_ne!(
                c.also(),
                Some(c.severity()),
                "{c}: `also` repeats the severity"
            );
        }
        assert_eq!(Code::find("U999"), None);
    }

    #[test]
    fn only_errors_block() {
        for c in Code::all() {
            if c.severity() != Severity::Error {
                for out in [Output::Mjcf, Output::Urdf, Output::Yaml] {
                    assert!(
                        !c.effect(out).blocks(|_| false),
                        "{c} is a {} and cannot block {out:?}",
                        c.severity().as_str()
                    );
                }
            }
        }
    }

    #[test]
    fn a_repair_flag_unblocks_only_its_codes() {
        let on = |f: Flag| f == FixInertia;
        assert!(!INVALID_INERTIA.effect(Output::Mjcf).blocks(on));
        assert!(INVALID_INERTIA.effect(Output::Mjcf).blocks(|_| false));
        assert!(MJCF_MESH.effect(Output::Mjcf).blocks(on));
        assert!(DUPLICATE_LINK.effect(Output::Mjcf).blocks(on));
        assert!(!MULTIPLE_ROOTS.effect(Output::Mjcf).blocks(|_| false));
    }
}
