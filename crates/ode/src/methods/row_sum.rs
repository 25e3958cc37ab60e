//! The stage-combination kernel the explicit Runge-Kutta pairs share, as macros so that each
//! tableau row is a compile-time constant.

/// `acc = start + h * sum_j row[j] * k_j` for a tableau row `row` (a constant) and the stage
/// indices `j` written out, so that every zero coefficient drops out at compile time and each
/// term is one multiply-add on a block of four components held in registers (a runtime loop
/// over the row kept its branches and reloaded the accumulator). `from y` starts from the
/// state `y`, `from zero` from 0. Each component is summed in stage order: the same result,
/// to the bit, as a stage-by-stage loop.
///
/// Each stage block is sliced once to the accumulator's length before the loop, so that the
/// block reads inside it need no bounds check even when the block stride is known only at run
/// time (the general, run-time-length path); with the lengths known at compile time the
/// slicing folds away.
macro_rules! row_sum {
    ($acc:expr, from zero, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {
        row_sum!(@sum $acc, |_i: usize| 0.0, $h, $row, $k, $stride; $($j)*)
    };
    ($acc:expr, from $a:expr, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {{
        let acc: &mut [f64] = $acc;
        let a: &[f64] = &$a[..acc.len()];
        row_sum!(@sum acc, |i: usize| a[i], $h, $row, $k, $stride; $($j)*)
    }};
    (@sum $acc:expr, $start:expr, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {{
        let acc: &mut [f64] = $acc;
        let (k, stride, h): (&[f64], usize, f64) = ($k, $stride, $h);
        let row = &$row;
        let start = $start;
        let m = acc.len();
        let hc = [$(h * row[$j]),*];
        // The stage blocks, each exactly `m` long (one bounds check each, here).
        let blocks = [$(&k[$j * stride..][..m]),*];
        for i in 0..m {
            let mut x = start(i);
            // `t` counts the terms; it is a constant in the unrolled code.
            let mut t = 0;
            $(
                if row[$j] != 0.0 {
                    x += hc[t] * blocks[t][i];
                }
                t += 1;
            )*
            let _ = t;
            acc[i] = x;
        }
    }};
}

#[cfg(test)]
mod tests {
    /// A row with zeros in it, as the tableaux have.
    const ROW: [f64; 6] = [0.25, 0.0, -1.5, 0.0, 3.0e-3, 7.0];

    /// The stage-by-stage loop the kernel must reproduce to the bit: the accumulator updated
    /// once per nonzero coefficient, in stage order.
    fn stage_by_stage(
        start: Option<&[f64]>,
        h: f64,
        k: &[f64],
        stride: usize,
        m: usize,
    ) -> Vec<f64> {
        let mut acc: Vec<f64> = (0..m).map(|i| start.map_or(0.0, |a| a[i])).collect();
        for (j, &c) in ROW.iter().enumerate() {
            if c != 0.0 {
                let hc = h * c;
                for i in 0..m {
                    acc[i] += hc * k[j * stride + i];
                }
            }
        }
        acc
    }

    #[test]
    fn row_sum_equals_the_stage_by_stage_loop_to_the_bit() {
        // A stride known only at run time, longer than the summed part (the coupled
        // components), lengths on and off the multiples of four.
        for (stride, m) in [(13, 13), (13, 8), (100, 100), (7, 5), (3, 1)] {
            let stride = std::hint::black_box(stride);
            let k: Vec<f64> = (0..ROW.len() * stride)
                .map(|x| (x as f64 * 0.713).sin() * 10f64.powi((x % 7) as i32 - 3))
                .collect();
            let y: Vec<f64> = (0..stride).map(|i| 1.0 + (i as f64 * 1.37).cos()).collect();
            let h = 0.37;
            let mut from_y = vec![f64::NAN; m];
            row_sum!(&mut from_y[..], from &y, h, ROW, &k, stride; 0 1 2 3 4 5);
            let mut from_zero = vec![f64::NAN; m];
            row_sum!(&mut from_zero[..], from zero, h, ROW, &k, stride; 0 1 2 3 4 5);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&from_y),
                bits(&stage_by_stage(Some(&y), h, &k, stride, m))
            );
            assert_eq!(
                bits(&from_zero),
                bits(&stage_by_stage(None, h, &k, stride, m))
            );
        }
    }
}
