//! Controllability (spec §3): rank M N = n and a tension f with (M N)ᵀ f = 0,
//! strictly positive on open rows — or a certificate direction.

use nalgebra::DMatrix;

use super::linalg::{REL_TOL, Rref, clean, rref};
use super::tension::{
    Reduced, alternative, null_space_tensions, range_certificate, solve_tensions,
};

/// The controllability verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Controllability {
    /// True when any generalised force is reachable with admissible inputs.
    pub controllable: bool,
    /// n: the number of independent motions the constraints allow.
    pub motions: usize,
    /// rank(M N).
    pub rank: usize,
    /// When controllable: f with Mᵀ f = 0 (within constraint forces), min over open rows = 1.
    pub tensions: Option<Vec<f64>>,
    /// When not: x (θ order) with C x = 0 and either M x = 0, x ≠ 0, or
    /// (M x) ≥ 0 on open rows, = 0 on the others, M x ≠ 0. Max |x| = 1.
    pub direction: Option<Vec<f64>>,
}

/// `p = M N` (rows: inputs, columns: allowed motions), `basis = N` (θ × n).
pub fn controllability(p: &DMatrix<f64>, basis: &DMatrix<f64>, open: &[bool]) -> Controllability {
    decide(p, &rref(&p.transpose()), None, Some(basis), open)
}

/// [`controllability`] given the row echelon form `pt` of pᵀ, the null space
/// `z` of pᵀ when already computed, and `basis` N (`None`: the identity, so
/// no n × n matrix is built for a mechanism without constraints).
pub(crate) fn decide(
    p: &DMatrix<f64>,
    pt: &Rref,
    z: Option<&DMatrix<f64>>,
    basis: Option<&DMatrix<f64>>,
    open: &[bool],
) -> Controllability {
    let n = p.ncols();
    let rank = pt.rank();
    let mut out = Controllability {
        controllable: false,
        motions: n,
        rank,
        tensions: None,
        direction: None,
    };
    let lift = |y: Vec<f64>| {
        normalise(&match basis {
            Some(b) => (b * nalgebra::DVector::from_vec(y)).as_slice().to_vec(),
            None => y,
        })
    };
    if rank < n {
        // Only the first null vector is shown: never build the whole null
        // space of a wide M (20,000 joints, one tendon: 20,000 × 19,999).
        let y = rref(p).null_vector(0).unwrap_or_else(|| vec![0.0; n]);
        out.direction = Some(lift(y));
        return out;
    }
    let own;
    let z = match z {
        Some(z) => z,
        None => {
            own = pt.null_space();
            &own
        }
    };
    let f = match z.ncols() {
        _ if !open.iter().any(|&o| o) => Some(vec![0.0; p.nrows()]),
        0 => None,
        1 => one_dimensional(z.column(0).as_slice(), open),
        _ => match null_space_tensions(z, open) {
            Reduced::Found(f) => Some(f),
            Reduced::Infeasible => None,
            Reduced::Undecided => solve_tensions(p, &vec![0.0; n], open, 1.0).ok(),
        },
    };
    match f.and_then(|f| positive(f, open)) {
        Some(f) => {
            out.controllable = true;
            out.tensions = Some(f);
        }
        None => {
            let y = range_certificate(p, pt, z, open)
                .or_else(|| alternative(p, None, open))
                .unwrap_or_else(|| vec![0.0; n]);
            out.direction = Some(lift(y));
        }
    }
    out
}

fn one_dimensional(z: &[f64], open: &[bool]) -> Option<Vec<f64>> {
    let first = z.iter().zip(open).find(|&(_, &o)| o).map(|(v, _)| *v)?;
    Some(z.iter().map(|v| v * first.signum()).collect())
}

/// Scales f so that min over open rows is 1; `None` unless all open entries are > 0.
fn positive(mut f: Vec<f64>, open: &[bool]) -> Option<Vec<f64>> {
    let scale = f.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    let min = f
        .iter()
        .zip(open)
        .filter(|&(_, &o)| o)
        .map(|(v, _)| *v)
        .fold(f64::INFINITY, f64::min);
    if min == f64::INFINITY {
        return Some(f);
    }
    if min <= 1e3 * REL_TOL * scale {
        return None;
    }
    f.iter_mut().for_each(|v| *v = snap(*v / min));
    Some(f)
}

/// Rounds to 12 decimals so exact answers print exactly (1.0, not 0.9999999999999998).
pub(crate) fn snap(v: f64) -> f64 {
    let s = (v * 1e12).round() / 1e12;
    if s == 0.0 { 0.0 } else { s }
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
