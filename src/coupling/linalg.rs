//! Small dense linear algebra with relative tolerances: row echelon form,
//! rank, null spaces, inverse and pseudo-inverse.
//!
//! Rank decisions use Gaussian elimination with partial (row) pivoting on a
//! row-major copy: a pivot is accepted when its magnitude exceeds
//! [`REL_TOL`] × the largest entry of the original matrix. It is O(r·c·min(r,c))
//! and skips zero multipliers, so the triangular matrices of serial chains cost
//! far less than an SVD (which takes seconds at 1000 × 1000).

use nalgebra::DMatrix;

/// Relative tolerance for rank and zero tests: an entry is zero when it is
/// below `REL_TOL` × the scale (largest magnitude) of the matrix it belongs to.
pub const REL_TOL: f64 = 1e-9;

/// Largest absolute entry (0 for an empty matrix).
pub fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0_f64, |acc, v| acc.max(v.abs()))
}

/// Absolute tolerance for `m`: [`REL_TOL`] × its scale.
pub fn tolerance(m: &DMatrix<f64>) -> f64 {
    REL_TOL * max_abs(m)
}

/// Reduced row echelon form: nonzero rows only, each with a unit pivot.
#[derive(Debug, Clone, PartialEq)]
pub struct Rref {
    /// Number of columns.
    pub ncols: usize,
    /// Nonzero rows, pivot entries equal to 1, zeros above and below pivots.
    pub rows: Vec<Vec<f64>>,
    /// Pivot column of each row, increasing.
    pub pivots: Vec<usize>,
}

impl Rref {
    /// Rank of the matrix.
    pub fn rank(&self) -> usize {
        self.pivots.len()
    }

    /// Null-space basis as columns: one per free column, with 1 in that column.
    pub fn null_space(&self) -> DMatrix<f64> {
        let mut is_pivot = vec![false; self.ncols];
        for &p in &self.pivots {
            is_pivot[p] = true;
        }
        let free: Vec<usize> = (0..self.ncols).filter(|&c| !is_pivot[c]).collect();
        let mut n = DMatrix::zeros(self.ncols, free.len());
        for (k, &f) in free.iter().enumerate() {
            n[(f, k)] = 1.0;
            for (row, &p) in self.rows.iter().zip(&self.pivots) {
                n[(p, k)] = -row[f];
            }
        }
        n
    }

    /// The rows as a matrix (rank × ncols).
    pub fn matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.rows.len(), self.ncols, |i, j| self.rows[i][j])
    }
}

/// Reduced row echelon form of `m`, with tolerance relative to its scale.
pub fn rref(m: &DMatrix<f64>) -> Rref {
    rref_with(m, tolerance(m))
}

/// Reduced row echelon form of `m` with absolute pivot tolerance `tol`.
pub fn rref_with(m: &DMatrix<f64>, tol: f64) -> Rref {
    let (nr, nc) = m.shape();
    let mut a: Vec<Vec<f64>> = (0..nr)
        .map(|i| m.row(i).iter().copied().collect())
        .collect();
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..nc {
        // The O(n³) kernel of the analysis: stop at the wall-clock limit.
        if r == nr || super::budget::expired() {
            break;
        }
        let Some(p) = pivot_row(&a, r, c, tol) else {
            a.iter_mut().skip(r).for_each(|row| row[c] = 0.0);
            continue;
        };
        a.swap(r, p);
        eliminate_column(&mut a, r, c);
        pivots.push(c);
        r += 1;
    }
    a.truncate(r);
    for (row, &c) in a.iter_mut().zip(&pivots) {
        let inv = 1.0 / row[c];
        row.iter_mut().for_each(|v| *v *= inv);
        row[c] = 1.0;
    }
    Rref {
        ncols: nc,
        rows: a,
        pivots,
    }
}

fn pivot_row(a: &[Vec<f64>], r: usize, c: usize, tol: f64) -> Option<usize> {
    let (mut best, mut at) = (tol, None);
    for (i, row) in a.iter().enumerate().skip(r) {
        if row[c].abs() > best {
            best = row[c].abs();
            at = Some(i);
        }
    }
    at
}

/// Clears column `c` in every row but `r`, using row `r` (pivot at `c`).
fn eliminate_column(a: &mut [Vec<f64>], r: usize, c: usize) {
    let (before, rest) = a.split_at_mut(r);
    let Some((pivot_row, after)) = rest.split_first_mut() else {
        return;
    };
    let pivot = pivot_row[c];
    for row in before.iter_mut().chain(after.iter_mut()) {
        let f = row[c] / pivot;
        if f != 0.0 {
            for (x, &p) in row[c..].iter_mut().zip(&pivot_row[c..]) {
                *x -= f * p;
            }
            row[c] = 0.0;
        }
    }
}

/// Rank of `m`.
pub fn rank(m: &DMatrix<f64>) -> usize {
    rref(m).rank()
}

/// Inverse or Moore–Penrose pseudo-inverse of a matrix.
#[derive(Debug, Clone, PartialEq)]
pub enum Inverse {
    /// Square and full rank.
    Exact(DMatrix<f64>),
    /// Otherwise: the pseudo-inverse.
    Pseudo(DMatrix<f64>),
}

impl Inverse {
    /// The matrix, whichever kind.
    pub fn matrix(&self) -> &DMatrix<f64> {
        match self {
            Inverse::Exact(m) | Inverse::Pseudo(m) => m,
        }
    }
}

/// Inverse (square, full rank) or pseudo-inverse of `a`, whose rank is `rank`.
/// Full column or row rank uses a Householder QR (A⁺ = R⁻¹Qᵀ); only
/// rank-deficient matrices pay for an SVD. `None` only if a solver fails.
pub fn inverse(a: &DMatrix<f64>, rank: usize) -> Option<Inverse> {
    let (nr, nc) = a.shape();
    if nr == 0 || nc == 0 {
        return Some(Inverse::Pseudo(DMatrix::zeros(nc, nr)));
    }
    if nr == nc && rank == nr {
        return a.clone().try_inverse().map(Inverse::Exact);
    }
    if rank == nc {
        return qr_pinv(a).map(Inverse::Pseudo);
    }
    if rank == nr {
        return qr_pinv(&a.transpose()).map(|p| Inverse::Pseudo(p.transpose()));
    }
    let eps = tolerance(a).max(f64::MIN_POSITIVE);
    a.clone().pseudo_inverse(eps).ok().map(Inverse::Pseudo)
}

/// Pseudo-inverse of a tall matrix of full column rank.
fn qr_pinv(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let qr = a.clone().qr();
    let (q, r) = (qr.q(), qr.r());
    r.solve_upper_triangular(&q.transpose())
}

/// Sets entries below `tol` in magnitude to exactly zero (and −0 to 0).
pub fn clean(v: &mut [f64], tol: f64) {
    for x in v.iter_mut() {
        if x.abs() <= tol {
            *x = 0.0;
        }
    }
}
