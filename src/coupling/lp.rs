//! A small dense linear-programming solver: two-phase simplex with Bland's
//! rule (no cycling), for the feasibility and tension problems.
//!
//! Solves `minimise cᵀx subject to A x = b, x ≥ 0`. Rows are equilibrated
//! (divided by their largest entry) before solving; a pivot must exceed
//! [`PIVOT_TOL`] and a reduced cost is negative below −[`COST_TOL`] × max|c|.
//! Phase 1 is infeasible when its optimum exceeds [`FEAS_TOL`] × (1 + max|b|).

use nalgebra::DMatrix;

/// Smallest accepted pivot magnitude (rows are scaled to max 1).
pub const PIVOT_TOL: f64 = 1e-10;
/// Relative tolerance for negative reduced costs.
pub const COST_TOL: f64 = 1e-10;
/// Relative tolerance for phase-1 infeasibility.
pub const FEAS_TOL: f64 = 1e-9;

/// Outcome of [`minimize`].
#[derive(Debug, Clone, PartialEq)]
pub enum LpResult {
    /// An optimal vertex.
    Optimal(Vec<f64>),
    /// No x ≥ 0 with A x = b.
    Infeasible,
    /// The objective decreases without bound.
    Unbounded,
    /// The iteration cap was reached (numerical trouble).
    IterationLimit,
}

struct Tableau {
    t: Vec<Vec<f64>>, // m constraint rows then the cost row; last column = rhs
    basis: Vec<usize>,
    width: usize, // number of variables (columns before rhs)
}

impl Tableau {
    fn pivot(&mut self, r: usize, c: usize) {
        let p = self.t[r][c];
        self.t[r].iter_mut().for_each(|v| *v /= p);
        let (before, rest) = self.t.split_at_mut(r);
        let Some((prow, after)) = rest.split_first_mut() else {
            return;
        };
        for row in before.iter_mut().chain(after.iter_mut()) {
            if super::budget::tick() {
                break;
            }
            let f = row[c];
            if f != 0.0 {
                row.iter_mut()
                    .zip(prow.iter())
                    .for_each(|(x, &y)| *x -= f * y);
                row[c] = 0.0;
            }
        }
        self.basis[r] = c;
    }

    /// Runs simplex on the cost row with columns `< allowed`; `Ok(())` at optimum.
    fn run(&mut self, allowed: usize, cost_tol: f64, cap: usize) -> Result<(), LpResult> {
        let m = self.basis.len();
        for _ in 0..cap {
            if super::budget::expired() {
                return Err(LpResult::IterationLimit);
            }
            let cost = &self.t[m];
            let Some(c) = (0..allowed).find(|&j| cost[j] < -cost_tol) else {
                return Ok(());
            };
            let mut best: Option<(f64, usize, usize)> = None;
            for r in 0..m {
                let a = self.t[r][c];
                if a > PIVOT_TOL {
                    let ratio = self.t[r][self.width] / a;
                    let better = match best {
                        None => true,
                        Some((br, _, bv)) => {
                            ratio < br - 1e-12 * br.abs().max(1.0)
                                || (ratio <= br + 1e-12 * br.abs().max(1.0) && self.basis[r] < bv)
                        }
                    };
                    if better {
                        best = Some((ratio, r, self.basis[r]));
                    }
                }
            }
            let Some((_, r, _)) = best else {
                return Err(LpResult::Unbounded);
            };
            self.pivot(r, c);
        }
        Err(LpResult::IterationLimit)
    }
}

/// Minimises `cᵀx` subject to `a x = b`, `x ≥ 0`. Never panics; mismatched
/// dimensions are reported as infeasible.
pub fn minimize(c: &[f64], a: &DMatrix<f64>, b: &[f64]) -> LpResult {
    match minimize_basis(c, a, b) {
        Ok((x, _)) => LpResult::Optimal(x),
        Err(e) => e,
    }
}

/// [`minimize`] that also returns the optimal basis: for each row, the
/// basic variable (`≥ a.ncols()` for an artificial left in a redundant row).
/// The tableau is sized with the analysis memory guard first; a refusal
/// (like the deadline) is [`LpResult::IterationLimit`].
pub fn minimize_basis(
    c: &[f64],
    a: &DMatrix<f64>,
    b: &[f64],
) -> Result<(Vec<f64>, Vec<usize>), LpResult> {
    let (m, n) = a.shape();
    if c.len() != n || b.len() != m || c.iter().chain(b).chain(a.iter()).any(|v| !v.is_finite()) {
        return Err(LpResult::Infeasible);
    }
    if !super::budget::reserve(m + 1, n + m + 1) {
        return Err(LpResult::IterationLimit);
    }
    let width = n + m;
    let mut t = Vec::with_capacity(m + 1);
    for (i, &bi) in b.iter().enumerate() {
        let scale = a.row(i).iter().fold(bi.abs(), |s, v| s.max(v.abs()));
        let sign = if bi < 0.0 { -1.0 } else { 1.0 };
        let k = if scale > 0.0 { sign / scale } else { 1.0 };
        let mut row: Vec<f64> = a.row(i).iter().map(|v| v * k).collect();
        row.extend((0..m).map(|j| if j == i { 1.0 } else { 0.0 }));
        row.push(bi * k);
        t.push(row);
    }
    let mut cost = vec![0.0; width + 1];
    for row in &t {
        for j in 0..n {
            cost[j] -= row[j];
        }
        cost[width] -= row[width];
    }
    t.push(cost);
    let mut tab = Tableau {
        t,
        basis: (n..n + m).collect(),
        width,
    };
    let cap = 50 * (m + n) + 1000;
    tab.run(n, COST_TOL, cap)?;
    let bmax = tab.t[..m]
        .iter()
        .fold(0.0_f64, |s, r| s.max(r[width].abs()));
    if -tab.t[m][width] > FEAS_TOL * (1.0 + bmax) {
        return Err(LpResult::Infeasible);
    }
    drive_out_artificials(&mut tab, n);
    let x = phase_two(&mut tab, c, n, cap)?;
    Ok((x, tab.basis))
}

fn drive_out_artificials(tab: &mut Tableau, n: usize) {
    for r in 0..tab.basis.len() {
        if tab.basis[r] >= n {
            if let Some(j) = (0..n).find(|&j| tab.t[r][j].abs() > PIVOT_TOL) {
                tab.pivot(r, j);
            }
        }
    }
}

fn phase_two(tab: &mut Tableau, c: &[f64], n: usize, cap: usize) -> Result<Vec<f64>, LpResult> {
    let m = tab.basis.len();
    let mut cost = vec![0.0; tab.width + 1];
    cost[..n].copy_from_slice(c);
    for r in 0..m {
        let bv = tab.basis[r];
        let f = if bv < n { cost[bv] } else { 0.0 };
        if f != 0.0 {
            cost.iter_mut()
                .zip(&tab.t[r])
                .for_each(|(x, &y)| *x -= f * y);
        }
    }
    tab.t[m] = cost;
    let cmax = c.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    tab.run(n, COST_TOL * cmax.max(1e-300), cap)?;
    let mut x = vec![0.0; n];
    for r in 0..m {
        if tab.basis[r] < n {
            x[tab.basis[r]] = tab.t[r][tab.width].max(0.0);
        }
    }
    Ok(x)
}
