//! The whole analysis of a mechanism: validation, graph, elimination, matrices, verdicts.

use foldhash::HashMap;

use nalgebra::{DMatrix, DVector};

use super::budget::{self, Guard};
use super::control::{Controllability, controllability, decide};
use super::eliminate::{Elimination, InputKind, InputRow, eliminate};
use super::factor::{Factorization, NotFactorable, factor_displacement, factor_rotation};
use super::linalg::{Inverse, inverse, rref};
use super::tension::{TensionFailure, solve_tensions};
use crate::graph::{Dof, Mechanism, MechanismGraph, Problem, validate};

/// One row of A_rot / M: an actuated tendon or a drive.
#[derive(Debug, Clone, PartialEq)]
pub struct InputInfo {
    /// Index into `Mechanism::elements`.
    pub element: usize,
    /// Open, endless or drive.
    pub kind: InputKind,
}

/// The n + 1 rule for mechanisms driven only by open tendons.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OpenTendonRule {
    /// Number of allowed motions n.
    pub joints: usize,
    /// Number of open tendons.
    pub tendons: usize,
    /// `tendons ≥ joints + 1`.
    pub satisfied: bool,
}

/// The coupling matrices and verdicts.
#[derive(Debug, Clone, PartialEq)]
pub struct Coupling {
    /// Joint index of each θ column.
    pub joints: Vec<usize>,
    /// Rows of A_rot and M, document order.
    pub inputs: Vec<InputInfo>,
    /// Element index of each row of A (actuated tendons only).
    pub tendon_rows: Vec<usize>,
    /// s = A θ, metres per radian.
    pub a: DMatrix<f64>,
    /// φ = A_rot θ: tendon rows A/(σ_first R_first), drive rows unit.
    pub a_rot: DMatrix<f64>,
    /// M: A's rows and unit drive rows, in `inputs` order.
    pub m: DMatrix<f64>,
    /// C θ = 0, independent rows in reduced row echelon form.
    pub constraints: DMatrix<f64>,
    /// N: basis of null(C) as columns; `None` means the identity (no constraints).
    pub motions: Option<DMatrix<f64>>,
    /// rank(A_rot).
    pub rank_a_rot: usize,
    /// Inverse or pseudo-inverse of A_rot (`None` only if a solver failed).
    pub inverse: Option<Inverse>,
    /// Basis of null(Mᵀ) (columns): tensions that load no joint.
    pub tension_null_space: DMatrix<f64>,
    /// A = B R.
    pub factor: Result<Factorization, NotFactorable>,
    /// A_rot = B_rot R_rot.
    pub factor_rot: Result<Factorization, NotFactorable>,
    /// Controllability verdict.
    pub controllability: Controllability,
    /// n + 1 rule, when every input is an open tendon.
    pub open_rule: Option<OpenTendonRule>,
    /// Degrees of freedom.
    pub dof: Dof,
}

/// Everything found about a mechanism.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Every problem, validation first.
    pub problems: Vec<Problem>,
    /// The graph, unless a blocking problem prevented it.
    pub graph: Option<MechanismGraph>,
    /// The coupling analysis, unless a blocking problem prevented it.
    pub coupling: Option<Coupling>,
}

/// [`analyze`] under a wall-clock limit: past `limit`, the analysis stops
/// early and reports [`Problem::OutOfTime`] with neither graph nor coupling.
pub fn analyze_within(m: &Mechanism, limit: Option<std::time::Duration>) -> Analysis {
    analyze_guarded(
        m,
        Guard {
            time: limit,
            memory: None,
        },
    )
}

/// [`analyze`] under a wall-clock limit and a bound on the bytes of its
/// dense matrices: past either, the analysis stops early and reports
/// [`Problem::OutOfTime`] or [`Problem::OutOfMemory`] with neither graph nor
/// coupling. An analysis that finishes after its deadline is out of time too.
pub fn analyze_guarded(m: &Mechanism, guard: Guard) -> Analysis {
    let (mut an, stop) = budget::run_guarded(guard, || analyze(m));
    if stop.stopped() {
        an.problems.retain(|p| !p.needs_complete_analysis());
        an.problems.push(match stop.memory {
            Some(needed) => Problem::OutOfMemory {
                limit_bytes: guard.memory.unwrap_or(0),
                needed_bytes: needed,
            },
            None => Problem::OutOfTime {
                limit_ms: guard
                    .time
                    .map_or(0, |l| u64::try_from(l.as_millis()).unwrap_or(u64::MAX)),
            },
        });
        an.graph = None;
        an.coupling = None;
    }
    an
}

/// Analyses `m`. Never panics; blocking problems stop before the graph.
pub fn analyze(m: &Mechanism) -> Analysis {
    let mut problems = validate(m);
    if problems.iter().any(Problem::blocks_analysis) {
        return Analysis {
            problems,
            graph: None,
            coupling: None,
        };
    }
    let graph = match MechanismGraph::build(m) {
        Ok((g, p)) => {
            problems.extend(p);
            g
        }
        Err(p) => {
            problems.extend(p);
            return Analysis {
                problems,
                graph: None,
                coupling: None,
            };
        }
    };
    let coupling = if budget::expired() {
        None
    } else {
        couple(m, &graph, &mut problems)
    };
    Analysis {
        problems,
        graph: Some(graph),
        coupling,
    }
}

/// Removes the last-bit noise that products of radius ratios leave
/// (0.006000000000000001 for R3 = 0.006): a value within 4 ulps of a short
/// decimal (at most 10 significant digits) becomes that decimal. Entries of
/// A are signed sums of the radii the file states, so this recovers them
/// exactly; values that are not near a short decimal are left alone.
pub fn tidy(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let r: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    if (r - x).abs() <= 4.0 * f64::EPSILON * x.abs() {
        r
    } else {
        x
    }
}

/// [`tidy`] with a memo: the entries of A repeat (a chain of n joints has
/// n²/2 entries and a few dozen distinct values), and formatting each one
/// was a tenth of the analysis.
#[derive(Default)]
struct Tidy(HashMap<u64, f64>);

impl Tidy {
    fn get(&mut self, x: f64) -> f64 {
        *self.0.entry(x.to_bits()).or_insert_with(|| tidy(x))
    }
}

/// The rows of `inputs` as a dense matrix over `nt` θ columns, each row
/// divided by `scale(row)` and tidied: the same values, bit for bit, as
/// dividing the dense row (zeros included, so 0/−k stays −0) and tidying it.
fn dense(
    inputs: &[&InputRow],
    nt: usize,
    scale: impl Fn(&InputRow) -> f64,
    memo: &mut Tidy,
) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(inputs.len(), nt);
    for (i, input) in inputs.iter().enumerate() {
        if budget::tick() {
            break;
        }
        let k = scale(input);
        let zero = memo.get(0.0 / k);
        if zero.to_bits() != 0 {
            out.row_mut(i).fill(zero);
        }
        for &(c, v) in &input.row {
            if c < nt {
                out[(i, c)] = memo.get((0.0 + v) / k);
            }
        }
    }
    out
}

fn couple(m: &Mechanism, g: &MechanismGraph, problems: &mut Vec<Problem>) -> Option<Coupling> {
    let el = eliminate(m, g);
    if budget::expired() {
        return None;
    }
    let dof = pair_problems(m, g, &el, problems);
    let mats = Matrices::of(m, &el)?;
    let nt = el.theta.len();
    let ni = el.inputs.len();
    if !budget::reserve(nt, ni) {
        return None;
    }
    let mt = rref(&mats.m.transpose());
    let rank_a_rot = mt.rank();
    let tension_null_space = mt.null_space();
    let motions = (el.constraints.nrows() > 0).then(|| rref(&el.constraints).null_space());
    if budget::expired() {
        return None;
    }
    let open: Vec<bool> = el
        .inputs
        .iter()
        .map(|i| i.kind == InputKind::Open)
        .collect();
    let control = match &motions {
        None => decide(&mats.m, &mt, Some(&tension_null_space), None, &open),
        Some(n) => {
            if !budget::reserve(ni, n.ncols()) {
                return None;
            }
            controllability(&(&mats.m * n), n, &open)
        }
    };
    if budget::expired() {
        return None;
    }
    if !control.controllable {
        problems.push(Problem::NotControllable {
            direction: control.direction.clone().unwrap_or_default(),
        });
    }
    let n_motions = control.motions;
    let open_rule = open.iter().all(|&o| o).then_some(OpenTendonRule {
        joints: n_motions,
        tendons: open.len(),
        satisfied: open.len() > n_motions,
    });
    let factor = factor_displacement(m, &mats.col, &mats.tendon_rows, &mats.a);
    let factor_rot = factor_rotation(&mats.a_rot);
    let inverse = inverse(&mats.a_rot, rank_a_rot);
    if budget::expired() {
        return None;
    }
    Some(Coupling {
        joints: el.theta.clone(),
        inputs: el
            .inputs
            .iter()
            .map(|i| InputInfo {
                element: i.element,
                kind: i.kind,
            })
            .collect(),
        factor,
        factor_rot,
        inverse,
        tension_null_space,
        tendon_rows: mats.tendon_rows,
        a: mats.a,
        a_rot: mats.a_rot,
        m: mats.m,
        constraints: el.constraints,
        motions,
        rank_a_rot,
        controllability: control,
        open_rule,
        dof,
    })
}

/// The eliminated inputs whose ends nothing anchors (unless already reported
/// as ending on an idler) and dependent pulley pairs; the degrees of freedom.
fn pair_problems(
    m: &Mechanism,
    g: &MechanismGraph,
    el: &Elimination,
    problems: &mut Vec<Problem>,
) -> Dof {
    let flagged = |t: usize| {
        problems
            .iter()
            .any(|p| matches!(p, Problem::EndsOnIdler { tendon, .. } if *tendon == t))
    };
    let unanchored: Vec<Problem> = el
        .problems
        .iter()
        .filter(|p| !matches!(p, Problem::Unanchored { tendon } if flagged(*tendon)))
        .cloned()
        .collect();
    problems.extend(unanchored);
    let dof = Dof::new(m, g, el.pair_rank);
    if dof.dof != dof.paper_dof {
        problems.push(Problem::DependentPairs {
            dof: dof.dof,
            paper_dof: dof.paper_dof,
        });
    }
    dof
}

/// M, A_rot and A of the eliminated inputs, the element of each row of A
/// and the θ column of each joint.
struct Matrices {
    m: DMatrix<f64>,
    a_rot: DMatrix<f64>,
    a: DMatrix<f64>,
    tendon_rows: Vec<usize>,
    col: Vec<Option<usize>>,
}

impl Matrices {
    /// `None` when the memory guard refuses them.
    fn of(m: &Mechanism, el: &Elimination) -> Option<Matrices> {
        let nt = el.theta.len();
        let ni = el.inputs.len();
        // M, A_rot, A and the two structure matrices B, B_rot: sized before any
        // is allocated (the kernels below size their own copies).
        if !budget::reserve(5 * ni, nt) {
            return None;
        }
        let mut memo = Tidy::default();
        let all: Vec<&InputRow> = el.inputs.iter().collect();
        let tendon_idx: Vec<usize> = (0..ni)
            .filter(|&i| el.inputs[i].kind != InputKind::Drive)
            .collect();
        let tendons: Vec<&InputRow> = tendon_idx.iter().map(|&i| &el.inputs[i]).collect();
        let mm = dense(&all, nt, |_| 1.0, &mut memo);
        let a_rot = dense(&all, nt, |i| i.scale, &mut memo);
        let a = dense(&tendons, nt, |_| 1.0, &mut memo);
        let tendon_rows: Vec<usize> = tendon_idx.iter().map(|&i| el.inputs[i].element).collect();
        let mut col = vec![None; m.joints.len()];
        for (c, &j) in el.theta.iter().enumerate() {
            col[j] = Some(c);
        }
        Some(Matrices {
            m: mm,
            a_rot,
            a,
            tendon_rows,
            col,
        })
    }
}

impl Coupling {
    /// Tensions f (one per input row) with f ≥ `f_min` on open rows and Mᵀ f = τ,
    /// minimising the total open tension. With passive constraints, τ need only
    /// be met along the allowed motions: Nᵀ Mᵀ f = Nᵀ τ (the constraint forces of
    /// the passive tendons take the rest). Drives and endless tendons are free in sign.
    pub fn distribute_tensions(&self, tau: &[f64], f_min: f64) -> Result<Vec<f64>, TensionFailure> {
        let nt = self.joints.len();
        if tau.len() != nt {
            return Err(TensionFailure::WrongLength {
                expected: nt,
                got: tau.len(),
            });
        }
        if !(f_min.is_finite() && f_min >= 0.0) || tau.iter().any(|t| !t.is_finite()) {
            return Err(TensionFailure::BadMinimum);
        }
        let open: Vec<bool> = self
            .inputs
            .iter()
            .map(|i| i.kind == InputKind::Open)
            .collect();
        let t = DVector::from_column_slice(tau);
        let (p, b, basis) = match &self.motions {
            None => (self.m.clone(), t, DMatrix::identity(nt, nt)),
            Some(n) => (&self.m * n, n.transpose() * t, n.clone()),
        };
        solve_tensions(&p, b.as_slice(), &open, f_min).map_err(|cert| match cert {
            Some(y) => TensionFailure::Infeasible {
                direction: (basis * DVector::from_vec(y)).as_slice().to_vec(),
            },
            None => TensionFailure::Numerical,
        })
    }
}
