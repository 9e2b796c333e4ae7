//! capstan: robot descriptions with tendon-driven and coupled mechanisms.
//!
//! The crate is a compiler: files go through the [`source`] map into the
//! lossless [`xml`] tree, readers ([`urdf`]) build the [`model`] IR, the
//! [`lint`] rules and the analysis ([`kinematics`], [`graph`],
//! [`coupling`]) check it, and writers emit other formats. Every stage
//! reports [`diag::Diagnostic`]s and keeps going. See ARCHITECTURE.md.
//!
//! No input may make the library panic: outside tests, `unwrap`, `expect`,
//! `panic!`, `unreachable!` and unchecked indexing are denied. The numeric
//! kernels that index matrices they sized themselves allow indexing at the
//! top of their module, each with the reason.
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::unreachable,
        clippy::todo,
        clippy::unimplemented,
        clippy::indexing_slicing
    )
)]

pub mod bench_gen;
pub mod cli;
pub mod config;
pub mod coupling;
pub mod diag;
pub mod discover;
pub mod emit;
pub mod graph;
pub mod kinematics;
pub mod lint;
pub mod model;
pub mod session;
pub mod source;
pub mod tendon;
pub mod urdf;
pub mod xacro;
pub mod xml;
