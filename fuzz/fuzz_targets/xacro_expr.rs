//! xacro's expression language on arbitrary strings, with tight
//! [`Limits`]: the first byte picks the entry point (`eval_text` for a
//! `${…}`/`$(…)` text, `eval_expr` for a bare Python expression, or the
//! `$(…)` resolver), the rest is the input. Results are formatted with
//! `str()` and `repr()` as the expander does. Errors are fine; panics,
//! hangs and unbounded memory are not.
//!
//! Every allocation is counted (a counting global allocator): an input
//! that makes the evaluator hold more than 1 GiB at once aborts with
//! "allocation limit", so libFuzzer saves it as a finding. The limits
//! below allow at most about 40 MB of live values, so anything near the
//! bound is an allocation the size limit does not count.
#![no_main]

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Bytes the evaluator may hold at once before the run is a finding.
const ALLOC_LIMIT: usize = 1 << 30;

static LIVE: AtomicUsize = AtomicUsize::new(0);

struct Counting;

fn grow(by: usize) {
    let live = LIVE.fetch_add(by, Ordering::Relaxed) + by;
    if live > ALLOC_LIMIT {
        // No allocation here: stderr is unbuffered and the text is static.
        let _ = std::io::stderr().write_all(b"allocation limit: more than 1 GiB live\n");
        std::process::abort();
    }
}

// SAFETY: every call is forwarded to `System` with the same arguments; the
// counter is only arithmetic on the sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        grow(l.size());
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(l) }
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        grow(l.size());
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc_zeroed(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size(), Ordering::Relaxed);
        // SAFETY: `p` came from `alloc` with this layout.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        if new > l.size() {
            grow(new - l.size());
        } else {
            LIVE.fetch_sub(l.size() - new, Ordering::Relaxed);
        }
        // SAFETY: `p` came from `alloc` with layout `l`.
        unsafe { System.realloc(p, l, new) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

use capstan::xacro::eval::{
    EmptyScope, Limits, NoSubst, eval_expr_with, eval_text_with, parse_expr, py_repr, py_str,
    resolve_args,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let Ok(src) = std::str::from_utf8(rest) else {
        return;
    };
    let limits = Limits {
        max_expr_len: 1 << 16,
        max_size: 1 << 20,
        max_steps: 1_000_000,
        ..Limits::default()
    };
    let r = match mode % 4 {
        0 => eval_text_with(src, &EmptyScope, &NoSubst, &limits),
        1 => eval_expr_with(src, &EmptyScope, &NoSubst, &limits),
        2 => {
            let _ = parse_expr(src, &limits);
            return;
        }
        _ => {
            let _ = resolve_args(src, &NoSubst, &limits);
            return;
        }
    };
    if let Ok(v) = r {
        let _ = py_str(&v);
        let _ = py_repr(&v);
    }
});
