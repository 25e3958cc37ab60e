//! Brent's method for a bracketed root.

/// A root of `f` in [a, b], where f(a) and f(b) differ in sign (or one is zero), to within
/// `xtol` (absolute), by Brent's method (inverse quadratic interpolation, secant and
/// bisection). `None` when the bracket does not bracket. Any error of `f` is passed on.
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    xtol: f64,
) -> Result<Option<f64>, E> {
    let (fa, fb) = (f(a)?, f(b)?);
    brent_known(f, (a, fa), (b, fb), xtol)
}

/// [`brent`] with f(a) and f(b) already known, trying `guess` first (a cheap estimate of the
/// root, e.g. from interpolation): when it lies inside the bracket, f is evaluated there and
/// the search continues on whichever part brackets the root.
pub(crate) fn brent_from<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    guess: f64,
    xtol: f64,
) -> Result<Option<f64>, E> {
    if fa.signum() == fb.signum() && fa != 0.0 && fb != 0.0 {
        return Ok(None);
    }
    if guess > a.min(b) && guess < a.max(b) && fa != 0.0 && fb != 0.0 {
        let fg = f(guess)?;
        if fg == 0.0 {
            return Ok(Some(guess));
        }
        return if fg.signum() == fa.signum() {
            brent_known(f, (guess, fg), (b, fb), xtol)
        } else {
            brent_known(f, (a, fa), (guess, fg), xtol)
        };
    }
    brent_known(f, (a, fa), (b, fb), xtol)
}

/// Brent's iteration on a bracket whose end values are known.
fn brent_known<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    xtol: f64,
) -> Result<Option<f64>, E> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (fa, fb);
    if fa == 0.0 {
        return Ok(Some(a));
    }
    if fb == 0.0 {
        return Ok(Some(b));
    }
    if fa.signum() == fb.signum() {
        return Ok(None);
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(Some(b));
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a.to_bits() == c.to_bits() {
                (2.0 * m * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Ok(Some(b))
}

/// The polynomial through a few points (x_i, y_i), in Lagrange form.
pub(crate) struct Interpolant<'a> {
    x: &'a [f64],
    y: &'a [f64],
}

impl<'a> Interpolant<'a> {
    /// Through (x[i], y[i]); the x distinct.
    pub fn new(x: &'a [f64], y: &'a [f64]) -> Self {
        Self { x, y }
    }

    /// The value at `t`.
    pub fn at(&self, t: f64) -> f64 {
        let mut sum = 0.0;
        for (i, (&xi, &yi)) in self.x.iter().zip(self.y).enumerate() {
            let mut w = yi;
            for (j, &xj) in self.x.iter().enumerate() {
                if j != i {
                    w *= (t - xj) / (xi - xj);
                }
            }
            sum += w;
        }
        sum
    }

    /// A zero in [a, b] by bisection when the values at a and b differ in sign, otherwise
    /// the midpoint.
    pub fn root_between(&self, a: f64, b: f64) -> f64 {
        let (mut lo, mut hi) = (a, b);
        let mut f_lo = self.at(lo);
        if f_lo.signum() == self.at(hi).signum() {
            return 0.5 * (a + b);
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            let f_mid = self.at(mid);
            if f_mid.signum() == f_lo.signum() {
                lo = mid;
                f_lo = f_mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_the_cube_root_of_two() {
        let r = super::brent(|x| Ok::<_, ()>(x * x * x - 2.0), 0.0, 2.0, 1e-14);
        let r = r.ok().flatten().unwrap_or(f64::NAN);
        assert!((r - 2f64.cbrt()).abs() < 1e-13, "{r}");
    }

    #[test]
    fn the_cubic_through_four_points_is_exact_on_a_cubic() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let y = x.map(|t: f64| (t - 1.3) * (t * t + 1.0));
        let p = super::Interpolant::new(&x, &y);
        assert!((p.root_between(1.0, 2.0) - 1.3).abs() < 1e-12);
        assert!((p.at(2.5) - 1.2 * 7.25).abs() < 1e-12);
    }

    #[test]
    fn a_good_guess_saves_evaluations_and_finds_the_same_root() {
        let mut calls = 0;
        let f = |x: f64| x * x * x - 2.0;
        let r = super::brent_from(
            |x| {
                calls += 1;
                Ok::<_, ()>(f(x))
            },
            (0.0, f(0.0)),
            (2.0, f(2.0)),
            1.26,
            1e-14,
        );
        let r = r.ok().flatten().unwrap_or(f64::NAN);
        assert!((r - 2f64.cbrt()).abs() < 1e-13, "{r}");
        let mut plain = 0;
        let _ = super::brent(
            |x| {
                plain += 1;
                Ok::<_, ()>(f(x))
            },
            0.0,
            2.0,
            1e-14,
        );
        assert!(
            calls + 2 < plain,
            "{calls} evaluations from the guess, {plain} without"
        );
    }
}
