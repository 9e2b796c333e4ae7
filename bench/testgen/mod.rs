//! Generators of large valid inputs for the benchmarks, the examples and the
//! tests: not part of the library. Each user includes this folder as a
//! module (`#[path = "…/bench/testgen/mod.rs"] mod testgen;`): the examples
//! `gen_robot` and `coupling_bench`, `benches/lint.rs` and the integration
//! tests that need a big robot.
#![allow(dead_code, reason = "each includer uses part of the generators")]

pub mod mechanism;
pub mod robot;
