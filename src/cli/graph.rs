//! `capstan graph FILE [--format dot|svg] [-o OUT]`: the mechanism graph and
//! the kinematic tree, as Graphviz DOT (two graphs in one file, the
//! mechanism graph first) or as an SVG drawn by capstan itself.

use super::analyze::load;
use super::output::{Failure, report_target, write_report};
use super::{EXIT_CLEAN, EXIT_FINDINGS, InputArgs};
use crate::emit::svg::{self, Tree};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GraphFormat {
    /// Graphviz DOT: the mechanism graph, then the kinematic tree.
    #[default]
    Dot,
    /// SVG with two panels, laid out by capstan (no Graphviz needed).
    Svg,
}

#[derive(Args, Debug)]
pub struct GraphArgs {
    /// A URDF file with capstan tendon elements.
    pub file: PathBuf,
    #[arg(long, value_enum, default_value_t)]
    pub format: GraphFormat,
    /// Output file (`-` or absent: stdout). Written to a temporary file
    /// beside it, then renamed; never the input.
    #[arg(short = 'o', long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub input: InputArgs,
}

pub fn run(a: &GraphArgs) -> Result<i32, Failure> {
    let out = match report_target(a.output.as_deref(), &a.file) {
        Ok(o) => o,
        Err(code) => return Ok(code),
    };
    let an = match load(&a.file, &a.input)? {
        Ok(an) => an,
        Err(code) => return Ok(code),
    };
    super::output::limit_output(a.input.max_output_size, &an.session.reader);
    let Some((robot, diags)) = an.findings() else {
        return Ok(EXIT_FINDINGS);
    };
    // Only the graph section: the matrices and their inverse are not drawn.
    let Some(graph) = crate::emit::analysis::GraphSection::of(robot, &an.analysis) else {
        let style = crate::diag::render::HumanStyle { color: false };
        for d in diags.iter().filter(|d| d.is_error()) {
            eprintln!(
                "{}",
                crate::diag::render::human(d, &an.session.sources, style)
            );
        }
        return Ok(EXIT_FINDINGS);
    };
    let name = robot
        .name
        .as_ref()
        .map_or("mechanism", |n| n.value.as_str());
    let tree = Tree::of(robot);
    let text = match a.format {
        GraphFormat::Dot => {
            let mut t = crate::emit::dot::to_dot(name, graph);
            t.push_str(&crate::emit::dot::tree_to_dot(name, &tree));
            t
        }
        GraphFormat::Svg => svg::document(
            &format!("{name}: mechanism graph and kinematic tree"),
            &[
                svg::mechanism_panel_of(name, graph),
                svg::tree_panel(name, &tree),
            ],
        ),
    };
    let status = if diags.iter().any(|d| d.is_error()) {
        EXIT_FINDINGS
    } else {
        EXIT_CLEAN
    };
    // A reader that stops early (`| head`) does not change the verdict.
    match write_report(out, &an.session.reader, &text) {
        Ok(Err(code)) => Ok(code),
        Ok(Ok(())) | Err(Failure::BrokenPipe) => Ok(status),
        Err(e) => Err(e),
    }
}
