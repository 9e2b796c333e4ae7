//! `capstan convert FILE --to urdf|yaml|json`: the robot with its tendon
//! extension compiled (docs/urdf-output.md). Diagnostics go to stderr.

use super::{ConvertArgs, RosVersion, Target};
use crate::analysis::Analysed;
use crate::cli::output::{Failure, atomic_write, output_target, print, refuse_inputs};
use crate::cli::{EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::diag::codes::Output;
use crate::diag::render::{HumanStyle, human};
use crate::driver::session::{Loaded, Session};
use crate::emit::analysis::{Document, Input};
use crate::emit::urdf::{self, Options, Ros, params::params};

/// Runs the conversion; `a.to` is not `Mjcf`.
pub fn run(a: &ConvertArgs) -> Result<i32, Failure> {
    let mut session = a.input.session_for(&a.file).map_err(Failure::Usage)?;
    // One file per run, and the process exits after writing: freeing a
    // large file's tree and model is millions of small frees (12% of
    // converting a 20,000-link tree), so they are left to the OS.
    let loaded = std::mem::ManuallyDrop::new(session.load_file(&a.file));
    let style = HumanStyle {
        color: a.color.enabled_stderr(),
    };
    let report = |s: &Session, ds: &[Diagnostic]| {
        for d in ds {
            eprintln!("{}", human(d, &s.sources, style));
        }
    };
    let analysis = session.analysis(&loaded);
    let errors = blocking(a.to, &session, &loaded, analysis.as_ref());
    if loaded.io_error {
        report(&session, &errors);
        return Ok(EXIT_ERROR);
    }
    let out = match out_target(a, &loaded) {
        Ok(out) => out,
        Err(d) => {
            report(&session, &[*d]);
            return Ok(EXIT_ERROR);
        }
    };
    if !errors.is_empty() {
        report(&session, &errors);
        report(&session, &[refusal(a.to, errors.len())]);
        return Ok(EXIT_FINDINGS);
    }
    let result = match a.to {
        Target::Urdf => to_urdf(a, &loaded, analysis.as_ref()),
        _ => to_values(a, &session, &loaded, analysis),
    };
    let (text, diags) = match result {
        Ok(t) => t,
        Err(ds) => {
            // The file's own errors first: they may be why it cannot be
            // converted (no robot, no extension).
            let own: Vec<Diagnostic> = loaded
                .diags
                .iter()
                .filter(|d| d.is_error())
                .cloned()
                .collect();
            report(&session, &own);
            report(&session, &ds);
            return Ok(EXIT_FINDINGS);
        }
    };
    report(&session, &diags);
    crate::cli::output::limit_output(a.input.max_output_size, &session.reader);
    if let Some(o) = out {
        let code = codes::URDF_OUTPUT_IS_INPUT;
        let allowed = a.in_place.then_some(a.file.as_path());
        if let Err(d) = refuse_inputs(o, &session.reader, allowed, code) {
            report(&session, &[*d]);
            return Ok(EXIT_ERROR);
        }
        if let Err(e) = atomic_write(o, text.as_bytes()) {
            return Ok(crate::cli::output::write_failed(&e));
        }
    } else {
        print(&text)?;
    }
    Ok(EXIT_CLEAN)
}

/// Where the output goes (`None`: stdout), or why it cannot: `--in-place`
/// on xacro (its macros would be replaced by their expansion), or `-o`
/// naming the input.
fn out_target<'a>(
    a: &'a ConvertArgs,
    loaded: &Loaded,
) -> Result<Option<&'a std::path::Path>, Box<Diagnostic>> {
    if a.in_place && loaded.xacro.is_some() {
        let d = Diagnostic::new(
            codes::URDF_IN_PLACE_NOT_URDF,
            format!(
                "refusing --in-place on `{}`: it is xacro, and its macros would be replaced by their expansion",
                a.file.display()
            ),
        )
        .help("write the converted URDF elsewhere with -o");
        return Err(Box::new(d));
    }
    if a.in_place {
        return Ok(Some(a.file.as_path()));
    }
    output_target(a.output.as_deref(), &a.file, codes::URDF_OUTPUT_IS_INPUT).map_err(|d| {
        if a.to == Target::Urdf {
            Box::new((*d).help("to rewrite the input itself, use --in-place instead of -o"))
        } else {
            d
        }
    })
}

/// The findings that stop `a.to`: errors whose code declares that they
/// block it ([`Code::effect`](crate::diag::Code::effect)). The analysis
/// (`--to json`) is written whatever the file holds: its diagnostics are
/// part of it.
fn blocking(
    to: Target,
    session: &Session,
    loaded: &Loaded,
    analysis: Option<&Analysed>,
) -> Vec<Diagnostic> {
    let mut found = session.lint_with(loaded, analysis);
    // An unreadable file is an I/O error whatever the format.
    if loaded.io_error {
        found.retain(Diagnostic::is_error);
        return found;
    }
    let out = match to {
        Target::Urdf => Output::Urdf,
        Target::Yaml => Output::Yaml,
        Target::Json | Target::Mjcf => return Vec::new(),
    };
    found.retain(|d| d.is_error() && d.code.effect(out).blocks(|_| false));
    found
}

fn refusal(to: Target, n: usize) -> Diagnostic {
    let what = if to == Target::Urdf {
        "URDF"
    } else {
        "parameters"
    };
    Diagnostic::new(
        codes::URDF_REFUSED,
        format!(
            "not writing {what}: {n} error{} above would make it wrong",
            if n == 1 { "" } else { "s" }
        ),
    )
}

type Written = Result<(String, Vec<Diagnostic>), Vec<Diagnostic>>;

fn not_a_robot() -> Vec<Diagnostic> {
    vec![Diagnostic::new(
        codes::URDF_REFUSED,
        "cannot convert: the file is not a readable robot",
    )]
}

fn to_urdf(a: &ConvertArgs, loaded: &Loaded, analysis: Option<&Analysed>) -> Written {
    let (Some(doc), Some(robot)) = (&loaded.doc, &loaded.robot) else {
        return Err(not_a_robot());
    };
    let opts = Options {
        ros: match a.ros {
            RosVersion::One => Ros::One,
            RosVersion::Two => Ros::Two,
        },
        strip_extension: a.strip_extension,
    };
    let w = urdf::emit(doc, robot, analysis, &opts)?;
    Ok((w.text, w.diags))
}

/// `--to yaml` (controller parameters) and `--to json` (the analysis).
fn to_values(
    a: &ConvertArgs,
    session: &Session,
    loaded: &Loaded,
    analysis: Option<Analysed>,
) -> Written {
    let Some(robot) = &loaded.robot else {
        return Err(not_a_robot());
    };
    let Some(rep) = analysis else {
        return Err(vec![Diagnostic::new(
            codes::URDF_REFUSED,
            "cannot convert: the file has no elements of the tendon extension (urn:capstan:tendon:1)",
        )]);
    };
    if a.to == Target::Json {
        let diags = session.lint_with(loaded, Some(&rep));
        let file = a.file.display().to_string();
        let doc = Document::of(&Input {
            file: &file,
            robot,
            analysis: &rep,
            diags: &diags,
            sources: &session.sources,
            request: None,
            equilibrium: None,
        });
        return Ok((doc.to_pretty_string(), Vec::new()));
    }
    let complete = rep.complete().map_err(|mut errors| {
        errors.push(Diagnostic::new(
            codes::URDF_REFUSED,
            "cannot write parameters: the tendon extension has errors",
        ));
        errors
    })?;
    let plan = complete.plan(robot);
    let v = params(robot, complete, plan, &a.node).unwrap_or_default();
    Ok((crate::emit::yaml::to_yaml(&v), plan.diags.clone()))
}
