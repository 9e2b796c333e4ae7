//! Tree parsing, URDF reading and lint on large inputs.
//!
//! ```sh
//! cargo bench --bench lint                  # all cases, a few minutes on 2 cores
//! cargo bench --bench lint -- chain_20000   # one input
//! ```
//!
//! Inputs: the largest example-robot-data URDF (found through
//! `tools/peers/erd_urdfs.py` with `$CAPSTAN_PYTHON`, else `<repo>/.venv`;
//! skipped with a message when neither works), and the generated
//! 20,000-link chain and wide tree (`bench/testgen/`). Throughput is
//! in bytes of URDF text. `bench/compare_check_urdf.sh` times the CLI
//! against `check_urdf`.

#[path = "../bench/testgen/mod.rs"]
mod testgen;

use capstan::driver::session::Session;
use capstan::source::{PackageResolver, SourceMap};
use capstan::xml::{self, ParseOptions};
use criterion::{BatchSize, Criterion, SamplingMode, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;
use testgen::robot::{Options, urdf};

struct Input {
    name: String,
    text: String,
    /// Where the file lives, so mesh paths resolve as in `capstan lint`.
    path: Option<PathBuf>,
    /// `--package NAME=DIR`s that resolve its `package://` URIs.
    packages: Vec<(String, PathBuf)>,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn python() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CAPSTAN_PYTHON").filter(|p| !p.is_empty()) {
        return Some(PathBuf::from(p));
    }
    let venv = repo().join(".venv/bin/python");
    venv.is_file().then_some(venv)
}

/// `tools/peers/erd_urdfs.py ARGS`' stdout lines.
fn erd_urdfs(py: &Path, args: &[&str]) -> Result<Vec<String>, String> {
    let out = Command::new(py)
        .arg(repo().join("tools/peers/erd_urdfs.py"))
        .args(args)
        .output()
        .map_err(|e| format!("{}: {e}", py.display()))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).trim().to_string());
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect())
}

/// The largest URDF of example-robot-data, by bytes, with its packages.
fn largest_erd() -> Result<Input, String> {
    let py = python().ok_or("no $CAPSTAN_PYTHON and no <repo>/.venv")?;
    let path = erd_urdfs(&py, &[])?
        .into_iter()
        .map(PathBuf::from)
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.len(), p)))
        .max()
        .map(|(_, p)| p)
        .ok_or("erd_urdfs.py listed no file")?;
    let packages = erd_urdfs(&py, &["--packages"])?
        .iter()
        .filter_map(|l| l.split_once('='))
        .map(|(n, d)| (n.to_string(), PathBuf::from(d)))
        .collect();
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let stem = path
        .file_stem()
        .map_or("erd".into(), |s| s.to_string_lossy().into_owned());
    Ok(Input {
        name: format!("erd_{stem}"),
        text,
        path: Some(path),
        packages,
    })
}

fn inputs() -> Vec<Input> {
    // `cargo test --all-targets` runs this binary without `--bench`, and
    // criterion then runs each case once: small robots keep that quick.
    let n = if std::env::args().any(|a| a == "--bench") {
        20_000
    } else {
        500
    };
    let mut v = Vec::new();
    match largest_erd() {
        Ok(i) => v.push(i),
        Err(e) => eprintln!("skipping the example-robot-data case: {e}"),
    }
    v.push(Input {
        name: format!("chain_{n}"),
        text: urdf(&Options::chain(n)),
        path: None,
        packages: Vec::new(),
    });
    v.push(Input {
        name: format!("wide10_{n}"),
        text: urdf(&Options::wide(n, 10)),
        path: None,
        packages: Vec::new(),
    });
    v
}

fn group<'a>(
    c: &'a mut Criterion,
    name: &str,
) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(name);
    // One iteration of the big inputs takes 10–500 ms: few, flat samples
    // keep the whole run within minutes on 2 busy cores.
    g.sampling_mode(SamplingMode::Flat)
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4));
    g
}

fn label(i: &Input) -> String {
    format!("{} ({:.1} MB)", i.name, i.text.len() as f64 / 1e6)
}

fn benches(c: &mut Criterion) {
    let inputs = inputs();
    let opts = ParseOptions::default();

    let mut g = group(c, "xml_parse");
    for i in &inputs {
        let mut sources = SourceMap::new();
        let text = capstan::source::Text::from(i.text.as_str());
        let id = sources.add(i.name.clone(), None, text.clone());
        g.throughput(Throughput::Bytes(i.text.len() as u64));
        g.bench_function(label(i), |b| {
            b.iter_with_large_drop(|| xml::parse(black_box(&text), id, &opts))
        });
    }
    g.finish();

    let mut g = group(c, "urdf_read");
    for i in &inputs {
        let mut sources = SourceMap::new();
        let text = capstan::source::Text::from(i.text.as_str());
        let id = sources.add(i.name.clone(), None, text.clone());
        let Some(doc) = xml::parse(&text, id, &opts).0 else {
            eprintln!("skipping urdf_read on {}: not well-formed", i.name);
            continue;
        };
        g.throughput(Throughput::Bytes(i.text.len() as u64));
        g.bench_function(label(i), |b| {
            b.iter_with_large_drop(|| capstan::urdf::read(black_box(&doc)))
        });
    }
    g.finish();

    // The rules alone, on a file already read (includes U028's stat calls
    // for files with meshes).
    let mut g = group(c, "lint_rules");
    for i in &inputs {
        let mut s = session(i);
        let loaded = s.load_text(i.name.clone(), i.path.clone(), i.text.clone(), false);
        g.throughput(Throughput::Bytes(i.text.len() as u64));
        g.bench_function(label(i), |b| b.iter(|| s.lint(black_box(&loaded))));
    }
    g.finish();

    // What `capstan lint FILE` does after reading the bytes: source map,
    // XML tree, URDF read, every rule, sorted diagnostics.
    let mut g = group(c, "lint_full");
    for i in &inputs {
        g.throughput(Throughput::Bytes(i.text.len() as u64));
        g.bench_function(label(i), |b| {
            b.iter_batched(
                || i.text.clone(),
                |text| {
                    let mut s = session(i);
                    let loaded = s.load_text(i.name.clone(), i.path.clone(), text, false);
                    let diags = s.lint(&loaded);
                    (s, loaded, diags)
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.finish();
}

fn session(i: &Input) -> Session {
    let mut r = PackageResolver::new();
    for (name, dir) in &i.packages {
        r.add_package(name.clone(), dir.clone());
    }
    Session::new(r, Default::default())
}

criterion_group!(lint, benches);
criterion_main!(lint);
