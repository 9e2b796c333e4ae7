//! Times `urdf::read` alone (issue 14, the reader's row): the file is
//! parsed once, then read `REPS` times; prints the fastest and the median
//! read and the sizes of the model's records.
//!
//! `cargo run --release --example urdf_read -- FILE [REPS]`

use capstan::model::{
    Collision, Geometry, Inertial, Joint, Limit, Link, Material, MaterialRef, Num, Pose, Visual,
};
use capstan::source::FileId;
use std::process::ExitCode;
use std::time::Instant;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: urdf_read FILE [REPS]");
        return ExitCode::from(2);
    };
    let reps: usize = args.next().and_then(|r| r.parse().ok()).unwrap_or(9);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => capstan::source::Text::from(t),
        Err(e) => {
            eprintln!("urdf_read: {path}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let opts = capstan::xml::ParseOptions::default();
    let (Some(doc), _) = capstan::xml::parse(&text, FileId::new(0), &opts) else {
        eprintln!("urdf_read: {path}: not well-formed");
        return ExitCode::FAILURE;
    };
    let mut times = Vec::with_capacity(reps);
    let mut links = 0;
    for _ in 0..reps {
        let t = Instant::now();
        let (robot, diags) = capstan::urdf::read(&doc);
        times.push(t.elapsed().as_secs_f64() * 1e3);
        links = robot.links.len();
        drop((robot, diags));
    }
    times.sort_by(f64::total_cmp);
    let median = times.get(times.len() / 2).copied().unwrap_or(0.0);
    let min = times.first().copied().unwrap_or(0.0);
    println!("read: min {min:.2} ms, median {median:.2} ms over {reps} ({links} links)");
    println!(
        "sizes: Link {} Joint {} Visual {} Collision {} Inertial {} Pose {} Material {}",
        size_of::<Link>(),
        size_of::<Joint>(),
        size_of::<Visual>(),
        size_of::<Collision>(),
        size_of::<Inertial>(),
        size_of::<Pose>(),
        size_of::<Material>()
    );
    println!(
        "sizes: Geometry {} MaterialRef {} Limit {} Num {}",
        size_of::<Geometry>(),
        size_of::<MaterialRef>(),
        size_of::<Limit>(),
        size_of::<Num>()
    );
    ExitCode::SUCCESS
}
