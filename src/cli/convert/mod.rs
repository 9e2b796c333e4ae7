//! `capstan convert FILE --to mjcf|urdf|yaml|json [-o OUT]`: write a robot
//! in another format: MJCF ([`mjcf`]), or the URDF with its tendon
//! extension compiled, the controller parameters and the analysis
//! ([`urdf`]). Diagnostics go to stderr (stdout may carry the output).

mod mjcf;
mod urdf;

use super::output::Failure;
use super::{ColorChoice, InputArgs};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// MuJoCo XML.
    Mjcf,
    /// URDF with the tendon extension compiled into mimic joints and
    /// transmissions (docs/urdf-output.md).
    Urdf,
    /// A ros2 parameter file for a coupling-aware controller.
    Yaml,
    /// The whole analysis (as `capstan analyze --format json`).
    Json,
}

/// Transmission format of `--to urdf`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RosVersion {
    /// ROS 1 `<transmission>` blocks.
    #[value(name = "1")]
    One,
    /// `<ros2_control>` transmissions.
    #[default]
    #[value(name = "2")]
    Two,
}

/// How `--to mjcf` writes the tendon extension's tendons.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TendonsArg {
    /// Fixed tendons: the rows of A over the joints (no geometry).
    #[default]
    Fixed,
    /// Spatial tendons routed over cylinder geoms on the pulleys' axes.
    Spatial,
}

#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The URDF file to convert.
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum)]
    pub to: Target,
    /// Output file (`-` or absent: stdout). Written to a temporary file
    /// beside it, then renamed; never the input.
    #[arg(short = 'o', long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// With --to urdf: rewrite the input file itself (atomically: a
    /// failure leaves it as it was).
    #[arg(long, conflicts_with = "output")]
    pub in_place: bool,
    /// Folder for meshes converted to OBJ (COLLADA, ASCII STL). Default
    /// with -o: `<OUT stem>_meshes` beside OUT.
    #[arg(long, value_name = "DIR")]
    pub mesh_dir: Option<PathBuf>,
    /// Give the root body a free joint instead of welding it to the world.
    #[arg(long)]
    pub floating_base: bool,
    /// Leave out visual geoms.
    #[arg(long)]
    pub no_visual: bool,
    /// Repair inertias MuJoCo refuses and massless moving bodies (docs/mjcf.md).
    #[arg(long)]
    pub fix_inertia: bool,
    /// Leave out geoms whose mesh is missing or unreadable instead of refusing.
    #[arg(long)]
    pub skip_bad_meshes: bool,
    /// Add visual cylinders (group 1, no contact) for the tendon
    /// extension's pulleys.
    #[arg(long)]
    pub pulley_geoms: bool,
    /// `--to mjcf`: the extension's tendons as fixed tendons (A's rows) or
    /// as spatial tendons routed over the pulleys (docs/mjcf.md).
    #[arg(long, value_enum, default_value_t)]
    pub tendons: TendonsArg,
    /// `--to urdf`: ROS 1 or ros2_control transmissions.
    #[arg(long, value_enum, default_value_t)]
    pub ros: RosVersion,
    /// `--to urdf`: drop the `capstan:` elements.
    #[arg(long)]
    pub strip_extension: bool,
    /// `--to yaml`: the node name of the parameter file.
    #[arg(long, default_value = "capstan_coupling_controller")]
    pub node: String,
    #[arg(long, value_enum, default_value_t)]
    pub color: ColorChoice,
    #[command(flatten)]
    pub input: InputArgs,
}

pub fn run(a: &ConvertArgs) -> Result<i32, Failure> {
    if a.in_place && a.to != Target::Urdf {
        return Err(Failure::Usage(
            "--in-place rewrites the input URDF, so it goes with --to urdf only; use -o for other formats".into(),
        ));
    }
    match a.to {
        Target::Mjcf => mjcf::run(a),
        _ => urdf::run(a),
    }
}
