//! xacro's `parse_macro_arg`: the `params="a b:=1 c:=^|x *d **e"` syntax.
//!
//! The reference uses the regex
//! `^\s*([^\s:=]+?)\s*:?=\s*(\^\|?)?(DEFAULT)(?:\s+|$)(.*)` with
//! `DEFAULT = \$\{.*?\}|\$\(.*?\)|(?:'.*?'|".*?"|[^\s'"]+)+|`; this is a
//! hand-written matcher with the same backtracking order.

/// One parsed parameter: name, and (forward name, default text) if any
/// `=` / `:=` was given.
pub type ParsedParam = (String, Option<(Option<String>, Option<String>)>);

/// Parse the first parameter spec of `s`; returns it and the rest.
pub fn parse_macro_arg(s: &str) -> (ParsedParam, &str) {
    // An ASCII spec (all of PR2's) is read as its bytes, with no list of
    // its characters made first.
    let found = if s.is_ascii() {
        match_with_default(s.as_bytes())
    } else {
        let c: Vec<char> = s.chars().collect();
        match_with_default(&c)
            .map(|(p, j)| (p, s.char_indices().nth(j).map_or(s.len(), |(at, _)| at)))
    };
    if let Some((p, at)) = found {
        // (the rest of the line: the reference's `.*` stops at a newline)
        let rest = s.get(at..).unwrap_or("");
        return (p, rest.split('\n').next().unwrap_or(""));
    }
    let t = s.trim_start();
    let mut it = t.splitn(2, char::is_whitespace);
    let name = it.next().unwrap_or("").to_string();
    let rest = it.next().unwrap_or("").trim_start();
    ((name, None), rest)
}

/// A character of a spec: a `char`, or a byte of an ASCII spec.
trait Unit: Copy + PartialEq {
    fn ch(self) -> char;
}

impl Unit for char {
    fn ch(self) -> char {
        self
    }
}

impl Unit for u8 {
    fn ch(self) -> char {
        char::from(self)
    }
}

fn is_space<C: Unit>(c: C) -> bool {
    c.ch().is_whitespace()
}

fn is<C: Unit>(c: Option<&C>, want: char) -> bool {
    c.is_some_and(|u| u.ch() == want)
}

fn text<C: Unit>(c: &[C]) -> String {
    c.iter().map(|u| u.ch()).collect()
}

/// The spec at the start of `c` and where the rest starts (in units of `c`).
fn match_with_default<C: Unit>(c: &[C]) -> Option<(ParsedParam, usize)> {
    let mut i = 0;
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    let start = i;
    while c
        .get(i)
        .is_some_and(|&ch| !is_space(ch) && ch.ch() != ':' && ch.ch() != '=')
    {
        i += 1;
    }
    if i == start {
        return None;
    }
    let name = text(c.get(start..i)?);
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    if is(c.get(i), ':') {
        i += 1;
    }
    if !is(c.get(i), '=') {
        return None;
    }
    i += 1;
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    let mut forward = false;
    if is(c.get(i), '^') {
        forward = true;
        i += 1;
        if is(c.get(i), '|') {
            i += 1;
        }
    }
    let end = default_end(c, i)?;
    let default = text(c.get(i..end)?);
    let mut j = end;
    while c.get(j).is_some_and(|&ch| is_space(ch)) {
        j += 1;
    }
    c.get(j..)?;
    let fwd = forward.then(|| name.clone());
    let default = (!default.is_empty()).then_some(default);
    Some(((name, Some((fwd, default))), j))
}

/// The end of DEFAULT at `i`: the first candidate end, in the regex
/// engine's preference order, followed by white space or the end.
///
/// The candidates are tried as they are found, so a long default stops
/// at its first (greedy) split instead of listing up to 10,000 of them.
fn default_end<C: Unit>(c: &[C], i: usize) -> Option<usize> {
    let ok = |e: usize| e == c.len() || c.get(e).is_some_and(|&ch| is_space(ch));
    for (open, close) in [('{', '}'), ('(', ')')] {
        if is(c.get(i), '$') && is(c.get(i + 1), open) {
            let mut j = i + 2;
            while let Some(ch) = c.get(j).map(|u| u.ch()) {
                if ch == '\n' {
                    break;
                }
                if ch == close && ok(j + 1) {
                    return Some(j + 1);
                }
                j += 1;
            }
        }
    }
    let mut budget = 10_000usize;
    if let Some(e) = plus(c, i, &ok, &mut budget) {
        return Some(e);
    }
    ok(i).then_some(i)
}

/// The first end of `(?:'.*?'|".*?"|[^\s'"]+)+` at `i` that `ok` accepts,
/// in greedy (depth-first) order; at most `budget` atoms are tried.
fn plus<C: Unit>(
    c: &[C],
    i: usize,
    ok: &dyn Fn(usize) -> bool,
    budget: &mut usize,
) -> Option<usize> {
    for e in atom_ends(c, i) {
        if *budget == 0 {
            return None;
        }
        *budget -= 1;
        if let Some(r) = plus(c, e, ok, budget) {
            return Some(r);
        }
        if ok(e) {
            return Some(e);
        }
    }
    None
}

fn atom_ends<C: Unit>(c: &[C], i: usize) -> Vec<usize> {
    let mut v = Vec::new();
    match c.get(i).map(|u| u.ch()) {
        Some(q) if q == '\'' || q == '"' => {
            let mut j = i + 1;
            while let Some(ch) = c.get(j).map(|u| u.ch()) {
                if ch == '\n' {
                    break;
                }
                if ch == q {
                    v.push(j + 1);
                }
                j += 1;
            }
        }
        Some(_) => {
            let mut j = i;
            while c
                .get(j)
                .is_some_and(|&ch| !is_space(ch) && ch.ch() != '\'' && ch.ch() != '"')
            {
                j += 1;
            }
            v.extend((i + 1..=j).rev());
        }
        None => {}
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> (ParsedParam, String) {
        let (param, rest) = parse_macro_arg(s);
        (param, rest.to_string())
    }

    #[test]
    fn bytes_and_characters_read_a_spec_alike() {
        let specs = [
            "a b",
            "  a:=1   b c",
            "a:=^|x",
            "a='x y' c",
            "a:=${1 + 2} c",
            "a:=\"q\" 'r' s",
            "a:=$(arg x) y\nz",
            "a:= b",
            "=1",
            "",
            "*block **rest",
        ];
        for s in specs {
            let c: Vec<char> = s.chars().collect();
            assert_eq!(
                match_with_default(s.as_bytes()),
                match_with_default(&c),
                "{s:?}"
            );
        }
        assert_eq!(
            p("é:=1 b\nc"),
            (("é".into(), Some((None, Some("1".into())))), "b".into())
        );
        assert_eq!(
            p("a:=1 b\nc"),
            (("a".into(), Some((None, Some("1".into())))), "b".into())
        );
        assert_eq!(
            p("é:='ü x' c"),
            (("é".into(), Some((None, Some("'ü x'".into())))), "c".into())
        );
    }

    #[test]
    fn forms() {
        assert_eq!(p("a b"), (("a".into(), None), "b".into()));
        assert_eq!(
            p("a:=1 b"),
            (("a".into(), Some((None, Some("1".into())))), "b".into())
        );
        assert_eq!(
            p("a:=^|x"),
            (
                ("a".into(), Some((Some("a".into()), Some("x".into())))),
                "".into()
            )
        );
        assert_eq!(
            p("a='x y' c"),
            (("a".into(), Some((None, Some("'x y'".into())))), "c".into())
        );
        assert_eq!(
            p("a:=${1 + 2} c"),
            (
                ("a".into(), Some((None, Some("${1 + 2}".into())))),
                "c".into()
            )
        );
        assert_eq!(
            p("a:=^"),
            (("a".into(), Some((Some("a".into()), None))), "".into())
        );
    }
}
