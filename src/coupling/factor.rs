//! Factorisations A = B R (Eq. 26–28) and A_rot = B_rot R_rot (Eq. 32).

use nalgebra::DMatrix;

use super::linalg::{REL_TOL, max_abs};
use crate::graph::Mechanism;

/// A structure matrix B (entries −1, 0, 1) and diagonal R.
#[derive(Debug, Clone, PartialEq)]
pub struct Factorization {
    /// Structure matrix, same shape as the factored matrix.
    pub b: DMatrix<f64>,
    /// Diagonal of R, one per θ column (0 where no pulley / no entry).
    pub r: Vec<f64>,
}

/// Why a matrix does not factor.
#[derive(Debug, Clone, PartialEq)]
pub enum NotFactorable {
    /// Two pulleys of actuated tendons on the axis of θ column `column` differ in radius.
    RadiiDiffer {
        column: usize,
        pulleys: [usize; 2],
        radii: [f64; 2],
    },
    /// Entry (row, column) is not −R, 0 or +R of its column.
    EntryNotUnit {
        row: usize,
        column: usize,
        value: f64,
    },
    /// Two nonzero entries of a column of A_rot differ in magnitude.
    MagnitudesDiffer {
        column: usize,
        rows: [usize; 2],
        values: [f64; 2],
    },
}

/// A = B R with R the common radius per axis of the pulleys of the actuated
/// tendons `tendons` (element indices, A's row order).
pub fn factor_displacement(
    m: &Mechanism,
    col: &[Option<usize>],
    tendons: &[usize],
    a: &DMatrix<f64>,
) -> Result<Factorization, NotFactorable> {
    let mut radius: Vec<Option<(usize, f64)>> = vec![None; a.ncols()];
    for t in tendons.iter().filter_map(|&e| m.tendon(e)) {
        for w in &t.wraps {
            let Some(p) = m.pulley(w.pulley) else {
                continue;
            };
            let Some(c) = col.get(p.joint).copied().flatten() else {
                continue;
            };
            match radius.get(c).copied().flatten() {
                None => radius[c] = Some((w.pulley, p.radius)),
                Some((q, rq)) if (rq - p.radius).abs() > REL_TOL * rq.max(p.radius) => {
                    return Err(NotFactorable::RadiiDiffer {
                        column: c,
                        pulleys: [q, w.pulley],
                        radii: [rq, p.radius],
                    });
                }
                Some(_) => {}
            }
        }
    }
    let r: Vec<f64> = radius.iter().map(|x| x.map_or(0.0, |(_, r)| r)).collect();
    unit_structure(a, &r)
}

/// A_rot = B_rot R_rot with R_rot the common magnitude of each column's nonzero entries.
pub fn factor_rotation(a: &DMatrix<f64>) -> Result<Factorization, NotFactorable> {
    let tol = REL_TOL * max_abs(a);
    let mut r = vec![0.0; a.ncols()];
    for c in 0..a.ncols() {
        if super::budget::tick() {
            break;
        }
        let mut first: Option<(usize, f64)> = None;
        for i in 0..a.nrows() {
            let v = a[(i, c)].abs();
            if v <= tol {
                continue;
            }
            match first {
                None => first = Some((i, v)),
                Some((k, u)) if (u - v).abs() > REL_TOL * u.max(v) * 1e3 => {
                    return Err(NotFactorable::MagnitudesDiffer {
                        column: c,
                        rows: [k, i],
                        values: [u, v],
                    });
                }
                Some(_) => {}
            }
        }
        r[c] = first.map_or(0.0, |f| f.1);
    }
    unit_structure(a, &r)
}

/// B = A R⁻¹ rounded, checked entry by entry.
fn unit_structure(a: &DMatrix<f64>, r: &[f64]) -> Result<Factorization, NotFactorable> {
    let tol = 1e3 * REL_TOL * max_abs(a).max(f64::MIN_POSITIVE);
    let mut b = DMatrix::zeros(a.nrows(), a.ncols());
    for i in 0..a.nrows() {
        if super::budget::tick() {
            break;
        }
        for (c, &rc) in r.iter().enumerate() {
            let v = a[(i, c)];
            let s = if v.abs() <= tol {
                0.0
            } else if rc > 0.0 && (v.abs() - rc).abs() <= tol {
                v.signum()
            } else {
                return Err(NotFactorable::EntryNotUnit {
                    row: i,
                    column: c,
                    value: v,
                });
            };
            b[(i, c)] = s;
        }
    }
    Ok(Factorization { b, r: r.to_vec() })
}
