//! Round numbers for scales: the length of a map's scale bar, and the value ranges of plot
//! axes with some room above and below the data.

/// The largest number of the form 1, 2 or 5 × 10^n that is not above `limit` (positive and
/// finite; 0 otherwise).
pub fn round_down_1_2_5(limit: f64) -> f64 {
    if !(limit.is_finite() && limit > 0.0) {
        return 0.0;
    }
    let decade = 10f64.powf(limit.log10().floor());
    // Guard the floor against rounding (log10(1000) may come out a hair below 3).
    let decade = if decade * 10.0 <= limit {
        decade * 10.0
    } else {
        decade
    };
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|mantissa| mantissa * decade)
        .find(|&value| value <= limit * (1.0 + 1e-12))
        .unwrap_or(decade)
}

/// A map's scale bar.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleBar {
    /// Its length on the ground, m.
    pub length_m: f64,
    /// Its label (`500 m`, `2 km`).
    pub label: String,
}

/// The longest round scale bar (1, 2 or 5 × 10^n m) not longer than `max_length_m`.
pub fn scale_bar(max_length_m: f64) -> ScaleBar {
    let length_m = round_down_1_2_5(max_length_m);
    let label = if length_m >= 1000.0 {
        format!("{} km", length_m / 1000.0)
    } else {
        format!("{length_m} m")
    };
    ScaleBar { length_m, label }
}

/// An axis range covering `[low, high]` with `fraction` of the span added on each side;
/// a span smaller than `minimum_span` is widened to it about its middle. Non-finite
/// bounds give `0..minimum_span`.
pub fn padded_range(low: f64, high: f64, fraction: f64, minimum_span: f64) -> (f64, f64) {
    if !(low.is_finite() && high.is_finite()) || low > high {
        return (0.0, minimum_span);
    }
    let span = high - low;
    if span < minimum_span {
        let middle = (low + high) / 2.0;
        return (middle - minimum_span / 2.0, middle + minimum_span / 2.0);
    }
    (low - fraction * span, high + fraction * span)
}

/// The smallest and largest finite value of `values` (`None` if there is none).
pub fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|value| value.is_finite())
        .fold(None, |range, value| match range {
            None => Some((value, value)),
            Some((low, high)) => Some((low.min(value), high.max(value))),
        })
}

#[cfg(test)]
mod tests {
    use super::{extent, padded_range, round_down_1_2_5, scale_bar};

    #[test]
    fn rounds_down_to_one_two_or_five_times_a_power_of_ten() {
        for (limit, expected) in [
            (1.0, 1.0),
            (1.9, 1.0),
            (2.0, 2.0),
            (4.99, 2.0),
            (5.0, 5.0),
            (9.99, 5.0),
            (10.0, 10.0),
            (1000.0, 1000.0),
            (3456.0, 2000.0),
            (0.07, 0.05),
            (123_456.0, 100_000.0),
        ] {
            assert!(
                (round_down_1_2_5(limit) - expected).abs() < 1e-9 * expected,
                "{limit}: {}",
                round_down_1_2_5(limit)
            );
        }
        assert_eq!(round_down_1_2_5(0.0), 0.0);
        assert_eq!(round_down_1_2_5(-3.0), 0.0);
        assert_eq!(round_down_1_2_5(f64::NAN), 0.0);
    }

    #[test]
    fn every_power_of_ten_is_its_own_rounding() {
        for exponent in -6..=9 {
            let value = 10f64.powi(exponent);
            let rounded = round_down_1_2_5(value);
            assert!((rounded / value - 1.0).abs() < 1e-12, "{value}: {rounded}");
        }
    }

    #[test]
    fn scale_bars_are_labelled_in_metres_or_kilometres() {
        let bar = scale_bar(4321.0);
        assert_eq!((bar.length_m, bar.label.as_str()), (2000.0, "2 km"));
        let bar = scale_bar(730.0);
        assert_eq!((bar.length_m, bar.label.as_str()), (500.0, "500 m"));
        let bar = scale_bar(12_000.0);
        assert_eq!((bar.length_m, bar.label.as_str()), (10_000.0, "10 km"));
    }

    #[test]
    fn ranges_get_room_and_degenerate_ones_a_minimum_span() {
        assert_eq!(padded_range(1000.0, 2000.0, 0.05, 10.0), (950.0, 2050.0));
        assert_eq!(padded_range(50.0, 50.0, 0.05, 10.0), (45.0, 55.0));
        assert_eq!(padded_range(f64::NAN, 3.0, 0.05, 10.0), (0.0, 10.0));
    }

    #[test]
    fn extent_skips_non_finite_values() {
        assert_eq!(extent([3.0, f64::NAN, -1.0, 7.5]), Some((-1.0, 7.5)));
        assert_eq!(extent([f64::INFINITY]), None);
        assert_eq!(extent(Vec::new()), None);
    }
}
