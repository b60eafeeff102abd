//! Reading the user's files, with errors that name the file.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};
use rtdas_horizon::Horizon;
use rtdas_planner::style::DriverStyle;
use rtdas_simulator::TimeCycle;
use rtdas_vehicle::Vehicle;

fn read(path: &Path, what: &str) -> Result<String> {
    fs::read_to_string(path).with_context(|| format!("cannot read {what} file {}", path.display()))
}

/// Loads and validates a horizon file.
pub fn horizon(path: &Path) -> Result<Horizon> {
    let text = read(path, "horizon")?;
    Horizon::from_json_str(&text)
        .with_context(|| format!("invalid horizon file {}", path.display()))
}

/// Loads and validates a vehicle file.
pub fn vehicle(path: &Path) -> Result<Vehicle> {
    let text = read(path, "vehicle")?;
    Vehicle::from_toml_str(&text)
        .with_context(|| format!("invalid vehicle file {}", path.display()))
}

/// A built-in style by name, or a style file.
pub fn style(name_or_path: &str) -> Result<DriverStyle> {
    if let Some(style) = DriverStyle::builtin(name_or_path) {
        return Ok(style);
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        anyhow::bail!(
            "unknown driver style {name_or_path:?}: use one of {} or the path of a style TOML file",
            DriverStyle::BUILTIN_NAMES.join(", ")
        );
    }
    let text = read(path, "style")?;
    DriverStyle::from_toml_str(&text)
        .with_context(|| format!("invalid style file {}", path.display()))
}

/// Creates the folder an output file goes into, if it does not exist.
pub fn ensure_parent_dir(path: &Path) -> Result<()> {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => {
            fs::create_dir_all(parent).with_context(|| {
                format!(
                    "cannot create folder {} for {}",
                    parent.display(),
                    path.display()
                )
            })
        }
        _ => Ok(()),
    }
}

/// Reads a time-based drive cycle (CSV).
pub fn cycle(path: &Path) -> Result<TimeCycle> {
    let text = read(path, "cycle")?;
    let (cycle, _) = TimeCycle::from_csv_str(&text)
        .with_context(|| format!("invalid cycle file {}", path.display()))?;
    Ok(cycle)
}
