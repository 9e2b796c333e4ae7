//! Property tests: elimination against the closed form and against an
//! independent dense least-squares solve of all the wrap equations.

use capstan::coupling::{Coupling, analyze};
use capstan::graph::{Element, Mechanism, Problem, TendonKind};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() % 10_000) as f64 / 10_000.0 < p
    }
    fn radius(&mut self) -> f64 {
        0.005 + 0.015 * (self.next() % 10_000) as f64 / 10_000.0
    }
    fn sense(&mut self) -> i8 {
        if self.chance(0.5) { 1 } else { -1 }
    }
}

/// A random branching mechanism. `simple`: every tendon is idlers then a
/// pulley fixed to the last child link, no sharing (the closed form applies).
fn random_mechanism(seed: u64, simple: bool) -> Mechanism {
    let mut r = Rng(seed | 1);
    let mut m = Mechanism::default();
    let links = 2 + r.below(8);
    m.add_link("l0");
    for j in 0..links - 1 {
        let l = m.add_link(&format!("l{}", j + 1));
        let parent = r.below(j + 1);
        m.add_joint(&format!("j{j}"), parent, l);
    }
    for t in 0..1 + r.below(8) {
        let mut path = vec![r.below(m.joints.len())];
        loop {
            let child = m.joints[*path.last().unwrap()].child;
            let next: Vec<usize> = (0..m.joints.len())
                .filter(|&k| m.joints[k].parent == child)
                .collect();
            if next.is_empty() || !r.chance(0.85) {
                break;
            }
            path.push(next[r.below(next.len())]);
        }
        let mut wraps = Vec::new();
        for (i, &j) in path.iter().enumerate() {
            let last = i + 1 == path.len();
            let (parent, child) = (m.joints[j].parent, m.joints[j].child);
            let existing: Vec<usize> = (0..m.pulleys.len())
                .filter(|&p| m.pulleys[p].joint == j && m.pulleys[p].fixed_to.is_none())
                .collect();
            let radius = r.radius();
            let p = if last {
                m.add_pulley("end", j, radius, Some(child))
            } else if !simple && r.chance(0.2) {
                let link = if r.chance(0.5) { parent } else { child };
                m.add_pulley("fixed", j, radius, Some(link))
            } else if !simple && !existing.is_empty() && r.chance(0.5) {
                existing[r.below(existing.len())]
            } else {
                m.add_pulley("idler", j, radius, None)
            };
            wraps.push((p, r.sense()));
        }
        let kind = if r.chance(0.5) {
            TendonKind::Open
        } else {
            TendonKind::Endless
        };
        m.add_tendon(&format!("t{t}"), kind, &wraps);
    }
    if r.chance(0.3) {
        let j = r.below(m.joints.len());
        m.add_drive("drive", j);
    }
    m
}

/// α_j(X) of a pulley about its own axis: ψ, 0 (fixed to parent) or θ_j (fixed to child).
enum Alpha {
    Psi(usize),
    Zero,
    Theta(usize),
}

fn alpha(m: &Mechanism, p: usize, idler_var: &[Option<usize>]) -> Alpha {
    let pl = &m.pulleys[p];
    match pl.fixed_to {
        None => Alpha::Psi(idler_var[p].unwrap()),
        Some(l) if l == m.joints[pl.joint].child => Alpha::Theta(pl.joint),
        Some(_) => Alpha::Zero,
    }
}

/// Dense system over [θ of all joints | ψ of all idlers], one row per consecutive
/// wrap pair of every tendon (duplicates kept), written from Eq. 1 and Eq. 2 directly.
fn dense_system(m: &Mechanism) -> (DMatrix<f64>, usize, Vec<Option<usize>>) {
    let nj = m.joints.len();
    let mut idler_var = vec![None; m.pulleys.len()];
    let mut k = nj;
    for (p, pl) in m.pulleys.iter().enumerate() {
        if pl.fixed_to.is_none() {
            idler_var[p] = Some(k);
            k += 1;
        }
    }
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for e in &m.elements {
        let Element::Tendon(t) = e else { continue };
        for w in t.wraps.windows(2) {
            let mut row = vec![0.0; k];
            let (i, q) = (w[0].pulley, w[1].pulley);
            let ci = f64::from(w[0].sense) * m.pulleys[i].radius;
            let cq = f64::from(w[1].sense) * m.pulleys[q].radius;
            let a = m.pulleys[i].joint;
            // θ_{i,L} = α_a(i) − α_a(L), L = C(a): α_a(L) = θ_a.
            add(&mut row, alpha(m, i, &idler_var), ci);
            row[a] -= ci;
            // θ_{k,L} = α_b(k) − α_b(L), L = P(b): α_b(L) = 0.
            add(&mut row, alpha(m, q, &idler_var), -cq);
            rows.push(row);
        }
    }
    (
        DMatrix::from_fn(rows.len(), k, |i, j| rows[i][j]),
        nj,
        idler_var,
    )
}

fn add(row: &mut [f64], a: Alpha, c: f64) {
    match a {
        Alpha::Psi(v) => row[v] += c,
        Alpha::Theta(j) => row[j] += c,
        Alpha::Zero => {}
    }
}

fn rank(m: &DMatrix<f64>) -> usize {
    if m.nrows() == 0 || m.ncols() == 0 {
        return 0;
    }
    m.clone()
        .svd(false, false)
        .rank(1e-9 * m.amax().max(1e-300))
}

/// s of every actuated tendon for joint angles `theta` (all joints), by least squares.
fn displacements(m: &Mechanism, c: &Coupling, theta: &DVector<f64>) -> (DVector<f64>, f64) {
    let (e, nj, idler_var) = dense_system(m);
    let ep = e.columns(nj, e.ncols() - nj).into_owned();
    let rhs = -(e.columns(0, nj) * theta);
    let psi = if ep.ncols() == 0 || ep.nrows() == 0 {
        DVector::zeros(ep.ncols())
    } else {
        ep.clone().svd(true, true).solve(&rhs, 1e-12).unwrap()
    };
    let residual = if ep.nrows() == 0 {
        0.0
    } else {
        (&ep * &psi - &rhs).amax()
    };
    let s: Vec<f64> = c
        .tendon_rows
        .iter()
        .map(|&el| {
            let t = m.tendon(el).unwrap();
            let w = t.wraps[0];
            let pl = &m.pulleys[w.pulley];
            let phi = match alpha(m, w.pulley, &idler_var) {
                Alpha::Psi(v) => psi[v - nj],
                Alpha::Theta(j) => theta[j],
                Alpha::Zero => 0.0,
            };
            f64::from(w.sense) * pl.radius * phi
        })
        .collect();
    (DVector::from_vec(s), residual)
}

fn skip(problems: &[Problem]) -> bool {
    problems
        .iter()
        .any(|p| matches!(p, Problem::Unanchored { .. } | Problem::Numerical { .. }))
}

fn check_dense(seed: u64, simple: bool) -> Result<(), TestCaseError> {
    let m = random_mechanism(seed, simple);
    let an = analyze(&m);
    let Some(c) = an.coupling else {
        prop_assert!(false, "no analysis: {:?}", an.problems);
        unreachable!()
    };
    if skip(&an.problems) {
        return Ok(());
    }
    let nt = c.joints.len();
    let n = c
        .motions
        .clone()
        .unwrap_or_else(|| DMatrix::identity(nt, nt));
    // Allowed motion dimension equals the dense count.
    let (e, nj, _) = dense_system(&m);
    let ep = e.columns(nj, e.ncols() - nj).into_owned();
    let reached_dims = nt as i64 - (rank(&e) as i64 - rank(&ep) as i64);
    prop_assert_eq!(n.ncols() as i64, reached_dims);
    prop_assert_eq!(c.dof.pair_rank, rank(&e));
    let mut r = Rng(seed ^ 0x9e37_79b9);
    let y = DVector::from_fn(n.ncols(), |_, _| r.radius() * 40.0 - 0.5);
    let full = |th: &DVector<f64>| {
        let mut v = DVector::zeros(m.joints.len());
        for (col, &j) in c.joints.iter().enumerate() {
            v[j] = th[col];
        }
        v
    };
    let theta = &n * &y;
    let (s0, res0) = displacements(&m, &c, &full(&theta));
    prop_assert!(res0 < 1e-10, "inconsistent at an allowed θ: {res0}");
    let h = 1e-3;
    for k in 0..n.ncols() {
        let d = n.column(k).into_owned();
        let (s1, _) = displacements(&m, &c, &full(&(&theta + &d * h)));
        let fd = (s1 - &s0) / h;
        let ad = &c.a * &d;
        prop_assert!(
            (&fd - &ad).amax() < 1e-7,
            "direction {k}: fd {fd} vs A d {ad}"
        );
        // Virtual work: τ = Aᵀ f does work f·(A d) along d.
        let f = DVector::from_fn(c.a.nrows(), |i, _| 1.0 + i as f64);
        let tau = c.a.transpose() * &f;
        prop_assert!((tau.dot(&d) - f.dot(&fd)).abs() < 1e-7);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn elimination_matches_dense_least_squares(seed in any::<u64>()) {
        check_dense(seed, false)?;
    }

    #[test]
    fn elimination_matches_dense_on_simple(seed in any::<u64>()) {
        check_dense(seed, true)?;
    }

    #[test]
    fn elimination_matches_closed_form(seed in any::<u64>()) {
        let m = random_mechanism(seed, true);
        let c = analyze(&m).coupling.unwrap();
        prop_assert_eq!(c.constraints.nrows(), 0);
        for (row, &el) in c.tendon_rows.iter().enumerate() {
            let t = m.tendon(el).unwrap();
            let mut expect = vec![0.0; c.joints.len()];
            for w in &t.wraps {
                let p = &m.pulleys[w.pulley];
                let col = c.joints.iter().position(|&j| j == p.joint).unwrap();
                expect[col] += f64::from(w.sense) * p.radius;
            }
            for (col, v) in expect.iter().enumerate() {
                prop_assert!((c.a[(row, col)] - v).abs() < 1e-14, "row {row} col {col}");
            }
        }
    }

    #[test]
    fn analysis_never_panics_on_garbage(seed in any::<u64>(), bad in 0usize..40) {
        let mut m = random_mechanism(seed, false);
        let mut r = Rng(seed ^ 77);
        match bad % 6 {
            0 => if let Some(p) = m.pulleys.first_mut() { p.joint = bad * 1000 },
            1 => if let Some(p) = m.pulleys.last_mut() { p.radius = f64::NAN },
            2 => if let Some(j) = m.joints.last_mut() { j.child = 0 },
            3 => if let Some(Element::Tendon(t)) = m.elements.first_mut() { t.wraps.reverse() },
            4 => if let Some(Element::Tendon(t)) = m.elements.first_mut() { t.wraps.clear() },
            _ => if let Some(p) = m.pulleys.first_mut() { p.fixed_to = Some(r.below(9)) },
        }
        let an = analyze(&m);
        for p in &an.problems {
            prop_assert!(!p.code().is_empty() && !p.to_string().is_empty());
        }
    }
}

/// The LP over all tendons that controllability used before it moved to the
/// null-space coordinates: min Σ open f subject to Pᵀ f = 0, f_open ≥ 1,
/// other rows free (split f = e⁺ − e⁻), as a standard-form LP for
/// `capstan::coupling::lp::minimize`. `Some(f)` when feasible.
fn tensions_by_the_full_lp(p: &DMatrix<f64>, open: &[bool]) -> Option<Vec<f64>> {
    use capstan::coupling::lp::{LpResult, minimize};
    let (m, n) = p.shape();
    let free: Vec<usize> = (0..m).filter(|&i| !open[i]).collect();
    let nv = m + free.len();
    let mut a = DMatrix::zeros(n, nv);
    let mut c = vec![0.0; nv];
    let mut rhs = vec![0.0; n];
    for i in 0..m {
        for j in 0..n {
            a[(j, i)] = p[(i, j)];
            if open[i] {
                rhs[j] -= p[(i, j)];
            }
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
                .map(|i| if open[i] { x[i] + 1.0 } else { x[i] })
                .collect();
            for (k, &i) in free.iter().enumerate() {
                f[i] -= x[m + k];
            }
            Some(f)
        }
        _ => None,
    }
}

/// Controllability from the analysis (the LP over the null-space
/// coordinates, the certificate in the range of P) against the full LP on
/// random mechanisms with extra tendons (so null(Pᵀ) often has dimension
/// 2 or more): the same verdict; tensions that load no joint, ≥ 1 on open
/// rows, with the full LP's optimum Σ open f; certificates that are
/// certificates. Mechanisms whose analysis is skipped by `skip` are left out.
#[test]
fn controllability_agrees_with_the_lp_over_all_tendons() {
    let (mut checked, mut wide, mut controllable) = (0, 0, 0);
    for seed in 0..400u64 {
        let seed = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) + 3;
        let mut m = random_mechanism(seed, false);
        // Extra open tendons, each a single wrap fixed to a joint's child.
        let mut r = Rng(seed ^ 0x5555);
        for k in 0..1 + r.below(4) {
            let j = r.below(m.joints.len());
            let child = m.joints[j].child;
            let p = m.add_pulley("extra", j, r.radius(), Some(child));
            m.add_tendon(&format!("x{k}"), TendonKind::Open, &[(p, r.sense())]);
        }
        let an = analyze(&m);
        let Some(c) = an.coupling else { continue };
        if skip(&an.problems) {
            continue;
        }
        let nt = c.joints.len();
        let basis = c
            .motions
            .clone()
            .unwrap_or_else(|| DMatrix::identity(nt, nt));
        let p = &c.m * &basis;
        let open: Vec<bool> = c
            .inputs
            .iter()
            .map(|i| i.kind == capstan::coupling::InputKind::Open)
            .collect();
        let ctl = &c.controllability;
        checked += 1;
        wide += usize::from(c.m.nrows() >= ctl.rank + 2);
        if ctl.rank < p.ncols() {
            assert!(!ctl.controllable, "seed {seed}");
            continue;
        }
        let full = tensions_by_the_full_lp(&p, &open);
        let expect = !open.iter().any(|&o| o) || full.is_some();
        assert_eq!(
            ctl.controllable, expect,
            "seed {seed}: {:?} vs {full:?}",
            ctl.tensions
        );
        if let Some(f) = &ctl.tensions {
            controllable += 1;
            let load = p.transpose() * DVector::from_column_slice(f);
            assert!(
                load.amax() < 1e-9 * (1.0 + f.iter().fold(0.0_f64, |s, v| s.max(v.abs()))),
                "seed {seed}: {load}"
            );
            assert!(
                f.iter().zip(&open).all(|(v, &o)| !o || *v >= 1.0 - 1e-9),
                "seed {seed}: {f:?}"
            );
            if let Some(g) = full {
                // The analysis scales f so min over open rows is 1: so is the full LP's optimum.
                let (a, b): (f64, f64) = (
                    f.iter()
                        .zip(&open)
                        .filter(|&(_, &o)| o)
                        .map(|(v, _)| v)
                        .sum(),
                    g.iter()
                        .zip(&open)
                        .filter(|&(_, &o)| o)
                        .map(|(v, _)| v)
                        .sum(),
                );
                assert!(
                    (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                    "seed {seed}: Σ {a} vs {b}"
                );
            }
        } else {
            let x = ctl.direction.clone().unwrap();
            let px = &c.m * DVector::from_column_slice(&x);
            let scale = px.amax();
            assert!(scale > 1e-9, "seed {seed}: M x = 0");
            for i in 0..px.len() {
                let ok = if open[i] {
                    px[i] >= -1e-7 * scale
                } else {
                    px[i].abs() <= 1e-7 * scale.max(1e-12)
                };
                assert!(ok, "seed {seed}: (M x)_{i} = {} of {scale}", px[i]);
            }
        }
    }
    println!("checked {checked}, null(Pᵀ) of dimension ≥ 2: {wide}, controllable {controllable}");
    assert!(
        checked > 300 && wide > 100 && controllable > 30,
        "{checked} {wide} {controllable}"
    );
}

/// The generator really exercises what the dense check is meant to cover.
#[test]
fn generator_covers_shared_idlers_fixed_mid_route_constraints_branching() {
    let (mut constrained, mut shared, mut mid_fixed, mut branching, mut skipped, mut passive) =
        (0, 0, 0, 0, 0, 0);
    for seed in 0..300u64 {
        let seed = seed.wrapping_mul(0x2545_f491_4f6c_dd1d) + 1;
        let m = random_mechanism(seed, false);
        let an = analyze(&m);
        if skip(&an.problems) {
            skipped += 1;
        }
        let c = an.coupling.unwrap();
        constrained += usize::from(c.constraints.nrows() > 0);
        let mut uses = vec![0; m.pulleys.len()];
        for e in &m.elements {
            if let Element::Tendon(t) = e {
                t.wraps.iter().for_each(|w| uses[w.pulley] += 1);
                let n = t.wraps.len();
                mid_fixed += usize::from(
                    t.wraps[..n - 1]
                        .iter()
                        .skip(1)
                        .any(|w| m.pulleys[w.pulley].fixed_to.is_some()),
                );
                passive += usize::from(m.is_passive(t));
            }
        }
        shared += usize::from(uses.iter().any(|&u| u > 1));
        branching += usize::from(
            (0..m.links.len()).any(|l| m.joints.iter().filter(|j| j.parent == l).count() > 1),
        );
        check_dense(seed, false).unwrap();
    }
    println!(
        "constrained {constrained} shared {shared} mid-fixed {mid_fixed} passive {passive} branching {branching} skipped {skipped}"
    );
    assert!(constrained > 20 && shared > 20 && mid_fixed > 20 && branching > 50 && passive > 10);
    assert!(skipped < 30);
}
