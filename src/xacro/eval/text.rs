//! Text substitution: xacro's `eval_text` with its `QuickLexer`, and the
//! roslaunch-derived `$(…)` resolver (`resolve_args`, `_collect_args`).
//!
//! Lexer rules, tried in this order at each position:
//! 1. `^\$\$+(\{|\()` — an escape: one `$` is dropped (`$${x}` → `${x}`).
//! 2. `^\$\{[^\}]*\}` — an expression (cannot contain `}`).
//! 3. `^\$\([^\)]*\)` — a substitution arg (cannot contain `)`).
//! 4. `[^$]+|\$[^{($]+|\$$` — plain text.
//!
//! Anything else (`${` without `}`, `$$` not before `{`/`(`) is an
//! `invalid expression` error. A text made of a single token returns that
//! token's typed value; otherwise the parts are joined with `str()`.

use foldhash::HashMap;
use std::borrow::Cow;
use std::cell::RefCell;
use std::rc::Rc;

use super::ast::Expr;
use super::error::{ErrorKind, EvalError, EvalResult};
use super::format::{py_str, write_py_str};
use super::host::{Scope, SubstArgs};
use super::interp::{Ctx, Mode};
use super::limits::Limits;
use super::parser::parse_expr;
use super::value::Value;
use crate::diag::Limit;

/// One lexed piece of a text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Piece<'a> {
    /// Literal text (escapes already reduced).
    Text(&'a str),
    /// The inside of `${…}`.
    Expr(&'a str),
    /// The inside of `$(…)`.
    Extension(&'a str),
}

/// Split text exactly as xacro's `LEXER` does.
pub fn lex_text(text: &str) -> EvalResult<Vec<Piece<'_>>> {
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let (piece, len) = next_piece(rest).ok_or_else(|| {
            EvalError::new(ErrorKind::Xacro, format!("invalid expression: {rest}"))
        })?;
        out.push(piece);
        rest = rest.get(len..).unwrap_or("");
    }
    Ok(out)
}

fn next_piece(s: &str) -> Option<(Piece<'_>, usize)> {
    let b = s.as_bytes();
    // 1. $$+ followed by { or (
    let dollars = b.iter().take_while(|&&c| c == b'$').count();
    if dollars >= 2 && matches!(b.get(dollars), Some(b'{' | b'(')) {
        return Some((Piece::Text(s.get(1..=dollars)?), dollars + 1));
    }
    if b.first() == Some(&b'$') {
        match b.get(1) {
            Some(b'{') => {
                return memchr::memchr(b'}', b)
                    .map(|e| (Piece::Expr(s.get(2..e).unwrap_or("")), e + 1));
            }
            Some(b'(') => {
                return s
                    .find(')')
                    .map(|e| (Piece::Extension(s.get(2..e).unwrap_or("")), e + 1));
            }
            None => return Some((Piece::Text(s), s.len())),
            Some(b'$') => return None,
            Some(_) => {
                let end = s.get(1..)?.find(['{', '(', '$']).map_or(s.len(), |i| i + 1);
                return Some((Piece::Text(s.get(..end)?), end));
            }
        }
    }
    let end = memchr::memchr(b'$', b).unwrap_or(s.len());
    Some((Piece::Text(s.get(..end)?), end))
}

/// Evaluate a `${…}` expression body (xacro's `safe_eval`).
pub fn eval_expr(expr: &str, scope: &dyn Scope, subst: &dyn SubstArgs) -> EvalResult<Value> {
    eval_expr_with(expr, scope, subst, &Limits::default())
}

/// [`eval_expr`] with explicit limits.
pub fn eval_expr_with(
    expr: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
) -> EvalResult<Value> {
    eval_in_mode(expr, scope, subst, limits, Mode::Xacro)
}

fn eval_in_mode(
    expr: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
    mode: Mode,
) -> EvalResult<Value> {
    let trimmed = expr.trim_start();
    let lead = expr.len() - trimmed.len();
    let ast = parse_cached(trimmed.trim_end(), limits).map_err(|e| shift(e, lead))?;
    let mut ctx = Ctx::new(scope, subst, mode, *limits);
    ctx.eval(&ast, &None).map_err(|e| shift(e, lead))
}

fn shift(mut e: EvalError, by: usize) -> EvalError {
    e.offset = e.offset.map(|o| o + by);
    e
}

/// Parsed expressions of this thread, by source: a xacro file evaluates
/// the same `${…}` in every macro call, so each is parsed once. The limits
/// that bound parsing are part of the key (a change empties the cache),
/// and the cache is emptied when its sources exceed [`PARSE_CACHE_BYTES`].
struct ParseCache {
    limits: (usize, usize),
    map: HashMap<Box<str>, Rc<Expr>>,
    bytes: usize,
}

/// Total source bytes the parse cache may hold before it is emptied.
const PARSE_CACHE_BYTES: usize = 8 << 20;

thread_local! {
    static PARSED: RefCell<ParseCache> = RefCell::new(ParseCache {
        limits: (0, 0),
        map: HashMap::default(),
        bytes: 0,
    });
}

/// Leaves this thread's parsed expressions to the OS instead of freeing
/// them when the thread ends (for a process about to exit).
pub fn forget_parse_cache() {
    PARSED.with(|c| {
        if let Ok(mut c) = c.try_borrow_mut() {
            std::mem::forget(std::mem::take(&mut c.map));
            c.bytes = 0;
        }
    });
}

/// [`parse_expr`] through the thread's cache (errors are not cached).
fn parse_cached(src: &str, limits: &Limits) -> EvalResult<Rc<Expr>> {
    let lim = (limits.max_expr_len, limits.max_depth);
    let hit = PARSED.with(|c| {
        let c = c.borrow();
        if c.limits == lim {
            c.map.get(src).cloned()
        } else {
            None
        }
    });
    if let Some(ast) = hit {
        return Ok(ast);
    }
    let ast = Rc::new(parse_expr(src, limits)?);
    PARSED.with(|c| {
        let mut c = c.borrow_mut();
        if c.limits != lim || c.bytes + src.len() > PARSE_CACHE_BYTES {
            c.map.clear();
            c.bytes = 0;
            c.limits = lim;
        }
        c.bytes += src.len();
        c.map.insert(Box::from(src), ast.clone());
    });
    Ok(ast)
}

/// xacro's `eval_text`: substitute `${…}` and `$(…)` in `text`.
pub fn eval_text(text: &str, scope: &dyn Scope, subst: &dyn SubstArgs) -> EvalResult<Value> {
    eval_text_with(text, scope, subst, &Limits::default())
}

/// [`eval_text`] with explicit limits.
pub fn eval_text_with(
    text: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
) -> EvalResult<Value> {
    if !text.contains('$') {
        // One plain-text piece: the text itself.
        return Ok(Value::str(text));
    }
    // One piece (most texts with a `$`: a lone `${…}`): no lists.
    if let Some((p, len)) = next_piece(text) {
        if len == text.len() {
            let r = match p {
                Piece::Text(t) => Value::str(t),
                Piece::Expr(e) => handle_expr(e, scope, subst, limits)?,
                Piece::Extension(x) => handle_extension(x, scope, subst, limits)?,
            };
            super::value::check_expanded_size(&r, limits.max_size)?;
            return Ok(r);
        }
    }
    let pieces = lex_text(text)?;
    let mut results = Vec::with_capacity(pieces.len());
    for p in pieces {
        results.push(match p {
            Piece::Text(t) => Value::str(t),
            Piece::Expr(e) => handle_expr(e, scope, subst, limits)?,
            Piece::Extension(x) => handle_extension(x, scope, subst, limits)?,
        });
    }
    for r in &results {
        // `str()` of the result is what xacro writes.
        super::value::check_expanded_size(r, limits.max_size)?;
    }
    if results.len() == 1 {
        return Ok(results.pop().unwrap_or(Value::None));
    }
    let mut out = String::new();
    for r in &results {
        write_py_str(r, &mut out);
        if out.len() > limits.max_size {
            return Err(EvalError::limit(
                Limit::MaxExprSize,
                "substituted text too large",
            ));
        }
    }
    Ok(Value::str(out))
}

/// Pieces of a text that [`eval_text_into`] keeps from its first lexing
/// pass (the others are lexed again when evaluated).
const KEPT_PIECES: usize = 8;

/// `str()` of [`eval_text_with`]'s value, appended to `out`: what xacro
/// writes into attributes and text. Same pieces, same evaluation order and
/// the same errors, without a `Value` per literal piece or a `String` per
/// piece and per result.
pub fn eval_text_into(
    text: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
    out: &mut String,
) -> EvalResult<()> {
    if !text.contains('$') {
        out.push_str(text);
        return Ok(());
    }
    // Lex the whole text first: an invalid piece is an error before any
    // piece is evaluated, as in `lex_text`. The first pieces are kept
    // (most texts have a few), the others lexed again below.
    let mut kept: [Option<Piece<'_>>; KEPT_PIECES] = Default::default();
    let mut kept_end = 0;
    let mut count = 0usize;
    let mut rest = text;
    while !rest.is_empty() {
        let (p, len) = next_piece(rest).ok_or_else(|| {
            EvalError::new(ErrorKind::Xacro, format!("invalid expression: {rest}"))
        })?;
        if let Some(k) = kept.get_mut(count) {
            *k = Some(p);
        }
        count += 1;
        rest = rest.get(len..).unwrap_or("");
        if count <= KEPT_PIECES {
            kept_end = text.len() - rest.len();
        }
    }
    let eval_piece = |p: Piece<'_>| -> EvalResult<Option<Value>> {
        Ok(match p {
            Piece::Text(_) => None,
            Piece::Expr(e) => Some(handle_expr(e, scope, subst, limits)?),
            Piece::Extension(x) => Some(handle_extension(x, scope, subst, limits)?),
        })
    };
    if count == 1 {
        let Some(p) = kept.first_mut().and_then(Option::take) else {
            return Err(EvalError::new(
                ErrorKind::Xacro,
                format!("invalid expression: {text}"),
            ));
        };
        match (eval_piece(p.clone())?, p) {
            (Some(v), _) => {
                super::value::check_expanded_size(&v, limits.max_size)?;
                write_py_str(&v, out);
            }
            (None, Piece::Text(t)) => out.push_str(t),
            (None, _) => {}
        }
        return Ok(());
    }
    // The first results are kept in place, the others in a list made only
    // for a text of more pieces.
    let mut first: [Option<Result<Value, &str>>; KEPT_PIECES] = Default::default();
    let mut more: Vec<Result<Value, &str>> = Vec::new();
    let mut rest = text.get(kept_end..).unwrap_or("");
    for i in 0..count {
        let p = match kept.get_mut(i).and_then(Option::take) {
            Some(p) => p,
            None => {
                let Some((p, len)) = next_piece(rest) else {
                    break;
                };
                rest = rest.get(len..).unwrap_or("");
                p
            }
        };
        let r = match p {
            Piece::Text(t) => Err(t),
            p => Ok(eval_piece(p)?.unwrap_or(Value::None)),
        };
        match first.get_mut(i) {
            Some(slot) => *slot = Some(r),
            None => more.push(r),
        }
    }
    let results = || first.iter().flatten().chain(&more);
    for r in results().flatten() {
        super::value::check_expanded_size(r, limits.max_size)?;
    }
    let start = out.len();
    for r in results() {
        match r {
            Ok(v) => write_py_str(v, out),
            Err(t) => out.push_str(t),
        }
        if out.len() - start > limits.max_size {
            return Err(EvalError::limit(
                Limit::MaxExprSize,
                "substituted text too large",
            ));
        }
    }
    Ok(())
}

/// [`eval_text`] followed by `str()`: what xacro writes into attributes.
pub fn eval_text_str(text: &str, scope: &dyn Scope, subst: &dyn SubstArgs) -> EvalResult<String> {
    eval_text(text, scope, subst).map(|v| py_str(&v))
}

fn handle_expr(
    body: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
) -> EvalResult<Value> {
    let ctx_line = || format!("when evaluating expression '{body}'");
    let src = text_str(body, scope, subst, limits).map_err(|e| e.with_context(ctx_line()))?;
    eval_expr_with(&src, scope, subst, limits).map_err(|e| e.with_context(ctx_line()))
}

/// `str()` of [`eval_text_with`]'s value. A text with no `$` is its own
/// value and is returned as it is, with nothing evaluated or copied.
pub fn text_str<'a>(
    text: &'a str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
) -> EvalResult<Cow<'a, str>> {
    if !text.contains('$') {
        return Ok(Cow::Borrowed(text));
    }
    eval_text_with(text, scope, subst, limits).map(|v| Cow::Owned(py_str(&v)))
}

fn handle_extension(
    body: &str,
    scope: &dyn Scope,
    subst: &dyn SubstArgs,
    limits: &Limits,
) -> EvalResult<Value> {
    let s = format!("$({})", text_str(body, scope, subst, limits)?);
    eval_extension(&s, subst, limits).map(Value::str)
}

/// xacro's `eval_extension` for a complete `$(…)` string.
pub fn eval_extension(s: &str, subst: &dyn SubstArgs, limits: &Limits) -> EvalResult<String> {
    if s == "$(cwd)" {
        return subst.cwd();
    }
    resolve_args(s, subst, limits)
}

/// roslaunch's `resolve_args` as used by xacro.
pub fn resolve_args(arg_str: &str, subst: &dyn SubstArgs, limits: &Limits) -> EvalResult<String> {
    if arg_str.is_empty() {
        return Ok(String::new());
    }
    if let Some(expr) = arg_str
        .strip_prefix("$(eval ")
        .and_then(|r| r.strip_suffix(')'))
    {
        return subst_eval(expr, subst, limits);
    }
    let all = ["env", "optenv", "dirname", "arg", "find"];
    let resolved = resolve_pass(arg_str, subst, &all)?;
    if !resolved.contains('$') {
        return Ok(resolved); // (no `$(find)` left for the second pass)
    }
    resolve_pass(&resolved, subst, &["find"])
}

fn subst_eval(expr: &str, subst: &dyn SubstArgs, limits: &Limits) -> EvalResult<String> {
    if expr.contains("__") {
        return Err(subst_err(
            "$(eval ...) may not contain double underscore expressions",
        ));
    }
    let scope = super::host::EmptyScope;
    eval_in_mode(expr, &scope, subst, limits, Mode::SubstEval).map(|v| py_str(&v))
}

fn subst_err(msg: impl Into<String>) -> EvalError {
    EvalError::new(ErrorKind::Subst, msg)
}

const VALID: [&str; 5] = ["find", "env", "optenv", "dirname", "arg"];

fn resolve_pass(arg_str: &str, subst: &dyn SubstArgs, commands: &[&str]) -> EvalResult<String> {
    let mut resolved = arg_str.to_string();
    for a in collect_args(arg_str)? {
        let splits: Vec<&str> = a.split(' ').filter(|s| !s.is_empty()).collect();
        let Some(&command) = splits.first() else {
            return Err(subst_err(format!(
                "Unknown substitution command []. Valid commands are {VALID:?}"
            )));
        };
        if !VALID.contains(&command) {
            return Err(subst_err(format!(
                "Unknown substitution command [{a}]. Valid commands are ['find', 'env', 'optenv', 'dirname', 'arg']"
            )));
        }
        if !commands.contains(&command) {
            continue;
        }
        let args = splits.get(1..).unwrap_or(&[]);
        let value = run_command(command, &a, args, subst)?;
        resolved = resolved.replace(&format!("$({a})"), &value);
    }
    Ok(resolved)
}

fn run_command(command: &str, a: &str, args: &[&str], subst: &dyn SubstArgs) -> EvalResult<String> {
    match command {
        "env" => {
            let [name] = args else {
                return Err(subst_err(format!(
                    "$(env var) command only accepts one argument [{a}]"
                )));
            };
            subst
                .env(name)
                .ok_or_else(|| subst_err(format!("environment variable '{name}' is not set")))
        }
        "optenv" => {
            let Some((name, default)) = args.split_first() else {
                return Err(subst_err(format!(
                    "$(optenv var) must specify an environment variable [{a}]"
                )));
            };
            Ok(subst.env(name).unwrap_or_else(|| default.join(" ")))
        }
        "dirname" => subst.dirname().ok_or_else(|| {
            subst_err("Cannot substitute $(dirname),no file/directory information available.")
        }),
        "arg" => match args {
            [] => Err(subst_err(format!(
                "$(arg var) must specify a variable name [{a}]"
            ))),
            [name] => subst
                .arg(name)
                .ok_or_else(|| subst_err(format!("Undefined substitution argument {name}"))),
            _ => Err(subst_err(format!(
                "$(arg var) may only specify one arg [{a}]"
            ))),
        },
        _ => {
            let [pkg] = args else {
                return Err(subst_err(format!(
                    "$(find pkg) accepts exactly one argument [{a}]"
                )));
            };
            subst.find(pkg)
        }
    }
}

/// roslaunch's `_collect_args` state machine.
pub fn collect_args(arg_str: &str) -> EvalResult<Vec<String>> {
    #[derive(PartialEq)]
    enum St {
        Out,
        Dollar,
        Lp,
        In,
    }
    let mut buf = String::new();
    let mut args = Vec::new();
    let mut state = St::Out;
    for c in arg_str.chars() {
        match c {
            '$' => match state {
                St::Out => state = St::Dollar,
                St::Dollar => {}
                _ => {
                    return Err(subst_err(format!(
                        "Dollar signs \"$\" cannot be inside of substitution args [{arg_str}]"
                    )));
                }
            },
            '(' => match state {
                St::Dollar => state = St::Lp,
                St::Out => {}
                _ => {
                    return Err(subst_err(format!(
                        "Invalid left parenthesis \"(\" in substitution args [{arg_str}]"
                    )));
                }
            },
            ')' => {
                if state == St::In {
                    args.push(std::mem::take(&mut buf));
                }
                state = St::Out;
            }
            _ => match state {
                St::Dollar => state = St::Out,
                St::Lp => state = St::In,
                _ => {}
            },
        }
        if state == St::In {
            buf.push(c);
        }
    }
    Ok(args)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::xacro::eval::{EmptyScope, NoSubst};

    #[test]
    fn str_of_a_text_borrows_text_with_no_dollar() {
        let limits = Limits::default();
        let plain = text_str("a (b) {c}", &EmptyScope, &NoSubst, &limits).unwrap();
        assert!(matches!(plain, Cow::Borrowed("a (b) {c}")));
        let made = text_str("x${1 + 1}y", &EmptyScope, &NoSubst, &limits).unwrap();
        assert!(matches!(&made, Cow::Owned(s) if s == "x2y"));
        assert!(text_str("${(}", &EmptyScope, &NoSubst, &limits).is_err());
    }

    #[test]
    fn lexer_pieces() {
        let p = lex_text("a${b}$(c)$${d}$").unwrap_or_default();
        assert_eq!(
            p,
            vec![
                Piece::Text("a"),
                Piece::Expr("b"),
                Piece::Extension("c"),
                Piece::Text("${"),
                Piece::Text("d}"),
                Piece::Text("$"),
            ]
        );
        assert!(lex_text("${abc").is_err());
        assert!(lex_text("a$$b").is_err());
    }

    #[test]
    fn collect() {
        assert_eq!(
            collect_args("$(find a)/x $(arg b)").unwrap_or_default(),
            vec!["find a".to_string(), "arg b".to_string()]
        );
    }
}
