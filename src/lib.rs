//! capstan: robot descriptions with tendon-driven and coupled mechanisms.
//!
//! The crate is a compiler: files go through the [`source`] map into the
//! lossless [`xml`] tree ([`xacro`] expanded first), readers ([`urdf`],
//! [`extension`]) build the [`model`] IR, the [`analysis`] stage (on
//! [`graph`], [`coupling`] and [`kinematics`]) makes it an
//! [`analysis::Analysed`], the [`lint`] rules check both, and the writers
//! ([`emit`]) emit other formats; [`driver`] and [`cli`] run the stages.
//! Every stage reports [`diag::Diagnostic`]s and keeps going. Modules
//! import only the layers below them (`src/layers.rs`). See
//! ARCHITECTURE.md.
//!
//! The examples below go through the stages in order, on the paper's
//! finger (`examples/tsai-lee-finger.urdf`: three joints driven by four
//! open tendons, described in the tendon extension).
//!
//! # Read
//!
//! A [`driver::session::Session`] holds a run's source map, package
//! resolver and limits; `load_file` reads, decodes, expands xacro, parses
//! and reads the robot, keeping every diagnostic (reading never stops at
//! the first problem). The IR is arenas with typed handles:
//!
//! ```
//! use capstan::driver::session::Session;
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tsai-lee-finger.urdf");
//! let mut session = Session::default();
//! let loaded = session.load_file(path.as_ref());
//! let robot = loaded.robot.as_ref().expect("a <robot>");
//! assert_eq!(robot.name.as_ref().map(|n| n.value.as_str()), Some("finger"));
//! let joints: Vec<&str> = robot.joints.values().map(|j| j.name.value.as_str()).collect();
//! assert_eq!(joints, ["j1", "j2", "j3"]);
//! let elbow = robot.joint("j2").expect("by name");
//! let parent = robot.joints[elbow].parent.expect("resolved once, by the reader");
//! assert_eq!(robot.link_name(parent), "link1");
//! ```
//!
//! # Lint
//!
//! `Session::lint` runs every rule ([`lint`]) on the loaded file and
//! returns the findings sorted; each has a stable code that owns its
//! severity ([`diag::codes`]), a span, and renders as rustc does:
//!
//! ```
//! use capstan::diag::render::{HumanStyle, human};
//! use capstan::driver::session::Session;
//!
//! let text = r#"<robot name="r"><link name="a"/><link name="b"/>
//!   <joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint>
//! </robot>"#;
//! let mut session = Session::default();
//! let loaded = session.load_text("r.urdf".into(), None, text.into(), false);
//! let findings = session.lint(&loaded);
//! let missing = findings.iter().find(|d| d.code.as_str() == "U017").expect("no <limit>");
//! assert!(missing.is_error());
//! let shown = human(missing, &session.sources, HumanStyle { color: false });
//! assert!(shown.contains("r.urdf:2:"), "{shown}");
//! ```
//!
//! # Analyse
//!
//! The tendon extension is read and analysed once per file
//! (`Session::analysis`, or [`analysis::analyze`] on a robot and its read
//! extension): the structure matrix A (s = A θ), controllability with its
//! certificate, the mechanism graph. [`analysis::Analysed::complete`] is
//! the one decision whether the writers may use it:
//!
//! ```
//! use capstan::driver::session::Session;
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tsai-lee-finger.urdf");
//! let mut session = Session::default();
//! let loaded = session.load_file(path.as_ref());
//! let analysed = session.analysis(&loaded).expect("the file has the extension");
//! let complete = analysed.complete().expect("no finding blocks the analysis");
//! let coupling = complete.coupling();
//! assert_eq!((coupling.a.nrows(), coupling.a.ncols()), (4, 3), "4 tendons, 3 joints");
//! assert!(coupling.controllability.controllable);
//! // Positive tensions that load no joint: the certificate.
//! let f = coupling.controllability.tensions.as_ref().expect("certificate");
//! assert!(f.iter().all(|&t| t > 0.0));
//! ```
//!
//! # Write
//!
//! Each writer takes the typed stage it needs: the MJCF writer a
//! [`emit::mjcf::Validated`] that [`emit::mjcf::validate`] makes from the
//! lint findings (tendons become MuJoCo tendons with A's rows), and with
//! the `urdf-rs` feature (on by default) the IR converts to the
//! `urdf_rs::Robot` of k, urdf-viz and openrr ([`model::interop`]). No
//! writer writes files: the caller does (the CLI atomically).
//!
//! ```
//! use capstan::driver::session::Session;
//! use capstan::emit::mjcf::{self, Inputs, Options};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tsai-lee-finger.urdf");
//! let mut session = Session::default();
//! let loaded = session.load_file(path.as_ref());
//! let analysed = session.analysis(&loaded);
//! let findings = session.lint_with(&loaded, analysed.as_ref());
//! let robot = loaded.robot.as_ref().expect("a <robot>");
//!
//! let opts = Options::default();
//! let validated = mjcf::validate(robot, &findings, &opts).expect("nothing blocks MJCF");
//! let inputs = Inputs {
//!     resolver: &session.resolver,
//!     base_dir: None,
//!     fallback_name: "finger",
//!     analysis: analysed.as_ref(),
//!     reader: &session.reader,
//! };
//! let model = mjcf::emit(&validated, &inputs, &opts).expect("MJCF");
//! assert!(model.text.contains("<mujoco model=\"finger\">"));
//! assert_eq!(model.text.matches("<fixed name=").count(), 4, "the tendons, as fixed tendons");
//!
//! # #[cfg(feature = "urdf-rs")] {
//! let theirs = capstan::model::interop::to_urdf_rs(robot).expect("a complete robot");
//! assert_eq!(theirs.joints.len(), 3);
//! # }
//! ```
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
/// What the fuzz targets of `fuzz/` check beyond the public API: each
/// function panics where two ways of reading the same text disagree.
/// Only with the feature `fuzz-hooks`, which `fuzz/` turns on.
#[cfg(feature = "fuzz-hooks")]
#[doc(hidden)]
pub mod fuzz_hooks {
    pub use crate::urdf::agree::{halves_agree, windowed_agree};
    pub use crate::xml::readers_agree;
}
pub mod graph;
pub mod kinematics;
#[cfg(test)]
mod layers;
pub mod lint;
pub mod mesh;
pub mod model;
pub mod source;
pub mod urdf;
pub mod xacro;
pub mod xml;
