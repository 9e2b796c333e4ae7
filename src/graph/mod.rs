//! The mechanism graph of Tsai & Lee (1988) §3–4: links and idler pulleys as
//! vertices, turning pairs as thin edges labelled by axis, pulley pairs as
//! double-line (parallel) or heavy (cross) edges, fundamental circuits and the
//! structural characteristics of §4. Pure data; no file format.

pub mod budget;
mod build;
mod circuit;
mod indices;
mod mechanism;
mod problem;
mod tree;
mod types;
mod validate;

pub use circuit::{is_link, transfer_vertex};
pub use indices::Indices;
pub use mechanism::{
    ActuatorSpec, ChainJoint, Element, Mechanism, PulleySpec, TendonKind, TendonSpec, Wrap,
};
pub use problem::{ActuatorField, CarrierFault, Problem, Severity, Site, Target};
pub use tree::LinkTree;
pub use types::{FCircuit, MechanismGraph, PairEdge, Routing, ThinEdge, Vertex};
pub use validate::validate;

/// Degrees of freedom, counted two ways (§4 i).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dof {
    /// Moving joints plus idler pulleys.
    pub turning_pairs: usize,
    /// Rank of the pulley-pair equations (Eq. 1 with Eq. 2 substituted).
    pub pair_rank: usize,
    /// `turning_pairs − pair_rank`.
    pub dof: i64,
    /// The paper's F = n − 1 − p.
    pub paper_dof: i64,
}

impl Dof {
    /// Counts for graph `g` of mechanism `m` given the rank of its pair equations.
    pub fn new(m: &Mechanism, g: &MechanismGraph, pair_rank: usize) -> Dof {
        let turning_pairs = m.joints.len() + g.idlers();
        Dof {
            turning_pairs,
            pair_rank,
            dof: turning_pairs as i64 - pair_rank as i64,
            paper_dof: g.paper_dof(),
        }
    }
}
