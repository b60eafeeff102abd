//! Criterion benchmarks of the reconstructor on a realistic provider-generated frame
//! stream: rtdas's provider (default configuration, retransmission on) driving a synthetic
//! 40 km mountain road at 20 m/s (building the real CG-2 needs the OSM import, too slow
//! for a benchmark's setup) with the CG-2's character: curvature changing at every 5 m
//! segment, slope at most of them, a speed-limit or
//! form change every ~400 m, a point feature every ~150 m, a junction turn every ~2 km,
//! about 5 side roads per km (each a STUB with a sub-path).
//!
//! * `push`: decode + reconstruct per frame (throughput in frames), both byte orders.
//! * `path_horizon_8km`: building the 8 km `PathHorizon` once (what the advisor asks for
//!   when the revision changed).
//!
//! Run: `cargo bench -p rtdas-adasis --bench reconstruct`.

#![allow(missing_docs)] // criterion's macros generate undocumented items

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use rtdas_adasis::{
    ByteOrder, Frame, Provider, ProviderConfig, Reconstructor, ReconstructorConfig, VehicleState,
};
use rtdas_horizon::{Horizon, PointFeature, PointKind, RoadForm, Segment, SegmentFlags};

/// A deterministic xorshift generator of numbers in [0, 1).
fn generator(mut state: u64) -> impl FnMut() -> f64 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A deterministic winding mountain road of `length_m` in 5 m segments.
fn mountain_road(length_m: f64) -> Horizon {
    let mut next = generator(0x9E37_79B9_7F4A_7C15);
    // Side roads from a generator of their own, so the road is the same with or without.
    let mut side = generator(0xD1B5_4A32_D192_ED03);
    let count = (length_m / 5.0) as usize;
    let mut segments = Vec::with_capacity(count);
    let mut points = Vec::new();
    let (mut curvature, mut slope, mut limit_kmh, mut form) =
        (0.0f64, 0.0f64, 50.0, RoadForm::Normal);
    for index in 0..count {
        let offset_m = index as f64 * 5.0;
        curvature = (curvature + (next() - 0.5) * 0.004).clamp(-0.05, 0.05);
        if next() < 0.6 {
            slope = (slope + (next() - 0.5) * 0.6).clamp(-9.0, 9.0);
        }
        if next() < 0.0125 {
            limit_kmh = [30.0, 50.0, 60.0, 70.0, 90.0][(next() * 5.0) as usize % 5];
            form = if next() < 0.1 {
                RoadForm::Roundabout
            } else {
                RoadForm::Normal
            };
        }
        if next() < 0.033 {
            let kind = [
                PointKind::PedestrianCrossing,
                PointKind::GiveWay,
                PointKind::TrafficSignals,
            ][(next() * 3.0) as usize % 3];
            points.push(PointFeature { offset_m, kind });
        }
        if next() < 0.0025 {
            points.push(PointFeature {
                offset_m,
                kind: PointKind::JunctionTurn {
                    turn_angle_deg: (next() - 0.5) * 300.0,
                },
            });
        }
        // About 5 side roads per km (the bundled routes have 4.4 to 5.8), one or two per
        // node, any class and angle.
        if side() < 0.022 {
            for _ in 0..1 + usize::from(side() < 0.1) {
                points.push(PointFeature {
                    offset_m,
                    kind: PointKind::SideRoad {
                        turn_angle_deg: 179.0 - side() * 358.0,
                        functional_road_class: 1 + (side() * 6.0) as u8 % 6,
                        road_form: [RoadForm::Normal, RoadForm::SlipRoad, RoadForm::Service]
                            [(side() * 3.0) as usize % 3],
                    },
                });
            }
        }
        segments.push(
            Segment::straight(5.0)
                .with_curvature_per_m(curvature)
                .with_slope_percent(slope)
                .with_speed_limit_mps(Some(limit_kmh / 3.6))
                .with_road_form(form)
                .with_flags(SegmentFlags::default()),
        );
    }
    points.push(PointFeature {
        offset_m: count as f64 * 5.0,
        kind: PointKind::EndOfRoute,
    });
    Horizon::new(segments, points).expect("valid road")
}

/// The provider's frames for the whole road at 20 m/s.
fn stream(road: &Horizon, order: ByteOrder) -> Vec<(f64, Frame)> {
    let config = ProviderConfig {
        byte_order: order,
        ..ProviderConfig::default()
    };
    let mut provider = Provider::new(road, config).expect("provider");
    let counts = provider.planned_counts();
    // 204 side roads, 13 of them where all 55 sub-path indices are in use (SubPathIdx 5).
    assert!(counts.side_road > 150, "side roads: {counts:?}");
    let mut frames = Vec::new();
    let steps = (road.length_m() / 20.0 / 0.1) as usize;
    for step in 0..=steps {
        let time_s = step as f64 * 0.1;
        provider
            .step(
                VehicleState {
                    time_s,
                    offset_m: (time_s * 20.0).min(road.length_m()),
                    speed_mps: 20.0,
                },
                &mut frames,
            )
            .expect("state");
    }
    frames
        .into_iter()
        .map(|timed| (timed.time_s, timed.frame))
        .collect()
}

fn push(criterion: &mut Criterion) {
    let road = mountain_road(40_000.0);
    let mut group = criterion.benchmark_group("reconstruct_push");
    for order in [ByteOrder::Motorola, ByteOrder::Intel] {
        let frames = stream(&road, order);
        group.throughput(Throughput::Elements(frames.len() as u64));
        group.sample_size(10);
        group.bench_function(format!("{order:?}"), |bencher| {
            bencher.iter_batched_ref(
                || {
                    Reconstructor::new(ReconstructorConfig {
                        byte_order: order,
                        ..ReconstructorConfig::default()
                    })
                },
                |reconstructor| {
                    for (time_s, frame) in &frames {
                        reconstructor.push(*time_s, black_box(frame));
                    }
                    reconstructor.revision()
                },
                BatchSize::LargeInput,
            );
        });
    }
    group.finish();
}

fn path_horizon(criterion: &mut Criterion) {
    let road = mountain_road(40_000.0);
    let frames = stream(&road, ByteOrder::Motorola);
    // Stop half way: a full 8 km horizon ahead.
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut now_s = 0.0;
    for (time_s, frame) in frames.iter().take_while(|(time_s, _)| *time_s < 1000.0) {
        reconstructor.push(*time_s, frame);
        now_s = *time_s;
    }
    let built = reconstructor.path_horizon(now_s).expect("horizon");
    assert!(built.horizon.length_m() > 8000.0);
    let mut group = criterion.benchmark_group("reconstruct_path_horizon");
    group.bench_function(
        format!("8km_{}_segments", built.horizon.segments().len()),
        |bencher| {
            bencher.iter(|| {
                reconstructor
                    .path_horizon(black_box(now_s))
                    .map(|path| path.revision)
            })
        },
    );
    group.finish();
}

criterion_group!(benches, push, path_horizon);
criterion_main!(benches);
