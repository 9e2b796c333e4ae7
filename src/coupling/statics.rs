//! The statics of version 1.1 (spec §6): springs K, θ₀ over the θ columns,
//! the **restrained** verdict with its certificate, the equilibrium maps G
//! (under tensions) and H (under positions), and the equilibrium under
//! given commands with slack open tendons.
//!
//! Every map is over the rows of M (actuated tendons and drives, in input
//! order): a drive's tension is its torque, its length its joint angle.

use nalgebra::{DMatrix, DVector};

use super::analysis::Coupling;
use super::control::{controllability, snap};
use super::eliminate::InputKind;
use super::linalg::{REL_TOL, clean, rref};

/// A tension (N) below −this is a push: the taut/slack split is wrong.
const TOL_TENSION: f64 = 1e-9;
/// A length (m) more than this on the wrong side of its command.
const TOL_LENGTH: f64 = 1e-12;
/// A KKT matrix is singular below this ratio of its singular values.
const TOL_SINGULAR: f64 = 1e-12;
/// Most taut/slack splits tried when the pivoting meets a singular one.
const MAX_SPLITS: u32 = 1 << 16;

/// The springs over θ: stiffness K (0 where a joint has none) and rest θ₀.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Springs {
    pub stiffness: Vec<f64>,
    pub rest: Vec<f64>,
}

/// The restrained verdict (spec §6).
#[derive(Debug, Clone, PartialEq)]
pub struct Restraint {
    /// No allowed direction is resisted by no input and no spring.
    pub restrained: bool,
    /// When not: x (θ order, max |x| = 1) with C x = 0, K x = 0 and the
    /// certificate of spec §3 (M x ≥ 0 on open rows, = 0 on the others).
    pub direction: Option<Vec<f64>>,
    /// n − rank(M N): the motions the inputs do not set.
    pub underactuation: usize,
    /// The motions the springs set (θ order, each max |x| = 1): a basis of
    /// the allowed motions M does not see, or, when M has full rank but
    /// open tendons cannot push, the direction they cannot resist.
    pub spring_set: Vec<Vec<f64>>,
}

/// How an input is held in [`equilibrium`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Command {
    /// A force actuator: the tension (N; a drive's torque, N·m). On an open
    /// tendon a negative value is held as 0.
    Force(f64),
    /// A position actuator pulling through an elastic tendon: commanded
    /// length `s` (m), tension `stiffness · (s − a·θ)`.
    Elastic { s: f64, stiffness: f64 },
    /// An inextensible tendon held at length `s` (an open one: a·θ ≥ s).
    Length(f64),
}

/// The rest posture under commands.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// Joint angles, θ order.
    pub theta: Vec<f64>,
    /// Per input: its tension at rest (drives: torque).
    pub tension: Vec<f64>,
    /// Per input: a·θ (a tendon's drawn-out length s).
    pub length: Vec<f64>,
    /// Per input: false for an open tendon that is slack.
    pub taut: Vec<bool>,
}

/// Why there is no single equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub enum EquilibriumFailure {
    /// One command per input is needed.
    WrongLength { expected: usize, got: usize },
    /// A command or spring value is not finite.
    NotFinite,
    /// Some motion is resisted by nothing under these commands (no spring,
    /// no taut elastic tendon, no held length), or held lengths conflict.
    Unresisted,
    /// These open inputs carry no tension and, slack, leave a motion free:
    /// the posture is not unique.
    NotUnique { inputs: Vec<usize> },
}

/// The restrained verdict of `c` with spring stiffnesses `k` (θ order).
pub fn restraint(c: &Coupling, k: &[f64]) -> Restraint {
    let ctl = &c.controllability;
    let spring_set = spring_set(c);
    let underactuation = ctl.motions.saturating_sub(ctl.rank);
    let mut out = Restraint {
        restrained: ctl.controllable,
        direction: None,
        underactuation,
        spring_set,
    };
    if ctl.controllable {
        return out;
    }
    if !k.iter().any(|&v| v > 0.0) {
        out.direction = ctl.direction.clone();
        return out;
    }
    let nt = c.joints.len();
    let springs: Vec<usize> = (0..nt)
        .filter(|&j| k.get(j).is_some_and(|&v| v > 0.0))
        .collect();
    let mut s = DMatrix::zeros(c.constraints.nrows() + springs.len(), nt);
    s.rows_mut(0, c.constraints.nrows())
        .copy_from(&c.constraints);
    for (r, &j) in springs.iter().enumerate() {
        s[(c.constraints.nrows() + r, j)] = 1.0;
    }
    let free = rref(&s).null_space();
    if free.ncols() == 0 {
        out.restrained = true;
        return out;
    }
    let open = open_rows(c);
    let verdict = controllability(&(&c.m * &free), &free, &open);
    out.restrained = verdict.controllable;
    out.direction = verdict.direction;
    out
}

/// Which rows of M are open tendons.
fn open_rows(c: &Coupling) -> Vec<bool> {
    c.inputs.iter().map(|i| i.kind == InputKind::Open).collect()
}

/// N as a matrix (the identity when there are no constraints).
fn motions(c: &Coupling) -> DMatrix<f64> {
    c.motions
        .clone()
        .unwrap_or_else(|| DMatrix::identity(c.joints.len(), c.joints.len()))
}

fn spring_set(c: &Coupling) -> Vec<Vec<f64>> {
    let ctl = &c.controllability;
    if ctl.controllable {
        return Vec::new();
    }
    if ctl.rank < ctl.motions {
        let n = motions(c);
        let z = rref(&(&c.m * &n)).null_space();
        let lifted = &n * z;
        return lifted
            .column_iter()
            .map(|x| normalise(x.as_slice()))
            .collect();
    }
    ctl.direction.iter().cloned().collect()
}

fn normalise(x: &[f64]) -> Vec<f64> {
    let scale = x.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    if scale == 0.0 {
        return x.to_vec();
    }
    let mut v: Vec<f64> = x.iter().map(|v| snap(v / scale)).collect();
    clean(&mut v, 1e3 * REL_TOL);
    v
}

/// Whether the symmetric matrix `w` is positive definite (smallest
/// eigenvalue above 1e-12 of the largest; an empty matrix is).
fn positive_definite(w: &DMatrix<f64>) -> bool {
    if w.nrows() == 0 {
        return true;
    }
    let e = w.clone().symmetric_eigen().eigenvalues;
    let (lo, hi) = e.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
        (lo.min(*v), hi.max(v.abs()))
    });
    hi > 0.0 && lo > TOL_SINGULAR * hi
}

/// G = N (NᵀKN)⁻¹ Nᵀ Mᵀ (θ × inputs, rad per newton of each input);
/// `None` when NᵀKN is not positive definite (a motion no spring resists).
pub fn compliance(c: &Coupling, k: &[f64]) -> Option<DMatrix<f64>> {
    let n = motions(c);
    let kd = DMatrix::from_diagonal(&DVector::from_column_slice(k));
    let w = n.transpose() * &kd * &n;
    if !positive_definite(&w) {
        return None;
    }
    let rhs = n.transpose() * c.m.transpose();
    let y = w.cholesky()?.solve(&rhs);
    Some(&n * y)
}

/// H = ∂θ/∂s (θ × inputs): the θ minimising ½(θ−θ₀)ᵀK(θ−θ₀) under M θ = s
/// and C θ = 0 moves by H ds. `None` when the rows of C and M are dependent
/// (not every s can be held) or a motion they leave is resisted by no spring.
pub fn posture_map(c: &Coupling, k: &[f64]) -> Option<DMatrix<f64>> {
    let nt = c.joints.len();
    let (p, m) = (c.constraints.nrows(), c.m.nrows());
    let mut e = DMatrix::zeros(p + m, nt);
    e.rows_mut(0, p).copy_from(&c.constraints);
    e.rows_mut(p, m).copy_from(&c.m);
    let echelon = rref(&e);
    if echelon.rank() < p + m {
        return None;
    }
    let kd = DMatrix::from_diagonal(&DVector::from_column_slice(k));
    let z = echelon.null_space();
    if !positive_definite(&(z.transpose() * &kd * &z)) {
        return None;
    }
    let size = nt + p + m;
    let mut kkt = DMatrix::zeros(size, size);
    kkt.view_mut((0, 0), (nt, nt)).copy_from(&kd);
    kkt.view_mut((nt, 0), (p + m, nt)).copy_from(&e);
    kkt.view_mut((0, nt), (nt, p + m))
        .copy_from(&(-e.transpose()));
    let mut d = DMatrix::zeros(size, m);
    for i in 0..m {
        d[(nt + p + i, i)] = 1.0;
    }
    let x = kkt.lu().solve(&d)?;
    Some(x.rows(0, nt).into_owned())
}

/// One taut/slack split's KKT system:
/// [H −Eᵀ; E 0] [θ; μ] = [r; e] with H = K + Σ k a aᵀ over taut elastic
/// inputs, r = Kθ₀ + Σ f a + Σ k s a, E the constraints and the taut held
/// lengths (length rows scaled to norm 1).
/// One equality row of a split: the row, its right-hand side and, for a
/// held length, the input and the row's norm (to scale its multiplier).
type EqRow = (DVector<f64>, f64, Option<(usize, f64)>);

struct Split<'a> {
    c: &'a Coupling,
    springs: &'a Springs,
    commands: &'a [Command],
    open: Vec<bool>,
}

impl Split<'_> {
    fn unilateral(&self, i: usize) -> bool {
        self.open[i] && !matches!(self.commands[i], Command::Force(_))
    }

    fn held(&self, i: usize, f: f64) -> f64 {
        if self.open[i] { f.max(0.0) } else { f }
    }

    /// θ and the tensions with `taut`, or `None` when singular.
    fn solve(&self, taut: &[bool]) -> Option<(DVector<f64>, Vec<f64>)> {
        let nt = self.c.joints.len();
        let mut h = DMatrix::from_diagonal(&DVector::from_column_slice(&self.springs.stiffness));
        let mut r = DVector::from_fn(nt, |j, _| self.springs.stiffness[j] * self.springs.rest[j]);
        let mut eq: Vec<EqRow> = self
            .c
            .constraints
            .row_iter()
            .map(|row| (row.transpose(), 0.0, None))
            .collect();
        for (i, cmd) in self.commands.iter().enumerate() {
            let a = self.c.m.row(i).transpose();
            match *cmd {
                Command::Force(f) => r += &a * self.held(i, f),
                _ if !taut[i] => {}
                Command::Elastic { s, stiffness } => {
                    h += &a * a.transpose() * stiffness;
                    r += &a * (stiffness * s);
                }
                Command::Length(s) => {
                    let norm = a.norm();
                    if norm == 0.0 {
                        return None;
                    }
                    eq.push((a / norm, s / norm, Some((i, norm))));
                }
            }
        }
        let size = nt + eq.len();
        let mut kkt = DMatrix::zeros(size, size);
        kkt.view_mut((0, 0), (nt, nt)).copy_from(&h);
        let mut rhs = DVector::zeros(size);
        rhs.rows_mut(0, nt).copy_from(&r);
        for (q, (row, e, _)) in eq.iter().enumerate() {
            for j in 0..nt {
                kkt[(nt + q, j)] = row[j];
                kkt[(j, nt + q)] = -row[j];
            }
            rhs[nt + q] = *e;
        }
        let sv = kkt.clone().svd(false, false).singular_values;
        let (lo, hi) = sv.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
        if size > 0 && (lo.is_nan() || lo <= TOL_SINGULAR * hi) {
            return None;
        }
        let x = kkt.lu().solve(&rhs)?;
        let theta = x.rows(0, nt).into_owned();
        let mut tension: Vec<f64> = (0..self.commands.len())
            .map(|i| match self.commands[i] {
                Command::Force(f) => self.held(i, f),
                Command::Elastic { s, stiffness } if taut[i] => {
                    stiffness * (s - self.c.m.row(i).transpose().dot(&theta))
                }
                _ => 0.0,
            })
            .collect();
        for (q, (_, _, input)) in eq.iter().enumerate() {
            if let Some((i, norm)) = input {
                tension[*i] = x[nt + q] / norm;
            }
        }
        Some((theta, tension))
    }

    /// The first unilateral input whose state the solution contradicts.
    fn violated(&self, taut: &[bool], theta: &DVector<f64>, tension: &[f64]) -> Option<usize> {
        (0..self.commands.len()).find(|&i| {
            if !self.unilateral(i) {
                return false;
            }
            let s = self.c.m.row(i).transpose().dot(theta);
            match (self.commands[i], taut[i]) {
                (_, true) => tension[i] < -TOL_TENSION,
                (Command::Elastic { s: cmd, .. }, false) => cmd - s > TOL_LENGTH,
                (Command::Length(cmd), false) => s - cmd < -TOL_LENGTH,
                (Command::Force(_), false) => false,
            }
        })
    }
}

/// The rest posture of `c` with `springs` under one command per input:
/// the minimum of the springs' and elastic tendons' energy less the work of
/// the forces, under C θ = 0 and the held lengths, with open tendons that
/// would push left slack (a bound-constrained QP). Solved exactly by
/// principal pivoting over the taut/slack splits (Murty's least-index rule,
/// finite for this convex problem); when it meets a singular split, every
/// split is tried.
pub fn equilibrium(
    c: &Coupling,
    springs: &Springs,
    commands: &[Command],
) -> Result<Equilibrium, EquilibriumFailure> {
    let (nt, ni) = (c.joints.len(), c.inputs.len());
    if commands.len() != ni {
        return Err(EquilibriumFailure::WrongLength {
            expected: ni,
            got: commands.len(),
        });
    }
    if springs.stiffness.len() != nt || springs.rest.len() != nt {
        return Err(EquilibriumFailure::WrongLength {
            expected: nt,
            got: springs.stiffness.len(),
        });
    }
    let finite = |v: f64| v.is_finite();
    let ok = commands.iter().all(|c| match *c {
        Command::Force(f) | Command::Length(f) => finite(f),
        Command::Elastic { s, stiffness } => finite(s) && finite(stiffness) && stiffness > 0.0,
    }) && springs
        .stiffness
        .iter()
        .chain(&springs.rest)
        .all(|v| finite(*v));
    if !ok {
        return Err(EquilibriumFailure::NotFinite);
    }
    let split = Split {
        c,
        springs,
        commands,
        open: open_rows(c),
    };
    let (taut, theta, tension) = pivot(&split)
        .or_else(|| enumerate(&split))
        .ok_or(EquilibriumFailure::Unresisted)?;
    let ties: Vec<usize> = (0..ni)
        .filter(|&i| split.unilateral(i) && taut[i] && tension[i].abs() <= TOL_TENSION)
        .filter(|&i| {
            let mut t = taut.clone();
            t[i] = false;
            split.solve(&t).is_none()
        })
        .collect();
    if !ties.is_empty() {
        return Err(EquilibriumFailure::NotUnique { inputs: ties });
    }
    let length = (0..ni)
        .map(|i| c.m.row(i).transpose().dot(&theta))
        .collect();
    let taut = (0..ni)
        .map(|i| match commands[i] {
            Command::Force(_) => !split.open[i] || tension[i] > 0.0,
            _ => taut[i],
        })
        .collect();
    Ok(Equilibrium {
        theta: theta.as_slice().to_vec(),
        tension,
        length,
        taut,
    })
}

type Solved = (Vec<bool>, DVector<f64>, Vec<f64>);

/// Murty's least-index principal pivoting from every input taut; `None`
/// when a split is singular or the iterations run out.
fn pivot(split: &Split<'_>) -> Option<Solved> {
    let ni = split.commands.len();
    let uni = (0..ni).filter(|&i| split.unilateral(i)).count();
    let mut taut = vec![true; ni];
    let cap = 1u64 << uni.min(20);
    for _ in 0..=cap {
        let (theta, tension) = split.solve(&taut)?;
        match split.violated(&taut, &theta, &tension) {
            None => return Some((taut, theta, tension)),
            Some(i) => taut[i] = !taut[i],
        }
    }
    None
}

/// Every split of the unilateral inputs (at most [`MAX_SPLITS`]); the first
/// consistent one.
fn enumerate(split: &Split<'_>) -> Option<Solved> {
    let ni = split.commands.len();
    let uni: Vec<usize> = (0..ni).filter(|&i| split.unilateral(i)).collect();
    let count = 1u32.checked_shl(u32::try_from(uni.len()).ok()?)?;
    if count > MAX_SPLITS {
        return None;
    }
    (0..count).find_map(|mask| {
        let mut taut = vec![true; ni];
        for (b, &i) in uni.iter().enumerate() {
            if mask & (1 << b) != 0 {
                taut[i] = false;
            }
        }
        let (theta, tension) = split.solve(&taut)?;
        split
            .violated(&taut, &theta, &tension)
            .is_none()
            .then_some((taut, theta, tension))
    })
}
