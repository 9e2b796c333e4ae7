//! The tendon extension on bytes: decode → parse → `urdf::read` →
//! extension reader (names, pulleys, routes) → equivalent chain →
//! mechanism graph → analysis (coupling matrix, controllability with
//! certificate) → the analysis document (JSON, YAML, text) with a tension
//! distribution for a torque on every joint.
#![no_main]

use capstan::emit::analysis::{Input, TensionRequest, to_json};
use capstan::session::{Limits, Session};
use capstan::source::PackageResolver;
use capstan::xacro::eval::Limits as EvalLimits;
use capstan::xacro::expand::MemoryFiles;
use capstan::xml::ParseOptions;
use libfuzzer_sys::fuzz_target;
use std::sync::Arc;

fuzz_target!(|data: &[u8]| {
    let limits = Limits {
        max_file_size: 1 << 20,
        xml: ParseOptions {
            max_depth: 200,
            max_nodes: 100_000,
        },
    };
    let mut s = Session::new(PackageResolver::new(), limits);
    s.expand.files = Arc::new(MemoryFiles::default());
    s.expand.max_nodes = 100_000;
    s.expand.parse = limits.xml;
    s.expand.max_macro_depth = 100;
    s.expand.max_include_depth = 10;
    s.expand.eval = EvalLimits {
        max_expr_len: 1 << 16,
        max_size: 1 << 20,
        max_steps: 1_000_000,
        ..EvalLimits::default()
    };
    let loaded = s.load_bytes("fuzz.urdf".into(), None, data);
    let Some(report) = s.tendon(&loaded) else {
        return;
    };
    let Some(robot) = &loaded.robot else { return };
    let diags = s.lint_with(&loaded, Some(&report));
    // A torque on each joint of the analysis, from the input's length, so
    // the tension distribution runs with varied right-hand sides.
    let request = report.analysis.coupling.as_ref().map(|c| TensionRequest {
        torque: (0..c.joints.len())
            .map(|k| ((data.len() + 3 * k) % 7) as f64 - 3.0)
            .collect(),
        min_tension: (data.len() % 3) as f64,
    });
    let v = to_json(&Input {
        file: "fuzz.urdf",
        robot,
        report: &report,
        diags: &diags,
        sources: &s.sources,
        request: request.as_ref(),
    });
    let _ = capstan::emit::yaml::to_yaml(&v);
    let _ = capstan::emit::text::to_text(&v);
});
