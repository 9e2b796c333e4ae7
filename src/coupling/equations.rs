//! Eq. 1 for each distinct pulley pair, with the coaxial conditions (Eq. 2)
//! substituted, in the variables θ (joint columns) and ψ (idler rotations).
//!
//! For a pair (i on axis a, k on axis b) with carrier L = C(a) = P(b):
//! `σ_i R_i θ_{i,L} = σ_k R_k θ_{k,L}`, where θ_{i,L} = α_a(i) − θ_a and
//! θ_{k,L} = α_b(k); α is ψ for an idler, 0 for a pulley fixed to the joint's
//! parent and θ for one fixed to its child.

use crate::graph::{Mechanism, PairEdge};

/// `Σ idler coef·ψ + Σ θ coef·θ = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PairEquation {
    /// (pulley index, coefficient) for the idlers involved (0, 1 or 2).
    pub idlers: Terms,
    /// (θ column, coefficient): 0, 1 or 2.
    pub theta: Terms,
}

/// At most two `(index, coefficient)` terms, held inline: a pair equation
/// has at most two of each kind, and a chain of 1000 joints has 500,000
/// equations (two vectors each were a tenth of the elimination).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Terms {
    len: usize,
    items: [(usize, f64); 2],
}

impl Terms {
    /// Appends `t`; a third term is dropped (no equation has one).
    pub fn push(&mut self, t: (usize, f64)) {
        if let Some(slot) = self.items.get_mut(self.len) {
            *slot = t;
            self.len += 1;
        }
    }

    /// The terms, in the order pushed.
    pub fn as_slice(&self) -> &[(usize, f64)] {
        self.items.get(..self.len).unwrap_or(&[])
    }

    /// Iterates over the terms.
    pub fn iter(&self) -> std::slice::Iter<'_, (usize, f64)> {
        self.as_slice().iter()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.len
    }

    /// [`super::sparse::merge`] of the terms, inline: sorted by index
    /// (stably), equal indices summed in order, exact zeros dropped.
    pub fn merged(self) -> Terms {
        let mut out = Terms::default();
        let mut items = self.items;
        if self.len == 2 && items[1].0 < items[0].0 {
            items.swap(0, 1);
        }
        for &(c, v) in items.get(..self.len).unwrap_or(&[]) {
            match out.len.checked_sub(1).and_then(|i| out.items.get_mut(i)) {
                Some(last) if last.0 == c => last.1 += v,
                _ => out.push((c, v)),
            }
        }
        let mut kept = Terms::default();
        for &t in out.iter() {
            if t.1 != 0.0 {
                kept.push(t);
            }
        }
        kept
    }
}

impl<'a> IntoIterator for &'a Terms {
    type Item = &'a (usize, f64);
    type IntoIter = std::slice::Iter<'a, (usize, f64)>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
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
        idlers: Terms::default(),
        theta: Terms::default(),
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
