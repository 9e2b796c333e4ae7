//! Problems found in a [`Mechanism`](super::Mechanism), as structured values
//! carrying indices so a reader can map them back to file spans.

use std::fmt;

/// Where a bad reference was written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Site {
    /// `joints[joint]` (its parent or child link).
    Joint(usize),
    /// `pulleys[pulley]` (its joint or `fixed_to` link).
    Pulley(usize),
    /// Wrap `wrap` of the tendon at `elements[element]`.
    Wrap {
        /// Element index of the tendon.
        element: usize,
        /// Wrap index within the tendon.
        wrap: usize,
    },
    /// The drive at `elements[element]`.
    Drive(usize),
}

/// What a bad index was meant to refer to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// A link.
    Link,
    /// A joint.
    Joint,
    /// A pulley.
    Pulley,
}

/// Why two consecutive wraps have no carrier (paper §4, characteristic vi).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CarrierFault {
    /// Both pulleys turn about the same axis.
    SameAxis,
    /// The axes are adjacent but listed distal first.
    DistalFirst,
    /// No link holds both axes.
    NotAdjacent,
}

/// Which actuator attribute is out of range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActuatorField {
    /// `reduction` (finite, > 0).
    Reduction,
    /// `max_tension` (finite, > 0).
    MaxTension,
    /// `max_torque` (finite, > 0).
    MaxTorque,
}

/// How serious a problem is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// The description is suspicious but the analysis is meaningful.
    Warning,
    /// The description is wrong.
    Error,
}

/// One problem. Tendon and drive positions are indices into `Mechanism::elements`.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// An index that is out of range.
    BadIndex {
        site: Site,
        target: Target,
        index: usize,
    },
    /// A joint whose parent and child are the same link.
    JointSelfLoop { joint: usize },
    /// A link that is the child of two joints (§4 ii: thin edges form no circuit).
    LinkHasTwoParents {
        link: usize,
        first: usize,
        second: usize,
    },
    /// The tree has no root link (every link has a parent) — §4 ii.
    NoRoot,
    /// More than one link has no parent (the chain is not one tree) — §4 ii.
    SeveralRoots { roots: Vec<usize> },
    /// Links not reachable from the root (they sit on a cycle of joints) — §4 ii.
    Unreachable { links: Vec<usize> },
    /// Radius not finite or not > 0.
    BadRadius { pulley: usize, radius: f64 },
    /// A pulley on a joint that is not revolute/continuous (§4 v: no turning pair).
    PulleyOnNonRevolute { pulley: usize, joint: usize },
    /// `fixed_to` is neither the parent nor the child of the pulley's joint.
    FixedToNotOnJoint { pulley: usize, link: usize },
    /// A drive on a joint that is not revolute/continuous.
    DriveOnNonRevolute { drive: usize, joint: usize },
    /// A tendon with no wrap.
    EmptyRoute { tendon: usize },
    /// A sense other than +1 or -1.
    BadSense {
        tendon: usize,
        wrap: usize,
        sense: i8,
    },
    /// A single wrap not on a pulley fixed to its joint's child link.
    SingleWrapNotFixedToChild { tendon: usize, pulley: usize },
    /// Wraps `wrap - 1` and `wrap` have no carrier (§4 vi).
    NoCarrier {
        tendon: usize,
        wrap: usize,
        fault: CarrierFault,
    },
    /// An open tendon whose last pulley is an idler: nothing anchors it.
    EndsOnIdler { tendon: usize, pulley: usize },
    /// A passive tendon (first pulley fixed) that carries an actuator.
    PassiveWithActuator { tendon: usize },
    /// An actuator attribute out of range.
    BadActuator {
        tendon: usize,
        field: ActuatorField,
        value: f64,
    },
    /// Two tendons wrap the same pulley pair with opposite routing: the joint locks.
    OppositeRouting {
        pulleys: [usize; 2],
        tendons: [usize; 2],
    },
    /// A pulley pair whose two pulleys are the same graph vertex: its f-circuit
    /// has no thin edge (§4 iii) and its equation is void.
    DegeneratePair { pulleys: [usize; 2], vertex: usize },
    /// An f-circuit with no transfer vertex (§4 vi).
    NoTransferVertex { pulleys: [usize; 2] },
    /// A pulley pair that closes no f-circuit (§4 iv).
    MissingCircuit { pulleys: [usize; 2] },
    /// The pulley-pair equations are dependent (special proportions, §2 iii / §4 i):
    /// the rank count `dof` differs from the paper's F = n − 1 − p.
    DependentPairs { dof: i64, paper_dof: i64 },
    /// An actuated tendon whose input is not determined by the joint angles
    /// (a loop of idlers that nothing anchors).
    Unanchored { tendon: usize },
    /// The mechanism is not controllable; `direction` is the certificate x (θ order).
    NotControllable { direction: Vec<f64> },
    /// A numerical procedure gave up (iteration limit); `what` names it.
    Numerical { what: &'static str },
    /// The analysis ran past its wall-clock limit (`--max-analysis-time`)
    /// and was stopped; nothing else it found is reported.
    OutOfTime { limit_ms: u64 },
    /// The dense matrices of the analysis would take `needed_bytes`, over
    /// its memory limit (`--max-analysis-memory`); it was stopped before
    /// allocating them and nothing else it found is reported.
    OutOfMemory { limit_bytes: u64, needed_bytes: u64 },
}

impl Problem {
    /// Stable machine-readable code.
    pub fn code(&self) -> &'static str {
        use Problem::*;
        match self {
            BadIndex { .. } => "bad-index",
            JointSelfLoop { .. } => "joint-self-loop",
            LinkHasTwoParents { .. } => "link-two-parents",
            NoRoot => "no-root",
            SeveralRoots { .. } => "several-roots",
            Unreachable { .. } => "joint-cycle",
            BadRadius { .. } => "bad-radius",
            PulleyOnNonRevolute { .. } => "pulley-non-revolute",
            FixedToNotOnJoint { .. } => "fixed-to-not-on-joint",
            DriveOnNonRevolute { .. } => "drive-non-revolute",
            EmptyRoute { .. } => "empty-route",
            BadSense { .. } => "bad-sense",
            SingleWrapNotFixedToChild { .. } => "single-wrap-not-fixed",
            NoCarrier { .. } => "no-carrier",
            EndsOnIdler { .. } => "ends-on-idler",
            PassiveWithActuator { .. } => "passive-with-actuator",
            BadActuator { .. } => "bad-actuator",
            OppositeRouting { .. } => "opposite-routing",
            DegeneratePair { .. } => "degenerate-pair",
            NoTransferVertex { .. } => "no-transfer-vertex",
            MissingCircuit { .. } => "missing-circuit",
            DependentPairs { .. } => "dependent-pairs",
            Unanchored { .. } => "unanchored",
            NotControllable { .. } => "not-controllable",
            Numerical { .. } => "numerical",
            OutOfTime { .. } => "out-of-time",
            OutOfMemory { .. } => "out-of-memory",
        }
    }

    /// Error or warning.
    pub fn severity(&self) -> Severity {
        match self {
            Problem::DependentPairs { .. } | Problem::DegeneratePair { .. } => Severity::Warning,
            _ => Severity::Error,
        }
    }

    /// Findings that only a finished analysis can make (verdicts from the
    /// coupling matrices); dropped when the analysis was stopped early.
    pub fn needs_complete_analysis(&self) -> bool {
        use Problem::*;
        matches!(
            self,
            DependentPairs { .. } | Unanchored { .. } | NotControllable { .. } | Numerical { .. }
        )
    }

    /// True when the analysis cannot go on past this problem.
    pub fn blocks_analysis(&self) -> bool {
        use Problem::*;
        !matches!(
            self,
            EndsOnIdler { .. }
                | PassiveWithActuator { .. }
                | BadActuator { .. }
                | OppositeRouting { .. }
                | DegeneratePair { .. }
                | DependentPairs { .. }
                | Unanchored { .. }
                | NotControllable { .. }
                | Numerical { .. }
        )
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Problem::*;
        match self {
            BadIndex { .. }
            | JointSelfLoop { .. }
            | LinkHasTwoParents { .. }
            | NoRoot
            | SeveralRoots { .. }
            | Unreachable { .. } => self.fmt_structure(f),
            BadRadius { .. }
            | PulleyOnNonRevolute { .. }
            | FixedToNotOnJoint { .. }
            | DriveOnNonRevolute { .. } => self.fmt_mounts(f),
            EmptyRoute { .. }
            | BadSense { .. }
            | SingleWrapNotFixedToChild { .. }
            | NoCarrier { .. }
            | EndsOnIdler { .. }
            | PassiveWithActuator { .. }
            | BadActuator { .. }
            | OppositeRouting { .. } => self.fmt_routes(f),
            DegeneratePair { .. }
            | NoTransferVertex { .. }
            | MissingCircuit { .. }
            | DependentPairs { .. }
            | Unanchored { .. }
            | NotControllable { .. }
            | Numerical { .. }
            | OutOfTime { .. }
            | OutOfMemory { .. } => self.fmt_graph(f),
        }
    }
}

impl Problem {
    /// The chain is not one tree, or an index is bad.
    fn fmt_structure(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Problem::*;
        match self {
            BadIndex {
                site,
                target,
                index,
            } => write!(
                f,
                "{site:?} refers to {target:?} #{index}, which does not exist"
            ),
            JointSelfLoop { joint } => write!(f, "joint #{joint} connects a link to itself"),
            LinkHasTwoParents {
                link,
                first,
                second,
            } => {
                write!(
                    f,
                    "link #{link} is the child of joints #{first} and #{second}; the chain must be a tree"
                )
            }
            NoRoot => write!(f, "every link has a parent joint: the chain has no root"),
            SeveralRoots { roots } => write!(
                f,
                "links {roots:?} have no parent: the chain must be one tree"
            ),
            Unreachable { links } => write!(
                f,
                "links {links:?} lie on a cycle of joints, not reachable from the root"
            ),
            _ => Ok(()),
        }
    }

    /// Pulleys and drives.
    fn fmt_mounts(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Problem::*;
        match self {
            BadRadius { pulley, radius } => write!(
                f,
                "pulley #{pulley} has radius {radius}; give a finite radius > 0"
            ),
            PulleyOnNonRevolute { pulley, joint } => {
                write!(
                    f,
                    "pulley #{pulley} is on joint #{joint}, which is not revolute or continuous"
                )
            }
            FixedToNotOnJoint { pulley, link } => {
                write!(
                    f,
                    "pulley #{pulley} is fixed to link #{link}, which is neither parent nor child of its joint"
                )
            }
            DriveOnNonRevolute { drive, joint } => write!(
                f,
                "drive #{drive} is on joint #{joint}, which is not revolute"
            ),
            _ => Ok(()),
        }
    }

    /// Tendon routes.
    fn fmt_routes(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Problem::*;
        match self {
            EmptyRoute { tendon } => write!(f, "tendon #{tendon} has no wrap"),
            BadSense {
                tendon,
                wrap,
                sense,
            } => write!(
                f,
                "tendon #{tendon} wrap {wrap} has sense {sense}; use + or -"
            ),
            SingleWrapNotFixedToChild { tendon, pulley } => write!(
                f,
                "tendon #{tendon} has a single wrap on pulley #{pulley}, which is not fixed to its joint's child link"
            ),
            NoCarrier {
                tendon,
                wrap,
                fault,
            } => {
                write!(
                    f,
                    "tendon #{tendon}: wraps {} and {wrap} have no carrier ({fault:?})",
                    wrap.saturating_sub(1)
                )
            }
            EndsOnIdler { tendon, pulley } => {
                write!(
                    f,
                    "open tendon #{tendon} ends on idler #{pulley}; end it on a pulley fixed to a link"
                )
            }
            PassiveWithActuator { tendon } => {
                write!(
                    f,
                    "tendon #{tendon} starts on a fixed pulley (passive) but has an actuator"
                )
            }
            BadActuator {
                tendon,
                field,
                value,
            } => write!(
                f,
                "tendon #{tendon}: actuator {field:?} = {value} is out of range"
            ),
            OppositeRouting { pulleys, tendons } => write!(
                f,
                "tendons #{} and #{} wrap pulleys {pulleys:?} with opposite routing, which locks the joint",
                tendons[0], tendons[1]
            ),
            _ => Ok(()),
        }
    }

    /// The graph, the verdicts and the limits.
    fn fmt_graph(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Problem::*;
        match self {
            DegeneratePair { pulleys, vertex } => {
                write!(
                    f,
                    "pulleys {pulleys:?} are both the graph vertex #{vertex}: the pair does nothing"
                )
            }
            NoTransferVertex { pulleys } => write!(
                f,
                "the f-circuit of pulleys {pulleys:?} has no transfer vertex"
            ),
            MissingCircuit { pulleys } => write!(f, "pulleys {pulleys:?} close no f-circuit"),
            DependentPairs { dof, paper_dof } => write!(
                f,
                "the pulley pairs are dependent: {dof} degrees of freedom, where F = n - 1 - p gives {paper_dof}"
            ),
            Unanchored { tendon } => write!(
                f,
                "tendon #{tendon}: its input is not determined by the joint angles"
            ),
            NotControllable { direction } => {
                write!(
                    f,
                    "not controllable: no inputs can resist the joint direction {direction:?}"
                )
            }
            Numerical { what } => write!(f, "numerical procedure gave up: {what}"),
            OutOfTime { limit_ms } => {
                write!(
                    f,
                    "the analysis ran longer than {limit_ms} ms and was stopped"
                )
            }
            OutOfMemory {
                limit_bytes,
                needed_bytes,
            } => write!(
                f,
                "the analysis needs at least {needed_bytes} bytes of dense matrices, over its limit of {limit_bytes}, and was stopped"
            ),

            _ => Ok(()),
        }
    }
}
