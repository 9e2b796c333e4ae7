//! The xacro expander on a main document plus named included files, all
//! served from memory (`MemoryFiles`), so the fuzzer never touches the disk.
//!
//! The input is a [`FileSet`]: records separated by the byte 0x1E. The
//! first record is the main document (`robot.urdf.xacro`); each further
//! record is `PATH\nTEXT` — an included file (or a YAML file for
//! `xacro.load_yaml`) at PATH, relative to the main document — or, when
//! it is a single line `NAME:=VALUE`, a `--arg` mapping. The first folder
//! of every PATH is a package for `$(find NAME)` (folder `NAME/`), and so
//! is `pkg`. This plain
//! layout lets `fuzz/seed.sh` turn real xacro files and their includes
//! into seeds, and lets libFuzzer mutate each file on its own.
//!
//! Errors are fine (they must be diagnostics); panics, hangs and memory
//! blow-ups are not. The expanded document is read as URDF too, and a
//! text-only expansion of the same files must write the same text.
#![no_main]

mod common;

use arbitrary::{Arbitrary, Unstructured};
use capstan::source::{PackageResolver, SourceMap};
use capstan::xacro::expand::{ExpandOptions, MemoryFiles, expand_text};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const SEP: u8 = 0x1E;

#[derive(Debug)]
struct FileSet {
    main: String,
    files: Vec<(String, String)>,
    args: Vec<(String, String)>,
}

impl<'a> Arbitrary<'a> for FileSet {
    fn arbitrary(u: &mut Unstructured<'a>) -> arbitrary::Result<Self> {
        let data = u.bytes(u.len())?;
        let mut records = data.split(|&b| b == SEP).map(String::from_utf8_lossy);
        let main = records.next().unwrap_or_default().into_owned();
        let mut files = Vec::new();
        let mut args = Vec::new();
        for r in records.take(8) {
            match r.split_once('\n') {
                Some((path, text)) => files.push((path.to_string(), text.to_string())),
                None => match r.split_once(":=") {
                    Some((k, v)) => args.push((k.to_string(), v.to_string())),
                    None => files.push((r.into_owned(), String::new())),
                },
            }
        }
        Ok(FileSet { main, files, args })
    }
}

fuzz_target!(|set: FileSet| {
    let mut fs = MemoryFiles::new();
    let mut packages = vec!["pkg".to_string()];
    for (path, text) in &set.files {
        fs.insert(path, text.clone());
        if let Some((first, _)) = path.split_once('/')
            && !first.is_empty()
            && !packages.iter().any(|p| p == first)
        {
            packages.push(first.to_string());
        }
    }
    for p in packages {
        fs.add_package(p.clone(), p);
    }
    let opts = ExpandOptions {
        args: set.args.clone(),
        ..common::expand_options(fs)
    };
    let mut sources = SourceMap::new();
    let main = set.main.clone();
    let x = expand_text(
        Path::new("robot.urdf.xacro"),
        set.main,
        &mut sources,
        &PackageResolver::new(),
        &opts,
    );
    // A text-only expansion (`capstan expand`) leaves the indentation
    // between plain elements out of its DOM: it must write the same text
    // (unless a limit stopped either, which counts nodes).
    let text_only = ExpandOptions {
        document: false,
        ..opts.clone()
    };
    let y = expand_text(
        Path::new("robot.urdf.xacro"),
        main,
        &mut SourceMap::new(),
        &PackageResolver::new(),
        &text_only,
    );
    let limited = |diags: &[capstan::diag::Diagnostic]| {
        diags.iter().any(|d| d.code == capstan::diag::codes::RESOURCE_LIMIT)
    };
    if !limited(&x.diags) && !limited(&y.diags) {
        assert_eq!(x.text, y.text, "text-only and document expansions differ");
    }
    if let Some(doc) = &x.doc {
        let _ = capstan::urdf::read(doc);
        for id in 0..doc.len() {
            let _ = x.call_chain(capstan::xml::NodeId(id as u32));
        }
    }
});
