//! Tension distribution: f with Pᵀ f = b, f ≥ f_min on open rows, minimum total
//! open tension, or a Farkas certificate that none exists.

use nalgebra::DMatrix;

use super::lp::{LpResult, minimize};

/// Why no tensions were found.
#[derive(Debug, Clone, PartialEq)]
pub enum TensionFailure {
    /// `tau` has the wrong length.
    WrongLength { expected: usize, got: usize },
    /// `f_min` is not finite or negative.
    BadMinimum,
    /// No tensions exist. `direction` x (θ order) satisfies (M x) ≥ 0 on open
    /// rows, = 0 on the others, and (τ − Mᵀ f_min)·x < 0: every admissible f
    /// does work ≥ f_min·(M x) along x, which τ does not.
    Infeasible { direction: Vec<f64> },
    /// The LP gave up.
    Numerical,
}

/// Solves `pᵀ f = b`, `f_i ≥ f_min` where `open[i]`, other `f_i` free,
/// minimising Σ open f. `Err(Some(y))`: a certificate `y` with (p y)_open ≥ 0,
/// (p y)_free = 0, (b − p_openᵀ f_min)·y < 0. `Err(None)`: numerical failure.
pub(crate) fn solve_tensions(
    p: &DMatrix<f64>,
    b: &[f64],
    open: &[bool],
    f_min: f64,
) -> Result<Vec<f64>, Option<Vec<f64>>> {
    let (m, n) = p.shape();
    let mut rhs: Vec<f64> = b.to_vec();
    for i in (0..m).filter(|&i| open[i]) {
        for (j, r) in rhs.iter_mut().enumerate() {
            *r -= f_min * p[(i, j)];
        }
    }
    // Variables: one per row (open: g = f − f_min; free: e⁺), then e⁻ per free row.
    let free: Vec<usize> = (0..m).filter(|&i| !open[i]).collect();
    let nv = m + free.len();
    let mut a = DMatrix::zeros(n, nv);
    let mut c = vec![0.0; nv];
    for i in 0..m {
        for j in 0..n {
            a[(j, i)] = p[(i, j)];
        }
        c[i] = if open[i] { 1.0 } else { 0.0 };
    }
    for (k, &i) in free.iter().enumerate() {
        for j in 0..n {
            a[(j, m + k)] = -p[(i, j)];
        }
    }
    match minimize(&c, &a, &rhs) {
        LpResult::Optimal(x) => {
            let mut f: Vec<f64> = (0..m)
                .map(|i| if open[i] { x[i] + f_min } else { x[i] })
                .collect();
            for (k, &i) in free.iter().enumerate() {
                f[i] -= x[m + k];
            }
            Ok(f)
        }
        LpResult::Infeasible => Err(certificate(p, &rhs, open)),
        LpResult::Unbounded | LpResult::IterationLimit => Err(None),
    }
}

/// Finds y with (p y)_open ≥ 0, (p y)_free = 0 and `target`·y = −1 (or, when
/// `target` is `None`, Σ_open (p y) = 1).
pub(crate) fn alternative(
    p: &DMatrix<f64>,
    target: Option<&[f64]>,
    open: &[bool],
) -> Option<Vec<f64>> {
    let (m, n) = p.shape();
    let opens: Vec<usize> = (0..m).filter(|&i| open[i]).collect();
    let nv = 2 * n + opens.len();
    let mut a = DMatrix::zeros(m + 1, nv);
    for i in 0..m {
        for j in 0..n {
            a[(i, j)] = p[(i, j)];
            a[(i, n + j)] = -p[(i, j)];
        }
    }
    for (k, &i) in opens.iter().enumerate() {
        a[(i, 2 * n + k)] = -1.0;
    }
    let mut b = vec![0.0; m + 1];
    match target {
        Some(t) => {
            for j in 0..n {
                a[(m, j)] = t[j];
                a[(m, n + j)] = -t[j];
            }
            b[m] = -1.0;
        }
        None => {
            for k in 0..opens.len() {
                a[(m, 2 * n + k)] = 1.0;
            }
            b[m] = 1.0;
        }
    }
    match minimize(&vec![0.0; nv], &a, &b) {
        LpResult::Optimal(x) => Some((0..n).map(|j| x[j] - x[n + j]).collect()),
        _ => None,
    }
}

fn certificate(p: &DMatrix<f64>, rhs: &[f64], open: &[bool]) -> Option<Vec<f64>> {
    alternative(p, Some(rhs), open)
}
