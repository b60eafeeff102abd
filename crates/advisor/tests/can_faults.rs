//! Fault injection through the whole chain (seeded): frames of a real drive, with 10 %
//! frame loss, duplicates, reordering within 50 ms, corrupted payloads, or POSITION
//! stopping, go through the reconstructor into the advisor. No panic; only `no_advice`
//! while POSITION is silent for more than 2 s; within 1 s of clean data the advice is the
//! clean run's again; the diagnostics count the faults. (The reconstructor's own fault
//! tests, in `crates/adasis/tests/faults.rs`, count each fault exactly.)

mod support;

use rtdas_adasis::provider::{Provider, ProviderConfig, TimedFrame, VehicleState};
use rtdas_adasis::reconstruct::{Diagnostics, Reconstructor, ReconstructorConfig};
use rtdas_adasis::Frame;
use rtdas_advisor::{Advisor, AdvisorSettings, Advisory, CanAdvisor};
use rtdas_planner::drive::{advised_drive, DriveSettings};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::synthetic::XorShift;
use rtdas_planner::{DecelerationModelKind, Planner};

use support::{andorra_route_horizons, hybrid};

/// Faults from this time, s ...
const FAULT_FROM_S: f64 = 60.0;
/// ... to this time, s; clean data after.
const FAULT_UNTIL_S: f64 = 120.0;
/// The drive is cut here, s.
const DRIVE_S: f64 = 200.0;
/// Advice must be the clean run's again this soon after clean data, s.
const RECOVERY_S: f64 = 1.0;
const AGREEMENT_M: f64 = 5.0;

/// A wheel speed reading: time, s, and speed, m/s.
type WheelSpeed = (f64, f64);

/// The clean frames of the first `DRIVE_S` of the hybrid's advised drive from Andorra la
/// Vella to Sant Julià de Lòria, and the wheel speeds.
fn clean_drive(planner: &Planner) -> (Vec<TimedFrame>, Vec<WheelSpeed>) {
    let horizon = andorra_route_horizons(&["andorra-la-vella--sant-julia-de-loria"]).remove(0);
    let plan = planner.plan(&horizon);
    let drive = advised_drive(
        &plan,
        DriveSettings {
            period_s: 0.05,
            ..DriveSettings::default()
        },
    );
    let mut provider = Provider::new(&horizon, ProviderConfig::default()).expect("provider");
    let mut frames = Vec::new();
    let mut speeds = Vec::new();
    for sample in drive.iter().take_while(|sample| sample.time_s <= DRIVE_S) {
        provider
            .step(
                VehicleState {
                    time_s: sample.time_s,
                    offset_m: sample.offset_m,
                    speed_mps: sample.speed_mps,
                },
                &mut frames,
            )
            .expect("provider step");
        speeds.push((sample.time_s, sample.speed_mps));
    }
    (frames, speeds)
}

fn in_window(time_s: f64) -> bool {
    (FAULT_FROM_S..FAULT_UNTIL_S).contains(&time_s)
}

/// The advisory current after each 0.1 s tick, and the diagnostics, of one run.
fn run(
    planner: &Planner,
    frames: &[TimedFrame],
    speeds: &[WheelSpeed],
) -> (Vec<(f64, Advisory)>, Diagnostics) {
    let advisor = Advisor::new(planner.clone(), AdvisorSettings::default()).expect("advisor");
    let mut chain = CanAdvisor::new(Reconstructor::new(ReconstructorConfig::default()), advisor);
    let mut timeline = Vec::new();
    let (mut next_tick, mut speed_index) = (1u64, 0usize);
    let mut clock_s: f64 = 0.0;
    for timed in frames {
        // Reordered frames arrive late: the receiver's clock never goes back.
        let time_s = timed.time_s.max(clock_s);
        loop {
            let tick_s = next_tick as f64 * 0.1;
            let speed = speeds
                .get(speed_index)
                .filter(|&&(at_s, _)| at_s < time_s && at_s <= tick_s);
            if let Some(&(at_s, speed_mps)) = speed {
                chain.vehicle_speed(at_s.max(clock_s), speed_mps);
                speed_index += 1;
            } else if tick_s < time_s {
                chain.tick(tick_s);
                timeline.push((tick_s, chain.advisor().current().clone()));
                next_tick += 1;
            } else {
                break;
            }
        }
        chain.frame(time_s, &timed.frame);
        clock_s = time_s;
    }
    (timeline, *chain.diagnostics())
}

/// Whether two advisories give the driver the same advice: what the driver sees, distances
/// from the vehicle, within 5 m. (Path offsets are the receiver's own coordinates: after a
/// corrupted POSITION offset the reconstructor may unwrap into another 8191 m period, which
/// shifts every offset and changes no distance.)
fn same_advice(a: &Advisory, b: &Advisory) -> bool {
    match (a, b) {
        (Advisory::ReleaseGas(a), Advisory::ReleaseGas(b)) => {
            (a.distance_to_release_m - b.distance_to_release_m).abs() <= AGREEMENT_M
                && (a.critical_distance_m - b.critical_distance_m).abs() <= AGREEMENT_M
                && a.due == b.due
        }
        (Advisory::BrakeNeeded(_), Advisory::BrakeNeeded(_))
        | (Advisory::Clear(_), Advisory::Clear(_)) => true,
        (Advisory::NoAdvice(a), Advisory::NoAdvice(b)) => a.reason == b.reason,
        _ => false,
    }
}

/// One fault: its name and how it changes the frames inside the window.
struct Fault {
    name: &'static str,
    inject: fn(&mut XorShift, Vec<TimedFrame>) -> Vec<TimedFrame>,
    check: fn(&Diagnostics, &Diagnostics),
}

fn is_position(frame: &Frame) -> bool {
    frame.payload[0] >> 5 == 1 // Motorola: the message type is the top 3 bits of byte 0
}

const FAULTS: [Fault; 5] = [
    Fault {
        name: "10 % frame loss",
        inject: |rng, frames| {
            frames
                .into_iter()
                .filter(|f| !in_window(f.time_s) || rng.next_unit() >= 0.1)
                .collect()
        },
        check: |clean, faulty| {
            assert!(
                faulty.counter_gaps.total() > clean.counter_gaps.total() + 1000,
                "{:?}",
                faulty.counter_gaps
            )
        },
    },
    Fault {
        name: "duplicates",
        inject: |rng, frames| {
            frames
                .into_iter()
                .flat_map(|f| {
                    let twice = in_window(f.time_s) && rng.next_unit() < 0.1;
                    std::iter::repeat(f).take(if twice { 2 } else { 1 })
                })
                .collect()
        },
        check: |clean, faulty| {
            assert!(
                faulty.duplicates.total() > clean.duplicates.total() + 1000,
                "{:?}",
                faulty.duplicates
            )
        },
    },
    Fault {
        name: "reordering within 50 ms",
        inject: |rng, frames| {
            let mut delayed: Vec<TimedFrame> = frames
                .into_iter()
                .map(|mut f| {
                    if in_window(f.time_s) {
                        f.time_s += rng.uniform(0.0, 0.05);
                    }
                    f
                })
                .collect();
            delayed.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
            delayed
        },
        check: |clean, faulty| {
            assert!(
                faulty.out_of_order.total() > clean.out_of_order.total() + 100,
                "{:?}",
                faulty.out_of_order
            )
        },
    },
    Fault {
        name: "corrupted payloads",
        inject: |rng, frames| {
            frames
                .into_iter()
                .map(|mut f| {
                    if in_window(f.time_s) && rng.next_unit() < 0.05 {
                        let bit = (rng.next_unit() * 64.0) as usize % 64;
                        f.frame.payload[bit / 8] ^= 1 << (bit % 8);
                    }
                    f
                })
                .collect()
        },
        check: |clean, faulty| {
            let noticed = |d: &Diagnostics| {
                d.decode_errors.invalid_code
                    + d.decode_errors.unsupported_type
                    + d.counter_gaps.total()
                    + d.retransmissions_corrected
                    + d.ignored
            };
            assert!(noticed(faulty) > noticed(clean) + 100, "{faulty:?}");
        },
    },
    Fault {
        name: "POSITION stopping for 5 s",
        inject: |_, frames| {
            frames
                .into_iter()
                .filter(|f| {
                    !(is_position(&f.frame)
                        && (FAULT_FROM_S..FAULT_FROM_S + 5.0).contains(&f.time_s))
                })
                .collect()
        },
        check: |clean, faulty| assert_eq!(faulty.stale_episodes, clean.stale_episodes + 1),
    },
];

#[test]
fn faults_give_no_wrong_advice_when_stale_and_the_clean_advice_within_a_second() {
    let planner = Planner::new(
        &hybrid(),
        DriverStyle::normal(),
        DecelerationModelKind::ExactRegen,
    )
    .expect("planner");
    let (frames, speeds) = clean_drive(&planner);
    let (clean, clean_diagnostics) = run(&planner, &frames, &speeds);
    let releases = clean
        .iter()
        .filter(|(t, a)| in_window(*t) && matches!(a, Advisory::ReleaseGas(_)))
        .count();
    assert!(
        releases > 20,
        "the fault window holds advice to lose ({releases} release_gas ticks)"
    );
    for (index, fault) in FAULTS.iter().enumerate() {
        let mut rng = XorShift::new(0x5eed + index as u64);
        let faulty_frames = (fault.inject)(&mut rng, frames.clone());
        let (faulty, diagnostics) = run(&planner, &faulty_frames, &speeds);
        (fault.check)(&clean_diagnostics, &diagnostics);
        let mut recovered_ticks = 0;
        for ((time_s, clean_advice), (_, advice)) in clean.iter().zip(&faulty) {
            if fault.name.starts_with("POSITION")
                && (FAULT_FROM_S + 2.2..FAULT_FROM_S + 5.0).contains(time_s)
            {
                assert!(
                    matches!(advice, Advisory::NoAdvice(_)),
                    "{}: advice at {time_s:.1} s while POSITION is silent: {advice:?}",
                    fault.name
                );
            }
            if *time_s >= FAULT_UNTIL_S + RECOVERY_S {
                recovered_ticks += 1;
                assert!(
                    same_advice(clean_advice, advice),
                    "{}: at {time_s:.1} s the advice is {advice:?}, clean {clean_advice:?}",
                    fault.name
                );
            }
        }
        assert!(
            recovered_ticks > 500,
            "{}: {recovered_ticks} ticks compared after recovery",
            fault.name
        );
    }
}
