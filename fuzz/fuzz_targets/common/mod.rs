//! What the targets share: the tight limits every fuzz input runs under
//! (so a slow-but-bounded input is not mistaken for a hang at libFuzzer's
//! 10 s timeout) and a session that expands xacro from an empty in-memory
//! file set, never touching the disk.
#![allow(dead_code)]

use capstan::driver::session::{Limits, Session};
use capstan::extension::TendonLimits;
use capstan::source::PackageResolver;
use capstan::xacro::eval::Limits as EvalLimits;
use capstan::xacro::expand::{ExpandOptions, MemoryFiles};
use capstan::xml::ParseOptions;
use std::sync::Arc;
use std::time::Duration;

pub const PARSE: ParseOptions = ParseOptions {
    max_depth: 200,
    max_nodes: 100_000,
    blank_text: true,
};

pub fn eval_limits() -> EvalLimits {
    EvalLimits {
        max_expr_len: 1 << 16,
        max_size: 1 << 20,
        max_steps: 1_000_000,
        ..EvalLimits::default()
    }
}

/// Expansion options with the fuzzing limits and `files` as the file set.
pub fn expand_options(files: MemoryFiles) -> ExpandOptions {
    ExpandOptions {
        max_depth: 300,
        max_macro_depth: 100,
        max_include_depth: 10,
        max_nodes: 100_000,
        eval: eval_limits(),
        parse: PARSE,
        files: Arc::new(files),
        ..ExpandOptions::default()
    }
}

/// A session with the fuzzing limits, reading nothing from disk.
pub fn session() -> Session {
    let limits = Limits {
        max_file_size: 1 << 20,
        xml: PARSE,
        tendon: TendonLimits {
            max_pulleys: 10_000,
            max_wraps: 100_000,
            max_analysis_time: Some(Duration::from_secs(2)),
            max_analysis_memory: 1 << 28,
        },
        ..Limits::default()
    };
    let mut s = Session::new(PackageResolver::new(), limits);
    s.expand = expand_options(MemoryFiles::default());
    s
}
