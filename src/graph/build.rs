//! The mechanism graph of paper §3(c): vertices, thin edges, pulley-pair edges.
#![allow(
    clippy::indexing_slicing,
    reason = "the graph's own vectors are sized from the mechanism, whose indices graph::validate checked before MechanismGraph::build runs (analyze calls them in that order)"
)]

use foldhash::HashMap;

use super::circuit::circuits;
use super::indices::Indices;
use super::mechanism::{Element, Mechanism};
use super::problem::Problem;
use super::tree::LinkTree;
use super::types::{MechanismGraph, PairEdge, Routing, ThinEdge, Vertex};
use super::validate::carrier_fault;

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
}

type Parts = (Vec<Vertex>, Vec<usize>, Vec<ThinEdge>);

fn vertices_and_edges(m: &Mechanism) -> Parts {
    // Sized for every pulley an idler (at most): not grown by doubling.
    let mut vertices: Vec<Vertex> = Vec::with_capacity(m.links.len() + m.pulleys.len());
    vertices.extend((0..m.links.len()).map(Vertex::Link));
    let mut thin: Vec<ThinEdge> = Vec::with_capacity(m.joints.len() + m.pulleys.len());
    thin.extend(m.joints.iter().enumerate().map(|(j, jt)| ThinEdge {
        joint: j,
        parent: jt.parent,
        child: jt.child,
    }));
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
    let windows: usize = m
        .elements
        .iter()
        .map(|el| match el {
            Element::Tendon(t) => t.wraps.len().saturating_sub(1),
            _ => 0,
        })
        .sum();
    let mut edges: Vec<PairEdge> = Vec::with_capacity(windows);
    // The parallel and the cross edge of each pulley pair (i, k): for the
    // first k that follows pulley i, in a slot of i's own (most pulleys
    // start one pair: an array indexed by pulley, in document order, no
    // hashing); further pairs of i in a seeded foldhash map. Only looked
    // up, never iterated: the edges keep their order of first use.
    let mut first: Vec<(usize, [Option<usize>; 2])> =
        vec![(usize::MAX, [None, None]); m.pulleys.len()];
    let mut more: HashMap<(usize, usize), [Option<usize>; 2]> = HashMap::default();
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
            let (this, other) = match r {
                Routing::Parallel => (0, 1),
                Routing::Cross => (1, 0),
            };
            let slot = match first.get_mut(i) {
                Some((at, slot)) if *at == k => slot,
                Some((at, slot)) if *at == usize::MAX => {
                    *at = k;
                    slot
                }
                _ => more.entry((i, k)).or_insert([None, None]),
            };
            if let Some(at) = slot[this] {
                edges[at].tendons.push(e);
                continue;
            }
            if let Some(at) = slot[other] {
                let first = edges[at].tendons.first().copied().unwrap_or(e);
                problems.push(Problem::OppositeRouting {
                    pulleys: [i, k],
                    tendons: [first, e],
                });
            }
            slot[this] = Some(edges.len());
            let carrier = m.joint(pk.joint).map_or(0, |j| j.parent);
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
                tendons: Indices::from([e].as_slice()),
            });
        }
    }
    edges
}
