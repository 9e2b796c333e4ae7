//! The command line: one file per subcommand. `main.rs` only calls [`run`]
//! and exits with the status it returns.

mod analyze;
mod convert;
mod expand;
mod graph;
mod lint;
mod output;
mod rule;

use crate::driver::config::{Config, find_config};
use crate::driver::session::Limits;
use crate::driver::session::Session;
use crate::extension::TendonLimits;
use crate::source::PackageResolver;
use crate::xacro::eval::Limits as EvalLimits;
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};

/// Exit statuses (ripgrep and ruff conventions).
pub const EXIT_CLEAN: i32 = 0;
pub const EXIT_FINDINGS: i32 = 1;
pub const EXIT_ERROR: i32 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "capstan",
    version,
    about = "Robot descriptions with tendon-driven and coupled mechanisms"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands. [`clap::Subcommand`] is written out (not derived) so
/// that each subcommand's arguments are defined only when it is the one
/// run ([`clap::Command::defer`]): defining all six was most of clap's
/// start-up, paid by every command (a third of `capstan --version`'s
/// instructions outside the dynamic loader).
#[derive(Debug)]
pub enum Command {
    /// `capstan lint` (its summary, as for every variant, in [`SUBCOMMANDS`]).
    Lint(lint::LintArgs),
    /// `capstan expand`.
    Expand(expand::ExpandArgs),
    /// `capstan rule`.
    Rule(rule::RuleArgs),
    /// `capstan analyze`.
    Analyze(analyze::AnalyzeArgs),
    /// `capstan graph`.
    Graph(graph::GraphArgs),
    /// `capstan convert`.
    Convert(convert::ConvertArgs),
}

/// A subcommand's name, its summary (the list of commands and its help
/// show it) and its argument definitions ([`define`]).
type SubcommandDef = (
    &'static str,
    &'static str,
    fn(clap::Command) -> clap::Command,
);

/// The subcommands in help order; for [`clap::Subcommand::augment_subcommands`].
const SUBCOMMANDS: [SubcommandDef; 6] = [
    (
        "lint",
        "Check URDF files: structure, physics, meshes, transmissions",
        define::<lint::LintArgs, 0>,
    ),
    (
        "expand",
        "Expand a xacro file into URDF, like the reference `xacro` command",
        define::<expand::ExpandArgs, 1>,
    ),
    (
        "rule",
        "Print the documentation of a rule (or list all rules)",
        define::<rule::RuleArgs, 2>,
    ),
    (
        "analyze",
        "Analyse tendon routing: coupling matrices, graph, controllability",
        define::<analyze::AnalyzeArgs, 3>,
    ),
    (
        "graph",
        "Write the mechanism graph and kinematic tree of a robot with tendons (DOT or SVG)",
        define::<graph::GraphArgs, 4>,
    ),
    (
        "convert",
        "Convert a robot to another format: MJCF, URDF with the tendons compiled, controller YAML, the analysis JSON",
        define::<convert::ConvertArgs, 5>,
    ),
];

/// Subcommand `I`'s arguments, then its summary, in the derive's order (a
/// flattened [`InputArgs`] sets the summary to its own doc comment, which
/// the subcommand's then replaces).
fn define<A: Args, const I: usize>(cmd: clap::Command) -> clap::Command {
    let about = SUBCOMMANDS.get(I).map_or("", |d| d.1);
    A::augment_args(cmd).about(about).long_about(None)
}

impl Subcommand for Command {
    fn augment_subcommands(cmd: clap::Command) -> clap::Command {
        SUBCOMMANDS.iter().fold(cmd, |cmd, &(name, about, define)| {
            // (the summary for the list of commands, before `define`)
            cmd.subcommand(
                clap::Command::new(name)
                    .about(about)
                    .long_about(None)
                    .defer(define),
            )
        })
    }

    fn augment_subcommands_for_update(cmd: clap::Command) -> clap::Command {
        Command::augment_subcommands(cmd)
    }

    fn has_subcommand(name: &str) -> bool {
        SUBCOMMANDS.iter().any(|(n, _, _)| *n == name)
    }
}

impl clap::FromArgMatches for Command {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        Command::from_arg_matches_mut(&mut m.clone())
    }

    fn from_arg_matches_mut(m: &mut clap::ArgMatches) -> Result<Self, clap::Error> {
        use clap::FromArgMatches as F;
        let Some((name, mut sub)) = m.remove_subcommand() else {
            return Err(clap::Error::raw(
                clap::error::ErrorKind::MissingSubcommand,
                "A subcommand is required but one was not provided.",
            ));
        };
        let m = &mut sub;
        Ok(match name.as_str() {
            "lint" => Command::Lint(F::from_arg_matches_mut(m)?),
            "expand" => Command::Expand(F::from_arg_matches_mut(m)?),
            "rule" => Command::Rule(F::from_arg_matches_mut(m)?),
            "analyze" => Command::Analyze(F::from_arg_matches_mut(m)?),
            "graph" => Command::Graph(F::from_arg_matches_mut(m)?),
            "convert" => Command::Convert(F::from_arg_matches_mut(m)?),
            _ => {
                return Err(clap::Error::raw(
                    clap::error::ErrorKind::InvalidSubcommand,
                    format!("The subcommand '{name}' wasn't recognized"),
                ));
            }
        })
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        *self = Command::from_arg_matches(m)?;
        Ok(())
    }
}

/// Options every command that reads robots takes.
#[derive(Args, Debug, Clone, Default)]
pub struct InputArgs {
    /// Use this configuration file instead of searching for capstan.toml
    /// (its `[packages]` and `[xacro] args`; lint also its rules).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Ignore every capstan.toml.
    #[arg(long, conflicts_with = "config")]
    pub no_config: bool,
    /// Map a ROS package name to a folder (repeatable): --package NAME=DIR.
    #[arg(long = "package", value_name = "NAME=DIR")]
    pub packages: Vec<String>,
    /// Largest input file in bytes.
    #[arg(long, value_name = "BYTES", default_value_t = Limits::default().max_file_size)]
    pub max_file_size: u64,
    /// Deepest XML element nesting accepted.
    #[arg(long, value_name = "N", default_value_t = Limits::default().xml.max_depth)]
    pub max_xml_depth: usize,
    /// Most XML nodes accepted in one file.
    #[arg(long, value_name = "N", default_value_t = Limits::default().xml.max_nodes)]
    pub max_xml_nodes: usize,
    /// A xacro substitution arg for xacro input (repeatable): --arg NAME:=VALUE.
    #[arg(long = "arg", value_name = "NAME:=VALUE")]
    pub xacro_args: Vec<String>,
    /// Deepest xacro macro call nesting.
    #[arg(long, value_name = "N", default_value_t = crate::xacro::expand::ExpandOptions::default().max_macro_depth)]
    pub max_macro_depth: usize,
    /// Deepest xacro include nesting.
    #[arg(long, value_name = "N", default_value_t = crate::xacro::expand::ExpandOptions::default().max_include_depth)]
    pub max_include_depth: usize,
    /// Most nodes a xacro expansion may create.
    #[arg(long, value_name = "N", default_value_t = crate::xacro::expand::ExpandOptions::default().max_nodes)]
    pub max_expand_nodes: usize,
    /// Most directory entries one xacro include glob may visit.
    #[arg(long, value_name = "N", default_value_t = crate::xacro::expand::ExpandOptions::default().max_glob_entries)]
    pub max_glob_entries: usize,
    /// Longest xacro expression in bytes.
    #[arg(long, value_name = "BYTES", default_value_t = EvalLimits::default().max_expr_len)]
    pub max_expr_len: usize,
    /// Deepest nesting inside one xacro expression (brackets, operators).
    #[arg(long, value_name = "N", default_value_t = EvalLimits::default().max_depth)]
    pub max_expr_depth: usize,
    /// Most evaluation steps of one xacro expression (nodes visited, loop iterations).
    #[arg(long, value_name = "N", default_value_t = EvalLimits::default().max_steps)]
    pub max_expr_steps: u64,
    /// Largest string (bytes) or list (items) a xacro expression may build.
    #[arg(long, value_name = "N", default_value_t = EvalLimits::default().max_size)]
    pub max_expr_size: usize,
    /// Most tendon-extension pulleys in one robot.
    #[arg(long, value_name = "N", default_value_t = TendonLimits::default().max_pulleys)]
    pub max_pulleys: usize,
    /// Most wraps over all tendons of one robot.
    #[arg(long, value_name = "N", default_value_t = TendonLimits::default().max_wraps)]
    pub max_wraps: usize,
    /// Longest tendon analysis of one robot, in seconds (0 for no limit).
    #[arg(long, value_name = "SECONDS", default_value_t = TendonLimits::default().max_analysis_secs())]
    pub max_analysis_time: f64,
    /// Largest output (each file written, or stdout) in bytes [default: 16 × the bytes read, at least 64 MiB].
    #[arg(long, value_name = "BYTES")]
    pub max_output_size: Option<u64>,
    /// Most bytes of dense matrices in one robot's tendon analysis (0 for no limit).
    #[arg(long, value_name = "BYTES", default_value_t = TendonLimits::default().max_analysis_memory)]
    pub max_analysis_memory: u64,
    /// Random joint configurations the tendon clearance rule (T024) checks, besides zero and the limits' corners (at most 10000).
    #[arg(long, value_name = "N", default_value_t = crate::lint::rules::tendon_clearance::SAMPLES)]
    pub clearance_samples: usize,
}

/// `NAME:=VALUE` → (NAME, VALUE).
pub fn parse_mapping(m: &str) -> Result<(String, String), String> {
    m.split_once(":=")
        .filter(|(n, _)| !n.is_empty())
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .ok_or_else(|| format!("expected NAME:=VALUE, got `{m}`"))
}

impl InputArgs {
    /// The session every command reads `file` with: the configuration that
    /// applies to it ([`InputArgs::config_for`]) merged into these options
    /// ([`InputArgs::with_config`]), then the resolver, limits and xacro
    /// options (`--arg`) of the result. `lint` merges per file the same way.
    /// Every file is read through one [`crate::source::Reader`] (the
    /// configuration too): `--max-file-size` for each, and the record of
    /// what was read that the writers check outputs against.
    pub fn session_for(&self, file: &Path) -> Result<Session, String> {
        let reader = self.reader();
        let input = match self.config_for(file, &reader)? {
            Some(cfg) => self.with_config(&cfg),
            None => self.clone(),
        };
        let mut session = Session::with_reader(
            std::sync::Arc::new(input.resolver()?),
            input.limits()?,
            reader,
        );
        session.set_expand(input.expand_options()?);
        Ok(session)
    }

    /// The configuration for `file`: `--config`, else the nearest
    /// capstan.toml above it; none with `--no-config`.
    pub fn config_for(
        &self,
        file: &Path,
        reader: &crate::source::Reader,
    ) -> Result<Option<Config>, String> {
        if self.no_config {
            return Ok(None);
        }
        let path = match &self.config {
            Some(p) => Some(p.clone()),
            None => {
                let abs = std::path::absolute(file).unwrap_or_else(|_| file.to_path_buf());
                abs.parent().and_then(find_config)
            }
        };
        path.map(|p| Config::load(&p, reader)).transpose()
    }

    /// These options with a configuration's `[packages]` (after the
    /// `--package` mappings, which win) and `[xacro] args` (before `--arg`,
    /// so the command line wins).
    pub fn with_config(&self, cfg: &Config) -> InputArgs {
        let mut input = self.clone();
        for (name, dir) in &cfg.packages {
            input.packages.push(format!("{name}={}", dir.display()));
        }
        let mut args: Vec<String> = cfg
            .xacro_args
            .iter()
            .map(|(n, v)| format!("{n}:={v}"))
            .collect();
        args.append(&mut input.xacro_args);
        input.xacro_args = args;
        input
    }

    /// The resolver for these options and the process environment.
    pub fn resolver(&self) -> Result<PackageResolver, String> {
        let mut r = PackageResolver::new();
        for p in &self.packages {
            let (name, dir) = p
                .split_once('=')
                .filter(|(n, d)| !n.is_empty() && !d.is_empty())
                .ok_or_else(|| format!("--package takes NAME=DIR, got `{p}`"))?;
            r.add_package(name, PathBuf::from(dir));
        }
        if let Ok(v) = std::env::var("ROS_PACKAGE_PATH") {
            r.set_ros_package_path(&v);
        }
        if let Ok(v) = std::env::var("AMENT_PREFIX_PATH") {
            r.set_ament_prefix_path(&v);
        }
        Ok(r)
    }

    /// The reader of a run: `--max-file-size` for every file read.
    pub fn reader(&self) -> crate::source::Reader {
        crate::source::Reader::new(self.max_file_size)
    }

    /// Expansion options for xacro input (`--arg` and the limits); files
    /// are read from disk through a reader of `--max-file-size` (see
    /// [`crate::driver::session::Session::set_expand`] to share one).
    pub fn expand_options(&self) -> Result<crate::xacro::expand::ExpandOptions, String> {
        let mut o = crate::xacro::expand::ExpandOptions {
            files: std::sync::Arc::new(crate::xacro::expand::DiskFiles::new(self.reader())),
            max_macro_depth: self.max_macro_depth,
            max_include_depth: self.max_include_depth,
            max_nodes: self.max_expand_nodes,
            max_glob_entries: self.max_glob_entries,
            parse: self.parse_options(),
            eval: EvalLimits {
                max_expr_len: self.max_expr_len,
                max_depth: self.max_expr_depth,
                max_steps: self.max_expr_steps,
                max_size: self.max_expr_size,
                ..EvalLimits::default()
            },
            ..Default::default()
        };
        for a in &self.xacro_args {
            o.args.push(parse_mapping(a)?);
        }
        Ok(o)
    }

    fn parse_options(&self) -> crate::xml::ParseOptions {
        crate::xml::ParseOptions {
            max_depth: self.max_xml_depth,
            max_nodes: self.max_xml_nodes,
            blank_text: true,
        }
    }

    /// The reading and analysis limits (`--max-…`).
    pub fn limits(&self) -> Result<Limits, String> {
        Ok(Limits {
            max_file_size: self.max_file_size,
            xml: self.parse_options(),
            tendon: TendonLimits {
                max_pulleys: self.max_pulleys,
                max_wraps: self.max_wraps,
                max_analysis_time: TendonLimits::analysis_time(self.max_analysis_time).ok_or_else(
                    || {
                        format!(
                            "--max-analysis-time takes seconds (a number ≥ 0), got `{}`",
                            self.max_analysis_time
                        )
                    },
                )?,
                max_analysis_memory: self.max_analysis_memory,
            },
            clearance_samples: clearance_samples(self.clearance_samples)?,
        })
    }
}

/// `--clearance-samples N`, refused past its limit.
fn clearance_samples(n: usize) -> Result<usize, String> {
    use crate::lint::rules::tendon_clearance::MAX_SAMPLES;
    if n > MAX_SAMPLES {
        return Err(format!(
            "--clearance-samples takes at most {MAX_SAMPLES} configurations (docs/limits.md), got {n}"
        ));
    }
    Ok(n)
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ColorChoice {
    #[default]
    Auto,
    Always,
    Never,
}

impl ColorChoice {
    /// Whether to colour diagnostics on stderr.
    pub fn enabled_stderr(self) -> bool {
        use std::io::IsTerminal;
        match self {
            ColorChoice::Always => true,
            ColorChoice::Never => false,
            ColorChoice::Auto => {
                std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                    && std::io::stderr().is_terminal()
            }
        }
    }

    /// Whether to colour output on stdout (`auto`: a terminal and no `NO_COLOR`).
    pub fn enabled(self) -> bool {
        use std::io::IsTerminal;
        match self {
            ColorChoice::Always => true,
            ColorChoice::Never => false,
            ColorChoice::Auto => {
                std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                    && std::io::stdout().is_terminal()
            }
        }
    }
}

/// Runs the command line and returns the exit status.
pub fn run<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() {
                EXIT_ERROR
            } else {
                EXIT_CLEAN
            };
            let _ = e.print();
            return code;
        }
    };
    let result = match cli.command {
        Command::Lint(a) => lint::run(&a),
        Command::Rule(a) => rule::run(&a),
        Command::Analyze(a) => analyze::run(&a),
        Command::Graph(a) => graph::run(&a),
        Command::Convert(a) => convert::run(&a),
        Command::Expand(a) => expand::run(&a),
    };
    match result {
        Ok(code) => code,
        Err(output::Failure::BrokenPipe) => EXIT_CLEAN,
        Err(output::Failure::Limit(msg)) => output::print_limit(&msg),
        Err(output::Failure::Usage(msg)) => {
            output::error_line(&msg);
            EXIT_ERROR
        }
    }
}
