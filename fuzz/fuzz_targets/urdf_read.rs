//! The whole lint path on bytes held in memory: decode → (xacro expansion
//! when the text is xacro, with includes from an empty in-memory file set)
//! → parse → `urdf::read` → tendon extension → every lint rule →
//! suppressions (expander and expression limits as in xacro_expand), then
//! every diagnostic rendered (human and JSON), which
//! resolves each span to a line and column.
#![no_main]

use capstan::diag::render::{HumanStyle, human, json_value};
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
    s.expand.max_macro_depth = 100;
    s.expand.max_include_depth = 10;
    s.expand.eval = EvalLimits {
        max_expr_len: 1 << 16,
        max_size: 1 << 20,
        max_steps: 1_000_000,
        ..EvalLimits::default()
    };
    s.expand.parse = limits.xml;
    let loaded = s.load_bytes("fuzz.urdf".into(), None, data);
    let diags = s.lint(&loaded);
    for d in &diags {
        let _ = human(d, &s.sources, HumanStyle { color: false });
        let _ = json_value(d, &s.sources);
    }
});
