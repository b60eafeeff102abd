//! Reading time-based cycles from CSV text: FASTSim's layout (`cycSecs,cycMps[,cycGrade]`,
//! as FASTSim ships UDDS, HWFET and WLTC, possibly with a UTF-8 byte-order mark and CRLF
//! line ends) and a plain layout (`time_s,speed_mps[,grade]`). Columns are found by name
//! in the header; other columns (FASTSim's `cycRoadType`) are ignored; a missing grade
//! column means a flat road. Strict: every row must parse, errors name the line, the
//! column and the value.

use crate::cycle::{CycleSample, TimeCycle};
use crate::cycle_error::{CycleError, CycleLocation, CycleProblem};

/// The column layout a cycle file was read with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CycleLayout {
    /// FASTSim's `cycSecs,cycMps[,cycGrade]`.
    FastSim,
    /// `time_s,speed_mps[,grade]`.
    Plain,
}

/// The names of the time, speed and grade columns of each layout.
const LAYOUTS: [(CycleLayout, [&str; 3]); 2] = [
    (CycleLayout::FastSim, ["cycSecs", "cycMps", "cycGrade"]),
    (CycleLayout::Plain, ["time_s", "speed_mps", "grade"]),
];

impl TimeCycle {
    /// Parses a cycle from CSV text (see the module documentation), returning it with the
    /// layout found.
    pub fn from_csv_str(text: &str) -> Result<(TimeCycle, CycleLayout), CycleError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(index, line)| (index + 1, line.trim_end_matches('\r')))
            .filter(|(_, line)| !line.trim().is_empty());
        let Some((header_line, header)) = lines.next() else {
            return Err(CycleError::whole(CycleProblem::TooShort { samples: 0 }));
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let Columns {
            layout,
            index: columns,
            names: column_names,
        } = find_layout(&names, header_line)?;
        let needed = columns.iter().flatten().max().map_or(0, |&index| index + 1);
        let mut samples = Vec::new();
        let mut sample_lines = Vec::new();
        for (line_number, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() < needed {
                return Err(CycleError::line(
                    line_number,
                    None,
                    Some(line),
                    CycleProblem::MissingField {
                        found: fields.len(),
                        needed,
                    },
                ));
            }
            let mut values = [0.0_f64; 3];
            for (slot, column) in columns.iter().enumerate() {
                let Some(index) = *column else { continue };
                let field = fields[index];
                let value: f64 = field.parse().map_err(|_| {
                    CycleError::line(
                        line_number,
                        Some(column_names[slot]),
                        Some(field),
                        CycleProblem::NotANumber,
                    )
                })?;
                if !value.is_finite() {
                    return Err(CycleError::line(
                        line_number,
                        Some(column_names[slot]),
                        Some(field),
                        CycleProblem::NotFinite,
                    ));
                }
                values[slot] = value;
            }
            samples.push(CycleSample {
                time_s: values[0],
                speed_mps: values[1],
                grade: values[2],
            });
            sample_lines.push((line_number, line));
        }
        let cycle = TimeCycle::new(&samples).map_err(|error| match error.location {
            CycleLocation::Sample(index) => {
                let slot = match error.column.as_deref() {
                    Some("time_s") => 0,
                    Some("speed_mps") => 1,
                    _ => 2,
                };
                let (line_number, line) = sample_lines[index];
                let field = columns[slot].map_or("", |column| {
                    line.split(',').map(str::trim).nth(column).unwrap_or("")
                });
                CycleError::line(
                    line_number,
                    Some(column_names[slot]),
                    Some(field),
                    error.problem,
                )
            }
            _ => error,
        })?;
        Ok((cycle, layout))
    }
}

/// The layout found in a header: column indices of time, speed and (optional) grade, and
/// their names.
struct Columns {
    layout: CycleLayout,
    index: [Option<usize>; 3],
    names: [&'static str; 3],
}

fn find_layout(names: &[&str], header_line: usize) -> Result<Columns, CycleError> {
    for (layout, column_names) in LAYOUTS {
        let position = |name: &str| names.iter().position(|&found| found == name);
        let (Some(time), Some(speed)) = (position(column_names[0]), position(column_names[1]))
        else {
            continue;
        };
        for name in column_names {
            if names.iter().filter(|&&found| found == name).count() > 1 {
                return Err(CycleError::line(
                    header_line,
                    Some(name),
                    None,
                    CycleProblem::DuplicateColumn,
                ));
            }
        }
        return Ok(Columns {
            layout,
            index: [Some(time), Some(speed), position(column_names[2])],
            names: column_names,
        });
    }
    Err(CycleError::line(
        header_line,
        None,
        Some(&names.join(",")),
        CycleProblem::UnknownHeader,
    ))
}
