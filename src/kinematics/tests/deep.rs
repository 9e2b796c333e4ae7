//! A 20,000-link chain: no recursion, no stack overflow, linear time.

use std::time::{Duration, Instant};

use super::{joint, serial};
use crate::kinematics::JointKind;

const N: usize = 20_000;

#[test]
fn deep_chain_is_iterative_and_fast() {
    let start = Instant::now();
    let joints = (0..N)
        .map(|_| {
            joint(
                JointKind::Revolute,
                [1e-3, 0.0, 0.0],
                [0.0; 3],
                [0.0, 0.0, 1.0],
            )
        })
        .collect();
    let m = serial(joints);
    let t = m.topology();
    assert_eq!(t.depth(N), Ok(N));
    assert_eq!(t.chain_to(N).map(|c| c.len()), Ok(N));
    assert_eq!(t.path(N, 0).map(|p| p.up.len()), Ok(N));
    assert_eq!(t.leaves(), vec![N]);

    let q = vec![0.0; N];
    let poses = m.forward(&q).expect("fk");
    assert!((poses[N].translation.vector.x - N as f64 * 1e-3).abs() < 1e-9);
    let axes = m.joint_axes(&q).expect("axes");
    assert_eq!(axes.iter().flatten().count(), N);

    let chain = m.dh_chain_to(N, &q).expect("dh");
    assert_eq!(chain.rows.len(), N);
    assert!(
        chain
            .rows
            .iter()
            .skip(1)
            .all(|r| (r.a - 1e-3).abs() < 1e-9 && r.alpha.abs() < 1e-9)
    );
    // Generous bound: the debug build on a busy 2-core machine.
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "took {:?}",
        start.elapsed()
    );
}
