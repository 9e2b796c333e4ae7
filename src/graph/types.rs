//! What the mechanism graph of paper §3(c) is: vertices, thin edges,
//! pulley-pair edges and their fundamental circuits. [`super::build`] makes
//! one, [`super::circuit`] finds its circuits.

use super::indices::Indices;
use super::tree::LinkTree;

/// A graph vertex: a link of the tree, or an idler pulley. A fixed pulley is its link's vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vertex {
    /// Link index.
    Link(usize),
    /// Pulley index of an idler.
    Idler(usize),
}

/// A turning pair, labelled by its axis: `child` turns about `joint` relative to `parent`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThinEdge {
    /// The axis (joint index) — the edge's level.
    pub joint: usize,
    /// Vertex of the parent link P(joint).
    pub parent: usize,
    /// Vertex of the child link or of the idler.
    pub child: usize,
}

/// Routing of a pulley pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Routing {
    /// Same senses: the double-line edge.
    Parallel,
    /// Opposite senses: the heavy edge.
    Cross,
}

/// One distinct pulley pair (double-line or heavy edge).
#[derive(Debug, Clone, PartialEq)]
pub struct PairEdge {
    /// Proximal then distal pulley.
    pub pulleys: [usize; 2],
    /// Senses of the two wraps in the first tendon using the pair.
    pub senses: [i8; 2],
    /// Axes (joint indices) of the two pulleys.
    pub axes: [usize; 2],
    /// Graph vertices of the two pulleys.
    pub vertices: [usize; 2],
    /// Parallel or cross.
    pub routing: Routing,
    /// The carrier link C(axes[0]) = P(axes[1]).
    pub carrier: usize,
    /// Element indices of the tendons over this pair, in document order.
    pub tendons: Indices<1>,
}

/// The graph of a validated mechanism.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismGraph {
    /// Links first (vertex l = link l), then idlers.
    pub vertices: Vec<Vertex>,
    /// Vertex of each pulley.
    pub pulley_vertex: Vec<usize>,
    /// One per joint (same index), then one per idler.
    pub thin_edges: Vec<ThinEdge>,
    /// Distinct pulley pairs in order of first use.
    pub pair_edges: Vec<PairEdge>,
    /// The f-circuit of each pair edge (same index).
    pub circuits: Vec<FCircuit>,
    /// The link tree.
    pub tree: LinkTree,
}

/// The f-circuit of one pair edge.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FCircuit {
    /// Index of the pair edge.
    pub pair: usize,
    /// Vertices of the tree path, from the proximal pulley's vertex to the distal one's.
    pub path: Indices<4>,
    /// Thin edges along the path (one fewer than `path`).
    pub edges: Indices<3>,
    /// The transfer vertex (the carrier), when characteristic (vi) holds.
    pub transfer: Option<usize>,
}

impl MechanismGraph {
    /// Number of idler pulleys.
    pub fn idlers(&self) -> usize {
        self.vertices.len() - self.tree.depth.len()
    }

    /// The paper's F = n − 1 − p (n vertices, p distinct pulley pairs).
    pub fn paper_dof(&self) -> i64 {
        self.vertices.len() as i64 - 1 - self.pair_edges.len() as i64
    }
}
