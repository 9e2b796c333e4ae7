//! The crate's layers, the one place their order is declared (ARCHITECTURE.md
//! draws it). A module may import its own layer's items and those of the
//! layers before it, never one after it; inside a module, its submodules may
//! not import each other in a circle, except in the port of the reference
//! xacro, whose evaluator is mutually recursive as Python's is. The test
//! below reads the `crate::…` paths of every file (tests excluded) and fails
//! on an arrow up or a circle.

/// Top-level modules, lowest first.
pub(crate) const LAYERS: &[&str] = &[
    "source",     // files, spans, decoding, package resolution
    "diag",       // diagnostics, the code registry, limits, every renderer and whole-run report
    "xml",        // the lossless tree
    "mesh",       // triangle meshes: the STL, OBJ and COLLADA readers
    "xacro",      // expression evaluator and expander
    "model",      // the IR
    "urdf",       // reader: tree → Robot
    "extension",  // reader: tree → the tendon extension's IR
    "graph",      // the Tsai–Lee mechanism graph
    "coupling",   // the coupling matrices and verdicts
    "kinematics", // FK, axes, DH tables
    "analysis",   // the tendon analysis stage: Analysed
    "lint",       // rules on the IR and the analysis
    "emit",       // writers
    "driver",     // session, configuration, file discovery
    "cli",        // the command line
];

/// Modules whose submodules may import each other in a circle.
pub(crate) const CIRCLES_ALLOWED: &[&str] = &["xacro"];

#[cfg(test)]
mod tests {
    use super::{CIRCLES_ALLOWED, LAYERS};
    use std::collections::{BTreeMap, BTreeSet};
    use std::path::{Path, PathBuf};

    /// Every `.rs` file under `dir`, sorted.
    fn files(dir: &Path) -> Vec<PathBuf> {
        let mut out = Vec::new();
        let mut todo = vec![dir.to_path_buf()];
        while let Some(d) = todo.pop() {
            for e in std::fs::read_dir(&d).unwrap().flatten() {
                let p = e.path();
                if p.is_dir() {
                    todo.push(p);
                } else if p.extension().is_some_and(|x| x == "rs") {
                    out.push(p);
                }
            }
        }
        out.sort();
        out
    }

    /// The text without comments and without its `#[cfg(test)] mod … { … }`
    /// blocks; `None` for a file that is itself a test module.
    fn code(path: &Path, test_files: &BTreeSet<PathBuf>) -> Option<String> {
        if test_files.contains(path) {
            return None;
        }
        let text = std::fs::read_to_string(path).unwrap();
        let mut out = String::new();
        for line in text.lines() {
            let l = match line.find("//") {
                Some(i) if !line[..i].contains('"') => &line[..i],
                _ => line,
            };
            out.push_str(l);
            out.push('\n');
        }
        while let Some(start) = out.find("#[cfg(test)]") {
            let after = start + "#[cfg(test)]".len();
            let Some(open) = test_block_open(&out[after..]) else {
                out.replace_range(start..after, "");
                continue;
            };
            let body = &out[after + open..];
            let mut depth = 0;
            let mut end = body.len();
            for (i, c) in body.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            end = i + 1;
                            break;
                        }
                    }
                    _ => {}
                }
            }
            out.replace_range(start..after + open + end, "");
        }
        Some(out)
    }

    /// Where the `{` of `mod NAME {` is, when `rest` starts with one.
    fn test_block_open(rest: &str) -> Option<usize> {
        let trimmed = rest.trim_start();
        let skipped = rest.len() - trimmed.len();
        let name = trimmed.strip_prefix("mod ")?;
        let n = name.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))?;
        let tail = &name[n..];
        let brace = tail.trim_start();
        brace
            .starts_with('{')
            .then(|| skipped + "mod ".len() + n + (tail.len() - brace.len()))
    }

    /// Files declared as test modules (`#[cfg(test)] mod name;`), and the
    /// folders of such modules.
    fn test_files(all: &[PathBuf]) -> BTreeSet<PathBuf> {
        let mut out = BTreeSet::new();
        for f in all {
            let text = std::fs::read_to_string(f).unwrap();
            let dir = if f.ends_with("mod.rs") || f.ends_with("lib.rs") {
                f.parent().unwrap().to_path_buf()
            } else {
                f.with_extension("")
            };
            let mut lines = text.lines().map(str::trim);
            while let Some(l) = lines.next() {
                if l != "#[cfg(test)]" {
                    continue;
                }
                let Some(name) = lines
                    .next()
                    .and_then(|n| n.strip_prefix("mod "))
                    .and_then(|n| n.strip_suffix(';'))
                else {
                    continue;
                };
                out.insert(dir.join(format!("{name}.rs")));
                let sub = dir.join(name);
                out.extend(all.iter().filter(|g| g.starts_with(&sub)).cloned());
            }
        }
        out
    }

    /// The names `path` reaches after each `crate::` (or `$crate::`):
    /// `crate::a::b` gives `a::b`, `crate::{a, b::c}` gives `a` and `b::c`.
    fn crate_paths(code: &str) -> Vec<String> {
        let mut out = Vec::new();
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            rest = &rest[i + "crate::".len()..];
            if let Some(group) = rest.strip_prefix('{') {
                let end = group.find('}').unwrap_or(group.len());
                for part in group[..end].split(',') {
                    out.push(path_of(part.trim()));
                }
            } else {
                out.push(path_of(rest));
            }
        }
        out.retain(|p| !p.is_empty());
        out
    }

    /// The leading `a::b::c` of `s` (lower-case segments: modules).
    fn path_of(s: &str) -> String {
        let mut segs = Vec::new();
        let mut rest = s;
        loop {
            let n = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            let seg = &rest[..n];
            if seg.is_empty() || !seg.starts_with(|c: char| c.is_ascii_lowercase()) {
                break;
            }
            segs.push(seg.to_string());
            match rest[n..].strip_prefix("::") {
                Some(r) => rest = r,
                None => break,
            }
        }
        segs.join("::")
    }

    /// The module path of a file: `src/emit/mjcf/body.rs` → `emit::mjcf::body`.
    fn module_of(src: &Path, f: &Path) -> Vec<String> {
        let rel = f.strip_prefix(src).unwrap().with_extension("");
        let mut segs: Vec<String> = rel
            .iter()
            .map(|s| s.to_string_lossy().into_owned())
            .collect();
        if segs.last().is_some_and(|s| s == "mod") {
            segs.pop();
        }
        segs
    }

    struct Crate {
        /// Module path of each non-test file and the module paths it names.
        uses: Vec<(Vec<String>, Vec<Vec<String>>)>,
    }

    fn read_crate() -> Crate {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let all = files(&src);
        let tests = test_files(&all);
        let mut uses = Vec::new();
        for f in &all {
            let Some(code) = code(f, &tests) else {
                continue;
            };
            let me = module_of(&src, f);
            let mut named: Vec<Vec<String>> = crate_paths(&code)
                .iter()
                .map(|p| p.split("::").map(String::from).collect())
                .collect();
            // `super::x` from a file directly in its parent's folder.
            let parent: Vec<String> = me[..me.len().saturating_sub(1)].to_vec();
            for part in supers(&code) {
                let mut p = parent.clone();
                p.push(part);
                named.push(p);
            }
            uses.push((me, named));
        }
        Crate { uses }
    }

    /// The first segment after each `super::` that is not part of
    /// `super::super::…`.
    fn supers(code: &str) -> Vec<String> {
        let mut out = Vec::new();
        for (i, _) in code.match_indices("super::") {
            let rest = &code[i + "super::".len()..];
            if code[..i].ends_with("super::") || rest.starts_with("super::") {
                continue;
            }
            let parts: Vec<&str> = match rest.strip_prefix('{') {
                Some(group) => group[..group.find('}').unwrap_or(group.len())]
                    .split(',')
                    .collect(),
                None => vec![rest],
            };
            for part in parts {
                let p = path_of(part.trim());
                out.extend(
                    p.split("::")
                        .next()
                        .filter(|s| !s.is_empty())
                        .map(String::from),
                );
            }
        }
        out
    }

    fn layer(m: &str) -> usize {
        LAYERS
            .iter()
            .position(|l| *l == m)
            .unwrap_or_else(|| panic!("module `{m}` is in no layer of src/layers.rs"))
    }

    #[test]
    fn no_module_imports_a_higher_layer() {
        let krate = read_crate();
        let mut up = Vec::new();
        for (me, named) in &krate.uses {
            let Some(top) = me
                .first()
                .filter(|t| *t != "lib" && *t != "main" && *t != "layers")
            else {
                continue;
            };
            for n in named {
                let Some(to) = n.first() else { continue };
                if !LAYERS.contains(&to.as_str()) {
                    continue;
                }
                if layer(to) > layer(top) {
                    up.push(format!("{} → crate::{}", me.join("::"), n.join("::")));
                }
            }
        }
        up.sort();
        up.dedup();
        assert!(
            up.is_empty(),
            "imports from a higher layer:\n{}",
            up.join("\n")
        );
    }

    #[test]
    fn every_top_level_module_has_a_layer() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
        let mods: Vec<&str> = lib
            .lines()
            .filter_map(|l| {
                l.strip_prefix("pub mod ")
                    .or_else(|| l.strip_prefix("mod "))
            })
            .filter_map(|l| l.strip_suffix(';'))
            .filter(|m| *m != "layers")
            .collect();
        let mut sorted: Vec<&str> = LAYERS.to_vec();
        sorted.sort();
        let mut found = mods.clone();
        found.sort();
        assert_eq!(found, sorted, "src/lib.rs modules and LAYERS differ");
    }

    /// Within each module folder, its direct submodules and the arrows
    /// between them (a submodule's files name a sibling).
    fn sibling_graphs(krate: &Crate) -> BTreeMap<Vec<String>, BTreeMap<String, BTreeSet<String>>> {
        let mut graphs: BTreeMap<Vec<String>, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
        let mods: BTreeSet<Vec<String>> = krate.uses.iter().map(|(m, _)| m.clone()).collect();
        for (me, named) in &krate.uses {
            for depth in 1..me.len() {
                let (parent, child) = (&me[..depth], &me[depth]);
                for n in named {
                    if n.len() <= depth || n[..depth] != *parent || n[depth] == *child {
                        continue;
                    }
                    let sib = &n[depth];
                    let mut full = parent.to_vec();
                    full.push(sib.clone());
                    if mods.iter().any(|m| m.starts_with(&full)) {
                        graphs
                            .entry(parent.to_vec())
                            .or_default()
                            .entry(child.clone())
                            .or_default()
                            .insert(sib.clone());
                    }
                }
            }
        }
        graphs
    }

    /// A circle of `g`, if it has one.
    fn circle(g: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
        fn visit(
            g: &BTreeMap<String, BTreeSet<String>>,
            v: &str,
            path: &mut Vec<String>,
            done: &mut BTreeSet<String>,
        ) -> Option<Vec<String>> {
            if let Some(i) = path.iter().position(|p| p == v) {
                let mut c = path[i..].to_vec();
                c.push(v.to_string());
                return Some(c);
            }
            if done.contains(v) {
                return None;
            }
            path.push(v.to_string());
            for w in g.get(v).into_iter().flatten() {
                if let Some(c) = visit(g, w, path, done) {
                    return Some(c);
                }
            }
            path.pop();
            done.insert(v.to_string());
            None
        }
        let mut done = BTreeSet::new();
        g.keys()
            .find_map(|v| visit(g, v, &mut Vec::new(), &mut done))
    }

    #[test]
    fn no_circle_between_submodules() {
        let krate = read_crate();
        let mut found = Vec::new();
        for (parent, g) in sibling_graphs(&krate) {
            if parent
                .first()
                .is_some_and(|t| CIRCLES_ALLOWED.contains(&t.as_str()))
            {
                continue;
            }
            if let Some(c) = circle(&g) {
                found.push(format!("{}: {}", parent.join("::"), c.join(" → ")));
            }
        }
        assert!(found.is_empty(), "circles:\n{}", found.join("\n"));
    }

    #[test]
    fn the_reader_finds_arrows_and_circles() {
        let paths = crate_paths(
            "use crate::{diag::codes, model};\nlet x = crate::emit::mjcf::Options::default();",
        );
        assert_eq!(paths, ["diag::codes", "model", "emit::mjcf"]);
        let cut = "fn f() { crate::lint::x(); }\n#[cfg(test)]\nmod tests {\n    use crate::cli; fn g() {}\n}\n";
        assert_eq!(
            test_block_open(&cut[cut.find(']').unwrap() + 1..]),
            Some(11)
        );
        assert_eq!(
            supers("use super::{a, b::C};\nsuper::super::x; super::c::d"),
            ["a", "b", "c"]
        );
        let mut g = BTreeMap::new();
        g.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
        g.insert("b".to_string(), BTreeSet::from(["a".to_string()]));
        assert!(circle(&g).is_some());
        g.insert("b".to_string(), BTreeSet::new());
        assert!(circle(&g).is_none());
    }
}
