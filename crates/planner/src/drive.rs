//! A drive that honours a plan: positions and speeds over time, for rigs and round trips
//! (the ADASIS provider needs a moving vehicle; the advisor's tests need one that follows
//! the advice).
//!
//! The speed at each offset is the plan's profile (the cruise speed where nothing ahead
//! demands less, the deceleration profile before critical points), limited going forwards
//! by a constant acceleration after slower stretches, and never below a creep speed (so a
//! drive rolls through a stop at walking pace instead of standing there for ever). Between
//! profile points the square of the speed is interpolated linearly in distance, which is
//! exact for constant deceleration or acceleration. This is kinematics, not a powertrain:
//! the simulator drives vehicles; this drives a position sensor.

use serde::Serialize;

use crate::plan::Plan;

/// How the drive is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSettings {
    /// Acceleration after slower stretches, m/s² (positive).
    pub acceleration_mps2: f64,
    /// Lowest speed of the drive, m/s (positive): stops are passed at this speed.
    pub creep_speed_mps: f64,
    /// Time between samples, s (positive).
    pub period_s: f64,
}

impl Default for DriveSettings {
    /// 1 m/s², 1 m/s creep, 10 Hz.
    fn default() -> Self {
        DriveSettings {
            acceleration_mps2: 1.0,
            creep_speed_mps: 1.0,
            period_s: 0.1,
        }
    }
}

/// One sample of a drive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveSample {
    /// Time since the start of the drive, s.
    pub time_s: f64,
    /// Distance from the start of the horizon, m.
    pub offset_m: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// The drive along the whole of `plan`'s horizon, from its start at the creep speed to its
/// end, one sample per `settings.period_s` (the last sample at the end). Settings that are
/// not positive and finite give an empty drive.
pub fn advised_drive(plan: &Plan, settings: DriveSettings) -> Vec<DriveSample> {
    let valid = |value: f64| value.is_finite() && value > 0.0;
    if !(valid(settings.acceleration_mps2)
        && valid(settings.creep_speed_mps)
        && valid(settings.period_s))
        || plan.profile.is_empty()
    {
        return Vec::new();
    }
    let creep_sq = settings.creep_speed_mps * settings.creep_speed_mps;
    // At each profile point: the squared profile speed, and the squared speed the drive can
    // have there, limited by the acceleration going forwards. Between points the drive is
    // the lower of the interpolated profile and the ramp from the previous point; the creep
    // floor applies last, so the drive stays at or under the profile wherever the profile
    // is above the creep speed.
    let acceleration = settings.acceleration_mps2;
    let offsets_m: Vec<f64> = plan.profile.iter().map(|point| point.offset_m).collect();
    let profile_sq: Vec<f64> = plan
        .profile
        .iter()
        .map(|p| p.speed_mps * p.speed_mps)
        .collect();
    let mut reachable_sq = Vec::with_capacity(profile_sq.len());
    for (index, &sq) in profile_sq.iter().enumerate() {
        let ramp = match index.checked_sub(1) {
            Some(before) => {
                reachable_sq[before] + 2.0 * acceleration * (offsets_m[index] - offsets_m[before])
            }
            None => creep_sq,
        };
        reachable_sq.push(sq.min(ramp));
    }
    let end_m = *offsets_m.last().expect("profile is not empty");
    let speed_at = |index: &mut usize, offset_m: f64| -> f64 {
        while *index + 1 < offsets_m.len() && offsets_m[*index + 1] <= offset_m {
            *index += 1;
        }
        let from = *index;
        let profile = match offsets_m.get(from + 1) {
            Some(&to) if to > offsets_m[from] => {
                let share = (offset_m - offsets_m[from]) / (to - offsets_m[from]);
                profile_sq[from] + (profile_sq[from + 1] - profile_sq[from]) * share
            }
            _ => profile_sq[from],
        };
        let ramp = reachable_sq[from] + 2.0 * acceleration * (offset_m - offsets_m[from]);
        profile.min(ramp).max(creep_sq).sqrt()
    };
    let mut samples = Vec::new();
    let mut index = 0;
    let mut offset_m = offsets_m[0];
    let mut step = 0u64;
    loop {
        let speed_mps = speed_at(&mut index, offset_m);
        samples.push(DriveSample {
            time_s: step as f64 * settings.period_s,
            offset_m,
            speed_mps,
        });
        if offset_m >= end_m {
            return samples;
        }
        offset_m = (offset_m + speed_mps * settings.period_s).min(end_m);
        step += 1;
    }
}
