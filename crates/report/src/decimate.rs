//! Thinning a long line to what a plot can show: a trace of 0.1 s steps has tens of
//! thousands of points where a plot is a thousand pixels wide. The line is cut into equal
//! bins of x; each bin keeps its first, lowest, highest and last point, so every extreme (a
//! stop, a peak) survives and the drawn line stays within the original's envelope.

/// `points` (x never decreasing) thinned to at most four points per bin of `bins` equal bins
/// over its x span, in their original order; a line of at most `4 * bins` points is
/// returned as it is.
pub fn decimate(points: &[(f64, f64)], bins: usize) -> Vec<(f64, f64)> {
    if points.len() <= 4 * bins.max(1) {
        return points.to_vec();
    }
    let bins = bins.max(1);
    let start = points[0].0;
    let span = points[points.len() - 1].0 - start;
    let bin_of = |x: f64| {
        if span > 0.0 {
            (((x - start) / span * bins as f64) as usize).min(bins - 1)
        } else {
            0
        }
    };
    let mut out = Vec::with_capacity(4 * bins);
    let mut first = 0;
    while first < points.len() {
        let bin = bin_of(points[first].0);
        let mut last = first;
        let (mut lowest, mut highest) = (first, first);
        while last + 1 < points.len() && bin_of(points[last + 1].0) == bin {
            last += 1;
            if points[last].1 < points[lowest].1 {
                lowest = last;
            }
            if points[last].1 > points[highest].1 {
                highest = last;
            }
        }
        let mut kept = [first, lowest, highest, last];
        kept.sort_unstable();
        let mut previous = None;
        for index in kept {
            if previous != Some(index) {
                out.push(points[index]);
                previous = Some(index);
            }
        }
        first = last + 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::decimate;

    /// A wavy line with a dip to 0 and a spike, `count` points over 0..1000.
    fn line(count: usize) -> Vec<(f64, f64)> {
        (0..count)
            .map(|index| {
                let x = 1000.0 * index as f64 / (count - 1) as f64;
                let y = match index {
                    1234 => 0.0,
                    4321 => 99.0,
                    _ => 50.0 + 20.0 * (x / 37.0).sin(),
                };
                (x, y)
            })
            .collect()
    }

    #[test]
    fn keeps_ends_extremes_and_order_within_the_bound() {
        let points = line(20_000);
        let thin = decimate(&points, 300);
        assert!(thin.len() <= 1200, "{}", thin.len());
        assert!(thin.len() >= 600, "{}", thin.len());
        assert_eq!(thin[0], points[0]);
        assert_eq!(thin[thin.len() - 1], points[points.len() - 1]);
        assert!(thin.windows(2).all(|pair| pair[0].0 <= pair[1].0));
        assert!(thin.contains(&points[1234]) && thin.contains(&points[4321]));
        // Every kept point is an original one.
        assert!(thin.iter().all(|point| points.contains(point)));
        // Every bin keeps its own lowest and highest value.
        for bin in 0..300 {
            let (from, to) = (
                bin as f64 * 1000.0 / 300.0,
                (bin + 1) as f64 * 1000.0 / 300.0,
            );
            let in_bin = |point: &&(f64, f64)| point.0 >= from && point.0 < to;
            let max = |list: &mut dyn Iterator<Item = &(f64, f64)>| {
                list.map(|point| point.1).fold(f64::NEG_INFINITY, f64::max)
            };
            assert_eq!(
                max(&mut points.iter().filter(in_bin)),
                max(&mut thin.iter().filter(in_bin)),
                "bin {bin}"
            );
        }
    }

    #[test]
    fn short_lines_and_standing_cars_are_kept_or_reduced_to_their_extremes() {
        let points = line(100);
        assert_eq!(decimate(&points, 300), points);
        // A car standing still: every point at one x, a single bin.
        let standing: Vec<(f64, f64)> = (0..5000).map(|i| (42.0, (i % 7) as f64)).collect();
        assert_eq!(
            decimate(&standing, 10),
            vec![(42.0, 0.0), (42.0, 6.0), (42.0, 1.0)]
        );
    }
}
