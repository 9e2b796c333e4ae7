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
pub fn parse_macro_arg(s: &str) -> (ParsedParam, String) {
    let c: Vec<char> = s.chars().collect();
    if let Some(r) = match_with_default(&c) {
        return r;
    }
    let t = s.trim_start();
    let mut it = t.splitn(2, char::is_whitespace);
    let name = it.next().unwrap_or("").to_string();
    let rest = it.next().unwrap_or("").trim_start().to_string();
    ((name, None), rest)
}

fn is_space(c: char) -> bool {
    c.is_whitespace()
}

fn match_with_default(c: &[char]) -> Option<(ParsedParam, String)> {
    let mut i = 0;
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    let start = i;
    while c
        .get(i)
        .is_some_and(|&ch| !is_space(ch) && ch != ':' && ch != '=')
    {
        i += 1;
    }
    if i == start {
        return None;
    }
    let name: String = c.get(start..i)?.iter().collect();
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    if c.get(i) == Some(&':') {
        i += 1;
    }
    if c.get(i) != Some(&'=') {
        return None;
    }
    i += 1;
    while c.get(i).is_some_and(|&ch| is_space(ch)) {
        i += 1;
    }
    let mut forward = false;
    if c.get(i) == Some(&'^') {
        forward = true;
        i += 1;
        if c.get(i) == Some(&'|') {
            i += 1;
        }
    }
    let end = default_end(c, i)?;
    let default: String = c.get(i..end)?.iter().collect();
    let mut j = end;
    while c.get(j).is_some_and(|&ch| is_space(ch)) {
        j += 1;
    }
    let rest: String = c.get(j..)?.iter().take_while(|&&ch| ch != '\n').collect();
    let fwd = forward.then(|| name.clone());
    let default = (!default.is_empty()).then_some(default);
    Some(((name, Some((fwd, default))), rest))
}

/// The end of DEFAULT at `i`: the first candidate end, in the regex
/// engine's preference order, followed by white space or the end.
///
/// The candidates are tried as they are found, so a long default stops
/// at its first (greedy) split instead of listing up to 10,000 of them.
fn default_end(c: &[char], i: usize) -> Option<usize> {
    let ok = |e: usize| e == c.len() || c.get(e).is_some_and(|&ch| is_space(ch));
    for (open, close) in [('{', '}'), ('(', ')')] {
        if c.get(i) == Some(&'$') && c.get(i + 1) == Some(&open) {
            let mut j = i + 2;
            while let Some(&ch) = c.get(j) {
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
fn plus(c: &[char], i: usize, ok: &dyn Fn(usize) -> bool, budget: &mut usize) -> Option<usize> {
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

fn atom_ends(c: &[char], i: usize) -> Vec<usize> {
    let mut v = Vec::new();
    match c.get(i) {
        Some(&q) if q == '\'' || q == '"' => {
            let mut j = i + 1;
            while let Some(&ch) = c.get(j) {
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
                .is_some_and(|&ch| !is_space(ch) && ch != '\'' && ch != '"')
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
        parse_macro_arg(s)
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
