//! `capstan convert FILE --to mjcf [-o OUT]`: write a robot in another
//! format. Diagnostics go to stderr (stdout may carry the output).

use super::output::{Failure, atomic_write, output_target, print, refuse_inputs};
use super::{ColorChoice, EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS, InputArgs};
use crate::diag::Diagnostic;
use crate::diag::render::{HumanStyle, human};
use crate::emit::mjcf::{self, GeneratedFile, Inputs, Options};
use crate::lint::codes;
use crate::session::Session;
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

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
    if a.to != Target::Mjcf {
        return super::convert_urdf::run(a);
    }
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
    let tendon = session.tendon(&loaded);
    let lint = session.lint_with(&loaded, tendon.as_ref());
    if loaded.io_error {
        report(&session, &lint);
        return Ok(EXIT_ERROR);
    }
    let out = match output_target(a.output.as_deref(), &a.file, codes::MJCF_OUTPUT_IS_INPUT) {
        Ok(out) => out,
        Err(d) => {
            report(&session, &[*d]);
            return Ok(EXIT_ERROR);
        }
    };
    let Some(robot) = &loaded.robot else {
        report(&session, &lint);
        return Ok(EXIT_FINDINGS);
    };
    let opts = Options {
        floating_base: a.floating_base,
        no_visual: a.no_visual,
        fix_inertia: a.fix_inertia,
        skip_bad_meshes: a.skip_bad_meshes,
        mesh_dir: mesh_dir(a.mesh_dir.as_deref(), out),
        pulley_geoms: a.pulley_geoms,
    };
    let v = match mjcf::validate(robot, &lint, &opts) {
        Ok(v) => v,
        Err(ds) => {
            report(&session, &ds);
            return Ok(EXIT_FINDINGS);
        }
    };
    let base = loaded
        .file
        .and_then(|f| session.sources.get(f))
        .and_then(|f| f.dir());
    let stem = a
        .file
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("robot")
        .to_string();
    let inputs = Inputs {
        resolver: &session.resolver,
        base_dir: base,
        fallback_name: &stem,
        tendon: tendon.as_ref(),
        reader: &session.reader,
    };
    let result = mjcf::emit(&v, &inputs, &opts);
    let m = match result {
        Ok(m) => m,
        Err(ds) => {
            report(&session, &ds);
            return Ok(EXIT_FINDINGS);
        }
    };
    // Findings the writer tolerated (a missing robot name, duplicate
    // materials, …) are still problems of the file: show them, as warnings,
    // unless --fix-inertia repaired them (its own warnings say so).
    let tolerated: Vec<Diagnostic> = lint
        .iter()
        .filter(|d| !(a.fix_inertia && matches!(d.code, "U024" | "U025")))
        .cloned()
        .map(|mut d| {
            if d.is_error() {
                d.severity = crate::diag::Severity::Warning;
                d.notes
                    .push("convert wrote the model anyway (see docs/mjcf.md)".into());
            }
            d
        })
        .collect();
    report(&session, &tolerated);
    report(&session, &m.diags);
    super::output::limit_output(a.input.max_output_size, &session.reader);
    // Every file the run read (the robot, includes, meshes) is refused as
    // an output, the converted meshes' paths included.
    let written = m.generated.iter().map(|f| f.path.as_path()).chain(out);
    for path in written {
        if let Err(d) = refuse_inputs(path, &session.reader, None, codes::MJCF_OUTPUT_IS_INPUT) {
            report(&session, &[*d]);
            return Ok(EXIT_ERROR);
        }
    }
    if let Err(e) = write_all(&m.generated, out, &m.text) {
        return Ok(super::output::write_failed(&e));
    }
    if out.is_none() {
        print(&m.text)?;
    }
    Ok(EXIT_CLEAN)
}

/// The absolute folder for converted meshes.
fn mesh_dir(explicit: Option<&Path>, out: Option<&Path>) -> Option<PathBuf> {
    let dir = explicit.map(Path::to_path_buf).or_else(|| {
        let o = out?;
        let stem = o.file_stem()?.to_string_lossy().into_owned();
        Some(o.with_file_name(format!("{stem}_meshes")))
    })?;
    if dir.is_absolute() {
        return Some(dir);
    }
    std::env::current_dir().ok().map(|c| c.join(dir))
}

/// Writes the generated meshes, then the document (if `out` is a file).
fn write_all(files: &[GeneratedFile], out: Option<&Path>, text: &str) -> Result<(), String> {
    for f in files {
        if let Some(dir) = f.path.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
        }
        atomic_write(&f.path, &f.bytes)?;
    }
    if let Some(o) = out {
        atomic_write(o, text.as_bytes())?;
    }
    Ok(())
}
