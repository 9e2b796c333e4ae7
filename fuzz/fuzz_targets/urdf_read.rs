//! The whole lint path on bytes held in memory: decode → (xacro expansion
//! when the text is xacro, with includes from an empty in-memory file set)
//! → parse → `urdf::read` → tendon extension → every lint rule →
//! suppressions (expander and expression limits as in xacro_expand), then
//! every diagnostic rendered (human and JSON), which
//! resolves each span to a line and column.
#![no_main]

mod common;

use capstan::diag::render::{HumanStyle, human, json_value};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut s = common::session();
    let loaded = s.load_bytes("fuzz.urdf".into(), None, data);
    let diags = s.lint(&loaded);
    for d in &diags {
        let _ = human(d, &s.sources, HumanStyle { color: false });
        let _ = json_value(d, &s.sources);
    }
});
