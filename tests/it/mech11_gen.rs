//! The 1.1 mechanism generator (tests/it/common/mech11.rs): deterministic,
//! its closed-form A and C are what capstan's analysis finds in its
//! version-1 rendering, and the seeds cover what issue 13's property tests
//! need (serial and branching chains, controllable and underactuated,
//! passive tendons, drives, springs, position-controlled elastic tendons,
//! slack open tendons at the reference equilibrium).

use crate::common;

use capstan::diag::Severity;
use capstan::driver::session::Session;
use common::equilibrium::{null_basis, solve};
use common::mech11::{Element, Kind, Mech};
use nalgebra::DMatrix;

/// Seeds checked against capstan's analysis.
const SEEDS: u64 = 300;

#[test]
fn generation_is_deterministic() {
    for seed in [0, 1, 17, 255] {
        let (a, b) = (Mech::generate(seed), Mech::generate(seed));
        assert_eq!(a.urdf(), b.urdf(), "seed {seed}");
        assert_eq!(a.mjcf(), b.mjcf(), "seed {seed}");
        assert_eq!(
            format!("{:?}", a.commands(seed)),
            format!("{:?}", b.commands(seed))
        );
    }
    assert_ne!(Mech::generate(1).urdf(), Mech::generate(2).urdf());
}

/// capstan's A (rows of actuated tendons), C and θ joint names for the
/// version-1 rendering, and whether the analysis calls it controllable.
fn capstan_view(m: &Mech) -> (DMatrix<f64>, DMatrix<f64>, Vec<String>, bool) {
    let mut s = Session::default();
    let loaded = s.load_text(format!("{}.urdf", m.name), None, m.urdf_v1(), false);
    let errors: Vec<_> = loaded
        .diags
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .collect();
    assert!(
        errors.is_empty(),
        "{}: reading: {errors:?}\n{}",
        m.name,
        m.urdf_v1()
    );
    let robot = loaded.robot.as_ref().expect("robot");
    let report = s.analysis(&loaded).expect("extension");
    let errors: Vec<_> = report
        .diagnostics()
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .map(|d| d.code.as_str())
        .collect();
    assert!(
        errors.iter().all(|c| *c == "T014"),
        "{}: analysis: {errors:?}\n{}",
        m.name,
        m.urdf_v1()
    );
    assert!(report.is_complete(), "{}: incomplete analysis", m.name);
    let c = report.coupling().expect("coupling");
    let names = c
        .joints
        .iter()
        .map(|&j| {
            robot.joints[report.built().chain.joints[j]]
                .name
                .value
                .to_string()
        })
        .collect();
    (
        c.a.clone(),
        c.constraints.clone(),
        names,
        c.controllability.controllable,
    )
}

/// Same row space: each one's rows vanish on the other's null space.
fn same_row_space(x: &DMatrix<f64>, y: &DMatrix<f64>) -> bool {
    let vanish =
        |a: &DMatrix<f64>, b: &DMatrix<f64>| a.nrows() == 0 || (a * null_basis(b)).amax() <= 1e-12;
    let rank = |a: &DMatrix<f64>| common::equilibrium::row_basis(a).len();
    rank(x) == rank(y) && vanish(x, y) && vanish(y, x)
}

#[derive(Default, Debug)]
struct Tally {
    branching: usize,
    controllable: usize,
    underactuated: usize,
    passive: usize,
    drives: usize,
    position: usize,
    unsprung: usize,
    equilibria: usize,
    slack: usize,
    max_joints: usize,
}

fn tally(t: &mut Tally, m: &Mech, controllable: bool) {
    t.max_joints = t.max_joints.max(m.joints.len());
    t.branching += usize::from(m.joints.iter().enumerate().any(|(j, jt)| jt.parent != j));
    t.controllable += usize::from(controllable);
    t.underactuated += usize::from(!controllable);
    let tendons = || {
        m.elements.iter().filter_map(|e| {
            if let Element::Tendon(t) = e {
                Some(t)
            } else {
                None
            }
        })
    };
    t.passive += usize::from(tendons().any(|t| t.kind == Kind::Passive));
    t.drives += usize::from(
        m.elements
            .iter()
            .any(|e| matches!(e, Element::Drive { .. })),
    );
    t.position += usize::from(m.inputs().iter().any(|i| i.position));
    t.unsprung += usize::from(m.columns().iter().any(|&j| m.joints[j].spring.is_none()));
}

#[test]
fn closed_form_matches_capstans_analysis_and_seeds_cover_the_cases() {
    let mut t = Tally::default();
    for seed in 0..SEEDS {
        let m = Mech::generate(seed);
        let (a, c, names, controllable) = capstan_view(&m);
        assert_eq!(names, m.column_names(), "{}: θ joints", m.name);
        let want = m.a();
        assert_eq!(a.shape(), want.shape(), "{}: A shape", m.name);
        assert!(
            (&a - &want).amax() <= 1e-15,
            "{}: A\n{a}\nclosed form\n{want}",
            m.name
        );
        assert!(
            same_row_space(&c, &m.c()),
            "{}: C\n{c}\nclosed form\n{}",
            m.name,
            m.c()
        );
        tally(&mut t, &m, controllable);
        if let Some(cmds) = m.commands(seed) {
            let eq = solve(&m.problem(&cmds)).expect("commands() checked it");
            t.equilibria += 1;
            t.slack += usize::from(eq.taut.iter().any(|x| !x));
        }
    }
    eprintln!("{t:?}");
    assert_eq!(t.max_joints, 6);
    for (what, n, at_least) in [
        ("branching", t.branching, 60),
        ("controllable", t.controllable, 30),
        ("underactuated", t.underactuated, 60),
        ("passive", t.passive, 30),
        ("drives", t.drives, 30),
        ("position-controlled", t.position, 60),
        ("with an unsprung joint", t.unsprung, 60),
        ("with a unique equilibrium", t.equilibria, 150),
        ("with a slack tendon", t.slack, 15),
    ] {
        assert!(
            n >= at_least,
            "{what}: {n} of {SEEDS} seeds, want ≥ {at_least} ({t:?})"
        );
    }
}

#[test]
fn rref_spans_c() {
    for seed in 0..SEEDS {
        let m = Mech::generate(seed);
        let c = m.c();
        let r = common::mech11::rref(&c);
        assert!(same_row_space(&c, &r), "{}", m.name);
        for (i, row) in r.row_iter().enumerate() {
            let lead = row.iter().position(|v| *v != 0.0).expect("no zero rows");
            assert!(
                (row[lead] - 1.0).abs() == 0.0,
                "{}: row {i} pivot {}",
                m.name,
                row[lead]
            );
        }
    }
}
