//! Tension distribution: f with Pᵀ f = b, f ≥ f_min on open rows, minimum total
//! open tension, or a Farkas certificate that none exists.

use nalgebra::{DMatrix, DVector};

use super::linalg::{REL_TOL, Rref, max_abs, solve_square};
use super::lp::{LpResult, minimize, minimize_basis};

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

/// What the LP over the null-space coordinates found.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Reduced {
    /// f = Z y with f ≥ 1 on open rows and minimum Σ open f.
    Found(Vec<f64>),
    /// No such f exists.
    Infeasible,
    /// The reduced LP could not decide (degenerate basis, numerical
    /// trouble); the caller falls back to the LP over all tendons.
    Undecided,
}

/// Tensions that load no joint, over the null-space coordinates: with `z`
/// (rows: inputs, d columns) a basis of null(Pᵀ), f = Z y, and the LP
/// `min Σ_open (Z y)` subject to `(Z y)_open ≥ 1` has d unknowns. It is
/// solved as its dual, `max Σ λ` subject to `Z_openᵀ λ = Z_openᵀ 1`, λ ≥ 0,
/// which has d rows whatever the number of tendons (λ = 1 is feasible, so an
/// unbounded dual means no tensions exist); y is then read off the optimal
/// basis B as the solution of `Z_B y = 1`. Same feasible set and objective as
/// [`solve_tensions`] with b = 0 and f_min = 1.
pub(crate) fn null_space_tensions(z: &DMatrix<f64>, open: &[bool]) -> Reduced {
    let opens: Vec<usize> = (0..z.nrows()).filter(|&i| open[i]).collect();
    let d = z.ncols();
    let a = DMatrix::from_fn(d, opens.len(), |k, j| z[(opens[j], k)]);
    let rhs: Vec<f64> = (0..d)
        .map(|k| opens.iter().map(|&i| z[(i, k)]).sum())
        .collect();
    let basis = match minimize_basis(&vec![-1.0; opens.len()], &a, &rhs) {
        Ok((_, basis)) => basis,
        Err(LpResult::Unbounded) => return Reduced::Infeasible,
        Err(_) => return Reduced::Undecided,
    };
    let tight: Vec<usize> = basis.into_iter().filter(|&j| j < opens.len()).collect();
    if tight.len() != d {
        return Reduced::Undecided;
    }
    let zb = DMatrix::from_fn(d, d, |r, k| z[(opens[tight[r]], k)]);
    let Some(y) = solve_square(&zb, &vec![1.0; d]) else {
        return Reduced::Undecided;
    };
    let f: Vec<f64> = (z * DVector::from_vec(y)).as_slice().to_vec();
    let scale = f.iter().fold(1.0_f64, |s, v| s.max(v.abs()));
    if opens.iter().any(|&i| f[i] < 1.0 - 1e3 * REL_TOL * scale) {
        return Reduced::Undecided;
    }
    Reduced::Found(f)
}

/// The certificate of [`alternative`] with no target, found in the range of
/// P: u = P y with u ≥ 0 on open rows, 0 on the others and Σ u = 1 exists iff
/// Zᵀ u = 0 for `z` a basis of null(Pᵀ), an LP of d + 1 rows whatever the
/// number of tendons; y then solves the square system of the independent
/// rows of P (the pivots of `pt`, the row echelon form of Pᵀ). P has full
/// column rank. `None` when the LP or the check of P y = u fails (the caller
/// falls back to [`alternative`]).
pub(crate) fn range_certificate(
    p: &DMatrix<f64>,
    pt: &Rref,
    z: &DMatrix<f64>,
    open: &[bool],
) -> Option<Vec<f64>> {
    let (m, n) = p.shape();
    let opens: Vec<usize> = (0..m).filter(|&i| open[i]).collect();
    let d = z.ncols();
    if pt.pivots.len() != n || z.nrows() != m {
        return None;
    }
    let a = DMatrix::from_fn(d + 1, opens.len(), |k, j| {
        if k < d { z[(opens[j], k)] } else { 1.0 }
    });
    let mut b = vec![0.0; d + 1];
    b[d] = 1.0;
    let LpResult::Optimal(uo) = minimize(&vec![0.0; opens.len()], &a, &b) else {
        return None;
    };
    let mut u = vec![0.0; m];
    for (j, &i) in opens.iter().enumerate() {
        u[i] = uo[j];
    }
    let pb = DMatrix::from_fn(n, n, |r, c| p[(pt.pivots[r], c)]);
    let ub: Vec<f64> = pt.pivots.iter().map(|&i| u[i]).collect();
    let y = solve_square(&pb, &ub)?;
    let py = p * DVector::from_column_slice(&y);
    let tol =
        1e-7 * max_abs(p).max(f64::MIN_POSITIVE) * y.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    let ok = (0..m).all(|i| (py[i] - u[i]).abs() <= tol.max(1e-7 * u[i].abs()));
    ok.then_some(y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupling::linalg::rref;

    /// A deterministic xorshift, so every run checks the same matrices.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 % 20_001) as f64 / 10_000.0 - 1.0
        }
    }

    /// A random m × n matrix P, with Pᵀ f0 = 0 for a positive f0 when `balanced`.
    fn random_p(r: &mut Rng, m: usize, n: usize, balanced: bool) -> DMatrix<f64> {
        let mut p = DMatrix::from_fn(m, n, |_, _| r.next());
        if balanced {
            let f0 = DVector::from_fn(m, |_, _| 1.5 + r.next());
            let proj = p.transpose() * &f0 / f0.norm_squared();
            p -= &f0 * proj.transpose();
        }
        p
    }

    fn open_sum(f: &[f64], open: &[bool]) -> f64 {
        f.iter()
            .zip(open)
            .filter(|&(_, &o)| o)
            .map(|(v, _)| v)
            .sum()
    }

    /// The LP over the null-space coordinates against the LP over all
    /// tendons (the one it replaced) on 400 random problems with d = m − n
    /// from 2 to 6: the same verdict, and where tensions exist the same
    /// optimum Σ open f, both feasible; the certificates found in the range
    /// of P are certificates.
    #[test]
    fn null_space_lp_agrees_with_the_full_lp() {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut found, mut same_vertex, mut infeasible) = (0, 0, 0);
        for case in 0..400 {
            let n = 1 + case % 7;
            let m = n + 2 + case % 5;
            let p = random_p(&mut r, m, n, case % 3 != 0);
            let open: Vec<bool> = (0..m).map(|i| i % 5 != 4 || case % 2 == 0).collect();
            let pt = rref(&p.transpose());
            if pt.rank() < n {
                continue;
            }
            let z = pt.null_space();
            let old = solve_tensions(&p, &vec![0.0; n], &open, 1.0);
            match (null_space_tensions(&z, &open), old) {
                (Reduced::Found(f), Ok(g)) => {
                    found += 1;
                    let residual = (p.transpose() * DVector::from_column_slice(&f)).amax();
                    assert!(residual < 1e-9, "case {case}: Pᵀf = {residual}");
                    assert!(f.iter().zip(&open).all(|(v, &o)| !o || *v >= 1.0 - 1e-9));
                    let (a, b) = (open_sum(&f, &open), open_sum(&g, &open));
                    assert!(
                        (a - b).abs() <= 1e-7 * a.abs().max(1.0),
                        "case {case}: {a} vs {b}"
                    );
                    same_vertex += usize::from(f.iter().zip(&g).all(|(x, y)| (x - y).abs() < 1e-9));
                }
                (Reduced::Infeasible, Err(_)) => {
                    infeasible += 1;
                    let y = range_certificate(&p, &pt, &z, &open).expect("a certificate");
                    let py = &p * DVector::from_column_slice(&y);
                    let scale = py.amax();
                    assert!(scale > 1e-9, "case {case}: P y = 0");
                    for i in 0..m {
                        let ok = if open[i] {
                            py[i] >= -1e-9 * scale
                        } else {
                            py[i].abs() <= 1e-9 * scale
                        };
                        assert!(ok, "case {case}: (P y)_{i} = {}", py[i]);
                    }
                }
                (Reduced::Undecided, _) => {}
                (new, old) => panic!("case {case}: reduced {new:?}, full {old:?}"),
            }
        }
        // Both kinds were exercised; most optima are unique vertices.
        assert!(found > 100 && infeasible > 50, "{found} {infeasible}");
        assert!(same_vertex * 10 >= found * 9, "{same_vertex} of {found}");
    }
}
