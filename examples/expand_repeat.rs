//! Expands one xacro file N times in one process, for profiling the
//! expander without process start-up (`perf record` on this, not on N runs
//! of `capstan expand`): `expand_repeat FILE N`. Packages are found as
//! `capstan expand` finds them, by their folder under the working directory.
use capstan::source::{PackageResolver, SourceMap};
use capstan::xacro::expand::{ExpandOptions, expand_file};
use std::path::PathBuf;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let file = PathBuf::from(args.next().expect("FILE"));
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(100);
    let mut resolver = PackageResolver::new();
    if let Ok(v) = std::env::var("ROS_PACKAGE_PATH") {
        resolver.set_ros_package_path(&v);
    }
    let opts = ExpandOptions {
        document: false,
        ..ExpandOptions::default()
    };
    let t = Instant::now();
    let mut bytes = 0;
    for _ in 0..n {
        let mut sources = SourceMap::new();
        let x = expand_file(&file, &mut sources, &resolver, &opts);
        bytes += x.text.map_or(0, |t| t.len());
    }
    let per = t.elapsed().as_secs_f64() / n as f64;
    println!("{n} expansions, {:.3} ms each, {bytes} bytes", per * 1e3);
}
