//! Small dense linear algebra with relative tolerances: row echelon form,
//! rank, null spaces, inverse and pseudo-inverse.
//!
//! Rank decisions use Gaussian elimination with partial (row) pivoting on a
//! row-major copy: a pivot is accepted when its magnitude exceeds
//! [`REL_TOL`] × the largest entry of the original matrix. It is O(r·c·min(r,c))
//! and skips zero multipliers, so the triangular matrices of serial chains cost
//! far less than an SVD (which takes seconds at 1000 × 1000).
//!
//! Every kernel here sizes its dense copies with [`budget::reserve`] and polls
//! the deadline ([`budget::expired`], [`budget::tick`]) at least once per
//! column or row, so `--max-analysis-time` stops it within a few milliseconds
//! even at thousands of columns. The inverse and the QR pseudo-inverse run
//! nalgebra's own steps (LU Gauss steps, Householder reflections, triangular
//! solves one right-hand side at a time) in nalgebra's order for each
//! column, only with the deadline polled between steps and the QR's columns
//! taken in blocks (so a 1001 × 1000 matrix is not streamed through the
//! cache once per step), so their results are bit for bit those of
//! `try_inverse` and `QR` + `solve_upper_triangular`.

use nalgebra::{ComplexField, DMatrix, DVector};

use super::budget;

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

    /// The free (non-pivot) columns, increasing.
    pub fn free_columns(&self) -> Vec<usize> {
        let mut is_pivot = vec![false; self.ncols];
        for &p in &self.pivots {
            if let Some(x) = is_pivot.get_mut(p) {
                *x = true;
            }
        }
        (0..self.ncols).filter(|&c| !is_pivot[c]).collect()
    }

    /// Null-space basis as columns: one per free column, with 1 in that column.
    /// Empty (ncols × 0) if the memory limit refuses it.
    pub fn null_space(&self) -> DMatrix<f64> {
        let free = self.free_columns();
        if !budget::reserve(self.ncols, free.len()) {
            return DMatrix::zeros(self.ncols, 0);
        }
        let mut n = DMatrix::zeros(self.ncols, free.len());
        for (k, &f) in free.iter().enumerate() {
            if budget::tick() {
                break;
            }
            n[(f, k)] = 1.0;
            for (row, &p) in self.rows.iter().zip(&self.pivots) {
                n[(p, k)] = -row[f];
            }
        }
        n
    }

    /// Column `k` of [`Rref::null_space`] alone, without the others.
    pub fn null_vector(&self, k: usize) -> Option<Vec<f64>> {
        let f = *self.free_columns().get(k)?;
        let mut v = vec![0.0; self.ncols];
        v[f] = 1.0;
        for (row, &p) in self.rows.iter().zip(&self.pivots) {
            v[p] = -row[f];
        }
        Some(v)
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
    if !budget::reserve(nr, nc) {
        return Rref {
            ncols: nc,
            rows: Vec::new(),
            pivots: Vec::new(),
        };
    }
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
        if budget::tick() {
            return;
        }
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

/// Largest `rows × cols × min(rows, cols)` for which a rank-deficient
/// pseudo-inverse is taken by SVD (nalgebra's, which cannot be stopped
/// half-way); larger ones go through a rank factorisation whose QRs poll the
/// deadline.
pub const SVD_WORK: usize = 1 << 18;

/// Inverse (square, full rank) or pseudo-inverse of `a`, whose rank is `rank`.
/// Full column or row rank uses a Householder QR (A⁺ = R⁻¹Qᵀ); rank-deficient
/// matrices pay for an SVD when small ([`SVD_WORK`]) and otherwise go through
/// A = C F (pivot columns times the row echelon form), A⁺ = F⁺ C⁺. `None` if a
/// solver fails, the deadline passes or the memory limit refuses the copies.
pub fn inverse(a: &DMatrix<f64>, rank: usize) -> Option<Inverse> {
    let (nr, nc) = a.shape();
    if nr == 0 || nc == 0 {
        return Some(Inverse::Pseudo(DMatrix::zeros(nc, nr)));
    }
    // The copy being factored, Q (or the LU's identity), R and the result.
    if !budget::reserve(4 * nr, nc) {
        return None;
    }
    if nr == nc && rank == nr {
        return if nr < 5 {
            a.clone().try_inverse()
        } else {
            lu_inverse(a)
        }
        .map(Inverse::Exact);
    }
    if rank == nc {
        return qr_pinv(a).map(Inverse::Pseudo);
    }
    if rank == nr {
        return qr_pinv(&a.transpose()).map(|p| Inverse::Pseudo(p.transpose()));
    }
    if nr.saturating_mul(nc).saturating_mul(nr.min(nc)) <= SVD_WORK {
        let eps = tolerance(a).max(f64::MIN_POSITIVE);
        return a.clone().pseudo_inverse(eps).ok().map(Inverse::Pseudo);
    }
    rank_factor_pinv(a).map(Inverse::Pseudo)
}

/// nalgebra's `try_inverse` for n ≥ 5 (LU with partial pivoting, then the
/// unit-lower and upper triangular solves of the permuted identity), with
/// the deadline polled at every column. Each update is nalgebra's
/// `y = a·x·1 + 1·y`; the ones with a zero factor (which leave `y` as it was,
/// up to the sign of a zero) are skipped, so a sparse matrix costs its
/// nonzeros (the identity of 2,000 drives: O(n²), not n³) and the values are
/// nalgebra's bit for bit.
fn lu_inverse(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let dim = a.nrows();
    let mut m = a.clone();
    let mut perm: Vec<usize> = (0..dim).collect();
    for i in 0..dim {
        if budget::expired() {
            return None;
        }
        let piv = m.view_range(i.., i).icamax() + i;
        let diag = m[(piv, i)];
        if diag == 0.0 {
            return None;
        }
        if piv != i {
            m.swap_rows(i, piv);
            perm.swap(i, piv);
        }
        let inv_diag = 1.0 / diag;
        let rows: Vec<usize> = ((i + 1)..dim).filter(|&r| m[(r, i)] != 0.0).collect();
        for &r in &rows {
            m[(r, i)] *= inv_diag;
        }
        for k in (i + 1)..dim {
            let f = -m[(i, k)];
            if f != 0.0 {
                for &r in &rows {
                    m[(r, k)] += f * m[(r, i)];
                }
            }
        }
    }
    if (0..dim).any(|i| m[(i, i)] == 0.0) {
        return None;
    }
    let below: Vec<Vec<usize>> = (0..dim)
        .map(|i| ((i + 1)..dim).filter(|&r| m[(r, i)] != 0.0).collect())
        .collect();
    let above: Vec<Vec<usize>> = (0..dim)
        .map(|i| (0..i).filter(|&r| m[(r, i)] != 0.0).collect())
        .collect();
    let mut out = DMatrix::zeros(dim, dim);
    let mut b = vec![0.0; dim];
    for (row, &k) in perm.iter().enumerate() {
        if budget::expired() {
            return None;
        }
        // Column k of the permuted identity has its one at `row`.
        b.fill(0.0);
        b[row] = 1.0;
        for i in 0..dim {
            let coeff = b[i];
            if coeff != 0.0 {
                for &r in &below[i] {
                    b[r] += -coeff * m[(r, i)];
                }
            }
        }
        for i in (0..dim).rev() {
            let coeff = b[i] / m[(i, i)];
            b[i] = coeff;
            if coeff != 0.0 {
                for &r in &above[i] {
                    b[r] += -coeff * m[(r, i)];
                }
            }
        }
        out.set_column(k, &DVector::from_column_slice(&b));
    }
    Some(out)
}

/// Columns per block of the blocked QR steps below: a block of columns of
/// 1000 rows (256 KB) stays in the cache while every reflection of a panel
/// is applied to it.
const QR_BLOCK: usize = 32;

/// Reflections applied together to each column of a block of Q (their axes,
/// 8 × 8 KB at 1000 rows, stay in the first-level cache with the column).
const Q_GROUP: usize = 8;

/// Pseudo-inverse of a tall matrix of full column rank: nalgebra's
/// `QR::new`, `q()`, `r()` and `solve_upper_triangular`, with the same
/// floating-point operations on every column in the same order, only
/// grouped by blocks of columns so the matrix is not streamed through the
/// cache once per Householder step (issue 14 item 1: a 1001 × 1000 A_rot).
/// Each column still receives nalgebra's reflections (a `dotc` and an
/// `axpy`) and its triangular-solve updates one after the other, so the
/// result is bit for bit nalgebra's. The O(n³) updates run on contiguous
/// column slices ([`dot`], [`reflect`]), which the compiler vectorizes
/// (nalgebra's strided loops it does not); R is read from the factored
/// matrix in place.
fn qr_pinv(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let (nr, nc) = a.shape();
    let min = nr.min(nc);
    let mut m = a.clone();
    let diag = householder_blocked(&mut m, min)?;
    let mut q = DMatrix::<f64>::identity(nr, min);
    let ms = m.as_slice();
    let qs = q.as_mut_slice();
    let steps: Vec<Step<'_>> = (0..min)
        .map(|i| {
            Some(Step {
                start: i,
                axis: ms.get(i * nr + i..(i + 1) * nr)?,
                sign: ComplexField::signum(*diag.get(i)?),
            })
        })
        .collect::<Option<_>>()?;
    // Reflection i touches the columns i.. of Q (nalgebra's `q()` applies
    // them from the last to the first): column j takes reflections j,
    // j − 1, …, 0 in turn. They go Q_GROUP at a time over a block of
    // QR_BLOCK columns (which stay in the cache), each column taking the
    // group's reflections one after the other, fused. Block k costs about k:
    // the blocks alternate between this thread and a helper.
    let q_block = |(k0, block): (usize, &mut [f64]), expired: &dyn Fn() -> bool| {
        let k1 = (k0 + QR_BLOCK).min(min);
        let mut hi = k1;
        while hi > 0 {
            if expired() {
                return false;
            }
            let lo = hi.saturating_sub(Q_GROUP);
            for j in lo.max(k0)..k1 {
                let (Some(col), Some(group)) = (
                    block.get_mut((j - k0) * nr..(j - k0 + 1) * nr),
                    steps.get(lo..hi.min(j + 1)),
                ) else {
                    return false;
                };
                reflect_steps(col, group.iter().rev().copied());
            }
            hi = lo;
        }
        true
    };
    // The costliest blocks (the last) first, so the two threads end together.
    let mut blocks: Vec<_> = (0..min)
        .step_by(QR_BLOCK)
        .zip(qs.chunks_mut(QR_BLOCK * nr))
        .collect();
    blocks.reverse();
    if !split_columns(blocks, nr * min * min / 2, q_block) {
        return None;
    }
    let mut x = q.transpose();
    solve_upper_blocked(&m, &diag, &mut x).then_some(x)
}

/// nalgebra's `dotc` of two real vectors of equal length (its eight
/// accumulators, summed in its order, then the tail), on slices.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0_f64; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let (ta, tb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for ((s, &p), &q) in acc.iter_mut().zip(x).zip(y) {
            *s += p * q;
        }
    }
    let mut res = 0.0;
    res += acc[0] + acc[4];
    res += acc[1] + acc[5];
    res += acc[2] + acc[6];
    res += acc[3] + acc[7];
    for (&p, &q) in ta.iter().zip(tb) {
        res += p * q;
    }
    res
}

/// nalgebra's `Reflection::reflect_with_sign` (bias 0) on one column:
/// `col = f·axis + sign·col` with `f = −2·sign·(axis · col)`.
fn reflect(axis: &[f64], col: &mut [f64], sign: f64) {
    let factor = dot(axis, col) * (sign * -2.0);
    update(axis, col, factor, sign);
}

/// The update of [`reflect`] with its factor known.
fn update(axis: &[f64], col: &mut [f64], factor: f64, sign: f64) {
    for (y, &x) in col.iter_mut().zip(axis) {
        *y = factor * x + sign * *y;
    }
}

/// One reflection of a sequence applied to a column: its axis holds rows
/// `start..` of the column.
#[derive(Clone, Copy)]
struct Step<'a> {
    start: usize,
    axis: &'a [f64],
    sign: f64,
}

/// Applies `steps` in order to `col` (a whole column), each as
/// [`reflect`] would on `col[start..]`: the same products and sums in the
/// same order, so the same bits. When a step starts one row after or one
/// row before the one before it (the reflections of a QR panel, or Q's
/// built from the last), its [`dot`] is summed while the step before
/// updates the column: one pass over the column per reflection, not two.
fn reflect_steps<'a>(col: &mut [f64], steps: impl IntoIterator<Item = Step<'a>>) {
    let mut cur: Option<(Step<'a>, f64)> = None;
    for next in steps {
        let d = match cur {
            None => dot(next.axis, &col[next.start..]),
            Some((c, d)) => {
                let f = d * (c.sign * -2.0);
                if next.start == c.start + 1 {
                    update_then_dot_below(col, c, f, next)
                } else if next.start + 1 == c.start {
                    update_then_dot_above(col, c, f, next)
                } else {
                    update(c.axis, &mut col[c.start..], f, c.sign);
                    dot(next.axis, &col[next.start..])
                }
            }
        };
        cur = Some((next, d));
    }
    if let Some((c, d)) = cur {
        update(c.axis, &mut col[c.start..], d * (c.sign * -2.0), c.sign);
    }
}

/// [`dot`]'s eight accumulators summed in its order, then `tail`'s
/// products.
fn finish_dot(acc: &[f64; 8], axis_tail: &[f64], col_tail: &[f64]) -> f64 {
    let mut res = 0.0;
    res += acc[0] + acc[4];
    res += acc[1] + acc[5];
    res += acc[2] + acc[6];
    res += acc[3] + acc[7];
    for (&p, &q) in axis_tail.iter().zip(col_tail) {
        res += p * q;
    }
    res
}

/// Over whole chunks of eight: `y = f·ax + sign·y`, then `acc[k] += bx·y`.
fn update_dot_chunks(y: &mut [f64], ax: &[f64], bx: &[f64], f: f64, sign: f64, acc: &mut [f64; 8]) {
    for ((yc, ac), bc) in y
        .chunks_exact_mut(8)
        .zip(ax.chunks_exact(8))
        .zip(bx.chunks_exact(8))
    {
        for k in 0..8 {
            yc[k] = f * ac[k] + sign * yc[k];
            acc[k] += bc[k] * yc[k];
        }
    }
}

/// Step `c` (factor `f`) on `col[c.start..]`, and the dot of step `n`,
/// which starts one row below it, with the column as `c` leaves it.
fn update_then_dot_below(col: &mut [f64], c: Step<'_>, f: f64, n: Step<'_>) -> f64 {
    let y = &mut col[c.start..];
    let Some((y0, y)) = y.split_first_mut() else {
        return 0.0;
    };
    let Some((&a0, ax)) = c.axis.split_first() else {
        return 0.0;
    };
    *y0 = f * a0 + c.sign * *y0;
    let len = y.len().min(ax.len()).min(n.axis.len());
    let full = len / 8 * 8;
    let mut acc = [0.0_f64; 8];
    update_dot_chunks(
        &mut y[..full],
        &ax[..full],
        &n.axis[..full],
        f,
        c.sign,
        &mut acc,
    );
    update(&ax[full..], &mut y[full..], f, c.sign);
    finish_dot(&acc, &n.axis[full..], &y[full..])
}

/// Step `c` (factor `f`) on `col[c.start..]`, and the dot of step `n`,
/// which starts one row above it (that row `c` does not touch), with the
/// column as `c` leaves it.
fn update_then_dot_above(col: &mut [f64], c: Step<'_>, f: f64, n: Step<'_>) -> f64 {
    let d = &mut col[n.start..];
    let len = d.len().min(n.axis.len());
    let mut acc = [0.0_f64; 8];
    let full = if len >= 8 && c.axis.len() + 1 >= len {
        // The first chunk: its row 0 is not reflected by `c`.
        acc[0] += n.axis[0] * d[0];
        for k in 1..8 {
            d[k] = f * c.axis[k - 1] + c.sign * d[k];
            acc[k] += n.axis[k] * d[k];
        }
        let full = len / 8 * 8;
        update_dot_chunks(
            &mut d[8..full],
            &c.axis[7..full - 1],
            &n.axis[8..full],
            f,
            c.sign,
            &mut acc,
        );
        update(&c.axis[full - 1..], &mut d[full..], f, c.sign);
        full
    } else {
        update(c.axis, &mut d[1..], f, c.sign);
        0
    };
    finish_dot(&acc, &n.axis[full..len], &d[full..len])
}

/// nalgebra's `QR::new` steps (`clear_column_unchecked` for each column in
/// turn) on `m`, returning the diagonal. A panel of [`QR_BLOCK`] columns is
/// reduced first, then its reflections are applied, in order, to each
/// later column: every column sees the same reflections in the same order.
fn householder_blocked(m: &mut DMatrix<f64>, min: usize) -> Option<Vec<f64>> {
    let (nr, nc) = m.shape();
    let mut diag = Vec::with_capacity(min);
    // The sign of each applied reflection; `None` when the column was zero
    // and nalgebra applies none.
    let mut signs: Vec<Option<f64>> = Vec::with_capacity(min);
    for i0 in (0..min).step_by(QR_BLOCK) {
        let i1 = (i0 + QR_BLOCK).min(min);
        for i in i0..i1 {
            if budget::expired() {
                return None;
            }
            let mut axis = m.view_range_mut(i.., i);
            let (norm, not_zero) = nalgebra::linalg::householder::reflection_axis_mut(&mut axis);
            let sign = not_zero.then(|| norm.signum());
            if let Some(sign) = sign {
                let (left, right) = m.as_mut_slice().split_at_mut((i + 1) * nr);
                let axis = left.get(i * nr + i..)?;
                for col in right.chunks_exact_mut(nr).take(i1 - i - 1) {
                    reflect(axis, col.get_mut(i..)?, sign);
                }
            }
            diag.push(norm);
            signs.push(sign);
        }
        let (left, right) = m.as_mut_slice().split_at_mut(i1 * nr);
        let panel: Vec<Step<'_>> = (i0..i1)
            .zip(signs.get(i0..i1)?)
            .filter_map(|(i, &sign)| {
                Some(Step {
                    start: i,
                    axis: left.get(i * nr + i..(i + 1) * nr)?,
                    sign: sign?,
                })
            })
            .collect();
        let update = |(j, col): (usize, &mut [f64]), expired: &dyn Fn() -> bool| {
            if j % QR_BLOCK == 0 && expired() {
                return false;
            }
            reflect_steps(col, panel.iter().copied());
            true
        };
        let cols: Vec<_> = (i1..nc).zip(right.chunks_exact_mut(nr)).collect();
        let work = (nc - i1) * (nr - i0) * panel.len();
        if !split_columns(cols, work, update) {
            return None;
        }
    }
    Some(diag)
}

/// nalgebra's `solve_upper_triangular_mut(r, x)` (back substitution, one
/// right-hand side at a time) for the R of a QR: its strict upper triangle
/// is that of the factored `m`, its diagonal the moduli of `diag`. Over
/// blocks of right-hand sides so each column of R is read once per block;
/// `false` on a zero diagonal entry or the deadline.
fn solve_upper_blocked(m: &DMatrix<f64>, diag: &[f64], x: &mut DMatrix<f64>) -> bool {
    let nr = m.nrows();
    let dim = diag.len();
    let ncols = x.ncols();
    let ms = m.as_slice();
    let blocks: Vec<&mut [f64]> = x.as_mut_slice().chunks_mut(QR_BLOCK * dim.max(1)).collect();
    let solve = |b: &mut [f64], expired: &dyn Fn() -> bool| solve_block(ms, nr, diag, b, expired);
    split_columns(blocks, dim * dim / 2 * ncols, solve)
}

/// [`solve_upper_blocked`] for one block of right-hand sides (whole
/// columns of `diag.len()` entries), R's rows from the last to the first.
fn solve_block(
    ms: &[f64],
    nr: usize,
    diag: &[f64],
    block: &mut [f64],
    expired: &dyn Fn() -> bool,
) -> bool {
    let mut i = diag.len();
    while i > 0 {
        if i % QR_BLOCK < 2 && expired() {
            return false;
        }
        // Rows i − 1 and i − 2 together where there are two: each
        // right-hand side is read and written once for both, and every
        // entry still takes row i − 1's update, then row i − 2's.
        let ok = if i >= 2 {
            solve_two_rows(ms, nr, diag, block, i - 2)
        } else {
            solve_row(ms, nr, diag, block, i - 1)
        };
        if !ok {
            return false;
        }
        i = i.saturating_sub(2);
    }
    true
}

/// Rows `lo + 1` and `lo` of the back substitution on every right-hand
/// side of `block`.
fn solve_two_rows(ms: &[f64], nr: usize, diag: &[f64], block: &mut [f64], lo: usize) -> bool {
    let dim = diag.len();
    let hi = lo + 1;
    let (Some(&d1), Some(&d2)) = (diag.get(hi), diag.get(lo)) else {
        return false;
    };
    let (d1, d2) = (ComplexField::modulus(d1), ComplexField::modulus(d2));
    if d1 == 0.0 || d2 == 0.0 {
        return false;
    }
    let (Some(r1), Some(r2)) = (ms.get(hi * nr..hi * nr + hi), ms.get(lo * nr..lo * nr + lo))
    else {
        return false;
    };
    let Some((&r1_lo, r1_above)) = r1.split_last() else {
        return false;
    };
    for b in block.chunks_exact_mut(dim) {
        let (above, rest) = b.split_at_mut(lo);
        let [b_lo, b_hi, ..] = rest else {
            return false;
        };
        let c1 = *b_hi / d1;
        *b_hi = c1;
        let m1 = -c1;
        *b_lo += m1 * r1_lo;
        let c2 = *b_lo / d2;
        *b_lo = c2;
        let m2 = -c2;
        for ((y, &p), &q) in above.iter_mut().zip(r1_above).zip(r2) {
            *y += m1 * p;
            *y += m2 * q;
        }
    }
    true
}

/// Row `row` of the back substitution on every right-hand side of `block`.
fn solve_row(ms: &[f64], nr: usize, diag: &[f64], block: &mut [f64], row: usize) -> bool {
    let dim = diag.len();
    let Some(&d) = diag.get(row) else {
        return false;
    };
    let d = ComplexField::modulus(d);
    if d == 0.0 {
        return false;
    }
    let Some(rcol) = ms.get(row * nr..row * nr + row) else {
        return false;
    };
    for b in block.chunks_exact_mut(dim) {
        let (above, rest) = b.split_at_mut(row);
        let Some(bi) = rest.first_mut() else {
            return false;
        };
        let coeff = *bi / d;
        *bi = coeff;
        let minus = -coeff;
        for (y, &r) in above.iter_mut().zip(rcol) {
            *y += minus * r;
        }
    }
    true
}

/// The least work (multiply-adds) for which a QR step hands half of its
/// columns to a helper thread: starting one costs tens of microseconds.
const SPLIT_WORK: usize = 1 << 20;

/// Runs `f` on every item of `items`, taken in order by this thread and a
/// scoped helper thread as each is free (this thread alone when `work` is
/// below [`SPLIT_WORK`], the machine has one core or no thread starts); true
/// when every call returned true. Each item is a set of whole columns that
/// `f` changes alone, so the result is the same, bit for bit, whichever
/// thread takes which. `f`'s second argument polls the deadline: the run's
/// own here, a copy of it ([`budget::remote`]) on the helper.
fn split_columns<T: Send>(
    items: Vec<T>,
    work: usize,
    f: impl Fn(T, &dyn Fn() -> bool) -> bool + Sync,
) -> bool {
    static CORES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    let cores = *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |p| p.get()));
    let queue = std::sync::Mutex::new(items.into_iter());
    let next = || queue.lock().ok().and_then(|mut q| q.next());
    let run = |expired: &dyn Fn() -> bool| {
        while let Some(x) = next() {
            if !f(x, expired) {
                return false;
            }
        }
        true
    };
    if work < SPLIT_WORK || cores < 2 {
        return run(&budget::expired);
    }
    let remote = budget::remote();
    std::thread::scope(|s| {
        let helper = std::thread::Builder::new().spawn_scoped(s, || run(&|| remote.expired()));
        let here = run(&budget::expired);
        // A panic in the helper is a failed step; without a helper, this
        // thread took every item.
        let there = match helper {
            Ok(h) => h.join().unwrap_or(false),
            Err(_) => true,
        };
        here && there
    })
}

/// A⁺ = F⁺ C⁺ for A = C F: F the rows of A's reduced row echelon form (full
/// row rank), C the pivot columns of A (full column rank).
fn rank_factor_pinv(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let e = rref(a);
    if e.rank() == 0 {
        return Some(DMatrix::zeros(a.ncols(), a.nrows()));
    }
    let f = e.matrix();
    let c = DMatrix::from_fn(a.nrows(), e.rank(), |i, k| a[(i, e.pivots[k])]);
    let c_pinv = qr_pinv(&c)?;
    let f_pinv = qr_pinv(&f.transpose())?.transpose();
    let mut out = DMatrix::zeros(a.ncols(), a.nrows());
    for j in 0..a.nrows() {
        if budget::expired() {
            return None;
        }
        out.set_column(j, &(&f_pinv * c_pinv.column(j)));
    }
    Some(out)
}

/// Solves the square system `a x = b` by Gaussian elimination with partial
/// pivoting; `None` if `a` is singular (pivot ≤ [`tolerance`]), the deadline
/// passes or the memory limit refuses the copy.
pub fn solve_square(a: &DMatrix<f64>, b: &[f64]) -> Option<Vec<f64>> {
    let n = a.nrows();
    if a.ncols() != n || b.len() != n || !budget::reserve(n, n) {
        return None;
    }
    let tol = tolerance(a);
    let mut m: Vec<Vec<f64>> = (0..n).map(|i| a.row(i).iter().copied().collect()).collect();
    let mut x = b.to_vec();
    for c in 0..n {
        if budget::expired() {
            return None;
        }
        let p = pivot_row(&m, c, c, tol)?;
        m.swap(c, p);
        x.swap(c, p);
        let (top, rest) = m.split_at_mut(c + 1);
        let pr = &top[c];
        for (k, row) in rest.iter_mut().enumerate() {
            let f = row[c] / pr[c];
            if f != 0.0 {
                for (v, &q) in row[c..].iter_mut().zip(&pr[c..]) {
                    *v -= f * q;
                }
                x[c + 1 + k] -= f * x[c];
            }
        }
    }
    for c in (0..n).rev() {
        let s: f64 = ((c + 1)..n).map(|j| m[c][j] * x[j]).sum();
        x[c] = (x[c] - s) / m[c][c];
    }
    Some(x)
}

/// Sets entries below `tol` in magnitude to exactly zero (and −0 to 0).
pub fn clean(v: &mut [f64], tol: f64) {
    for x in v.iter_mut() {
        if x.abs() <= tol {
            *x = 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random(seed: u64, r: usize, c: usize, density: u64) -> DMatrix<f64> {
        let mut s = seed | 1;
        DMatrix::from_fn(r, c, |_, _| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            if s % 100 < density {
                (s % 2001) as f64 / 1000.0 - 1.0
            } else {
                0.0
            }
        })
    }

    /// Equal values (a zero's sign may differ: every writer prints −0 as 0).
    fn same(a: &DMatrix<f64>, b: &DMatrix<f64>) -> bool {
        a.shape() == b.shape() && a.iter().zip(b.iter()).all(|(x, y)| x == y)
    }

    #[test]
    fn stoppable_lu_inverse_is_nalgebras_bit_for_bit() {
        for (k, n) in (5..40).enumerate() {
            for density in [100, 30, 5] {
                let mut a = random(k as u64 * 31 + density, n, n, density);
                for i in 0..n {
                    a[(i, (i * 7) % n)] += 2.0;
                }
                let ours = lu_inverse(&a);
                let theirs = a.clone().try_inverse();
                match (ours, theirs) {
                    (Some(x), Some(y)) => assert!(same(&x, &y), "n {n} density {density}"),
                    (None, None) => {}
                    (x, y) => panic!("n {n}: {} vs {}", x.is_some(), y.is_some()),
                }
            }
        }
    }

    #[test]
    fn stoppable_qr_pinv_is_nalgebras_bit_for_bit() {
        for (k, (r, c)) in [(6, 5), (12, 3), (30, 29), (41, 40), (9, 9)]
            .into_iter()
            .enumerate()
        {
            let a = random(k as u64 + 7, r, c, 60) + DMatrix::identity(r, c);
            let qr = a.clone().qr();
            let theirs = qr.r().solve_upper_triangular(&qr.q().transpose());
            let ours = qr_pinv(&a);
            assert!(same(&ours.unwrap(), &theirs.unwrap()), "{r} x {c}");
        }
    }

    /// Sizes past the block size, with a zero column (nalgebra applies no
    /// reflection for it) and triangular shapes like A_rot's.
    #[test]
    fn blocked_qr_pinv_is_nalgebras_bit_for_bit() {
        for (k, (r, c)) in [
            (33, 32),
            (70, 65),
            (101, 100),
            (97, 97),
            (200, 64),
            (258, 257),
            (16, 9),
        ]
        .into_iter()
        .enumerate()
        {
            let mut a = random(k as u64 + 70, r, c, 60) + DMatrix::identity(r, c);
            if k == 1 {
                a.column_mut(40).fill(0.0);
            }
            if k == 2 {
                a.fill_upper_triangle(0.0, 1);
            }
            let qr = a.clone().qr();
            let theirs = qr.r().solve_upper_triangular(&qr.q().transpose());
            let ours = qr_pinv(&a);
            match (ours, theirs) {
                (Some(o), Some(t)) => assert!(same(&o, &t), "{r} x {c}"),
                (o, t) => assert_eq!(o.is_some(), t.is_some(), "{r} x {c}"),
            }
        }
    }

    #[test]
    fn large_rank_deficient_pseudo_inverse_by_rank_factorisation() {
        // Rank 20 in 90 × 70: past SVD_WORK, so A = C F.
        let a = random(3, 90, 20, 100) * random(5, 20, 70, 100);
        let rank = rref(&a).rank();
        assert_eq!(rank, 20);
        let Some(Inverse::Pseudo(p)) = inverse(&a, rank) else {
            panic!("no pseudo-inverse");
        };
        let svd = a.clone().pseudo_inverse(1e-9).unwrap();
        assert!(
            (&p - &svd).amax() < 1e-8 * svd.amax(),
            "{}",
            (&p - &svd).amax()
        );
    }

    #[test]
    fn solve_square_solves() {
        let a = random(11, 30, 30, 100) + DMatrix::identity(30, 30) * 3.0;
        let x: Vec<f64> = (0..30).map(|i| i as f64 - 7.5).collect();
        let b = &a * DVector::from_column_slice(&x);
        let y = solve_square(&a, b.as_slice()).unwrap();
        assert!(x.iter().zip(&y).all(|(p, q)| (p - q).abs() < 1e-9));
        assert!(solve_square(&DMatrix::zeros(3, 3), &[1.0, 2.0, 3.0]).is_none());
    }
}
