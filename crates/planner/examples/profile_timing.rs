//! Times the backward pass over the benchmark's synthetic horizon per model, for quick
//! checks and `perf record` / `valgrind --tool=callgrind` (the criterion benchmark gives
//! the reference figures).
//!
//! Run: `cargo run --release -p rtdas-planner --example profile_timing [MODEL]`, with
//! `RTDAS_SEGMENTS` (default 1,000,000), `RTDAS_CRITICAL_POINTS` (default one per 100
//! segments, the benchmark's density) and `RTDAS_REPETITIONS` (default 20). Varying the
//! critical points' density separates the cost of a coasting segment from a cruising one
//! (`docs/benchmarks.md`, eighth session).

#[path = "../tests/support/shipped.rs"]
mod shipped;

use std::time::Instant;

use rtdas_planner::profile::BackwardPass;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::synthetic::SyntheticHorizon;
use rtdas_planner::{Planner, ProfileMode};

/// The count in the environment variable `name` (at least `minimum`), `default` if it is
/// unset.
fn setting(name: &str, default: usize, minimum: usize) -> Result<usize, String> {
    let count = match std::env::var(name) {
        Err(std::env::VarError::NotPresent) => return Ok(default),
        Err(std::env::VarError::NotUnicode(text)) => {
            return Err(format!("{name}: {text:?} is not a count"))
        }
        Ok(text) => text
            .parse::<usize>()
            .map_err(|error| format!("{name}: {text:?} is not a count ({error})"))?,
    };
    if count < minimum {
        return Err(format!("{name}: {count} is below the minimum {minimum}"));
    }
    Ok(count)
}

fn main() {
    let settings = setting("RTDAS_SEGMENTS", 1_000_000, 1).and_then(|segments| {
        Ok((
            segments,
            setting("RTDAS_CRITICAL_POINTS", segments / 100, 0)?,
            setting("RTDAS_REPETITIONS", 20, 1)?,
        ))
    });
    let (segments, critical_points, repetitions) = match settings {
        Ok(settings) => settings,
        Err(error) => {
            eprintln!("{error}");
            std::process::exit(2);
        }
    };
    let synthetic = SyntheticHorizon::generate(segments, critical_points, 0x5eed);
    let only = std::env::args().nth(1);
    for (vehicle, model) in shipped::shipped_models() {
        if only.as_deref().is_some_and(|name| name != model.name()) {
            continue;
        }
        let planner = match Planner::new(&vehicle, DriverStyle::normal(), model) {
            Ok(planner) => planner,
            Err(error) => return eprintln!("{error}"),
        };
        let mut buffers = BackwardPass::default();
        let mut times_s = Vec::with_capacity(repetitions);
        let mut releases = 0;
        for _ in 0..repetitions {
            let start = Instant::now();
            releases = synthetic.plan_into(&planner, &mut buffers).len();
            times_s.push(start.elapsed().as_secs_f64());
        }
        times_s.sort_by(f64::total_cmp);
        let best_s = times_s.first().copied().unwrap_or(f64::NAN);
        let median_s = times_s.get(times_s.len() / 2).copied().unwrap_or(f64::NAN);
        let cruise = buffers
            .points
            .as_slice()
            .iter()
            .filter(|point| point.mode == ProfileMode::Cruise)
            .count();
        println!(
            "{:<18} best of {repetitions}: {:7.2} ms, median {:7.2} ms  ({} points, {cruise} cruise; {releases} release points)",
            model.name(),
            best_s * 1e3,
            median_s * 1e3,
            buffers.points.len()
        );
    }
}
