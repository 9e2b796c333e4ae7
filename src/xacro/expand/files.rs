//! Where the expander gets files from: the text of `<xacro:include>`d
//! files (and the files a glob pattern names), `xacro.load_yaml()` and
//! `$(find pkg)`. [`DiskFiles`], the default, reads the file system
//! through a [`Reader`] (the size limit, regular files only, the record of
//! what was read);
//! [`MemoryFiles`] serves a fixed set of texts, so tests and fuzzers expand
//! documents with includes without touching the disk.

use super::include::fnmatch;
use crate::source::{PackageResolver, ReadError, Reader};
use std::collections::BTreeMap;
use std::fmt;
use std::io;
use std::path::{Component, Path, PathBuf};

/// The file access of one expansion ([`super::ExpandOptions::files`]).
pub trait Files: Send + Sync + fmt::Debug {
    /// The text of the file at `path` (as the expander resolved it: relative
    /// to the including file). An error of kind [`io::ErrorKind::NotFound`]
    /// means there is no such file (`optional="true"` includes skip it).
    fn read_to_string(&self, path: &Path) -> io::Result<String>;

    /// The files matching `pattern` (`*`, `?` and `[…]` in any component,
    /// hidden files only for a pattern starting with a dot), in any order.
    fn glob(&self, pattern: &Path) -> Vec<PathBuf>;

    /// [`Files::glob`], or `Err(max_entries)` when matching would visit
    /// more than `max_entries` directory entries (or match more files).
    fn glob_bounded(&self, pattern: &Path, max_entries: usize) -> Result<Vec<PathBuf>, usize> {
        let found = self.glob(pattern);
        if found.len() > max_entries {
            return Err(max_entries);
        }
        Ok(found)
    }

    /// The folder of package `name` for `$(find name)`; `from` is the folder
    /// of the file being expanded.
    fn find_package(
        &self,
        resolver: &PackageResolver,
        name: &str,
        from: Option<&Path>,
    ) -> Option<PathBuf>;
}

/// The file system, read through a [`Reader`], and the resolver for
/// packages. A file over the reader's size limit, or one that is not a
/// regular file, is an error carrying the [`ReadError`]
/// ([`ReadError::from_io`]).
#[derive(Debug, Default, Clone)]
pub struct DiskFiles {
    reader: Reader,
}

impl DiskFiles {
    /// Files read through `reader` (shared with the rest of the run).
    pub fn new(reader: Reader) -> DiskFiles {
        DiskFiles { reader }
    }
}

impl Files for DiskFiles {
    fn read_to_string(&self, path: &Path) -> io::Result<String> {
        self.reader.read_to_string(path).map_err(ReadError::into_io)
    }

    fn glob(&self, pattern: &Path) -> Vec<PathBuf> {
        super::include::glob(pattern, usize::MAX).unwrap_or_default()
    }

    fn glob_bounded(&self, pattern: &Path, max_entries: usize) -> Result<Vec<PathBuf>, usize> {
        super::include::glob(pattern, max_entries)
    }

    fn find_package(
        &self,
        resolver: &PackageResolver,
        name: &str,
        from: Option<&Path>,
    ) -> Option<PathBuf> {
        resolver.find_package(name, from).ok()
    }
}

/// A fixed set of files held in memory, and packages named explicitly.
/// Paths are compared after lexical normalisation (`.` dropped, `a/..`
/// removed), so `dir/../x.xacro` finds `x.xacro`. Nothing else exists.
#[derive(Debug, Default, Clone)]
pub struct MemoryFiles {
    files: BTreeMap<PathBuf, String>,
    packages: Vec<(String, PathBuf)>,
}

impl MemoryFiles {
    pub fn new() -> MemoryFiles {
        MemoryFiles::default()
    }

    /// Adds (or replaces) the file at `path`.
    pub fn insert(&mut self, path: impl AsRef<Path>, text: impl Into<String>) {
        self.files.insert(normalise(path.as_ref()), text.into());
    }

    /// Makes `$(find name)` give `dir`.
    pub fn add_package(&mut self, name: impl Into<String>, dir: impl Into<PathBuf>) {
        self.packages.push((name.into(), dir.into()));
    }
}

impl Files for MemoryFiles {
    fn read_to_string(&self, path: &Path) -> io::Result<String> {
        self.files
            .get(&normalise(path))
            .cloned()
            .ok_or_else(|| io::Error::from(io::ErrorKind::NotFound))
    }

    fn glob(&self, pattern: &Path) -> Vec<PathBuf> {
        let pat: Vec<Vec<char>> = components(&normalise(pattern));
        self.files
            .keys()
            .filter(|f| {
                let name = components(f);
                name.len() == pat.len()
                    && name.iter().zip(&pat).all(|(n, p)| {
                        (n.first() != Some(&'.') || p.first() == Some(&'.')) && fnmatch(n, p)
                    })
            })
            .cloned()
            .collect()
    }

    fn find_package(&self, _: &PackageResolver, name: &str, _: Option<&Path>) -> Option<PathBuf> {
        self.packages
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, d)| d.clone())
    }
}

fn components(p: &Path) -> Vec<Vec<char>> {
    p.components()
        .map(|c| c.as_os_str().to_string_lossy().chars().collect())
        .collect()
}

/// `path` without `.` components and with `name/..` pairs removed.
fn normalise(path: &Path) -> PathBuf {
    let mut out: Vec<Component<'_>> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.last() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                Some(Component::RootDir | Component::Prefix(_)) => {}
                _ => out.push(c),
            },
            _ => out.push(c),
        }
    }
    out.iter().collect()
}

/// Expands `text`, the file at `path`, reading every other file from
/// `files` and nothing from the disk (for the expander's tests).
#[cfg(test)]
pub(super) fn expand_with(
    files: std::sync::Arc<dyn Files>,
    path: &str,
    text: &str,
) -> super::Expansion {
    let opts = super::ExpandOptions {
        files,
        ..Default::default()
    };
    let mut sources = crate::source::SourceMap::new();
    let resolver = PackageResolver::new();
    super::expand_text(Path::new(path), text.into(), &mut sources, &resolver, &opts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    #[test]
    fn memory_files_serve_includes_globs_yaml_and_find() {
        let mut fs = MemoryFiles::new();
        fs.insert(
            "inc/a.xacro",
            "<r xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:include filename=\"../b.xacro\"/><link name=\"a\"/></r>",
        );
        fs.insert("b.xacro", "<r><link name=\"b\"/></r>");
        fs.insert("./g/x1.xacro", "<r><link name=\"g1\"/></r>");
        fs.insert("g/x2.xacro", "<r><link name=\"g2\"/></r>");
        fs.insert("g/.hidden.xacro", "<r><link name=\"hidden\"/></r>");
        fs.insert("pkg/p.yaml", "k: 7\n");
        fs.add_package("pkg", "pkg");
        let main = "<robot name=\"m\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n\
            <xacro:include filename=\"inc/a.xacro\"/>\n\
            <xacro:include filename=\"g/*.xacro\"/>\n\
            <xacro:include filename=\"missing.xacro\" optional=\"true\"/>\n\
            <link name=\"y${xacro.load_yaml('$(find pkg)/p.yaml')['k']}\"/>\n\
            </robot>";
        let x = expand_with(Arc::new(fs), "main.xacro", main);
        assert!(!x.diags.iter().any(|d| d.is_error()), "{:?}", x.diags);
        let text = x.text.unwrap_or_default();
        for name in ["\"b\"", "\"a\"", "\"g1\"", "\"g2\"", "\"y7\""] {
            assert!(text.contains(name), "{name} missing from {text}");
        }
        assert!(!text.contains("hidden"), "{text}");
        assert!(x.deps.iter().any(|d| d.ends_with("p.yaml")), "{:?}", x.deps);

        // Nothing else exists: a missing include is an error, not a disk read.
        let x = expand_with(Arc::new(MemoryFiles::new()), "main.xacro", main);
        let e = x.diags.iter().find(|d| d.is_error());
        assert!(
            e.is_some_and(|d| d.message.contains("No such file")),
            "{:?}",
            x.diags
        );
    }

    #[test]
    fn normalise_is_lexical() {
        assert_eq!(normalise(Path::new("./a/../b/./c")), PathBuf::from("b/c"));
        assert_eq!(normalise(Path::new("../x")), PathBuf::from("../x"));
        assert_eq!(normalise(Path::new("/../x")), PathBuf::from("/x"));
    }
}
