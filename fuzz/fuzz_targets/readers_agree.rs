//! The fast paths of reading, each against the plain way, on the same text:
//! 1. the one-pass XML reader (`xml/parse/fast.rs`) against the quick-xml
//!    reader: the same tree and warnings, with the blank texts and without;
//! 2. lint's windowed reading (each link and joint read as the parser
//!    completes it, then forgotten) against parsing the whole tree and then
//!    reading it: the same robot and findings, with and without the blank
//!    texts and under a small node limit;
//! 3. the file read in two halves, the second from a `<` on another
//!    thread, against one parse: the same tree, robot and findings, at up to
//!    32 of the text's `<` (spread over the text).
//!
//! Each check panics where the two ways differ (`capstan::fuzz_hooks`,
//! with capstan's feature `fuzz-hooks`). The large-file paths run here on small
//! inputs because the split point is given, not guessed from the size.
#![no_main]

use capstan::fuzz_hooks::{halves_agree, readers_agree, windowed_agree};
use capstan::source::Text;
use capstan::xml::ParseOptions;
use libfuzzer_sys::fuzz_target;

const SPLITS: usize = 32;

fuzz_target!(|data: &[u8]| {
    let Ok(s) = std::str::from_utf8(data) else {
        return;
    };
    let plain = ParseOptions {
        max_depth: 200,
        max_nodes: 100_000,
        blank_text: true,
    };
    let lean = ParseOptions {
        blank_text: false,
        ..plain
    };
    // A node limit that falls inside small documents too.
    let tight = ParseOptions {
        max_nodes: 1 + s.len() % 61,
        ..lean
    };
    readers_agree(s);
    for opts in [plain, lean, tight] {
        windowed_agree(s, &opts);
    }
    let text = Text::from(s);
    let lts: Vec<usize> = s.match_indices('<').map(|(i, _)| i).collect();
    let step = lts.len().div_ceil(SPLITS).max(1);
    for &at in lts.iter().step_by(step) {
        halves_agree(&text, &lean, at);
    }
    if let Some(&at) = lts.get(lts.len() / 2) {
        halves_agree(&text, &tight, at);
    }
});
