//! The tendon extension on bytes: decode → parse → `urdf::read` →
//! extension reader (names, pulleys, routes) → equivalent chain →
//! mechanism graph → analysis (coupling matrix, controllability with
//! certificate) → the analysis document (JSON, YAML, text) with a tension
//! distribution for a torque on every joint.
#![no_main]

mod common;

use capstan::emit::analysis::{Document, Input, TensionRequest, to_json};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut s = common::session();
    let loaded = s.load_bytes("fuzz.urdf".into(), None, data);
    let Some(report) = s.analysis(&loaded) else {
        return;
    };
    let Some(robot) = &loaded.robot else { return };
    let diags = s.lint_with(&loaded, Some(&report));
    // A torque on each joint of the analysis, from the input's length, so
    // the tension distribution runs with varied right-hand sides.
    let request = report.coupling().map(|c| TensionRequest {
        torque: (0..c.joints.len())
            .map(|k| ((data.len() + 3 * k) % 7) as f64 - 3.0)
            .collect(),
        min_tension: (data.len() % 3) as f64,
    });
    let input = Input {
        file: "fuzz.urdf",
        robot,
        analysis: &report,
        diags: &diags,
        sources: &s.sources,
        request: request.as_ref(),
        equilibrium: None,
    };
    let _ = capstan::emit::yaml::to_yaml(&to_json(&input));
    let doc = Document::of(&input);
    let _ = capstan::emit::text::to_text(&doc);
    let mut json = Vec::new();
    let _ = doc.write_json(&mut json);
});
