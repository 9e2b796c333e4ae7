//! xacro's expression language on arbitrary strings, with tight
//! [`Limits`]: the first byte picks the entry point (`eval_text` for a
//! `${…}`/`$(…)` text, `eval_expr` for a bare Python expression, or the
//! `$(…)` resolver), the rest is the input. Results are formatted with
//! `str()` and `repr()` as the expander does. Errors are fine; panics,
//! hangs and unbounded memory are not.
#![no_main]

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
