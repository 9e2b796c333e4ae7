//! Sparse rows: sorted `(column, value)` pairs.

/// A sparse row, sorted by column, no duplicate columns.
pub type SparseRow = Vec<(usize, f64)>;

/// Sorts by column and sums duplicates; drops exact zeros.
pub fn merge(mut terms: Vec<(usize, f64)>) -> SparseRow {
    terms.sort_by_key(|t| t.0);
    let mut out: SparseRow = Vec::with_capacity(terms.len());
    for (c, v) in terms {
        match out.last_mut() {
            Some(last) if last.0 == c => last.1 += v,
            _ => out.push((c, v)),
        }
    }
    out.retain(|t| t.1 != 0.0);
    out
}

/// Dense copy of `row` with `n` columns (columns ≥ n are ignored).
pub fn to_dense(row: &[(usize, f64)], n: usize) -> Vec<f64> {
    let mut d = vec![0.0; n];
    for &(c, v) in row {
        if let Some(x) = d.get_mut(c) {
            *x += v;
        }
    }
    d
}
