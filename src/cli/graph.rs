//! `capstan graph FILE`: the mechanism graph as Graphviz DOT.

use super::analyze::load;
use super::output::{Failure, print};
use super::{EXIT_CLEAN, EXIT_FINDINGS, InputArgs};
use crate::emit::analysis::{Input, to_json};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct GraphArgs {
    /// A URDF file with capstan tendon elements.
    pub file: PathBuf,
    #[command(flatten)]
    pub input: InputArgs,
}

pub fn run(a: &GraphArgs) -> Result<i32, Failure> {
    let an = match load(&a.file, &a.input)? {
        Ok(an) => an,
        Err(code) => return Ok(code),
    };
    let diags = an.session.lint_with(&an.loaded, Some(&an.report));
    let Some(robot) = &an.loaded.robot else {
        return Ok(EXIT_FINDINGS);
    };
    let file = a.file.display().to_string();
    let v = to_json(&Input {
        file: &file,
        robot,
        report: &an.report,
        diags: &diags,
        sources: &an.session.sources,
        request: None,
    });
    if v["graph"].is_null() {
        let style = crate::diag::render::HumanStyle { color: false };
        for d in diags.iter().filter(|d| d.is_error()) {
            eprintln!(
                "{}",
                crate::diag::render::human(d, &an.session.sources, style)
            );
        }
        return Ok(EXIT_FINDINGS);
    }
    let name = robot
        .name
        .as_ref()
        .map_or("mechanism", |n| n.value.as_str());
    print(&crate::emit::dot::to_dot(name, &v["graph"]))?;
    Ok(if diags.iter().any(|d| d.is_error()) {
        EXIT_FINDINGS
    } else {
        EXIT_CLEAN
    })
}
