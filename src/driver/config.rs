//! `capstan.toml`: which rules run where, package mappings and xacro
//! arguments for a repository. Found by searching upward from each linted
//! file; the nearest file applies (no merging), as with ruff. Unknown keys
//! and unknown rule codes are errors, never silence.
//!
//! ```toml
//! select = ["U", "X"]          # codes, names or code prefixes ("ALL")
//! ignore = ["U016"]
//! exclude = ["build/**"]       # paths (globs) not linted, relative to this file
//!
//! [packages]                   # package name -> folder, relative to this file
//! my_description = "src/my_description"
//!
//! [xacro]
//! args = { use_sim = "true" }
//!
//! [[overrides]]                # later entries win
//! paths = ["legacy/**"]
//! ignore = ["U024"]
//! ```

use crate::lint::{RuleFilter, check_selector};
use globset::{Glob, GlobSet, GlobSetBuilder};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub const FILE_NAME: &str = "capstan.toml";

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Raw {
    select: Option<Vec<String>>,
    ignore: Option<Vec<String>>,
    exclude: Option<Vec<String>>,
    packages: Option<BTreeMap<String, String>>,
    xacro: Option<RawXacro>,
    overrides: Option<Vec<RawOverride>>,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawXacro {
    args: Option<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawOverride {
    paths: Vec<String>,
    select: Option<Vec<String>>,
    ignore: Option<Vec<String>>,
}

/// A loaded configuration file.
#[derive(Debug, Clone)]
pub struct Config {
    pub path: PathBuf,
    pub dir: PathBuf,
    pub filter: RuleFilter,
    exclude: GlobSet,
    pub packages: Vec<(String, PathBuf)>,
    pub xacro_args: Vec<(String, String)>,
    overrides: Vec<(GlobSet, RuleFilter)>,
}

impl Config {
    /// Reads (through the run's `reader`: its size limit, regular files
    /// only) and checks a capstan.toml.
    pub fn load(path: &Path, reader: &crate::source::Reader) -> Result<Config, String> {
        let text = reader.read_to_string(path).map_err(|e| {
            e.limit_message(path)
                .unwrap_or_else(|| format!("{}: {e}", path.display()))
        })?;
        Config::parse(&text, path)
    }

    pub fn parse(text: &str, path: &Path) -> Result<Config, String> {
        let shown = path.display();
        let raw: Raw = toml::from_str(text).map_err(|e| format!("{shown}: {e}"))?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let sels = |v: &Option<Vec<String>>| -> Result<(), String> {
            for s in v.iter().flatten() {
                check_selector(s).map_err(|e| format!("{shown}: {e}"))?;
            }
            Ok(())
        };
        sels(&raw.select)?;
        sels(&raw.ignore)?;
        let mut overrides = Vec::new();
        for o in raw.overrides.unwrap_or_default() {
            sels(&o.select)?;
            sels(&o.ignore)?;
            overrides.push((
                globs(&o.paths).map_err(|e| format!("{shown}: {e}"))?,
                RuleFilter {
                    select: o.select,
                    ignore: o.ignore.unwrap_or_default(),
                },
            ));
        }
        Ok(Config {
            path: path.to_path_buf(),
            filter: RuleFilter {
                select: raw.select,
                ignore: raw.ignore.unwrap_or_default(),
            },
            exclude: globs(&raw.exclude.unwrap_or_default())
                .map_err(|e| format!("{shown}: {e}"))?,
            packages: raw
                .packages
                .unwrap_or_default()
                .into_iter()
                .map(|(k, v)| (k, dir.join(v)))
                .collect(),
            xacro_args: raw
                .xacro
                .and_then(|x| x.args)
                .unwrap_or_default()
                .into_iter()
                .collect(),
            overrides,
            dir,
        })
    }

    fn relative<'p>(&self, file: &'p Path) -> &'p Path {
        file.strip_prefix(&self.dir).unwrap_or(file)
    }

    /// Whether the file is excluded from linting.
    pub fn excludes(&self, file: &Path) -> bool {
        self.exclude.is_match(self.relative(file))
    }

    /// The rule filter for one file (overrides applied in order).
    pub fn filter_for(&self, file: &Path) -> RuleFilter {
        let rel = self.relative(file);
        let mut f = self.filter.clone();
        for (set, o) in &self.overrides {
            if set.is_match(rel) {
                f = RuleFilter {
                    select: o.select.clone().or(f.select),
                    ignore: f
                        .ignore
                        .into_iter()
                        .chain(o.ignore.iter().cloned())
                        .collect(),
                };
            }
        }
        f
    }
}

fn globs(patterns: &[String]) -> Result<GlobSet, String> {
    let mut b = GlobSetBuilder::new();
    for p in patterns {
        b.add(Glob::new(p).map_err(|e| format!("bad glob `{p}`: {e}"))?);
        // `dir/**` should also match `dir` itself and `name` any depth.
        if !p.contains('/') {
            b.add(Glob::new(&format!("**/{p}")).map_err(|e| format!("bad glob `{p}`: {e}"))?);
        }
    }
    b.build().map_err(|e| e.to_string())
}

/// The nearest capstan.toml at or above `dir`.
pub fn find_config(dir: &Path) -> Option<PathBuf> {
    dir.ancestors()
        .map(|d| d.join(FILE_NAME))
        // Anything by that name is the configuration: one that is not a
        // regular file is refused when it is read, not silently passed over.
        .find(|p| p.symlink_metadata().is_ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::codes;

    fn cfg(text: &str) -> Result<Config, String> {
        Config::parse(text, Path::new("/repo/capstan.toml"))
    }

    #[test]
    fn selects_ignores_and_overrides() {
        let c = cfg("select = [\"U\"]\nignore = [\"U016\", \"duplicate-link\"]\n[[overrides]]\npaths = [\"legacy/**\"]\nignore = [\"U024\"]\n")
            .unwrap_or_else(|e| panic!("{e}"));
        let f = c.filter_for(Path::new("/repo/robot.urdf"));
        assert!(f.enabled(codes::INVALID_INERTIA));
        assert!(!f.enabled(codes::NON_UNIT_AXIS));
        assert!(!f.enabled(codes::DUPLICATE_LINK));
        assert!(!f.enabled(codes::XML_SYNTAX));
        assert!(f.enabled(codes::IO_ERROR));
        let g = c.filter_for(Path::new("/repo/legacy/old.urdf"));
        assert!(!g.enabled(codes::INVALID_INERTIA));
    }

    #[test]
    fn unknown_keys_and_codes_are_errors() {
        assert!(
            cfg("selct = [\"U\"]")
                .unwrap_err()
                .contains("unknown field")
        );
        assert!(
            cfg("ignore = [\"Q999\"]")
                .unwrap_err()
                .contains("unknown rule code")
        );
        assert!(cfg("[[overrides]]\npaths=[\"a\"]\nselect=[\"nonsense\"]").is_err());
        assert!(cfg("[xacro]\nargz = {}").is_err());
    }

    #[test]
    fn excludes_and_packages_are_relative_to_the_file() {
        let c = cfg("exclude = [\"build/**\", \"*.bak.urdf\"]\n[packages]\nfoo = \"src/foo\"\n[xacro]\nargs = { sim = \"true\" }\n")
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(c.excludes(Path::new("/repo/build/x.urdf")));
        assert!(c.excludes(Path::new("/repo/a/b/c.bak.urdf")));
        assert!(!c.excludes(Path::new("/repo/robot.urdf")));
        assert_eq!(
            c.packages,
            vec![("foo".to_string(), PathBuf::from("/repo/src/foo"))]
        );
        assert_eq!(c.xacro_args, vec![("sim".to_string(), "true".to_string())]);
    }
}
