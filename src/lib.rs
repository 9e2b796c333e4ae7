//! capstan: robot descriptions with tendon-driven and coupled mechanisms.
//!
//! The crate is a compiler: files go through the [`source`] map into the
//! lossless [`xml`] tree ([`xacro`] expanded first), readers ([`urdf`],
//! [`extension`]) build the [`model`] IR, the [`analysis`] stage (on
//! [`graph`], [`coupling`] and [`kinematics`]) makes it an
//! [`analysis::Analysed`], the [`lint`] rules check both, and the writers
//! ([`emit`], [`report`]) emit other formats; [`driver`] and [`cli`] run
//! the stages. Every stage reports [`diag::Diagnostic`]s and keeps going.
//! Modules import only the layers below them (`src/layers.rs`). See
//! ARCHITECTURE.md.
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

pub mod analysis;
pub mod cli;
pub mod coupling;
pub mod diag;
pub mod driver;
pub mod emit;
pub mod extension;
pub mod graph;
pub mod kinematics;
#[cfg(test)]
mod layers;
pub mod lint;
pub mod model;
pub mod source;
pub mod urdf;
pub mod xacro;
pub mod xml;
