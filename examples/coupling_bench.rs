//! Times the coupling analysis of `testgen::mechanism::chain(n)`
//! (`bench/testgen/`).
//! Run: `cargo run --release --example coupling_bench [n...]`.

use std::time::Instant;

#[path = "../bench/testgen/mod.rs"]
mod testgen;

use capstan::coupling::{analyze, eliminate};
use capstan::graph::{MechanismGraph, validate};
use testgen::mechanism as bench;

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let sizes = if sizes.is_empty() {
        vec![10, 100, 300, 1000]
    } else {
        sizes
    };
    for n in sizes {
        let m = bench::chain(n);
        let wraps: usize = m
            .elements
            .iter()
            .filter_map(|e| match e {
                capstan::graph::Element::Tendon(t) => Some(t.wraps.len()),
                _ => None,
            })
            .sum();
        let t0 = Instant::now();
        let problems = validate(&m);
        let t1 = Instant::now();
        let Ok((g, _)) = MechanismGraph::build(&m) else {
            return;
        };
        let t2 = Instant::now();
        let el = eliminate(&m, &g);
        let t3 = Instant::now();
        let an = analyze(&m);
        let t4 = Instant::now();
        let c = an.coupling.as_ref();
        println!(
            "n={n:5} wraps={wraps:7} validate={:?} graph={:?} eliminate={:?} full-analysis={:?} problems={} controllable={:?} rank={}",
            t1 - t0,
            t2 - t1,
            t3 - t2,
            t4 - t3,
            problems.len() + an.problems.len(),
            c.map(|c| c.controllability.controllable),
            el.inputs.len().min(c.map_or(0, |c| c.rank_a_rot)),
        );
    }
}
