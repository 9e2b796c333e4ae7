//! The test-only reference of spec §6's equilibria
//! (tests/it/common/equilibrium.rs) against cases solved on paper, and its
//! two ways of getting G and H (the formulas, the KKT solve) against each
//! other and against finite differences of the solve.

use crate::common;

use common::equilibrium::{
    Command, Input, Problem, command_jacobian, compliance, null_basis, posture_map, solve,
};
use common::mech11::Rng;
use nalgebra::{DMatrix, DVector};

/// Hand-solved values are exact decimals: the solve differs by rounding.
const EXACT: f64 = 1e-12;

fn close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= EXACT * (1.0 + want.abs()),
        "{what}: got {got:e}, want {want:e}"
    );
}

fn close_all(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        close(*g, *w, &format!("{what}[{i}]"));
    }
}

/// One hinge, spring K = 0.5 N·m/rad resting at 0.2 rad, one tendon of
/// moment arm 0.01 m. Force f: 0.5 (θ − 0.2) = 0.01 f.
fn one_joint(open: bool, command: Command) -> Problem {
    Problem::new(&[0.5], &[0.2]).input(&[0.01], open, command)
}

#[test]
fn one_joint_under_a_tension() {
    let eq = solve(&one_joint(true, Command::Force(10.0))).unwrap();
    close(eq.theta[0], 0.4, "θ = 0.2 + 0.01·10/0.5");
    close(eq.tension[0], 10.0, "tension");
    close(eq.length[0], 0.004, "s = 0.01 θ");
    assert!(eq.taut[0]);
    // An open tendon cannot push: a negative command is held as 0.
    let eq = solve(&one_joint(true, Command::Force(-3.0))).unwrap();
    close(eq.theta[0], 0.2, "slack: the spring's rest");
    close(eq.tension[0], 0.0, "no tension");
    assert!(!eq.taut[0]);
    // An endless one pushes back.
    let eq = solve(&one_joint(false, Command::Force(-3.0))).unwrap();
    close(eq.theta[0], 0.2 - 0.03 / 0.5, "endless θ");
}

#[test]
fn one_joint_elastic_tendon_under_a_position_actuator() {
    // (0.5 + 1000·0.01²) θ = 0.5·0.2 + 1000·0.01·s: θ = (0.1 + 10 s)/0.6.
    let taut = Command::Elastic {
        s: 0.005,
        stiffness: 1000.0,
    };
    let eq = solve(&one_joint(true, taut)).unwrap();
    close(eq.theta[0], 0.25, "θ = 0.15/0.6");
    close(eq.tension[0], 2.5, "1000·(0.005 − 0.0025)");
    assert!(eq.taut[0] && eq.consistent_splits == 1);
    // s = 0.001 would need θ = 0.11/0.6 = 0.18333, s − 0.01θ < 0: slack.
    let slack = Command::Elastic {
        s: 0.001,
        stiffness: 1000.0,
    };
    let eq = solve(&one_joint(true, slack)).unwrap();
    close(eq.theta[0], 0.2, "slack: the spring's rest");
    close(eq.tension[0], 0.0, "slack tension");
    assert!(!eq.taut[0]);
    // Endless: the same command pushes, 1000·(0.001 − 0.0018333) < 0.
    let eq = solve(&one_joint(false, slack)).unwrap();
    close(eq.theta[0], 0.11 / 0.6, "endless θ");
    close(
        eq.tension[0],
        1000.0 * (0.001 - 0.01 * 0.11 / 0.6),
        "endless tension",
    );
}

#[test]
fn one_joint_inextensible_tendon_held_at_a_length() {
    // 0.01 θ = 0.003: θ = 0.3, tension 0.5·0.1/0.01 = 5.
    let eq = solve(&one_joint(true, Command::Length(0.003))).unwrap();
    close(eq.theta[0], 0.3, "θ");
    close(eq.tension[0], 5.0, "tension");
    // 0.001 would need −5 N: slack, θ at rest, s = 0.002 ≥ 0.001.
    let eq = solve(&one_joint(true, Command::Length(0.001))).unwrap();
    close(eq.theta[0], 0.2, "slack θ");
    close(eq.tension[0], 0.0, "slack tension");
    close(eq.length[0], 0.002, "slack s");
    let eq = solve(&one_joint(false, Command::Length(0.001))).unwrap();
    close(eq.tension[0], -5.0, "endless pushes");
}

/// The two-phalanx finger: springs 0.05 and 0.02 N·m/rad resting at 0 and
/// 0.1 rad, a flexor of moment arms 0.01 and 0.008 m.
fn finger(command: Command) -> Problem {
    Problem::new(&[0.05, 0.02], &[0.0, 0.1]).input(&[0.01, 0.008], true, command)
}

#[test]
fn two_joint_finger_closed_by_one_tendon_against_two_springs() {
    // θ = θ₀ + K⁻¹ aᵀ f: (0.01·2/0.05, 0.1 + 0.008·2/0.02) = (0.4, 0.9).
    let eq = solve(&finger(Command::Force(2.0))).unwrap();
    close_all(eq.theta.as_slice(), &[0.4, 0.9], "θ");
    // G = K⁻¹ aᵀ = (0.2, 0.4) rad/N.
    let p = finger(Command::Force(2.0));
    let g = compliance(&p.stiffness, &p.rows(), &p.constraints).unwrap();
    close_all(g.as_slice(), &[0.2, 0.4], "G");
    // H = K⁻¹aᵀ / (a K⁻¹ aᵀ), a K⁻¹ aᵀ = 0.002 + 0.0032 = 0.0052 m/N.
    let h = posture_map(&p.stiffness, &p.rows(), &p.constraints).unwrap();
    close_all(h.as_slice(), &[0.2 / 0.0052, 0.4 / 0.0052], "H");
    // s = 0.006 (a θ₀ = 0.0008 plus 0.0052): λ = 1 N, θ = θ₀ + (0.2, 0.4).
    let eq = solve(&finger(Command::Length(0.006))).unwrap();
    close_all(eq.theta.as_slice(), &[0.2, 0.5], "θ held");
    close(eq.tension[0], 1.0, "λ");
}

/// The finger with an elastic extensor (moment arms −0.01, −0.008 m,
/// 500 N/m) on a position actuator beside the 2 N flexor.
fn finger_with_extensor(s: f64) -> Problem {
    finger(Command::Force(2.0)).input(
        &[-0.01, -0.008],
        true,
        Command::Elastic {
            s,
            stiffness: 500.0,
        },
    )
}

#[test]
fn finger_extensor_slack_and_taut() {
    // s_cmd = −0.02 < −0.0112 = a_e θ at (0.4, 0.9): slack, θ as without it.
    let eq = solve(&finger_with_extensor(-0.02)).unwrap();
    close_all(eq.theta.as_slice(), &[0.4, 0.9], "slack θ");
    assert_eq!(eq.taut, vec![true, false]);
    close(eq.tension[1], 0.0, "slack tension");
    // s_cmd = 0: (K + k aaᵀ) θ = K θ₀ + a f, [0.1 0.04; 0.04 0.052] θ =
    // (0.02, 0.018): θ = (4/45, 5/18), tension 500 (0.01 θ1 + 0.008 θ2) = 14/9.
    let eq = solve(&finger_with_extensor(0.0)).unwrap();
    close_all(eq.theta.as_slice(), &[4.0 / 45.0, 5.0 / 18.0], "taut θ");
    close(eq.tension[1], 14.0 / 9.0, "taut tension");
    assert_eq!(eq.taut, vec![true, true]);
}

#[test]
fn passive_constraint_and_a_drive() {
    // θ1 + θ2 = 0, springs 1 and 3, 1 N·m on j1: 4 θ1 = 1.
    let p = Problem::new(&[1.0, 3.0], &[0.0, 0.0])
        .constraint(&[1.0, 1.0])
        .input(&[1.0, 0.0], false, Command::Force(1.0));
    let eq = solve(&p).unwrap();
    close_all(eq.theta.as_slice(), &[0.25, -0.25], "θ");
    let g = compliance(&p.stiffness, &p.rows(), &p.constraints).unwrap();
    close_all(g.as_slice(), &[0.25, -0.25], "G");
    // No spring on j2: the constraint still restrains it through j1's.
    let p = Problem::new(&[1.0, 0.0], &[0.1, 0.0])
        .constraint(&[1.0, 2.0])
        .input(&[1.0, 0.0], false, Command::Force(0.4));
    let eq = solve(&p).unwrap();
    close_all(
        eq.theta.as_slice(),
        &[0.5, -0.25],
        "θ1 = 0.1 + 0.4, θ2 = −θ1/2",
    );
}

#[test]
fn unrestrained_directions_are_refused() {
    // A tendon on two joints with no springs: nothing sets θ.
    let p = Problem::new(&[0.0, 0.0], &[0.0, 0.0]).input(&[0.01, 0.01], true, Command::Force(1.0));
    assert!(solve(&p).unwrap_err().contains("not restrained"));
    assert!(compliance(&p.stiffness, &p.rows(), &p.constraints).is_none());
    // Held at a length, θ1 + θ2 is set but θ1 − θ2 is not.
    assert!(posture_map(&p.stiffness, &p.rows(), &p.constraints).is_none());
    // One spring resists what the held length leaves free.
    let k = DVector::from_column_slice(&[0.1, 0.0]);
    let h = posture_map(&k, &p.rows(), &p.constraints).unwrap();
    close_all(
        h.as_slice(),
        &[0.0, 100.0],
        "H: j1 stays at rest, j2 takes s",
    );
    // Two held lengths on one joint: dependent rows.
    let a = DMatrix::from_row_slice(2, 1, &[0.01, 0.02]);
    assert!(posture_map(&DVector::from_element(1, 1.0), &a, &DMatrix::zeros(0, 1)).is_none());
}

#[test]
fn a_joint_held_only_by_an_open_elastic_tendon_flops() {
    // No spring on j2: at rest the tendon must carry no tension, and the
    // joint is free to turn further the slack way: not one equilibrium
    // (MuJoCo leaves it wherever the transient did).
    let p = Problem::new(&[0.1, 0.0], &[0.0, 0.0]).input(
        &[0.01, 0.01],
        true,
        Command::Elastic {
            s: 0.001,
            stiffness: 1000.0,
        },
    );
    assert!(
        solve(&p).unwrap_err().contains("not unique"),
        "{:?}",
        solve(&p)
    );
    // Endless, it holds j2 at s = 0.001 both ways: unique, θ = (0, 0.1).
    let p = Problem::new(&[0.1, 0.0], &[0.0, 0.0]).input(
        &[0.01, 0.01],
        false,
        Command::Elastic {
            s: 0.001,
            stiffness: 1000.0,
        },
    );
    let eq = solve(&p).unwrap();
    close_all(eq.theta.as_slice(), &[0.0, 0.1], "θ");
    close(eq.tension[0], 0.0, "no tension");
}

#[test]
fn a_tie_gives_one_posture() {
    // s_cmd exactly at the slack boundary: tension 0 both ways.
    let p = one_joint(
        true,
        Command::Elastic {
            s: 0.002,
            stiffness: 1000.0,
        },
    );
    let eq = solve(&p).unwrap();
    assert_eq!(eq.consistent_splits, 2);
    close(eq.theta[0], 0.2, "θ");
}

/// A random restrained problem: n joints, all sprung, `m` inputs built by
/// `command`, `p` random constraints.
fn random(
    r: &mut Rng,
    n: usize,
    m: usize,
    p: usize,
    command: &dyn Fn(&mut Rng) -> Command,
) -> Problem {
    let k: Vec<f64> = (0..n).map(|_| r.range(0.01, 0.5)).collect();
    let rest: Vec<f64> = (0..n).map(|_| r.range(-0.3, 0.3)).collect();
    let mut prob = Problem::new(&k, &rest);
    for _ in 0..p {
        let row: Vec<f64> = (0..n).map(|_| r.range(-0.02, 0.02)).collect();
        prob = prob.constraint(&row);
    }
    for _ in 0..m {
        let row: Vec<f64> = (0..n).map(|_| r.range(-0.02, 0.02)).collect();
        let open = r.unit() < 0.5;
        prob = prob.input(&row, open, command(r));
    }
    prob
}

#[test]
fn kkt_solve_gives_the_formula_g() {
    let mut r = Rng::new(1);
    for case in 0..200 {
        let n = 1 + case % 6;
        let p = case % n.min(3);
        let prob = random(&mut r, n, 1 + case % 5, p, &|r| {
            Command::Force(r.range(0.1, 5.0))
        });
        let eq = solve(&prob).unwrap();
        let jac = command_jacobian(&prob, &eq).unwrap();
        let g = compliance(&prob.stiffness, &prob.rows(), &prob.constraints).unwrap();
        assert!(
            (&jac - &g).amax() <= 1e-10 * (1.0 + g.amax()),
            "case {case}: {jac} vs {g}"
        );
        // θ = θ₀' + G f, θ₀' the rest projected onto the allowed motions
        // (the rest itself when there are no constraints).
        let f = DVector::from_iterator(eq.tension.len(), eq.tension.iter().copied());
        let zero = solve(&Problem {
            inputs: prob
                .inputs
                .iter()
                .map(|i| Input {
                    command: Command::Force(0.0),
                    ..i.clone()
                })
                .collect(),
            ..prob.clone()
        })
        .unwrap();
        let theta = &zero.theta + &g * f;
        assert!(
            (theta - &eq.theta).amax() <= 1e-10,
            "case {case}: θ = θ₀ + G f"
        );
        let c = &prob.constraints * &eq.theta;
        assert!(c.amax() <= 1e-14, "case {case}: C θ = {c}");
    }
}

fn held_length(i: &Input) -> f64 {
    match i.command {
        Command::Length(s) => s,
        other => panic!("not a length command: {other:?}"),
    }
}

#[test]
fn kkt_solve_gives_h_and_its_closed_form() {
    let mut r = Rng::new(2);
    for case in 0..200 {
        let n = 2 + case % 5;
        let p = case % 2;
        let m = 1 + case % (n - p);
        let prob = random(&mut r, n, m, p, &|r| {
            Command::Length(r.range(-0.003, 0.003))
        });
        let bilateral = Problem {
            inputs: prob
                .inputs
                .iter()
                .map(|i| Input {
                    open: false,
                    ..i.clone()
                })
                .collect(),
            ..prob.clone()
        };
        let eq = solve(&bilateral).unwrap();
        let h = posture_map(&prob.stiffness, &prob.rows(), &prob.constraints).unwrap();
        let jac = command_jacobian(&bilateral, &eq).unwrap();
        assert!(
            (&jac - &h).amax() <= 1e-9 * (1.0 + h.amax()),
            "case {case}: {jac} vs {h}"
        );
        // Closed form with W = NᵀKN: H = N W⁻¹ Bᵀ (B W⁻¹ Bᵀ)⁻¹, B = A N.
        let nb = null_basis(&prob.constraints);
        let w = nb.transpose() * DMatrix::from_diagonal(&prob.stiffness) * &nb;
        let winv = w.try_inverse().unwrap();
        let b = prob.rows() * &nb;
        let closed =
            &nb * &winv * b.transpose() * (&b * &winv * b.transpose()).try_inverse().unwrap();
        assert!(
            (&closed - &h).amax() <= 1e-9 * (1.0 + h.amax()),
            "case {case}: closed {closed} vs {h}"
        );
        // A θ = s and C θ = 0 hold, and the solve moves by H ds.
        let s = DVector::from_iterator(m, prob.inputs.iter().map(held_length));
        assert!(
            (prob.rows() * &eq.theta - &s).amax() <= 1e-15,
            "case {case}: A θ = s"
        );
        let ds = DVector::from_iterator(m, (0..m).map(|_| r.range(-1e-4, 1e-4)));
        let moved = Problem {
            inputs: bilateral
                .inputs
                .iter()
                .zip(ds.iter())
                .map(|(i, d)| Input {
                    command: Command::Length(held_length(i) + d),
                    ..i.clone()
                })
                .collect(),
            ..bilateral.clone()
        };
        let eq2 = solve(&moved).unwrap();
        let step = &eq2.theta - &eq.theta - &h * &ds;
        let scale = 1.0 + eq.theta.amax() + eq2.theta.amax();
        assert!(
            step.amax() <= 1e-9 * scale,
            "case {case}: Δθ = H Δs, off by {step}"
        );
    }
}

#[test]
fn slack_equilibria_are_energy_minima() {
    // With elastic open tendons the energy is ½(θ−θ₀)ᵀK(θ−θ₀) plus
    // ½ k max(0, s − a·θ)² (endless: without the max), convex: the
    // equilibrium must be its minimum, so no nearby θ is lower.
    let mut r = Rng::new(3);
    let mut slack = 0;
    for case in 0..300 {
        let n = 1 + case % 5;
        let prob = random(&mut r, n, 1 + case % 4, 0, &|r| Command::Elastic {
            s: r.range(-0.004, 0.004),
            stiffness: r.range(100.0, 3000.0),
        });
        let eq = solve(&prob).unwrap();
        slack += eq.taut.iter().filter(|t| !**t).count();
        let energy = |theta: &DVector<f64>| -> f64 {
            let d = theta - &prob.rest;
            let mut e = 0.5 * d.dot(&prob.stiffness.component_mul(&d));
            for inp in &prob.inputs {
                let Command::Elastic { s, stiffness } = inp.command else {
                    unreachable!()
                };
                let stretch = s - inp.row.dot(theta);
                if stretch > 0.0 || !inp.open {
                    e += 0.5 * stiffness * stretch * stretch;
                }
            }
            e
        };
        let best = energy(&eq.theta);
        for _ in 0..50 {
            let dx = DVector::from_iterator(n, (0..n).map(|_| r.range(-1e-3, 1e-3)));
            assert!(
                energy(&(&eq.theta + dx)) >= best - 1e-15,
                "case {case}: a lower energy nearby"
            );
        }
    }
    assert!(
        slack > 50,
        "the random problems exercise slack tendons ({slack})"
    );
}
