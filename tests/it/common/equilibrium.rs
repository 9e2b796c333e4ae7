//! An independent reference of the equilibria of spec §6 (version 1.1),
//! written for tests only and apart from src/: dense KKT solves of the
//! minimisations the spec states, in the spec's conventions (θ the joint
//! angles, s = a·θ the length drawn out at a tendon's first end, a tension
//! f > 0 pulls and loads the joints with aᵀf).
//!
//! - Force inputs: min ½(θ−θ₀)ᵀK(θ−θ₀) − Σ f a·θ.
//! - Elastic tendons under position actuators: + ½ k (s_cmd − a·θ)², the
//!   tension k (s_cmd − a·θ); on an open tendon only while that is ≥ 0.
//! - Inextensible tendons held at a length: a·θ = s (open: a·θ ≥ s, the
//!   tension the multiplier, ≥ 0).
//! - Passive constraints C θ = 0 throughout.
//!
//! Slack open tendons: every taut/slack split of the open position inputs
//! is solved (2^m small KKT systems) and the split whose solution is
//! consistent (taut ones pull, slack ones are slack) is the equilibrium —
//! the problem is convex, so every consistent split gives the same θ.
//! G = N (NᵀKN)⁻¹ Nᵀ Aᵀ and H = ∂θ/∂s are computed by their own formulas
//! ([`compliance`], [`posture_map`]) so that tests can hold them against
//! the KKT solve ([`command_jacobian`]).
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};

/// A tension (N) below −this is a push: the split is inconsistent.
pub const TOL_TENSION: f64 = 1e-9;
/// A length (m) more than this past its command is inconsistent.
pub const TOL_LENGTH: f64 = 1e-12;
/// The KKT matrix is singular below this ratio of singular values.
const TOL_RANK: f64 = 1e-12;

/// How an input is held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// A force actuator: the tension (N) or, for a drive, the torque
    /// (N·m). On an open tendon a negative value is held as 0, as MuJoCo's
    /// `ctrlrange="0 …"` holds it.
    Force(f64),
    /// A position actuator pulling through an elastic tendon: the
    /// commanded length `s` (m) and the tendon's `stiffness` (N/m).
    Elastic { s: f64, stiffness: f64 },
    /// An inextensible tendon held at length s (m).
    Length(f64),
}

/// One input: its row of A (a drive: the unit row), whether it can only
/// pull, and its command.
#[derive(Clone, Debug)]
pub struct Input {
    pub row: DVector<f64>,
    pub open: bool,
    pub command: Command,
}

impl Input {
    /// An open input held by position can go slack.
    fn unilateral(&self) -> bool {
        self.open && !matches!(self.command, Command::Force(_))
    }

    /// The force a force input applies (open: never negative).
    fn held(&self, f: f64) -> f64 {
        if self.open { f.max(0.0) } else { f }
    }
}

/// The statics of one mechanism under one set of commands.
#[derive(Clone, Debug)]
pub struct Problem {
    /// Spring stiffness per joint of θ (0 where there is none).
    pub stiffness: DVector<f64>,
    /// Spring rest angle per joint of θ.
    pub rest: DVector<f64>,
    /// Passive constraints, one row each (may have no rows).
    pub constraints: DMatrix<f64>,
    pub inputs: Vec<Input>,
}

impl Problem {
    /// Springs only: no constraints, no inputs.
    pub fn new(stiffness: &[f64], rest: &[f64]) -> Problem {
        assert_eq!(stiffness.len(), rest.len(), "one rest angle per stiffness");
        Problem {
            stiffness: DVector::from_column_slice(stiffness),
            rest: DVector::from_column_slice(rest),
            constraints: DMatrix::zeros(0, stiffness.len()),
            inputs: Vec::new(),
        }
    }

    /// Adds the passive constraint row·θ = 0.
    pub fn constraint(mut self, row: &[f64]) -> Problem {
        let n = self.n();
        assert_eq!(row.len(), n, "constraint row length");
        let p = self.constraints.nrows();
        self.constraints = self.constraints.insert_row(p, 0.0);
        for (j, v) in row.iter().enumerate() {
            self.constraints[(p, j)] = *v;
        }
        self
    }

    /// Adds an input with this row of A.
    pub fn input(mut self, row: &[f64], open: bool, command: Command) -> Problem {
        assert_eq!(row.len(), self.n(), "input row length");
        self.inputs.push(Input {
            row: DVector::from_column_slice(row),
            open,
            command,
        });
        self
    }

    /// Number of joints in θ.
    pub fn n(&self) -> usize {
        self.stiffness.len()
    }

    /// The input rows stacked (one row per input).
    pub fn rows(&self) -> DMatrix<f64> {
        let mut a = DMatrix::zeros(self.inputs.len(), self.n());
        for (i, inp) in self.inputs.iter().enumerate() {
            a.set_row(i, &inp.row.transpose());
        }
        a
    }
}

/// The equilibrium of a [`Problem`].
#[derive(Clone, Debug)]
pub struct Equilibrium {
    pub theta: DVector<f64>,
    /// Per input: the tension (torque for a drive) it carries at rest.
    pub tension: Vec<f64>,
    /// Per input: a·θ (for a tendon: s, its drawn-out length).
    pub length: Vec<f64>,
    /// Per input: false for an open position input that went slack (and
    /// an open force input held at 0).
    pub taut: Vec<bool>,
    /// How many taut/slack splits were consistent (more than one only at
    /// a tie, where a tension is exactly 0; they agree on θ).
    pub consistent_splits: usize,
}

/// One linear system: the KKT matrix of a taut/slack split and its
/// right-hand side.
struct System {
    matrix: DMatrix<f64>,
    rhs: DVector<f64>,
    /// Per equality row after the n joint rows: the input it holds (None:
    /// a constraint) and the norm it was divided by.
    rows: Vec<(Option<usize>, f64)>,
}

/// An orthonormal basis of the row space of `c` (rows).
pub fn row_basis(c: &DMatrix<f64>) -> Vec<DVector<f64>> {
    let (range, _) = split_spaces(c);
    range
}

/// An orthonormal basis of {x : c x = 0} as the columns of an n × d matrix
/// (the identity when `c` has no rows).
pub fn null_basis(c: &DMatrix<f64>) -> DMatrix<f64> {
    let (_, null) = split_spaces(c);
    let n = c.ncols();
    let mut out = DMatrix::zeros(n, null.len());
    for (k, v) in null.iter().enumerate() {
        out.set_column(k, v);
    }
    out
}

/// (row space, null space) of `c`, each an orthonormal list: the right
/// singular vectors of `c` (padded with zero rows to be at least square, so
/// that there are n of them), split at σ > 1e-10 σ_max.
fn split_spaces(c: &DMatrix<f64>) -> (Vec<DVector<f64>>, Vec<DVector<f64>>) {
    let (p, n) = c.shape();
    let mut padded = DMatrix::zeros(p.max(n), n);
    padded.view_mut((0, 0), (p, n)).copy_from(c);
    let svd = padded.svd(false, true);
    let (Some(v_t), sv) = (svd.v_t, svd.singular_values) else {
        return (Vec::new(), Vec::new());
    };
    let top = sv.iter().fold(0.0_f64, |m, v| m.max(*v));
    let (mut range, mut null) = (Vec::new(), Vec::new());
    for (k, sigma) in sv.iter().enumerate() {
        let v = v_t.row(k).transpose();
        if top > 0.0 && *sigma > 1e-10 * top {
            range.push(v);
        } else {
            null.push(v);
        }
    }
    (range, null)
}

/// The KKT system of `p` with `taut[i]` saying which inputs hold:
/// [H −Eᵀ; E 0] [θ; μ] = [r; e], H = K + Σ k a aᵀ over taut elastic
/// inputs, r = Kθ₀ + Σ f a + Σ k s a, E the constraints' row basis and the
/// taut length inputs (each row scaled to norm 1).
fn system(p: &Problem, taut: &[bool]) -> System {
    let n = p.n();
    let mut h = DMatrix::from_diagonal(&p.stiffness);
    let mut r = p.stiffness.component_mul(&p.rest);
    let mut eq: Vec<(DVector<f64>, f64, Option<usize>, f64)> = row_basis(&p.constraints)
        .into_iter()
        .map(|v| (v, 0.0, None, 1.0))
        .collect();
    for (i, inp) in p.inputs.iter().enumerate() {
        match inp.command {
            Command::Force(f) => r += &inp.row * inp.held(f),
            _ if !taut[i] => {}
            Command::Elastic { s, stiffness } => {
                h += &inp.row * inp.row.transpose() * stiffness;
                r += &inp.row * (stiffness * s);
            }
            Command::Length(s) => {
                let norm = inp.row.norm();
                eq.push((&inp.row / norm, s / norm, Some(i), norm));
            }
        }
    }
    let size = n + eq.len();
    let mut matrix = DMatrix::zeros(size, size);
    matrix.view_mut((0, 0), (n, n)).copy_from(&h);
    let mut rhs = DVector::zeros(size);
    rhs.rows_mut(0, n).copy_from(&r);
    for (k, (row, e, _, _)) in eq.iter().enumerate() {
        for j in 0..n {
            matrix[(n + k, j)] = row[j];
            matrix[(j, n + k)] = -row[j];
        }
        rhs[n + k] = *e;
    }
    let rows = eq.into_iter().map(|(_, _, i, norm)| (i, norm)).collect();
    System { matrix, rhs, rows }
}

/// Solves `m x = b`, or None when `m` is singular (a direction no spring,
/// elastic tendon or held length resists, or dependent held lengths).
fn solve_dense(m: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let sv = m.clone().svd(false, false).singular_values;
    let (lo, hi) = sv.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
        (lo.min(*v), hi.max(*v))
    });
    if m.nrows() > 0 && (lo.is_nan() || lo <= TOL_RANK * hi) {
        return None;
    }
    m.clone().lu().solve(b)
}

/// θ and the per-input tensions of one split, or None when singular.
fn solve_split(p: &Problem, taut: &[bool]) -> Option<(DVector<f64>, Vec<f64>)> {
    let sys = system(p, taut);
    let n = p.n();
    let x = solve_dense(
        &sys.matrix,
        &DMatrix::from_column_slice(sys.rhs.len(), 1, sys.rhs.as_slice()),
    )?;
    let theta = DVector::from_fn(n, |i, _| x[(i, 0)]);
    let mut tension: Vec<f64> = p
        .inputs
        .iter()
        .enumerate()
        .map(|(i, inp)| match inp.command {
            Command::Force(f) => inp.held(f),
            Command::Elastic { s, stiffness } if taut[i] => stiffness * (s - inp.row.dot(&theta)),
            _ => 0.0,
        })
        .collect();
    for (k, (input, norm)) in sys.rows.iter().enumerate() {
        if let Some(i) = input {
            tension[*i] = x[(n + k, 0)] / norm;
        }
    }
    Some((theta, tension))
}

/// Whether a split's solution is what it assumed: taut open position
/// inputs pull, slack ones are slack.
fn consistent(p: &Problem, taut: &[bool], theta: &DVector<f64>, tension: &[f64]) -> bool {
    p.inputs.iter().enumerate().all(|(i, inp)| {
        if !inp.unilateral() {
            return true;
        }
        let s = inp.row.dot(theta);
        match (inp.command, taut[i]) {
            (_, true) => tension[i] >= -TOL_TENSION,
            (Command::Elastic { s: cmd, .. }, false) => cmd - s <= TOL_LENGTH,
            (Command::Length(cmd), false) => s - cmd >= -TOL_LENGTH,
            (Command::Force(_), false) => true,
        }
    })
}

/// A consistent split: θ, tensions, which inputs hold.
type Split = (DVector<f64>, Vec<f64>, Vec<bool>);

/// The indices of the open position inputs (the ones that can go slack).
fn unilateral(p: &Problem) -> Vec<usize> {
    (0..p.inputs.len())
        .filter(|&i| p.inputs[i].unilateral())
        .collect()
}

/// `taut` with the inputs `uni[b]` for the set bits b of `mask` slack.
fn split_of(uni: &[usize], mask: u32, mut taut: Vec<bool>) -> Vec<bool> {
    for (b, &i) in uni.iter().enumerate() {
        if mask & (1 << b) != 0 {
            taut[i] = false;
        }
    }
    taut
}

/// Every consistent split, and whether any split was solvable.
fn consistent_splits(p: &Problem, uni: &[usize]) -> (Vec<Split>, bool) {
    let mut found = Vec::new();
    let mut solvable = false;
    for mask in 0u32..(1u32 << uni.len()) {
        let taut = split_of(uni, mask, vec![true; p.inputs.len()]);
        let Some((theta, tension)) = solve_split(p, &taut) else {
            continue;
        };
        solvable = true;
        if consistent(p, &taut, &theta, &tension) {
            found.push((theta, tension, taut));
        }
    }
    (found, solvable)
}

/// A taut open position input that carries no tension, whose going slack
/// leaves a direction unresisted: then θ can flop along it, slack, and the
/// equilibrium is not unique (a joint held only by one elastic tendon and
/// no spring: its tension must be 0). Subsets of such ties are checked
/// too (conservatively: any singular one counts).
fn flop(p: &Problem, (_, tension, taut): &Split) -> Option<String> {
    let ties: Vec<usize> = unilateral(p)
        .into_iter()
        .filter(|&i| taut[i] && tension[i].abs() <= TOL_TENSION)
        .collect();
    if ties.len() > 16 {
        return Some(format!("{} tendons at zero tension", ties.len()));
    }
    for mask in 1u32..(1u32 << ties.len()) {
        let flipped = split_of(&ties, mask, taut.clone());
        if solve_split(p, &flipped).is_none() {
            let which: Vec<usize> = (0..ties.len())
                .filter(|b| mask & (1 << b) != 0)
                .map(|b| ties[b])
                .collect();
            return Some(format!(
                "inputs {which:?} carry no tension and, slack, leave θ free"
            ));
        }
    }
    None
}

/// The equilibrium of `p`, or why there is none or it is not unique (no
/// split is solvable: a direction is left unresisted; the consistent
/// splits disagree; or a tendon at zero tension could go slack and let a
/// joint flop, see [`flop`]).
pub fn solve(p: &Problem) -> Result<Equilibrium, String> {
    let uni = unilateral(p);
    if uni.len() > 16 {
        return Err(format!(
            "{} open position inputs: too many splits",
            uni.len()
        ));
    }
    let (found, solvable) = consistent_splits(p, &uni);
    let Some(first) = found.first().cloned() else {
        return Err(if solvable {
            "no taut/slack split is consistent".to_string()
        } else {
            "not restrained: every KKT system is singular".to_string()
        });
    };
    for (other, _, _) in &found[1..] {
        let d = (other - &first.0).amax();
        if d > 1e-9 * (1.0 + first.0.amax()) {
            return Err(format!("two consistent splits differ by {d:e} rad"));
        }
    }
    if let Some(why) = flop(p, &first) {
        return Err(format!("not unique: {why}"));
    }
    let (theta, tension, taut) = first;
    let length = p.inputs.iter().map(|inp| inp.row.dot(&theta)).collect();
    let taut = taut
        .iter()
        .zip(&p.inputs)
        .zip(&tension)
        .map(|((t, inp), f)| match inp.command {
            Command::Force(_) => !inp.open || *f > 0.0,
            _ => *t,
        })
        .collect();
    Ok(Equilibrium {
        theta,
        tension,
        length,
        taut,
        consistent_splits: found.len(),
    })
}

/// ∂θ/∂(command of input i), column i, at the split of `eq` (exact: the
/// equilibrium is linear in the commands while the split holds). Force
/// columns are radians per newton (G's columns when every input is a
/// force), length columns radians per metre (H's), elastic ones radians
/// per metre of command; a slack input's column is 0.
pub fn command_jacobian(p: &Problem, eq: &Equilibrium) -> Option<DMatrix<f64>> {
    let taut: Vec<bool> = p
        .inputs
        .iter()
        .zip(&eq.taut)
        .map(|(inp, t)| !inp.unilateral() || *t)
        .collect();
    let sys = system(p, &taut);
    let n = p.n();
    let mut d = DMatrix::zeros(sys.rhs.len(), p.inputs.len());
    for (i, inp) in p.inputs.iter().enumerate() {
        match inp.command {
            Command::Force(_) if eq.taut[i] => d.view_mut((0, i), (n, 1)).copy_from(&inp.row),
            Command::Elastic { stiffness, .. } if taut[i] => {
                d.view_mut((0, i), (n, 1))
                    .copy_from(&(&inp.row * stiffness));
            }
            _ => {}
        }
    }
    for (k, (input, norm)) in sys.rows.iter().enumerate() {
        if let Some(i) = input {
            d[(n + k, *i)] = 1.0 / norm;
        }
    }
    let x = solve_dense(&sys.matrix, &d)?;
    Some(x.rows(0, n).into_owned())
}

/// Whether the symmetric positive semi-definite `w` is definite: its
/// Cholesky factor exists and its smallest singular value is above
/// [`TOL_RANK`] of the largest (a Cholesky of a singular matrix can succeed
/// on round-off: a pivot of 1e-17 where the exact one is 0).
fn definite(w: &DMatrix<f64>) -> bool {
    if w.nrows() == 0 {
        return true;
    }
    let sv = w.clone().svd(false, false).singular_values;
    let hi = sv.max();
    w.clone().cholesky().is_some() && hi > 0.0 && sv.min() > TOL_RANK * hi
}

/// G = N (NᵀKN)⁻¹ Nᵀ Aᵀ (spec §6): n × rows of `a`, radians per newton of
/// each input; None when NᵀKN is not positive definite.
pub fn compliance(
    stiffness: &DVector<f64>,
    a: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let n = null_basis(c);
    let w = n.transpose() * DMatrix::from_diagonal(stiffness) * &n;
    if !definite(&w) {
        return None;
    }
    let chol = w.cholesky()?;
    Some(&n * chol.solve(&(n.transpose() * a.transpose())))
}

/// H = ∂θ/∂s (spec §6): the θ minimising ½(θ−θ₀)ᵀK(θ−θ₀) under A θ = s
/// and C θ = 0 moves by H ds; n × rows of `a`. None when A θ = s, C θ = 0
/// cannot be met for every s (dependent rows) or leaves a direction no
/// spring resists (K not positive definite on {A x = 0, C x = 0}).
pub fn posture_map(
    stiffness: &DVector<f64>,
    a: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let n = stiffness.len();
    let basis = row_basis(c);
    let (m, p) = (a.nrows(), basis.len());
    let mut e = DMatrix::zeros(p + m, n);
    for (k, v) in basis.iter().enumerate() {
        e.set_row(k, &v.transpose());
    }
    e.view_mut((p, 0), (m, n)).copy_from(a);
    let k = DMatrix::from_diagonal(stiffness);
    let z = null_basis(&e);
    let independent = row_basis(&e).len() == p + m;
    if !independent || (z.ncols() > 0 && !definite(&(z.transpose() * &k * &z))) {
        return None;
    }
    let size = n + p + m;
    let mut kkt = DMatrix::zeros(size, size);
    kkt.view_mut((0, 0), (n, n)).copy_from(&k);
    kkt.view_mut((n, 0), (p + m, n)).copy_from(&e);
    kkt.view_mut((0, n), (n, p + m))
        .copy_from(&(-e.transpose()));
    let mut d = DMatrix::zeros(size, m);
    for i in 0..m {
        d[(n + p + i, i)] = 1.0;
    }
    let x = kkt.lu().solve(&d)?;
    Some(x.rows(0, n).into_owned())
}
