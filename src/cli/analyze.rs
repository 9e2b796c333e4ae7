//! `capstan analyze FILE`: the tendon analysis (coupling matrices, graph,
//! equivalent chain, verdicts) as text, JSON, YAML or a self-contained HTML
//! page, on stdout or (`-o`) into a file written atomically.

use super::output::{Failure, print_json, report_target, write_report};
use super::{EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS, InputArgs};
use crate::analysis::Analysed as Analysis;
use crate::driver::session::{Loaded, Session};
use crate::emit::analysis::{Document, EquilibriumRequest, Held, Input, TensionRequest};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AnalyzeFormat {
    #[default]
    Text,
    Json,
    Yaml,
    /// One self-contained HTML page (inline CSS and SVG) for a design review.
    Html,
}

#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    /// A URDF file with capstan tendon elements.
    pub file: PathBuf,
    #[arg(long, value_enum, default_value_t)]
    pub format: AnalyzeFormat,
    /// Output file (`-` or absent: stdout). Written to a temporary file
    /// beside it, then renamed; never the input.
    #[arg(short = 'o', long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Joint torques to distribute over the tendons (N·m), e.g. --torque j1=0.5 j2=-0.1;
    /// joints not named get 0.
    #[arg(long, value_name = "JOINT=NM", num_args = 1..)]
    pub torque: Vec<String>,
    /// Tendon tensions (N; a drive's torque, N·m) to find the rest posture
    /// under, e.g. --tension t1=5 t2=1; inputs not named are held by their
    /// actuator at 0 (version 1.1, spec §6).
    #[arg(long, value_name = "INPUT=N", num_args = 1..)]
    pub tension: Vec<String>,
    /// Drawn-out tendon lengths (m; a drive's angle, rad) to find the rest
    /// posture under, e.g. --length t1=0.004: through the tendon's
    /// stiffness when it has one, held exactly otherwise.
    #[arg(long, value_name = "INPUT=M", num_args = 1..)]
    pub length: Vec<String>,
    /// Smallest tension on open tendons when distributing torques (N).
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    pub min_tension: f64,
    #[command(flatten)]
    pub input: InputArgs,
}

/// A loaded file with its tendon extension analysed.
pub(super) struct Analysed {
    pub session: Session,
    pub loaded: Loaded,
    pub analysis: Analysis,
}

impl Analysed {
    /// Every finding of the file: lint rules and the analysis.
    pub(super) fn diags(&self) -> Vec<crate::diag::Diagnostic> {
        self.session.lint_with(&self.loaded, Some(&self.analysis))
    }

    /// The robot and every finding; `None` when the file has no robot.
    pub(super) fn findings(&self) -> Option<(&crate::model::Robot, Vec<crate::diag::Diagnostic>)> {
        let robot = self.loaded.robot.as_ref()?;
        Some((robot, self.diags()))
    }
}

/// Loads `file` and analyses its tendons; `Err(status)` after printing why not.
pub(super) fn load(
    file: &std::path::Path,
    input: &InputArgs,
) -> Result<Result<Analysed, i32>, Failure> {
    // analyze and graph never write the document back.
    let mut session = input.session_for(file).map_err(Failure::Usage)?.read_only();
    let loaded = session.load_file(file);
    if loaded.io_error || loaded.robot.is_none() {
        let diags = session.lint(&loaded);
        let style = crate::diag::render::HumanStyle { color: false };
        for d in &diags {
            eprintln!("{}", crate::diag::render::human(d, &session.sources, style));
        }
        return Ok(Err(if loaded.io_error {
            EXIT_ERROR
        } else {
            EXIT_FINDINGS
        }));
    }
    match session.analysis(&loaded) {
        Some(analysis) => Ok(Ok(Analysed {
            session,
            loaded,
            analysis,
        })),
        None => {
            let shown = file.display().to_string();
            eprintln!(
                "capstan: {} has no elements of the tendon extension (urn:capstan:tendon:1)",
                crate::diag::text::escape(&shown)
            );
            Ok(Err(EXIT_FINDINGS))
        }
    }
}

fn request(a: &AnalyzeArgs, an: &Analysed) -> Result<Option<TensionRequest>, Failure> {
    if a.torque.is_empty() {
        return Ok(None);
    }
    let Some(c) = an.analysis.coupling() else {
        return Ok(None);
    };
    let mech = an.analysis.mechanism();
    let names: Vec<&str> = c
        .joints
        .iter()
        .map(|&j| mech.joints.get(j).map_or("", |x| x.name.as_str()))
        .collect();
    let mut torque = vec![0.0; names.len()];
    for t in &a.torque {
        let (name, value) = t
            .split_once('=')
            .ok_or_else(|| Failure::Usage(format!("--torque takes JOINT=NM, got `{t}`")))?;
        let v: f64 = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| Failure::Usage(format!("--torque {t}: `{value}` is not a number")))?;
        let k = names.iter().position(|n| *n == name).ok_or_else(|| {
            Failure::Usage(format!(
                "--torque {t}: `{name}` is not a joint of the analysis ({})",
                names.join(", ")
            ))
        })?;
        if let Some(slot) = torque.get_mut(k) {
            *slot = v;
        }
    }
    if !(a.min_tension.is_finite() && a.min_tension >= 0.0) {
        return Err(Failure::Usage(
            "--min-tension must be a finite number ≥ 0".into(),
        ));
    }
    Ok(Some(TensionRequest {
        torque,
        min_tension: a.min_tension,
    }))
}

/// `NAME=VALUE` with VALUE a finite number.
fn name_value<'s>(flag: &str, t: &'s str) -> Result<(&'s str, f64), Failure> {
    let (name, value) = t
        .split_once('=')
        .ok_or_else(|| Failure::Usage(format!("{flag} takes INPUT=VALUE, got `{t}`")))?;
    let v: f64 = value
        .trim()
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite())
        .ok_or_else(|| Failure::Usage(format!("{flag} {t}: `{value}` is not a number")))?;
    Ok((name, v))
}

/// The `--tension`/`--length` commands by input row.
fn equilibrium_request(
    a: &AnalyzeArgs,
    an: &Analysed,
) -> Result<Option<EquilibriumRequest>, Failure> {
    if a.tension.is_empty() && a.length.is_empty() {
        return Ok(None);
    }
    let Some(c) = an.analysis.coupling() else {
        return Ok(None);
    };
    let names: Vec<String> = c
        .inputs
        .iter()
        .map(|i| match an.analysis.mechanism().elements.get(i.element) {
            Some(crate::graph::Element::Tendon(t)) => t.name.clone(),
            Some(crate::graph::Element::Drive { name, .. }) => name.clone(),
            None => String::new(),
        })
        .collect();
    let mut req = EquilibriumRequest::default();
    for (flag, held, list) in [
        ("--tension", Held::Tension, &a.tension),
        ("--length", Held::Length, &a.length),
    ] {
        for t in list {
            let (name, v) = name_value(flag, t)?;
            let i = names.iter().position(|n| n == name).ok_or_else(|| {
                Failure::Usage(format!(
                    "{flag} {t}: `{name}` is not an input of the analysis ({})",
                    names.join(", ")
                ))
            })?;
            if req.commands.iter().any(|(j, _, _)| *j == i) {
                return Err(Failure::Usage(format!(
                    "{flag} {t}: `{name}` has a command already"
                )));
            }
            req.commands.push((i, held, v));
        }
    }
    Ok(Some(req))
}

pub fn run(a: &AnalyzeArgs) -> Result<i32, Failure> {
    let out = match report_target(a.output.as_deref(), &a.file) {
        Ok(o) => o,
        Err(code) => return Ok(code),
    };
    let an = match load(&a.file, &a.input)? {
        Ok(an) => an,
        Err(code) => return Ok(code),
    };
    let (req, eq) = (request(a, &an)?, equilibrium_request(a, &an)?);
    super::output::limit_output(a.input.max_output_size, &an.session.reader);
    let Some((robot, diags)) = an.findings() else {
        return Ok(EXIT_ERROR);
    };
    let file = a.file.display().to_string();
    let input = Input {
        file: &file,
        robot,
        analysis: &an.analysis,
        diags: &diags,
        sources: &an.session.sources,
        request: req.as_ref(),
        equilibrium: eq.as_ref(),
    };
    // The graph section of a large mechanism (hundreds of thousands of
    // pulley pairs) is written one edge at a time, never held as one value.
    let doc = Document::of(&input);
    let status = if diags.iter().any(|d| d.is_error()) {
        EXIT_FINDINGS
    } else {
        EXIT_CLEAN
    };
    let text = match a.format {
        AnalyzeFormat::Json if out.is_none() => {
            // A reader that stops early does not change the verdict.
            match print_json(|w| doc.write_json(w)) {
                Ok(()) | Err(Failure::BrokenPipe) => {}
                Err(e) => return Err(e),
            }
            None
        }
        AnalyzeFormat::Json => {
            let path = out.unwrap_or(std::path::Path::new("-"));
            if let Err(d) = super::output::refuse_inputs(
                path,
                &an.session.reader,
                None,
                crate::diag::codes::REPORT_OUTPUT_IS_INPUT,
            ) {
                return Ok(super::output::print_refusal(&d));
            }
            let streamed = super::output::atomic_write_with(path, |w| {
                doc.write_json(&mut *w).map_err(std::io::Error::from)?;
                w.write_all(b"\n")
            });
            if let Err(e) = streamed {
                return Ok(super::output::write_failed(&e));
            }
            None
        }
        AnalyzeFormat::Yaml => Some(crate::emit::yaml::document_to_yaml(&doc)),
        AnalyzeFormat::Text => Some(crate::emit::text::to_text(&doc)),
        AnalyzeFormat::Html => Some(crate::emit::html::to_html(
            &doc,
            &crate::emit::svg::Tree::of(robot),
        )),
    };
    if let Some(text) = text {
        match write_report(out, &an.session.reader, &text) {
            Ok(Err(code)) => return Ok(code),
            Ok(Ok(())) | Err(Failure::BrokenPipe) => {}
            Err(e) => return Err(e),
        }
    }
    // The process ends here: freeing a large report (millions of small
    // allocations) costs more than building it; leave it to the OS.
    std::mem::forget(diags);
    std::mem::forget(an);
    Ok(status)
}
