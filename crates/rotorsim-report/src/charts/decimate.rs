//! Per-pixel min/max envelope decimation: a time series with many more samples than pixel
//! columns is reduced to, per column, its first, smallest, largest and last sample, in time
//! order. The line drawn through them covers exactly the band the data covers in that column,
//! so no extreme is lost and no aliasing pattern (moire) appears, unlike skipping samples.

/// Reduces `points` (x non-decreasing) to at most four points per pixel column of a plot
/// `columns` pixels wide spanning `x0..x1`. Points whose x is not non-decreasing, or that
/// already fit (at most four per column), are returned unchanged.
pub fn envelope(points: &[(f64, f64)], (x0, x1): (f64, f64), columns: u32) -> Vec<(f64, f64)> {
    let columns = columns.max(1) as usize;
    let sorted = points
        .windows(2)
        .all(|w| w[1].0 >= w[0].0 || w[1].0.is_nan());
    if points.len() <= 4 * columns || !sorted || x1.is_nan() || x0.is_nan() || x1 <= x0 {
        return points.to_vec();
    }
    let column_of = |x: f64| -> usize {
        let c = ((x - x0) / (x1 - x0) * columns as f64).floor();
        c.clamp(0.0, (columns - 1) as f64) as usize
    };
    let mut out = Vec::with_capacity(4 * columns + 4);
    let mut i = 0;
    while i < points.len() {
        let col = column_of(points[i].0);
        let start = i;
        let (mut lo, mut hi) = (start, start);
        while i < points.len() && column_of(points[i].0) == col {
            if points[i].1 < points[lo].1 {
                lo = i;
            }
            if points[i].1 > points[hi].1 {
                hi = i;
            }
            i += 1;
        }
        let end = i - 1;
        let mut keep = [start, lo, hi, end];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(points[k]);
                last = k;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::envelope;

    #[test]
    fn envelope_keeps_every_columns_extremes_and_the_ends() {
        // 100 000 samples of a 72 Hz ringing over 5 s, with one isolated spike.
        let mut pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let t = f64::from(i) * 5e-5;
                (t, (2.0 * std::f64::consts::PI * 72.0 * t).sin())
            })
            .collect();
        pts[54_321].1 = 7.5;
        let e = envelope(&pts, (0.0, 5.0), 800);
        assert!(e.len() <= 4 * 800);
        assert_eq!(e.first(), pts.first());
        assert_eq!(e.last(), pts.last());
        assert!(e.contains(&pts[54_321]), "the spike survives");
        let max = e.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let min = e.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert!((max - 7.5).abs() < 1e-12);
        assert!(min < -0.9999);
        // Time order is kept.
        assert!(e.windows(2).all(|w| w[1].0 >= w[0].0));
    }
}
