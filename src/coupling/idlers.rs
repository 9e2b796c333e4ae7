//! Elimination of the idler rotations ψ from the pair equations.
//!
//! Idlers and equations form a graph (an equation joins the one or two idlers
//! it mentions). Starting from equations with a single idler (anchored on a
//! fixed pulley) and walking outwards, each equation that meets an unknown
//! idler defines it lazily as `ψ = scale·ψ_base + Σ terms`; an equation whose
//! idlers are all known becomes a residual row in θ (a constraint, possibly
//! zero). A component that no fixed pulley anchors gets a free variable z at
//! its first idler. Expressions are only expanded (by walking the base chain)
//! for inputs and residuals, so a tendon of w wraps costs O(w).

use super::equations::{PairEquation, Terms};
use super::sparse::{SparseRow, merge};

#[derive(Debug, Clone)]
enum Node {
    Unknown,
    Known {
        base: Option<usize>,
        scale: f64,
        terms: Terms,
    },
}

/// Result of solving for the idlers. Variables: θ columns `0..n_theta`, then
/// free variables `n_theta + z`.
#[derive(Debug)]
pub(crate) struct IdlerSolution {
    nodes: Vec<Node>,
    /// Residual rows (constraints on θ and z).
    pub residuals: Vec<SparseRow>,
    /// Equations that determined an idler (each independent).
    pub determining: usize,
    /// Number of free variables.
    pub free: usize,
}

impl IdlerSolution {
    /// ψ of `pulley` as a sparse row over θ and z (`None` if not an idler with equations).
    pub fn expand(&self, pulley: usize) -> Option<SparseRow> {
        let mut out = Vec::new();
        let (mut cur, mut mul) = (Some(pulley), 1.0);
        let mut steps = 0usize;
        while let Some(p) = cur {
            let Some(Node::Known { base, scale, terms }) = self.nodes.get(p) else {
                return None;
            };
            out.extend(terms.iter().map(|&(c, v)| (c, mul * v)));
            mul *= scale;
            cur = *base;
            steps += 1;
            if steps > self.nodes.len() {
                return None;
            }
        }
        Some(merge(out))
    }

    fn combine(&self, eq: &PairEquation) -> Option<SparseRow> {
        let mut out: Vec<(usize, f64)> = eq.theta.as_slice().to_vec();
        for &(p, c) in &eq.idlers {
            out.extend(self.expand(p)?.into_iter().map(|(v, x)| (v, c * x)));
        }
        Some(merge(out))
    }
}

/// Solves the equations for the idlers of `pulleys` pulleys, θ having `n_theta` columns.
pub(crate) fn solve(eqs: &[PairEquation], pulleys: usize, n_theta: usize) -> IdlerSolution {
    // The equations of each idler, flat (`adj[start[p]..start[p + 1]]`, in
    // equation order): one allocation, not one vector per pulley.
    let mut start = vec![0usize; pulleys + 1];
    for eq in eqs {
        for &(p, _) in &eq.idlers {
            if let Some(s) = start.get_mut(p + 1) {
                *s += 1;
            }
        }
    }
    for p in 0..pulleys {
        start[p + 1] += start[p];
    }
    let mut fill = start.clone();
    let mut adj = vec![0usize; start[pulleys]];
    for (e, eq) in eqs.iter().enumerate() {
        for &(p, _) in &eq.idlers {
            if let Some(f) = fill.get_mut(p) {
                adj[*f] = e;
                *f += 1;
            }
        }
    }
    let mut s = Walker {
        eqs,
        start,
        adj,
        done: vec![false; eqs.len()],
        sol: IdlerSolution {
            nodes: vec![Node::Unknown; pulleys],
            residuals: Vec::new(),
            determining: 0,
            free: 0,
        },
        queue: Vec::new(),
    };
    for (e, eq) in eqs.iter().enumerate() {
        if eq.idlers.len() <= 1 && !s.done[e] {
            s.visit(e);
            s.walk();
        }
    }
    for p in 0..pulleys {
        if matches!(s.sol.nodes[p], Node::Unknown) && s.start[p] < s.start[p + 1] {
            let z = n_theta + s.sol.free;
            s.sol.free += 1;
            let mut terms = Terms::default();
            terms.push((z, 1.0));
            s.sol.nodes[p] = Node::Known {
                base: None,
                scale: 0.0,
                terms,
            };
            s.queue.push(p);
            s.walk();
        }
    }
    s.sol
}

struct Walker<'a> {
    eqs: &'a [PairEquation],
    /// Where each pulley's equations start in `adj` (`pulleys + 1` entries).
    start: Vec<usize>,
    adj: Vec<usize>,
    done: Vec<bool>,
    sol: IdlerSolution,
    queue: Vec<usize>,
}

impl Walker<'_> {
    fn known(&self, p: usize) -> bool {
        matches!(self.sol.nodes.get(p), Some(Node::Known { .. }))
    }

    fn walk(&mut self) {
        while let Some(p) = self.queue.pop() {
            if super::budget::tick() {
                self.queue.clear();
                return;
            }
            let (from, to) = (self.start[p], self.start[p + 1]);
            for k in from..to {
                let e = self.adj[k];
                if !self.done[e] {
                    self.visit(e);
                }
            }
        }
    }

    /// Uses equation `e`: defines its one unknown idler, or records a residual.
    fn visit(&mut self, e: usize) {
        self.done[e] = true;
        let eq = &self.eqs[e];
        let mut unknown = Terms::default();
        for &(p, c) in &eq.idlers {
            if !self.known(p) {
                unknown.push((p, c));
            }
        }
        match unknown.as_slice() {
            [] => {
                if let Some(row) = self.sol.combine(eq) {
                    self.sol.residuals.push(row);
                }
            }
            &[(u, cu)] => {
                let base = eq.idlers.iter().find(|&&(p, _)| p != u).copied();
                let mut terms = Terms::default();
                for &(c, v) in &eq.theta {
                    terms.push((c, -v / cu));
                }
                let node = match base {
                    Some((b, cb)) => Node::Known {
                        base: Some(b),
                        scale: -cb / cu,
                        terms: terms.merged(),
                    },
                    None => Node::Known {
                        base: None,
                        scale: 0.0,
                        terms: terms.merged(),
                    },
                };
                self.sol.nodes[u] = node;
                self.sol.determining += 1;
                self.queue.push(u);
            }
            _ => self.done[e] = false,
        }
    }
}
