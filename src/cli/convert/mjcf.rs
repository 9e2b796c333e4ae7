//! `capstan convert FILE --to mjcf [-o OUT]`: the robot as MJCF, converted
//! meshes beside it. Diagnostics go to stderr (stdout may carry the output).

use super::ConvertArgs;
use crate::cli::output::{Failure, atomic_write, output_target, print, refuse_inputs};
use crate::cli::{EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::diag::render::{HumanStyle, human};
use crate::driver::session::Session;
use crate::emit::mjcf::{self, GeneratedFile, Inputs, Options};
use std::path::{Path, PathBuf};

/// `--to mjcf`.
pub fn run(a: &ConvertArgs) -> Result<i32, Failure> {
    // The MJCF is written from the model, never from the URDF's tree.
    let mut session = a
        .input
        .session_for(&a.file)
        .map_err(Failure::Usage)?
        .read_only();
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
    let analysis = std::mem::ManuallyDrop::new(session.analysis(&loaded));
    let lint = session.lint_with(&loaded, analysis.as_ref());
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
    let opts = options(a, out);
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
    let stem = model_name(&a.file);
    let inputs = Inputs {
        resolver: &session.resolver,
        base_dir: base,
        fallback_name: &stem,
        analysis: analysis.as_ref(),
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
    report(&session, &v.tolerated);
    report(&session, &m.diags);
    crate::cli::output::limit_output(a.input.max_output_size, &session.reader);
    if let Err(d) = refuse_read_files(&m.generated, out, &session) {
        report(&session, &[*d]);
        return Ok(EXIT_ERROR);
    }
    if let Err(e) = write_all(&m.generated, out, &m.text) {
        return Ok(crate::cli::output::write_failed(&e));
    }
    if out.is_none() {
        print(&m.text)?;
    }
    Ok(EXIT_CLEAN)
}

/// The model's name when the robot has none: the file's stem.
fn model_name(file: &Path) -> String {
    file.file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("robot")
        .to_string()
}

/// Every file the run read (the robot, includes, meshes) is refused as an
/// output, the converted meshes' paths included.
fn refuse_read_files(
    generated: &[GeneratedFile],
    out: Option<&Path>,
    session: &Session,
) -> Result<(), Box<Diagnostic>> {
    let written = generated.iter().map(|f| f.path.as_path()).chain(out);
    for path in written {
        refuse_inputs(path, &session.reader, None, codes::MJCF_OUTPUT_IS_INPUT)?;
    }
    Ok(())
}

/// The writer's options from the command line; meshes go beside `out`.
fn options(a: &ConvertArgs, out: Option<&Path>) -> Options {
    Options {
        floating_base: a.floating_base,
        no_visual: a.no_visual,
        fix_inertia: a.fix_inertia,
        skip_bad_meshes: a.skip_bad_meshes,
        mesh_dir: mesh_dir(a.mesh_dir.as_deref(), out),
        pulley_geoms: a.pulley_geoms,
        spatial_tendons: a.tendons == super::TendonsArg::Spatial,
    }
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
