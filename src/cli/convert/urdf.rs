//! `capstan convert FILE --to urdf|yaml|json`: the robot with its tendon
//! extension compiled (docs/urdf-output.md). Diagnostics go to stderr.

use super::{ConvertArgs, RosVersion, Target};
use crate::cli::output::{Failure, atomic_write, output_target, print};
use crate::cli::{EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::diag::render::{HumanStyle, human};
use crate::driver::session::{Loaded, Session};
use crate::emit::analysis::{Document, Input};
use crate::emit::urdf::{self, Options, Ros, params::params};

/// Runs the conversion; `a.to` is not `Mjcf`.
pub fn run(a: &ConvertArgs) -> Result<i32, Failure> {
    let mut session = a.input.session_for(&a.file).map_err(Failure::Usage)?;
    let loaded = session.load_file(&a.file);
    let style = HumanStyle {
        color: a.color.enabled_stderr(),
    };
    let report = |s: &Session, ds: &[Diagnostic]| {
        for d in ds {
            eprintln!("{}", human(d, &s.sources, style));
        }
    };
    let errors: Vec<Diagnostic> = loaded
        .diags
        .iter()
        .filter(|d| d.is_error())
        .cloned()
        .collect();
    if loaded.io_error {
        report(&session, &errors);
        return Ok(EXIT_ERROR);
    }
    let target = if a.in_place {
        Ok(Some(a.file.as_path()))
    } else {
        output_target(a.output.as_deref(), &a.file, codes::URDF_OUTPUT_IS_INPUT)
    };
    let out = match target {
        Ok(out) => out,
        Err(d) => {
            let d = if a.to == Target::Urdf {
                (*d).help("to rewrite the input itself, use --in-place instead of -o")
            } else {
                *d
            };
            report(&session, &[d]);
            return Ok(EXIT_ERROR);
        }
    };
    let result = match a.to {
        Target::Urdf => to_urdf(a, &session, &loaded),
        _ => to_values(a, &session, &loaded),
    };
    let (text, diags) = match result {
        Ok(t) => t,
        Err(ds) => {
            report(&session, &errors);
            report(&session, &ds);
            return Ok(EXIT_FINDINGS);
        }
    };
    report(&session, &diags);
    if let Some(o) = out {
        if let Err(e) = atomic_write(o, text.as_bytes()) {
            eprintln!("capstan: error: {e}");
            return Ok(EXIT_ERROR);
        }
    } else {
        print(&text)?;
    }
    Ok(EXIT_CLEAN)
}

type Written = Result<(String, Vec<Diagnostic>), Vec<Diagnostic>>;

fn not_a_robot() -> Vec<Diagnostic> {
    vec![Diagnostic::new(
        codes::URDF_REFUSED,
        "cannot convert: the file is not a readable robot",
    )]
}

fn to_urdf(a: &ConvertArgs, session: &Session, loaded: &Loaded) -> Written {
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
    let analysis = session.analysis(loaded);
    let w = urdf::emit(doc, robot, analysis.as_ref(), &opts)?;
    Ok((w.text, w.diags))
}

/// `--to yaml` (controller parameters) and `--to json` (the analysis).
fn to_values(a: &ConvertArgs, session: &Session, loaded: &Loaded) -> Written {
    let Some(robot) = &loaded.robot else {
        return Err(not_a_robot());
    };
    let Some(rep) = session.analysis(loaded) else {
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
