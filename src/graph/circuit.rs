//! Fundamental circuits (paper §4 iii–vi): the tree path closing each pulley
//! pair and its transfer vertex.
#![allow(
    clippy::indexing_slicing,
    reason = "the graph's own vectors are sized from the mechanism, whose indices graph::validate checked before MechanismGraph::build runs (analyze calls them in that order)"
)]

use super::indices::Indices;
use super::problem::Problem;
use super::types::{FCircuit, MechanismGraph, Vertex};

/// Parent thin edge and depth of every vertex.
struct VertexTree {
    parent_edge: Vec<Option<usize>>,
    depth: Vec<usize>,
}

fn vertex_tree(g: &MechanismGraph) -> VertexTree {
    let links = g.tree.depth.len();
    let mut parent_edge: Vec<Option<usize>> = g.tree.parent_joint.clone();
    let mut depth = g.tree.depth.clone();
    parent_edge.resize(g.vertices.len(), None);
    depth.resize(g.vertices.len(), 0);
    for (e, edge) in g.thin_edges.iter().enumerate() {
        if edge.child >= links && edge.child < parent_edge.len() {
            parent_edge[edge.child] = Some(e);
            depth[edge.child] = g.tree.depth.get(edge.parent).map_or(0, |d| d + 1);
        }
    }
    VertexTree { parent_edge, depth }
}

impl VertexTree {
    fn up(&self, g: &MechanismGraph, v: usize) -> Option<(usize, usize)> {
        let e = (*self.parent_edge.get(v)?)?;
        Some((e, g.thin_edges.get(e)?.parent))
    }

    /// Tree path from `u` to `v`: vertices and edges, inline when short;
    /// `s` is scratch space for the two halves.
    fn path(
        &self,
        g: &MechanismGraph,
        u: usize,
        v: usize,
        s: &mut Scratch,
    ) -> Option<(Indices<4>, Indices<3>)> {
        let (mut a, mut b) = (u, v);
        for h in [&mut s.va, &mut s.ea, &mut s.vb, &mut s.eb] {
            h.clear();
        }
        s.va.push(a);
        s.vb.push(b);
        let depth = |x: usize| self.depth.get(x).copied().unwrap_or(0);
        while a != b {
            if depth(a) >= depth(b) {
                let (e, p) = self.up(g, a)?;
                s.ea.push(e);
                s.va.push(p);
                a = p;
            } else {
                let (e, p) = self.up(g, b)?;
                s.eb.push(e);
                s.vb.push(p);
                b = p;
            }
        }
        s.vb.pop();
        let va = s.va.iter().chain(s.vb.iter().rev()).copied().collect();
        let ea = s.ea.iter().chain(s.eb.iter().rev()).copied().collect();
        Some((va, ea))
    }
}

/// Reused buffers of [`VertexTree::path`] and [`circuits`].
#[derive(Default)]
struct Scratch {
    va: Vec<usize>,
    ea: Vec<usize>,
    vb: Vec<usize>,
    eb: Vec<usize>,
    levels: Vec<usize>,
}

/// The f-circuit of every pair edge, with problems for characteristics (iii), (iv), (vi).
pub(crate) fn circuits(g: &MechanismGraph, problems: &mut Vec<Problem>) -> Vec<FCircuit> {
    let vt = vertex_tree(g);
    let mut out = Vec::with_capacity(g.pair_edges.len());
    let mut s = Scratch::default();
    for (k, pair) in g.pair_edges.iter().enumerate() {
        if super::budget::tick() {
            break;
        }
        let [u, v] = pair.vertices;
        let Some((path, edges)) = vt.path(g, u, v, &mut s) else {
            problems.push(Problem::MissingCircuit {
                pulleys: pair.pulleys,
            });
            continue;
        };
        if edges.is_empty() {
            problems.push(Problem::DegeneratePair {
                pulleys: pair.pulleys,
                vertex: u,
            });
        }
        s.levels.clear();
        s.levels.extend(
            edges
                .iter()
                .filter_map(|&e| g.thin_edges.get(e).map(|t| t.joint)),
        );
        let transfer = transfer_vertex(&path, &s.levels, pair.carrier);
        if transfer.is_none() {
            problems.push(Problem::NoTransferVertex {
                pulleys: pair.pulleys,
            });
        }
        out.push(FCircuit {
            pair: k,
            path,
            edges,
            transfer,
        });
    }
    out
}

/// A vertex of `path` with all edges on one side at one level and all on the
/// other side at another level; the carrier when it qualifies.
///
/// Linear in the path: a split point s qualifies when `levels[..s]` and
/// `levels[s..]` are each of one level and differ at the split, so only the
/// ends of the first and last runs of equal levels can qualify.
pub fn transfer_vertex(path: &[usize], levels: &[usize], carrier: usize) -> Option<usize> {
    if levels.is_empty() {
        return path.first().copied();
    }
    // Length of the leading run of equal levels and start of the trailing one.
    let lead = levels.iter().take_while(|&&l| l == levels[0]).count();
    let last = levels[levels.len() - 1];
    let trail = levels.len() - levels.iter().rev().take_while(|&&l| l == last).count();
    let mut candidates: [Option<usize>; 3] = [None; 3];
    if lead == levels.len() {
        // One level throughout: both ends qualify (s = 0 and s = len).
        candidates[0] = Some(0);
        candidates[2] = Some(levels.len());
    } else if trail == lead {
        // Exactly two runs: the split between them.
        candidates[1] = Some(lead);
    }
    let vertices = candidates
        .iter()
        .flatten()
        .filter_map(|&s| path.get(s).copied());
    vertices
        .clone()
        .find(|&v| v == carrier)
        .or_else(|| vertices.clone().next())
}

/// True when vertex `v` of `g` is the link `link`.
pub fn is_link(g: &MechanismGraph, v: usize, link: usize) -> bool {
    g.vertices.get(v) == Some(&Vertex::Link(link))
}
