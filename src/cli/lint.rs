//! `capstan lint [PATH…]`: find the robot files (a folder is walked
//! honouring `.gitignore`; no path means the current folder), lint them in
//! parallel, and print the findings in a stable order in one of the
//! formats CI systems read.

use super::output::{Failure, print};
use super::{ColorChoice, EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS, InputArgs};
use crate::diag::render::{self, FileReport, Format};
use crate::driver::config::{Config, find_config};
use crate::driver::discover::{self, Kind};
use crate::driver::session::{Limits, Session};
use crate::lint::{RuleFilter, check_selector};
use crate::source::{PackageResolver, Reader};
use crate::xacro::expand::ExpandOptions;
use clap::{Args, ValueEnum};
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LintFormat {
    #[default]
    Human,
    Json,
    Sarif,
    Github,
    Junit,
}

#[derive(Args, Debug)]
pub struct LintArgs {
    /// Files or folders to check (default: the current folder).
    pub paths: Vec<PathBuf>,
    #[arg(long, value_enum, default_value_t)]
    pub format: LintFormat,
    #[arg(long, value_enum, default_value_t)]
    pub color: ColorChoice,
    /// Only these rules (codes, names or prefixes, comma separated); replaces the config's `select`.
    #[arg(long, value_delimiter = ',')]
    pub select: Vec<String>,
    /// Also skip these rules (added to the config's `ignore`).
    #[arg(long, value_delimiter = ',')]
    pub ignore: Vec<String>,
    /// Exit 0 even when errors are found (I/O and usage errors still exit 2).
    #[arg(long)]
    pub exit_zero: bool,
    /// Worker threads (default: the number of cores). A run of one large file (1 MB or
    /// more) reads its two halves on two of them. Output does not depend on it.
    #[arg(long, short = 'j', value_name = "N")]
    pub threads: Option<usize>,
    #[command(flatten)]
    pub input: InputArgs,
}

/// One file to lint, with the settings that apply to it.
struct Job {
    path: PathBuf,
    filter: RuleFilter,
    resolver: Arc<PackageResolver>,
    /// xacro arguments: the config's, then `--arg` (later ones win).
    expand: ExpandOptions,
}

pub fn run(a: &LintArgs) -> Result<i32, Failure> {
    let cli_filter = cli_filter(a)?;
    let mut configs = Configs::new(a)?;
    let (jobs, skipped) = plan(a, &mut configs, &cli_filter)?;
    let format = match a.format {
        LintFormat::Human => Format::Human {
            color: a.color.enabled(),
        },
        LintFormat::Json => Format::Json,
        LintFormat::Sarif => Format::Sarif,
        LintFormat::Github => Format::Github,
        LintFormat::Junit => Format::Junit,
    };
    let limits = a.input.limits().map_err(Failure::Usage)?;
    let mut reports = lint_all(jobs, limits, &configs.reader, format, a.threads);
    reports.extend(skipped.iter().map(|sk| skipped_report(format, sk)));
    let summary = render::summarize(&reports);
    super::output::limit_output(a.input.max_output_size, &configs.reader);
    let rules = |code: &str| {
        crate::lint::find_rule(code).map(|r| render::RuleDoc {
            name: r.name,
            summary: r.summary(),
            doc: r.doc,
            severity: r.severity(),
        })
    };
    let status = if reports.iter().any(|r| r.io_error) {
        EXIT_ERROR
    } else if summary.errors > 0 && !a.exit_zero {
        EXIT_FINDINGS
    } else {
        EXIT_CLEAN
    };
    // A reader that stops early (`| head`) does not change the verdict.
    match print(&render::report(format, &reports, &rules)) {
        Ok(()) | Err(Failure::BrokenPipe) => Ok(status),
        Err(e) => Err(e),
    }
}

fn cli_filter(a: &LintArgs) -> Result<RuleFilter, Failure> {
    for s in a.select.iter().chain(&a.ignore) {
        check_selector(s).map_err(Failure::Usage)?;
    }
    Ok(RuleFilter {
        select: (!a.select.is_empty()).then(|| a.select.clone()),
        ignore: a.ignore.clone(),
    })
}

/// A loaded configuration, and the resolver and xacro options of the
/// command line merged with it ([`InputArgs::with_config`]).
type Loaded = Arc<(Config, Arc<PackageResolver>, ExpandOptions)>;

/// Configuration files and the resolvers built from them, loaded once.
struct Configs<'a> {
    args: &'a LintArgs,
    /// Directory → nearest config (None: no config).
    by_dir: BTreeMap<PathBuf, Option<Loaded>>,
    /// Config path → loaded config and its resolver.
    loaded: BTreeMap<PathBuf, Loaded>,
    plain: Arc<PackageResolver>,
    /// Reads every file of the run: configurations, robots, includes.
    reader: Reader,
}

impl<'a> Configs<'a> {
    fn new(args: &'a LintArgs) -> Result<Configs<'a>, Failure> {
        let plain = Arc::new(args.input.resolver().map_err(Failure::Usage)?);
        let mut c = Configs {
            args,
            by_dir: BTreeMap::new(),
            loaded: BTreeMap::new(),
            plain,
            reader: args.input.reader(),
        };
        if let Some(p) = &args.input.config {
            c.load(p)?;
        }
        Ok(c)
    }

    fn load(&mut self, path: &Path) -> Result<Loaded, Failure> {
        let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        if let Some(c) = self.loaded.get(&key) {
            return Ok(c.clone());
        }
        let cfg = Config::load(path, &self.reader).map_err(Failure::Usage)?;
        let input = self.args.input.with_config(&cfg);
        let resolver = Arc::new(input.resolver().map_err(Failure::Usage)?);
        let expand = input.expand_options().map_err(Failure::Usage)?;
        let entry = Arc::new((cfg, resolver, expand));
        self.loaded.insert(key, entry.clone());
        Ok(entry)
    }

    /// The config that applies to a file.
    fn for_file(&mut self, file: &Path) -> Result<Option<Loaded>, Failure> {
        if self.args.input.no_config {
            return Ok(None);
        }
        if let Some(p) = self.args.input.config.clone() {
            return self.load(&p).map(Some);
        }
        let abs = std::path::absolute(file).unwrap_or_else(|_| file.to_path_buf());
        let dir = abs.parent().map(Path::to_path_buf).unwrap_or_default();
        if let Some(c) = self.by_dir.get(&dir) {
            return Ok(c.clone());
        }
        let found = match find_config(&dir) {
            Some(p) => Some(self.load(&p)?),
            None => None,
        };
        self.by_dir.insert(dir, found.clone());
        Ok(found)
    }
}

/// The files to lint: explicit files as given, folders walked; xacro
/// files reduced to the top-level robots (the rest is linted through them).
fn plan(
    a: &LintArgs,
    configs: &mut Configs<'_>,
    cli: &RuleFilter,
) -> Result<(Vec<Job>, Vec<discover::Skipped>), Failure> {
    let roots = if a.paths.is_empty() {
        vec![PathBuf::from(".")]
    } else {
        a.paths.clone()
    };
    let mut files: Vec<(PathBuf, Kind, bool)> = Vec::new();
    let mut skipped = Vec::new();
    for root in &roots {
        if root.is_dir() {
            let mut found = Vec::new();
            let walk = discover::walk(root, &|_| false);
            skipped.extend(walk.skipped);
            for (p, k) in walk.files {
                let excluded = configs
                    .for_file(&p)?
                    .is_some_and(|c| c.0.excludes(&abs(&p)));
                if !excluded {
                    found.push((p, k, false));
                }
            }
            files.extend(found);
        } else {
            let kind = discover::kind_of(root).unwrap_or(Kind::Urdf);
            files.push((root.clone(), kind, true));
        }
    }
    let walked_xacro: Vec<PathBuf> = files
        .iter()
        .filter(|(_, k, explicit)| *k == Kind::Xacro && !explicit)
        .map(|(p, _, _)| p.clone())
        .collect();
    let split = discover::split_xacro(&walked_xacro, &configs.plain, &configs.reader);
    let base = a.input.expand_options().map_err(Failure::Usage)?;
    let mut jobs = Vec::new();
    for (p, k, explicit) in files {
        if k == Kind::Xacro && !explicit && !split.top_level.contains(&p) {
            continue;
        }
        let cfg = configs.for_file(&p)?;
        let (filter, resolver, expand) = match &cfg {
            Some(c) => (c.0.filter_for(&abs(&p)).then(cli), c.1.clone(), c.2.clone()),
            None => (
                RuleFilter::default().then(cli),
                configs.plain.clone(),
                base.clone(),
            ),
        };
        jobs.push(Job {
            path: p,
            filter,
            resolver,
            expand,
        });
    }
    jobs.sort_by(|x, y| x.path.cmp(&y.path));
    jobs.dedup_by(|x, y| x.path == y.path);
    Ok((jobs, skipped))
}

/// A path the folder walk skipped, as a file report with one warning.
fn skipped_report(format: Format, sk: &discover::Skipped) -> FileReport {
    let shown = sk.path.display().to_string();
    let d = crate::diag::Diagnostic::new(
        crate::diag::codes::PATH_SKIPPED,
        format!("not linted: {}", sk.why),
    )
    .in_file(shown.clone());
    let mut r = render::file(
        format,
        &shown,
        &[d],
        &crate::source::SourceMap::new(),
        false,
    );
    r.skipped = true;
    r
}

fn abs(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// Lints every job on worker threads; results come back in job order.
fn lint_all(
    jobs: Vec<Job>,
    limits: Limits,
    reader: &Reader,
    format: Format,
    threads: Option<usize>,
) -> Vec<FileReport> {
    let n = jobs.len();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<FileReport>>> = Mutex::new(vec![None; n]);
    let progress = std::io::stderr().is_terminal() && n > 20;
    let cores = std::thread::available_parallelism().map_or(1, |p| p.get());
    let workers = threads.unwrap_or(cores).clamp(1, n.max(1));
    // A run of one file leaves the other cores idle: a large file may then
    // be read in two halves at once, unless `--threads 1`.
    let one = Alone {
        last: n == 1,
        parallel: n == 1 && threads.unwrap_or(cores) >= 2,
    };
    let show = |d: usize, job: &Job| {
        if progress {
            let shown = job.path.display().to_string();
            eprint!("\r\x1b[2K[{d}/{n}] {}", crate::diag::text::escape(&shown));
        }
    };
    if workers == 1 {
        // One worker runs on this thread: glibc grows a second thread's
        // heap a page at a time with an mprotect each (12% of linting the
        // 20,000-link chain), the main heap in steps of its top pad.
        let reports = jobs
            .iter()
            .enumerate()
            .map(|(i, job)| {
                let r = lint_one(job, limits, reader, format, one);
                show(i + 1, job);
                r
            })
            .collect();
        if progress {
            eprint!("\r\x1b[2K");
        }
        return reports;
    }
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(i) else { break };
                    let r = lint_one(job, limits, reader, format, one);
                    if let Ok(mut res) = results.lock() {
                        if let Some(slot) = res.get_mut(i) {
                            *slot = Some(r);
                        }
                    }
                    show(done.fetch_add(1, Ordering::Relaxed) + 1, job);
                }
            });
        }
    });
    if progress {
        eprint!("\r\x1b[2K");
    }
    results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect()
}

/// Whether a file is linted alone: the last of the run, and with cores to
/// spare.
#[derive(Clone, Copy)]
struct Alone {
    last: bool,
    parallel: bool,
}

fn lint_one(job: &Job, limits: Limits, reader: &Reader, format: Format, one: Alone) -> FileReport {
    let mut s =
        Session::with_reader(job.resolver.clone(), limits, reader.clone()).lint_only(one.parallel);
    s.set_expand(job.expand.clone());
    let loaded = s.load_file(&job.path);
    let shown = job.path.display().to_string();
    let diags: Vec<_> = s
        .lint(&loaded)
        .into_iter()
        .filter(|d| job.filter.enabled(d.code))
        .collect();
    let report = render::file(format, &shown, &diags, &s.sources, loaded.io_error);
    if one.last {
        // A one-file run exits once the report is printed: freeing a large
        // file's tree and model is millions of small frees (a quarter of
        // `capstan lint` on a 13 MB URDF, BENCHMARKS.md), so leave that to
        // the OS. With several files every file is freed as usual.
        std::mem::forget(loaded);
        std::mem::forget(s);
    }
    report
}
