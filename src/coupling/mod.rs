//! Coupling analysis of a tendon mechanism (spec §3): the displacement and
//! rotation matrices A and A_rot, passive constraints C, factorisations,
//! controllability and tension distribution, all by elimination over the
//! mechanism graph. See `docs/analysis.md` for the conventions.
#![allow(
    clippy::indexing_slicing,
    reason = "dense kernels index matrices and vectors they sized themselves; the mechanism's indices are checked by graph::validate (BadIndex blocks the analysis) before any kernel runs"
)]

mod analysis;
pub use crate::graph::budget;
mod control;
mod eliminate;
mod equations;
mod factor;
mod idlers;
pub mod linalg;
pub mod lp;
mod sparse;
pub mod statics;
mod tension;

pub use analysis::{
    Analysis, Coupling, InputInfo, OpenTendonRule, analyze, analyze_guarded, analyze_within,
};
pub use control::{Controllability, controllability};
pub use eliminate::{Elimination, InputKind, InputRow, eliminate, theta_joints};
pub use factor::{Factorization, NotFactorable, factor_rotation};
pub use sparse::SparseRow;
pub use tension::TensionFailure;
