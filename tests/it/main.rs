//! capstan's integration tests, one binary: each former `tests/NAME.rs` is a
//! module here, so the crate is linked once instead of thirty times. A test
//! keeps its path `NAME::test`: `cargo test --release --test it NAME::` runs
//! one former file (`scripts/test.sh` runs everything). The data the tests
//! read stays beside this folder (`tests/bad`, `tests/fixtures`,
//! `tests/xacro`, `tests/data`, `tests/snapshots`, `tests/golden`), found
//! from `CARGO_MANIFEST_DIR`.

mod common;
/// The generators of big robots and mechanisms (`bench/testgen/`).
#[path = "../../bench/testgen/mod.rs"]
mod testgen;

mod analysis_limits;
mod bad_inputs;
mod bad_rules;
mod cli_args;
mod convert_bad;
mod convert_effects;
mod convert_mjcf;
mod convert_urdf;
mod corpus_erd;
mod corpus_real;
mod coupling_control;
mod coupling_paper;
mod coupling_props;
mod determinism;
mod docs_output;
mod equilibrium_ref;
mod every_writer;
mod examples_paper;
mod goldens;
mod hostile;
mod html_browser;
mod limits;
mod lint_cli;
mod mech11_gen;
mod mesh_cache;
mod mjcf_equilibrium;
mod mjcf_peers;
mod mjcf_spatial;
mod mjcf_tendons;
mod mujoco_refuses;
mod packages_without_ros;
mod peers_corpus;
mod peers_smoke;
mod pictures;
mod rules;
mod rules_doc;
mod safe_output;
mod schemas;
mod structure;
mod tendon_clearance;
mod tendon_cli;
mod testgen_robots;
mod underactuated;
mod urdf_rs_interop;
mod xacro_eval;
mod xacro_eval_golden;
mod xacro_expand;
mod xacro_fuzz;
mod xacro_spans;
mod xml_roundtrip;
