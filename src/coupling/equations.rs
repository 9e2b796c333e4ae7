//! Eq. 1 for each distinct pulley pair, with the coaxial conditions (Eq. 2)
//! substituted, in the variables θ (joint columns) and ψ (idler rotations).
//!
//! For a pair (i on axis a, k on axis b) with carrier L = C(a) = P(b):
//! `σ_i R_i θ_{i,L} = σ_k R_k θ_{k,L}`, where θ_{i,L} = α_a(i) − θ_a and
//! θ_{k,L} = α_b(k); α is ψ for an idler, 0 for a pulley fixed to the joint's
//! parent and θ for one fixed to its child.

use crate::graph::{Mechanism, PairEdge};

/// `Σ idler coef·ψ + Σ θ coef·θ = 0`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PairEquation {
    /// (pulley index, coefficient) for the idlers involved (0, 1 or 2).
    pub idlers: Vec<(usize, f64)>,
    /// (θ column, coefficient).
    pub theta: Vec<(usize, f64)>,
}

/// Where a pulley sits relative to its joint.
enum Mount {
    Idler,
    Parent,
    Child,
}

fn mount(m: &Mechanism, pulley: usize) -> Option<(Mount, usize, f64)> {
    let p = m.pulley(pulley)?;
    let j = m.joint(p.joint)?;
    let mount = match p.fixed_to {
        None => Mount::Idler,
        Some(l) if l == j.child => Mount::Child,
        Some(_) => Mount::Parent,
    };
    Some((mount, p.joint, p.radius))
}

/// The equation of one pair edge; `col` maps a joint to its θ column.
pub(crate) fn pair_equation(
    m: &Mechanism,
    e: &PairEdge,
    col: &[Option<usize>],
) -> Option<PairEquation> {
    let [i, k] = e.pulleys;
    let (mi, a, ri) = mount(m, i)?;
    let (mk, b, rk) = mount(m, k)?;
    let ci = f64::from(e.senses[0]) * ri;
    let ck = f64::from(e.senses[1]) * rk;
    let mut eq = PairEquation {
        idlers: Vec::new(),
        theta: Vec::new(),
    };
    let theta = |joint: usize, coef: f64, eq: &mut PairEquation| {
        if let Some(c) = col.get(joint).copied().flatten() {
            eq.theta.push((c, coef));
        }
    };
    match mi {
        Mount::Idler => {
            eq.idlers.push((i, ci));
            theta(a, -ci, &mut eq);
        }
        Mount::Parent => theta(a, -ci, &mut eq),
        Mount::Child => {}
    }
    match mk {
        Mount::Idler => eq.idlers.push((k, -ck)),
        Mount::Parent => {}
        Mount::Child => theta(b, -ck, &mut eq),
    }
    Some(eq)
}
