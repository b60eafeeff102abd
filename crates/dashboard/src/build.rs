//! Building a replay from a horizon: plan → advised drive → ADASIS v2 provider frames →
//! [`CanAdvisor`] (reconstructor and advisor), so the samples carry what the real-time
//! advisor says on the bus, not what the plan says.
//!
//! The chain is fed as a car would feed it, in time order: the provider's frames, the
//! wheel speed at every drive sample (the advisor takes the freshest speed; POSITION
//! carries speed in 0.2 m/s steps only), and a tick every `sample_period_s`; after each
//! tick the advisor's current advisory is sampled with the drive's position and speed.

use rtdas_adasis::provider::{Provider, ProviderConfig, ProviderError, TimedFrame, VehicleState};
use rtdas_adasis::reconstruct::{Reconstructor, ReconstructorConfig};
use rtdas_advisor::{Advisor, AdvisorSettings, CanAdvisor, SettingsError};
use rtdas_horizon::Horizon;
use rtdas_planner::drive::{advised_drive, DriveSample, DriveSettings};
use rtdas_planner::{Plan, Planner};
use thiserror::Error;

use crate::replay::{
    CriticalMark, CruiseStep, ProfileMark, ReleaseMark, Replay, ReplayHeader, Sample,
    REPLAY_FORMAT, REPLAY_VERSION,
};

/// How a replay is made.
#[derive(Debug, Clone, PartialEq)]
pub struct BuildSettings {
    /// The advised drive (its `period_s` is the wheel-speed rate; 20 Hz by default, twice
    /// the POSITION rate, as `rtdas adasis encode` drives).
    pub drive: DriveSettings,
    /// The ADASIS v2 provider.
    pub provider: ProviderConfig,
    /// The reconstructor (its byte order must be the provider's).
    pub reconstructor: ReconstructorConfig,
    /// The advisor.
    pub advisor: AdvisorSettings,
    /// Time between samples (and advisor ticks), s.
    pub sample_period_s: f64,
}

impl Default for BuildSettings {
    /// A 20 Hz drive at 1 m/s² after slow stretches, the provider's and reconstructor's
    /// defaults (Motorola byte order both), the advisor's defaults, 10 Hz samples.
    fn default() -> Self {
        BuildSettings {
            drive: DriveSettings {
                period_s: 0.05,
                ..DriveSettings::default()
            },
            provider: ProviderConfig::default(),
            reconstructor: ReconstructorConfig::default(),
            advisor: AdvisorSettings::default(),
            sample_period_s: 0.1,
        }
    }
}

/// What the replay is of, for people.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReplaySource<'a> {
    /// What was driven.
    pub label: &'a str,
    /// The vehicle.
    pub vehicle: &'a str,
    /// The map data's attribution, if the horizon comes from a map.
    pub attribution: Option<&'a str>,
}

/// Why a replay could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BuildError {
    /// The provider does not accept the horizon or the drive.
    #[error("ADASIS provider: {0}")]
    Provider(#[from] ProviderError),
    /// An advisor setting is out of range.
    #[error(transparent)]
    Advisor(#[from] SettingsError),
    /// The sample period is not a positive, finite number.
    #[error("sample_period_s = {0}: must be a finite number above 0")]
    SamplePeriod(f64),
    /// The drive is empty (drive settings not positive, or an empty profile).
    #[error("the advised drive is empty: drive settings must be positive and finite")]
    EmptyDrive,
}

/// Builds the replay of the advised drive along `horizon` for `planner`'s vehicle and
/// style, the advisories coming through the whole CAN chain.
pub fn build_replay(
    horizon: &Horizon,
    planner: &Planner,
    source: ReplaySource<'_>,
    settings: &BuildSettings,
) -> Result<Replay, BuildError> {
    let period_s = settings.sample_period_s;
    if !(period_s.is_finite() && period_s > 0.0) {
        return Err(BuildError::SamplePeriod(period_s));
    }
    let plan = planner.plan(horizon);
    let drive = advised_drive(&plan, settings.drive);
    let Some(end_s) = drive.last().map(|sample| sample.time_s) else {
        return Err(BuildError::EmptyDrive);
    };
    let frames = provider_frames(horizon, &drive, settings.provider.clone())?;
    let advisor = Advisor::new(planner.clone(), settings.advisor)?;
    let mut chain = CanAdvisor::new(Reconstructor::new(settings.reconstructor.clone()), advisor);
    let mut samples = Vec::with_capacity((end_s / period_s) as usize + 2);
    let (mut next_frame, mut next_speed) = (0, 0);
    let mut tick = 0u64;
    loop {
        let now_s = tick as f64 * period_s;
        // Wheel speeds and frames up to this tick, in time order (a speed before a frame
        // of the same time).
        loop {
            let speed_s = drive.get(next_speed).map(|sample| sample.time_s);
            let frame_s = frames.get(next_frame).map(|frame| frame.time_s);
            match (speed_s, frame_s) {
                (Some(at_s), frame) if at_s <= now_s && frame.map_or(true, |f| at_s <= f) => {
                    chain.vehicle_speed(at_s, drive[next_speed].speed_mps);
                    next_speed += 1;
                }
                (_, Some(at_s)) if at_s <= now_s => {
                    chain.frame(at_s, &frames[next_frame].frame);
                    next_frame += 1;
                }
                _ => break,
            }
        }
        chain.tick(now_s);
        // The drive sample at this time (the drive is evenly sampled; its times and the
        // ticks' are multiples of their periods, computed apart).
        let at = (now_s / settings.drive.period_s).round() as usize;
        let vehicle = drive[at.min(drive.len() - 1)];
        samples.push(Sample {
            time_s: now_s,
            offset_m: vehicle.offset_m,
            speed_mps: vehicle.speed_mps,
            advisory: chain.advisor().current().clone(),
        });
        if now_s >= end_s {
            break;
        }
        tick += 1;
    }
    Ok(Replay {
        header: header(horizon, &plan, source),
        samples,
    })
}

/// The provider's frames for the drive, in transmission order.
fn provider_frames(
    horizon: &Horizon,
    drive: &[DriveSample],
    config: ProviderConfig,
) -> Result<Vec<TimedFrame>, ProviderError> {
    let mut provider = Provider::new(horizon, config)?;
    let mut frames = Vec::new();
    for sample in drive {
        provider.step(
            VehicleState {
                time_s: sample.time_s,
                offset_m: sample.offset_m,
                speed_mps: sample.speed_mps,
            },
            &mut frames,
        )?;
    }
    frames.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    Ok(frames)
}

/// The header: the plan's profile, cruise steps, critical and release points.
pub fn header(horizon: &Horizon, plan: &Plan, source: ReplaySource<'_>) -> ReplayHeader {
    let mut cruise: Vec<CruiseStep> = Vec::new();
    for (index, &speed_mps) in plan.cruise_speed_mps.iter().enumerate() {
        if cruise
            .last()
            .map_or(true, |step| step.speed_mps != speed_mps)
        {
            cruise.push(CruiseStep {
                from_m: horizon.segment_start_m(index),
                speed_mps,
            });
        }
    }
    ReplayHeader {
        format: REPLAY_FORMAT.to_owned(),
        version: REPLAY_VERSION,
        label: source.label.to_owned(),
        vehicle: source.vehicle.to_owned(),
        attribution: source.attribution.map(str::to_owned),
        length_m: horizon.length_m(),
        profile: plan
            .profile
            .iter()
            .map(|point| ProfileMark {
                offset_m: point.offset_m,
                speed_mps: point.speed_mps,
                mode: point.mode,
            })
            .collect(),
        cruise,
        critical_points: plan
            .critical_points
            .iter()
            .map(|point| CriticalMark {
                offset_m: point.offset_m,
                speed_mps: point.speed_mps,
                kind: point.kind,
                reason: point.reason.clone(),
            })
            .collect(),
        release_points: plan
            .release_points
            .iter()
            .map(|point| ReleaseMark {
                offset_m: point.offset_m,
                speed_mps: point.speed_mps,
                critical_offset_m: point.critical_offset_m,
            })
            .collect(),
    }
}
