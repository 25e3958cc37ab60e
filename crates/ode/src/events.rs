//! Sign-change detection and root refinement for switching functions.

/// Direction of a sign change of a switching function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// From negative to non-negative.
    Rising,
    /// From positive to non-positive.
    Falling,
}

/// The direction of a sign change between `ga` and `gb`, if there is one. A function that sits
/// at zero at the start of the interval has already reported that root.
#[inline]
pub(crate) fn crossing(ga: f64, gb: f64) -> Option<Direction> {
    if ga < 0.0 && gb >= 0.0 {
        Some(Direction::Rising)
    } else if ga > 0.0 && gb <= 0.0 {
        Some(Direction::Falling)
    } else {
        None
    }
}

/// Refines a sign change of `g` bracketed by `[a, b]` (with `g(a) = ga`, `g(b) = gb` of opposite
/// signs, or `gb = 0`) by the Illinois variant of regula falsi, until the bracket is no wider
/// than `tol`. Returns the right end of the final bracket: the first time known to be past the
/// sign change, so that the state there already has the new sign.
pub(crate) fn illinois<G: FnMut(f64) -> f64>(
    mut g: G,
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    tol: f64,
) -> f64 {
    let mut side = 0i8;
    for _ in 0..200 {
        if b - a <= tol || gb == 0.0 {
            break;
        }
        let mut t = (a * gb - b * ga) / (gb - ga);
        // Keep the trial strictly inside, and bisect when the secant stalls at an end.
        let margin = 0.25 * tol;
        if !(t > a + margin && t < b - margin) {
            t = 0.5 * (a + b);
        }
        let gt = g(t);
        if (gt < 0.0) == (ga < 0.0) && gt != 0.0 {
            a = t;
            ga = gt;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            b = t;
            gb = gt;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn illinois_finds_cube_root_of_two() {
        let root = illinois(|t| t * t * t - 2.0, 0.0, -2.0, 2.0, 6.0, 1e-14);
        assert!((root - 2f64.cbrt()).abs() < 1e-13, "{root}");
    }

    #[test]
    fn crossing_ignores_a_start_on_zero() {
        assert_eq!(crossing(0.0, 1.0), None);
        assert_eq!(crossing(-1.0, 0.0), Some(Direction::Rising));
        assert_eq!(crossing(1.0, -1.0), Some(Direction::Falling));
    }
}
