//! Benchmark mechanisms (`examples/coupling_bench.rs`, and through
//! [`super::robot::mechanism_urdf`] the tendon-chain robots).

use capstan::graph::{Mechanism, TendonKind};

/// An n-joint serial chain with n + 1 open tendons. Tendon k (1 ≤ k ≤ n) runs
/// over idlers of radius 0.010 on axes 1..k−1 to a pulley fixed to link k of
/// radius r_k = 0.020 + 0.0001·(k mod 10), senses alternating (cross routing).
/// Tendon n + 1 reaches axis n with sense − everywhere and radii chosen so that
/// equal tensions load no joint: the chain is controllable with f = (1, …, 1).
/// About n²/2 wraps.
pub fn chain(n: usize) -> Mechanism {
    let mut m = Mechanism::default();
    let mut link = m.add_link("base");
    let mut joints = Vec::with_capacity(n);
    for k in 1..=n {
        let next = m.add_link(&format!("link{k}"));
        joints.push(m.add_joint(&format!("j{k}"), link, next));
        link = next;
    }
    let rho = 0.010;
    let r = |k: usize| 0.020 + 0.0001 * (k % 10) as f64;
    for k in 1..=n {
        let mut wraps = Vec::with_capacity(k);
        for j in 1..k {
            let p = m.add_pulley(&format!("t{k}_a{j}"), joints[j - 1], rho, None);
            wraps.push((p, if (k - j) % 2 == 0 { 1 } else { -1 }));
        }
        let p = m.add_pulley(&format!("t{k}_end"), joints[k - 1], r(k), Some(k));
        wraps.push((p, 1));
        m.add_tendon(&format!("t{k}"), TendonKind::Open, &wraps);
    }
    // Column j of the first n rows sums to r_j + ρ·Σ_{k>j} (−1)^{k−j} ∈ {r_j, r_j − ρ}.
    let mut wraps = Vec::with_capacity(n);
    for j in 1..=n {
        let alt = if (n - j) % 2 == 1 { rho } else { 0.0 };
        let c = r(j) - alt;
        let fixed = (j == n).then_some(n);
        let p = m.add_pulley(&format!("t{}_a{j}", n + 1), joints[j - 1], c, fixed);
        wraps.push((p, -1));
    }
    if n > 0 {
        m.add_tendon(&format!("t{}", n + 1), TendonKind::Open, &wraps);
    }
    m
}
