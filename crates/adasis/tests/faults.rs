//! Fault injection at the reconstructor (seeded): frame loss, duplicates, reordering,
//! corrupted payloads and a POSITION outage on the real CG-2 route. No panic; the horizon
//! is correct whenever one is given (truncated where frames may be missing), stale while
//! POSITION is silent, correct again within 1 s of clean data; the diagnostics count each
//! fault as injected.

#[path = "reconstruct_support/mod.rs"]
mod support;

use std::sync::OnceLock;

use rtdas_adasis::reconstruct::PushOutcome;
use rtdas_adasis::{
    decode, ByteOrder, Frame, MessageType, Provider, ProviderConfig, Reconstructor,
    ReconstructorConfig, Unavailable,
};
use rtdas_horizon::Horizon;

use support::{compare, drive, route_horizons};

/// Faults are injected from this time on, s.
const FAULT_FROM_S: f64 = 100.0;
/// ... until this time, s; clean data after.
const FAULT_UNTIL_S: f64 = 160.0;
/// The drive lasts this long at 20 m/s, s.
const DRIVE_S: f64 = 220.0;

/// The CG-2 route horizon (built once).
fn route() -> &'static Horizon {
    static ROUTE: OnceLock<Horizon> = OnceLock::new();
    ROUTE.get_or_init(|| route_horizons().swap_remove(0).1)
}

/// The clean frame stream of the first `DRIVE_S` of the CG-2 at 20 m/s, with the message
/// type of every frame.
fn clean_frames() -> Vec<(f64, Frame, MessageType)> {
    let horizon = route();
    let mut provider = Provider::new(horizon, ProviderConfig::default()).expect("provider");
    let frames = drive(&mut provider, DRIVE_S * 20.0, 20.0, 0.0);
    frames
        .into_iter()
        .map(|timed| {
            let message = decode(&timed.frame.payload, ByteOrder::Motorola).expect("valid");
            (timed.time_s, timed.frame, message.message_type())
        })
        .collect()
}

/// A seeded xorshift64* generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// True with probability `p`.
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
}

/// What a run of the reconstructor over a frame stream showed.
#[derive(Debug, Default)]
struct Run {
    /// Checks with a horizon (all correct, else the run panics).
    correct: usize,
    /// Checks without one, with the first reasons seen.
    unavailable: Vec<(f64, String)>,
    /// The first check time at or after `FAULT_UNTIL_S` with a correct horizon, s.
    recovered_s: Option<f64>,
}

/// Pushes `frames` (in order) and checks the horizon every 0.25 s of frame time.
fn run(name: &str, frames: &[(f64, Frame)]) -> (Reconstructor, Run) {
    run_with(name, frames, ReconstructorConfig::default())
}

/// The reconstructor of a loss-only stream: a 2-bit counter cannot tell a late frame from
/// a new one after a loss, so with no reordering injected the late window is closed and
/// every skipped counter counts as lost.
fn loss_only() -> ReconstructorConfig {
    ReconstructorConfig {
        reorder_window_s: 0.0,
        ..ReconstructorConfig::default()
    }
}

/// [`run`] with a configuration.
fn run_with(
    name: &str,
    frames: &[(f64, Frame)],
    config: ReconstructorConfig,
) -> (Reconstructor, Run) {
    let horizon = route();
    let mut reconstructor = Reconstructor::new(config);
    let mut outcome = Run::default();
    let mut next_check_s = 1.0;
    for (time_s, frame) in frames {
        while *time_s >= next_check_s {
            match reconstructor.path_horizon(next_check_s) {
                Ok(path) => {
                    compare(horizon, &path, 0).unwrap_or_else(|problem| {
                        panic!("{name} at {next_check_s:.2} s: wrong horizon: {problem}")
                    });
                    outcome.correct += 1;
                    if next_check_s >= FAULT_UNTIL_S && outcome.recovered_s.is_none() {
                        outcome.recovered_s = Some(next_check_s);
                    }
                }
                Err(why) => outcome.unavailable.push((next_check_s, why.to_string())),
            }
            next_check_s += 0.25;
        }
        reconstructor.push(*time_s, frame);
    }
    (reconstructor, outcome)
}

/// Asserts that the horizon came back within 1 s of clean data and was available all
/// along outside the faults.
fn check_recovery(name: &str, outcome: &Run) {
    let recovered_s = outcome.recovered_s.expect("recovered");
    assert!(
        recovered_s <= FAULT_UNTIL_S + 1.0,
        "{name}: correct again only at {recovered_s} s"
    );
    for (time_s, why) in &outcome.unavailable {
        assert!(
            (FAULT_FROM_S..=recovered_s).contains(time_s) || *time_s < 2.0,
            "{name}: unavailable at {time_s} s outside the faults: {why}"
        );
    }
    println!(
        "{name}: {} correct checks, {} unavailable during the faults, recovered at {recovered_s} s",
        outcome.correct,
        outcome.unavailable.len()
    );
}

/// Per message type, the frames the counters can see missing when the frames of that type
/// marked `lost` (in stream order) do not arrive: a run of k lost frames shows as k mod 4,
/// except that 3 lost between two identical words (same content, same counter) look like a
/// repeat.
fn expected_gaps(frames: &[(f64, Frame, MessageType)], lost: &[bool], message: MessageType) -> u64 {
    let mut total = 0;
    let mut run = 0u64;
    let mut last_payload = None;
    for ((_, frame, kind), &lost) in frames.iter().zip(lost) {
        if *kind != message {
            continue;
        }
        if lost {
            run += 1;
        } else {
            if !(run % 4 == 3 && last_payload == Some(frame.payload)) {
                total += run % 4;
            }
            last_payload = Some(frame.payload);
            run = 0;
        }
    }
    total
}

fn faulty(time_s: f64) -> bool {
    (FAULT_FROM_S..FAULT_UNTIL_S).contains(&time_s)
}

#[test]
fn ten_percent_frame_loss() {
    let frames = clean_frames();
    let mut rng = Rng(0x5EED_0001);
    let lost: Vec<bool> = frames
        .iter()
        .map(|(time_s, _, _)| faulty(*time_s) && rng.chance(0.10))
        .collect();
    let kept: Vec<(f64, Frame)> = frames
        .iter()
        .zip(&lost)
        .filter(|(_, &lost)| !lost)
        .map(|((time_s, frame, _), _)| (*time_s, *frame))
        .collect();
    let (reconstructor, outcome) = run_with("loss", &kept, loss_only());
    check_recovery("loss", &outcome);
    let diagnostics = reconstructor.diagnostics();
    for message in MessageType::ALL {
        assert_eq!(
            diagnostics.counter_gaps.get(message),
            expected_gaps(&frames, &lost, message),
            "{message}"
        );
    }
    assert_eq!(diagnostics.duplicates.total(), 0);
    assert_eq!(diagnostics.out_of_order.total(), 0);
    assert!(diagnostics.holes_opened > 0 && diagnostics.holes_closed > 0);
    assert!(diagnostics.retransmissions_filled > 0, "{diagnostics:?}");
    println!(
        "loss: {} of {} frames dropped, {:?}",
        lost.iter().filter(|&&lost| lost).count(),
        frames.len(),
        diagnostics
    );
}

#[test]
fn duplicates_are_counted_and_ignored() {
    let frames = clean_frames();
    let mut rng = Rng(0x5EED_0002);
    let mut stream = Vec::new();
    let mut injected = rtdas_adasis::reconstruct::PerType::default();
    for (time_s, frame, message) in &frames {
        stream.push((*time_s, *frame));
        if faulty(*time_s) && rng.chance(0.05) {
            stream.push((*time_s + 1e-5, *frame));
            *injected.slot(*message) += 1;
        }
    }
    let (reconstructor, outcome) = run("duplicates", &stream);
    check_recovery("duplicates", &outcome);
    assert!(outcome.unavailable.iter().all(|(time_s, _)| *time_s < 2.0));
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.duplicates, injected);
    assert_eq!(diagnostics.counter_gaps.total(), 0);
    assert!(injected.total() > 1000);
}

#[test]
fn reordering_within_50_ms() {
    let frames = clean_frames();
    let mut rng = Rng(0x5EED_0003);
    let mut order: Vec<usize> = (0..frames.len()).collect();
    // Swapped neighbours of the same type: one arrives after a later one of its type.
    let mut same_type_swaps = rtdas_adasis::reconstruct::PerType::default();
    let mut swaps = 0;
    let mut index = 0;
    while index + 1 < frames.len() {
        let (time_s, _, message) = frames[index];
        if faulty(time_s) && frames[index + 1].0 - time_s <= 0.05 && rng.chance(0.05) {
            order.swap(index, index + 1);
            swaps += 1;
            if frames[index + 1].2 == message {
                *same_type_swaps.slot(message) += 1;
            }
            index += 2;
        } else {
            index += 1;
        }
    }
    // Arrival times stay in order (the receiver timestamps frames as they come).
    let stream: Vec<(f64, Frame)> = order
        .iter()
        .enumerate()
        .map(|(position, &original)| (frames[position].0, frames[original].1))
        .collect();
    let (reconstructor, outcome) = run("reordering", &stream);
    check_recovery("reordering", &outcome);
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.out_of_order, same_type_swaps, "{diagnostics:?}");
    assert_eq!(diagnostics.counter_gaps.total(), 0);
    assert_eq!(diagnostics.duplicates.total(), 0);
    assert!(same_type_swaps.total() > 100 && swaps > same_type_swaps.total());
}

#[test]
fn corrupted_payloads() {
    let frames = clean_frames();
    let mut rng = Rng(0x5EED_0004);
    let mut stream = Vec::new();
    let (mut bad_types, mut flipped_undecodable, mut flipped) = (0u64, 0u64, 0u64);
    let mut lost = Vec::new();
    for (time_s, frame, _) in &frames {
        let mut frame = *frame;
        let mut corrupted = false;
        if faulty(*time_s) && rng.chance(0.01) {
            // Message type 0 or 7 (byte 0 holds W[63:56] on a Motorola bus).
            let code = if rng.next() % 2 == 0 { 0 } else { 7 };
            frame.payload[0] = (frame.payload[0] & 0x1F) | (code << 5);
            bad_types += 1;
            corrupted = true;
        }
        lost.push(corrupted);
        stream.push((*time_s, frame));
    }
    let (reconstructor, outcome) = run_with("bad type codes", &stream, loss_only());
    check_recovery("bad type codes", &outcome);
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.decode_errors.unsupported_type, bad_types);
    assert_eq!(diagnostics.decode_errors.invalid_code, 0);
    for message in MessageType::ALL {
        assert_eq!(
            diagnostics.counter_gaps.get(message),
            expected_gaps(&frames, &lost, message)
        );
    }

    // Random bit flips: every flipped frame the codec rejects is counted; no panic. (A
    // flip that still decodes is undetectable without an end-to-end check: CAN's CRC is
    // what catches bus errors.)
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    for (index, (time_s, frame, _)) in frames.iter().enumerate() {
        let mut frame = *frame;
        if faulty(*time_s) && rng.chance(0.01) {
            let bit = rng.next() % 64;
            frame.payload[(bit / 8) as usize] ^= 1 << (bit % 8);
            flipped += 1;
            if decode(&frame.payload, ByteOrder::Motorola).is_err() {
                flipped_undecodable += 1;
            }
        }
        let outcome = reconstructor.push(*time_s, &frame);
        if outcome == PushOutcome::DecodeError {
            assert!(decode(&frame.payload, ByteOrder::Motorola).is_err());
        }
        if index % 500 == 0 {
            // Whatever the flips did, asking for a horizon never panics.
            let _ = reconstructor.path_horizon(*time_s);
        }
    }
    let errors = reconstructor.diagnostics().decode_errors;
    assert_eq!(
        errors.unsupported_type + errors.invalid_code,
        flipped_undecodable
    );
    assert!(flipped_undecodable > 0 && flipped > flipped_undecodable);
    println!("bit flips: {flipped} frames flipped, {flipped_undecodable} undecodable, {errors:?}");
}

#[test]
fn position_outage_makes_the_horizon_stale() {
    let frames = clean_frames();
    // No POSITION from 100 s to 103.5 s.
    let (outage_from_s, outage_until_s) = (FAULT_FROM_S, FAULT_FROM_S + 3.5);
    let stream: Vec<(f64, Frame)> = frames
        .iter()
        .filter(|(time_s, _, message)| {
            !(*message == MessageType::Position && (outage_from_s..outage_until_s).contains(time_s))
        })
        .map(|(time_s, frame, _)| (*time_s, *frame))
        .collect();
    let horizon = route();
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut stale_checks = 0;
    let mut recovered_s = None;
    let mut next_check_s = 1.0;
    for (time_s, frame) in &stream {
        while *time_s >= next_check_s {
            let result = reconstructor.path_horizon(next_check_s);
            // The last POSITION came at most 0.1 s before the outage.
            if next_check_s > outage_from_s + 2.0 && next_check_s < outage_until_s {
                assert!(
                    matches!(result, Err(Unavailable::Stale { .. })),
                    "at {next_check_s} s: {result:?}"
                );
                stale_checks += 1;
            } else if next_check_s >= outage_until_s + 0.25 || next_check_s < outage_from_s {
                let path = result.unwrap_or_else(|why| panic!("at {next_check_s} s: {why}"));
                compare(horizon, &path, 0).expect("correct");
                if next_check_s >= outage_until_s && recovered_s.is_none() {
                    recovered_s = Some(next_check_s);
                }
            }
            next_check_s += 0.25;
        }
        reconstructor.push(*time_s, frame);
    }
    assert!(stale_checks >= 5);
    assert!(recovered_s.expect("recovered") <= outage_until_s + 1.0);
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.stale_episodes, 1);
    // 35 POSITIONs missing: 35 mod 4 = 3 show in the counter.
    assert_eq!(diagnostics.counter_gaps.position, 3);
    assert!(reconstructor
        .vehicle_position(outage_until_s + 1.0)
        .is_some());
}
