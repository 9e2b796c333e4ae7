//! `capstan expand FILE.xacro [-o OUT] [NAME:=VALUE …]`: expand xacro like
//! the reference `xacro` command and write the URDF.

use super::output::{Failure, atomic_write, print};
use super::{ColorChoice, EXIT_CLEAN, EXIT_ERROR, EXIT_FINDINGS, InputArgs, parse_mapping};
use crate::diag::render::{HumanStyle, human};
use crate::source::{FileKey, SourceMap};
use crate::xacro::expand::{ExpandOptions, expand_file};
use clap::Args;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ExpandArgs {
    /// The xacro file.
    pub file: PathBuf,
    /// `NAME:=VALUE` substitution args, as for the reference `xacro`.
    #[arg(value_name = "NAME:=VALUE")]
    pub mappings: Vec<String>,
    /// Write to this file (atomically) instead of stdout.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Print the files read (includes, YAML) instead of the document.
    #[arg(long)]
    pub deps: bool,
    #[arg(long, value_enum, default_value_t)]
    pub color: ColorChoice,
    #[command(flatten)]
    pub input: InputArgs,
}

pub fn run(a: &ExpandArgs) -> Result<i32, Failure> {
    let session = a.input.session_for(&a.file).map_err(Failure::Usage)?;
    let reader = session.reader.clone();
    let mut opts: ExpandOptions = session.expand;
    opts.document = false; // only the text is written
    opts.exit_after = true; // the process ends after writing it
    for m in &a.mappings {
        opts.args.push(parse_mapping(m).map_err(Failure::Usage)?);
    }
    let out = a.output.as_deref().filter(|o| *o != Path::new("-"));
    if let Some(out) = out {
        if FileKey::of(out).is_some() && FileKey::of(out) == FileKey::of(&a.file) {
            return Err(Failure::Usage(format!(
                "refusing to overwrite the input file {}",
                a.file.display()
            )));
        }
    }
    // The sources and the expansion are left to the OS at exit, not freed.
    let mut sources = std::mem::ManuallyDrop::new(SourceMap::new());
    let x =
        std::mem::ManuallyDrop::new(expand_file(&a.file, &mut sources, &session.resolver, &opts));
    let style = HumanStyle {
        color: a.color.enabled_stderr(),
    };
    let mut err = String::new();
    for d in &x.diags {
        err.push_str(&human(d, &sources, style));
        err.push('\n');
    }
    let _ = std::io::stderr().write_all(err.as_bytes());
    let Some(text) = &x.text else {
        // A file that cannot be read is an I/O error; anything wrong in
        // the xacro (X003 limits included) is a finding, as in lint.
        let io = x
            .diags
            .iter()
            .any(|d| d.code == crate::diag::codes::IO_ERROR);
        return Ok(if io { EXIT_ERROR } else { EXIT_FINDINGS });
    };
    super::output::limit_output(a.input.max_output_size, &reader);
    if a.deps {
        let deps: Vec<String> = x.deps.iter().map(|p| p.display().to_string()).collect();
        print(&format!("{}\n", deps.join(" ")))?;
        return Ok(EXIT_CLEAN);
    }
    match out {
        None => print(text)?,
        Some(out) => {
            if let Some(read) = reader.was_read(out) {
                return Err(Failure::Usage(format!(
                    "refusing to overwrite `{}`: it is `{}`, which the expansion read",
                    out.display(),
                    read.display()
                )));
            }
            if let Err(e) = atomic_write(out, text.as_bytes()) {
                return Ok(super::output::write_failed(&e));
            }
        }
    }
    Ok(EXIT_CLEAN)
}
