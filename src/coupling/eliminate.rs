//! From the graph to input rows and constraints, by elimination.

use nalgebra::DMatrix;

use super::equations::{PairEquation, pair_equation};
use super::idlers::{IdlerSolution, solve};
use super::linalg::{REL_TOL, Rref, rref};
use super::sparse::{SparseRow, merge, to_dense};
use crate::graph::{Element, Mechanism, MechanismGraph, Problem, TendonKind, TendonSpec};

/// What drives an input row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// An open tendon: pulls only.
    Open,
    /// An endless tendon: both ways.
    Endless,
    /// A direct joint drive: both ways.
    Drive,
}

/// One input: an actuated tendon or a drive.
#[derive(Debug, Clone, PartialEq)]
pub struct InputRow {
    /// Index into `Mechanism::elements`.
    pub element: usize,
    /// Open, endless or drive.
    pub kind: InputKind,
    /// σ_first·R_first for tendons (metres), 1 for drives: the A_rot row is `row / scale`.
    pub scale: f64,
    /// Displacement row s = row·θ (metres per radian; unit row for a drive), sparse by θ column.
    pub row: SparseRow,
}

/// The eliminated system.
#[derive(Debug, Clone, PartialEq)]
pub struct Elimination {
    /// Joint index of each θ column.
    pub theta: Vec<usize>,
    /// Inputs in document order.
    pub inputs: Vec<InputRow>,
    /// Independent constraint rows C (reduced row echelon form, θ columns).
    pub constraints: DMatrix<f64>,
    /// Rank of the pulley-pair equations over θ and ψ.
    pub pair_rank: usize,
    /// Unanchored inputs.
    pub problems: Vec<Problem>,
}

/// Joints reached by a wrap or a drive, revolute only, in document order.
pub fn theta_joints(m: &Mechanism) -> Vec<usize> {
    let mut reached = vec![false; m.joints.len()];
    let mut mark = |j: usize| {
        if let Some(r) = reached.get_mut(j) {
            *r = true;
        }
    };
    for element in &m.elements {
        match element {
            Element::Tendon(t) => t
                .wraps
                .iter()
                .filter_map(|w| m.pulley(w.pulley))
                .for_each(|p| mark(p.joint)),
            Element::Drive { joint, .. } => mark(*joint),
        }
    }
    (0..m.joints.len())
        .filter(|&j| reached[j] && m.joints[j].revolute)
        .collect()
}

/// Eliminates the idlers of validated mechanism `m` with graph `g`.
pub fn eliminate(m: &Mechanism, g: &MechanismGraph) -> Elimination {
    let theta = theta_joints(m);
    let mut col = vec![None; m.joints.len()];
    for (c, &j) in theta.iter().enumerate() {
        col[j] = Some(c);
    }
    // Sized up front (at most one equation per pair edge): collected from
    // a filter, the list of 500,000 equations of 80 bytes grew by doubling.
    let mut eqs: Vec<PairEquation> = Vec::with_capacity(g.pair_edges.len());
    eqs.extend(
        g.pair_edges
            .iter()
            .take_while(|_| !super::budget::tick())
            .filter_map(|e| pair_equation(m, e, &col)),
    );
    let sol = solve(&eqs, m.pulleys.len(), theta.len());
    let reduced = reduce(&sol, theta.len());
    let constraints = constraint_matrix(&reduced, sol.free, theta.len());
    let mut problems = Vec::new();
    let mut inputs = Vec::new();
    for (e, element) in m.elements.iter().enumerate() {
        if super::budget::tick() {
            break;
        }
        let input = match element {
            Element::Drive { joint, .. } => col.get(*joint).copied().flatten().map(|c| InputRow {
                element: e,
                kind: InputKind::Drive,
                scale: 1.0,
                row: vec![(c, 1.0)],
            }),
            Element::Tendon(t) if m.is_passive(t) => None,
            Element::Tendon(t) => tendon_input(m, t, &col, &sol).map(|(scale, row)| {
                let (row, anchored) = substitute_free(row, &reduced, sol.free, theta.len());
                if !anchored {
                    problems.push(Problem::Unanchored { tendon: e });
                }
                let kind = if t.kind == TendonKind::Open {
                    InputKind::Open
                } else {
                    InputKind::Endless
                };
                InputRow {
                    element: e,
                    kind,
                    scale,
                    row,
                }
            }),
        };
        inputs.extend(input);
    }
    let pair_rank = sol.determining + reduced.rank();
    Elimination {
        theta,
        inputs,
        constraints,
        pair_rank,
        problems,
    }
}

/// (σR of the first wrap, displacement row over θ and z).
fn tendon_input(
    m: &Mechanism,
    t: &TendonSpec,
    col: &[Option<usize>],
    sol: &IdlerSolution,
) -> Option<(f64, SparseRow)> {
    let first = t.wraps.first()?;
    let pulley = m.pulley(first.pulley)?;
    let scale = f64::from(first.sense) * pulley.radius;
    let phi = if t.wraps.len() == 1 {
        vec![(col.get(pulley.joint).copied().flatten()?, 1.0)]
    } else {
        sol.expand(first.pulley)?
    };
    Some((
        scale,
        phi.into_iter().map(|(c, v)| (c, scale * v)).collect(),
    ))
}

/// Residual rows over [z | θ] (free variables first), reduced.
fn reduce(sol: &IdlerSolution, n_theta: usize) -> Rref {
    let width = sol.free + n_theta;
    let reorder = |v: usize| {
        if v < n_theta {
            sol.free + v
        } else {
            v - n_theta
        }
    };
    if !super::budget::reserve(sol.residuals.len(), width) {
        return Rref {
            ncols: width,
            rows: Vec::new(),
            pivots: Vec::new(),
        };
    }
    let mut dense = DMatrix::zeros(sol.residuals.len(), width);
    for (r, row) in sol.residuals.iter().enumerate() {
        for &(v, x) in row {
            dense[(r, reorder(v))] += x;
        }
    }
    rref(&dense)
}

/// The rows of the reduced residuals with no free variable, restricted to θ.
fn constraint_matrix(reduced: &Rref, free: usize, n_theta: usize) -> DMatrix<f64> {
    let rows: Vec<&Vec<f64>> = reduced
        .rows
        .iter()
        .zip(&reduced.pivots)
        .filter(|&(_, &p)| p >= free)
        .map(|(r, _)| r)
        .collect();
    if !super::budget::reserve(rows.len(), n_theta) {
        return DMatrix::zeros(0, n_theta);
    }
    DMatrix::from_fn(rows.len(), n_theta, |i, j| rows[i][free + j])
}

/// Replaces free variables that the residuals determine; reports whether any remain.
fn substitute_free(
    row: SparseRow,
    reduced: &Rref,
    free: usize,
    n_theta: usize,
) -> (SparseRow, bool) {
    if row.iter().all(|&(v, _)| v < n_theta) {
        return (row, true);
    }
    let scale = row.iter().fold(0.0_f64, |a, t| a.max(t.1.abs()));
    let reordered: SparseRow = merge(
        row.iter()
            .map(|&(v, x)| (if v < n_theta { free + v } else { v - n_theta }, x))
            .collect(),
    );
    let mut d = to_dense(&reordered, free + n_theta);
    for (r, &p) in reduced.rows.iter().zip(&reduced.pivots) {
        if p < free && d[p] != 0.0 {
            let f = d[p];
            d.iter_mut().zip(r).for_each(|(x, &y)| *x -= f * y);
        }
    }
    let anchored = d[..free]
        .iter()
        .all(|x| x.abs() <= REL_TOL * scale.max(f64::MIN_POSITIVE));
    let out = (0..n_theta)
        .map(|c| (c, d[free + c]))
        .filter(|t| t.1 != 0.0)
        .collect();
    (out, anchored)
}
