//! The mechanism graph of paper §3(c): vertices, thin edges, pulley-pair edges.
#![allow(
    clippy::indexing_slicing,
    reason = "the graph's own vectors are sized from the mechanism, whose indices graph::validate checked before MechanismGraph::build runs (analyze calls them in that order)"
)]

use std::collections::HashMap;

use super::circuit::{FCircuit, circuits};
use super::mechanism::{Element, Mechanism};
use super::problem::Problem;
use super::tree::LinkTree;
use super::validate::carrier_fault;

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
    pub tendons: Vec<usize>,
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

impl MechanismGraph {
    /// Builds the graph of a mechanism that passed [`super::validate`] with no
    /// blocking problem, and checks the structural characteristics of §4.
    pub fn build(m: &Mechanism) -> Result<(MechanismGraph, Vec<Problem>), Vec<Problem>> {
        let tree = LinkTree::build(m)?;
        let (vertices, pulley_vertex, thin_edges) = vertices_and_edges(m);
        let mut problems = Vec::new();
        let pair_edges = pair_edges(m, &pulley_vertex, &mut problems);
        let mut graph = MechanismGraph {
            vertices,
            pulley_vertex,
            thin_edges,
            pair_edges,
            circuits: Vec::new(),
            tree,
        };
        graph.circuits = circuits(&graph, &mut problems);
        Ok((graph, problems))
    }

    /// Number of idler pulleys.
    pub fn idlers(&self) -> usize {
        self.vertices.len() - self.tree.depth.len()
    }

    /// The paper's F = n − 1 − p (n vertices, p distinct pulley pairs).
    pub fn paper_dof(&self) -> i64 {
        self.vertices.len() as i64 - 1 - self.pair_edges.len() as i64
    }
}

type Parts = (Vec<Vertex>, Vec<usize>, Vec<ThinEdge>);

fn vertices_and_edges(m: &Mechanism) -> Parts {
    let mut vertices: Vec<Vertex> = (0..m.links.len()).map(Vertex::Link).collect();
    let mut thin: Vec<ThinEdge> = m
        .joints
        .iter()
        .enumerate()
        .map(|(j, jt)| ThinEdge {
            joint: j,
            parent: jt.parent,
            child: jt.child,
        })
        .collect();
    let mut pulley_vertex = Vec::with_capacity(m.pulleys.len());
    for (p, pulley) in m.pulleys.iter().enumerate() {
        let v = match pulley.fixed_to {
            Some(link) => link,
            None => {
                vertices.push(Vertex::Idler(p));
                let parent = m.joint(pulley.joint).map_or(0, |j| j.parent);
                thin.push(ThinEdge {
                    joint: pulley.joint,
                    parent,
                    child: vertices.len() - 1,
                });
                vertices.len() - 1
            }
        };
        pulley_vertex.push(v);
    }
    (vertices, pulley_vertex, thin)
}

fn routing(s0: i8, s1: i8) -> Routing {
    if s0 == s1 {
        Routing::Parallel
    } else {
        Routing::Cross
    }
}

fn pair_edges(m: &Mechanism, pv: &[usize], problems: &mut Vec<Problem>) -> Vec<PairEdge> {
    let mut edges: Vec<PairEdge> = Vec::new();
    // Only looked up, never iterated: the edges keep their order of first use.
    let mut index: HashMap<(usize, usize, Routing), usize> = HashMap::new();
    for (e, element) in m.elements.iter().enumerate() {
        let Element::Tendon(t) = element else {
            continue;
        };
        for w in t.wraps.windows(2) {
            if super::budget::tick() {
                return edges;
            }
            let (i, k) = (w[0].pulley, w[1].pulley);
            if carrier_fault(m, i, k).is_some() {
                continue;
            }
            let (Some(pi), Some(pk)) = (m.pulley(i), m.pulley(k)) else {
                continue;
            };
            let r = routing(w[0].sense, w[1].sense);
            if let Some(&at) = index.get(&(i, k, r)) {
                edges[at].tendons.push(e);
                continue;
            }
            let other = if r == Routing::Parallel {
                Routing::Cross
            } else {
                Routing::Parallel
            };
            if let Some(&at) = index.get(&(i, k, other)) {
                let first = edges[at].tendons.first().copied().unwrap_or(e);
                problems.push(Problem::OppositeRouting {
                    pulleys: [i, k],
                    tendons: [first, e],
                });
            }
            let carrier = m.joint(pk.joint).map_or(0, |j| j.parent);
            index.insert((i, k, r), edges.len());
            edges.push(PairEdge {
                pulleys: [i, k],
                senses: [w[0].sense, w[1].sense],
                axes: [pi.joint, pk.joint],
                vertices: [
                    pv.get(i).copied().unwrap_or(0),
                    pv.get(k).copied().unwrap_or(0),
                ],
                routing: r,
                carrier,
                tendons: vec![e],
            });
        }
    }
    edges
}
