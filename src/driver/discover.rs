//! Finding the robot files of a repository: a walk that honours
//! `.gitignore` (and `.ignore`, hidden files skipped), and the split of
//! xacro files into top-level robots and the files they include.

use crate::source::{PackageResolver, Reader, SourceMap};
use crate::xml::{self, ParseOptions};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Kind {
    Urdf,
    Xacro,
}

/// The kind of a robot file by its name, if it is one.
pub fn kind_of(path: &Path) -> Option<Kind> {
    let name = path.file_name()?.to_str()?;
    if name.ends_with(".xacro") {
        Some(Kind::Xacro)
    } else if name.ends_with(".urdf") {
        Some(Kind::Urdf)
    } else {
        None
    }
}

/// A path the walk could not use: reported (a warning), never dropped
/// silently.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Skipped {
    pub path: PathBuf,
    /// Why, e.g. "its name is not UTF-8", "cannot read the folder: …".
    pub why: String,
}

/// What [`walk`] found.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Walk {
    /// URDF and xacro files, sorted.
    pub files: Vec<(PathBuf, Kind)>,
    /// Folders it could not read, paths too long to open, robot files
    /// whose names are not UTF-8 (so they cannot be shown or configured).
    pub skipped: Vec<Skipped>,
}

/// Every URDF and xacro file under `root` (a file is returned as is),
/// sorted, skipping what `.gitignore` and `excluded` leave out, and the
/// paths it had to skip.
pub fn walk(root: &Path, excluded: &dyn Fn(&Path) -> bool) -> Walk {
    let mut out = Walk::default();
    let walker = ignore::WalkBuilder::new(root)
        .require_git(false)
        .hidden(true)
        .sort_by_file_name(|a, b| a.cmp(b))
        .build();
    for entry in walker {
        let entry = match entry {
            Ok(e) => e,
            Err(e) => {
                out.skipped.extend(skipped_by(&e, root));
                continue;
            }
        };
        let p = entry.path();
        if !entry.file_type().is_some_and(|t| t.is_file()) {
            continue;
        }
        let clean = p.strip_prefix("./").unwrap_or(p).to_path_buf();
        let Some(kind) = kind_of(p) else {
            let lossy = p.file_name().map(|n| n.to_string_lossy());
            if lossy.is_some_and(|n| kind_of(Path::new(n.as_ref())).is_some()) {
                out.skipped.push(Skipped {
                    path: clean,
                    why: "its name is not UTF-8".into(),
                });
            }
            continue;
        };
        if !excluded(&clean) {
            out.files.push((clean, kind));
        }
    }
    out.files.sort();
    out
}

/// The skipped path of a walk error that has one and an I/O cause (a
/// folder that cannot be read, a path too long); other errors (an ignore
/// file's bad glob) are not about a path the walk would lint.
fn skipped_by(e: &ignore::Error, root: &Path) -> Option<Skipped> {
    let mut path = None;
    let mut cur = e;
    loop {
        match cur {
            ignore::Error::WithPath { path: p, err } => {
                path = path.or(Some(p.clone()));
                cur = err;
            }
            ignore::Error::WithDepth { err, .. } | ignore::Error::WithLineNumber { err, .. } => {
                cur = err;
            }
            _ => break,
        }
    }
    let io = e.io_error()?;
    // The OS's error number, which the walker may keep inside its own error
    // (with the path repeated in its words).
    let raw = os_error(io);
    let words = raw.map_or_else(
        || io.to_string(),
        |c| std::io::Error::from_raw_os_error(c).to_string(),
    );
    let path = path.unwrap_or_else(|| root.to_path_buf());
    let long = raw == Some(libc::ENAMETOOLONG) || path.as_os_str().len() >= libc::PATH_MAX as usize;
    let io = words;
    let what = if long {
        "the path is too long to open".to_string()
    } else if path.is_dir() {
        format!("cannot read the folder: {io}")
    } else {
        format!("cannot read it: {io}")
    };
    let path = path
        .strip_prefix("./")
        .map_or(path.clone(), Path::to_path_buf);
    Some(Skipped { path, why: what })
}

/// The OS error number of `io` or of an I/O error among its causes.
fn os_error(io: &std::io::Error) -> Option<i32> {
    if let Some(c) = io.raw_os_error() {
        return Some(c);
    }
    let mut cause: Option<&(dyn std::error::Error + 'static)> = io.get_ref().map(|e| e as _);
    while let Some(c) = cause {
        if let Some(c) = c
            .downcast_ref::<std::io::Error>()
            .and_then(std::io::Error::raw_os_error)
        {
            return Some(c);
        }
        cause = c.source();
    }
    None
}

/// What the include scan found about a set of xacro files.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct XacroSplit {
    /// Files to expand and lint as robots.
    pub top_level: Vec<PathBuf>,
    /// Files included by another file of the set (linted through it).
    pub included: Vec<PathBuf>,
    /// Files that are neither: macro libraries nobody in the set includes.
    pub libraries: Vec<PathBuf>,
}

/// Splits xacro files into top-level robots (a `<robot>` root that is not
/// included by another file of the set and instantiates something: has a
/// child that is not a macro, property, arg or include definition), the
/// files they include, and unused macro libraries.
pub fn split_xacro(files: &[PathBuf], resolver: &PackageResolver, reader: &Reader) -> XacroSplit {
    let mut includes: BTreeSet<PathBuf> = BTreeSet::new();
    let mut instantiates = Vec::new();
    for f in files {
        let (inc, inst) = scan(f, resolver, reader);
        includes.extend(inc);
        instantiates.push(inst);
    }
    let mut split = XacroSplit::default();
    for (f, inst) in files.iter().zip(instantiates) {
        let canon = canonical(f);
        if includes.contains(&canon) {
            split.included.push(f.clone());
        } else if inst {
            split.top_level.push(f.clone());
        } else {
            split.libraries.push(f.clone());
        }
    }
    split
}

fn canonical(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
}

/// The files `f` includes (resolved where possible) and whether its root
/// is a `<robot>` that instantiates something.
fn scan(f: &Path, resolver: &PackageResolver, reader: &Reader) -> (Vec<PathBuf>, bool) {
    // A file that cannot be read here is reported when it is linted.
    let Ok(text) = reader.read_to_string(f) else {
        return (Vec::new(), false);
    };
    let text = crate::source::Text::from(text);
    let mut sm = SourceMap::new();
    let id = sm.add(f.display().to_string(), None, text.clone());
    let (Some(doc), _) = xml::parse(&text, id, &ParseOptions::default()) else {
        return (Vec::new(), false);
    };
    let dir = f.parent().unwrap_or(Path::new("."));
    let mut out = Vec::new();
    let Some(root) = doc.root else {
        return (out, false);
    };
    for id in doc.descendants(root) {
        let Some(e) = doc.element(id) else { continue };
        if e.name() == "xacro:include" {
            if let Some(p) = e
                .attr_value("filename")
                .and_then(|v| resolve_include(v, dir, resolver))
            {
                out.push(canonical(&p));
            }
        }
    }
    let is_robot = doc.element(root).is_some_and(|e| e.local_name() == "robot");
    let definitions = [
        "xacro:macro",
        "xacro:property",
        "xacro:arg",
        "xacro:include",
    ];
    let inst = is_robot
        && doc
            .child_elements(root)
            .any(|(_, e)| !definitions.contains(&e.name()));
    (out, inst)
}

/// Resolves an include filename written with `$(find pkg)` or a relative
/// path; `None` when it depends on arguments or properties.
fn resolve_include(v: &str, dir: &Path, resolver: &PackageResolver) -> Option<PathBuf> {
    let v = v.trim();
    if let Some(rest) = v.strip_prefix("$(find ") {
        let (pkg, tail) = rest.split_once(')')?;
        let base = resolver.find_package(pkg.trim(), Some(dir)).ok()?;
        let tail = tail.trim_start_matches('/');
        return (!tail.contains("$(") && !tail.contains("${")).then(|| base.join(tail));
    }
    if v.contains("$(") || v.contains("${") {
        return None;
    }
    let p = Path::new(v);
    Some(if p.is_absolute() {
        p.to_path_buf()
    } else {
        dir.join(p)
    })
}
