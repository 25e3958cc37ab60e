//! Vectors over the modes stored as their runs of nonzero entries. On a basis solved per block
//! (blocks.rs) the rows of Phi at a node, the mass solve's vectors built from them and the
//! static correction's rows span one block's modes (or a few), so products with them touch
//! those entries only; zeros are skipped, never rounded differently.

/// A vector stored as its runs of nonzero entries.
#[derive(Debug, Clone)]
pub(crate) struct Runs {
    /// (first index, length) of each run, the values back to back in `values`.
    runs: Vec<(usize, usize)>,
    values: Vec<f64>,
}

impl Runs {
    pub(crate) fn new(v: &[f64]) -> Self {
        let (mut runs, mut values) = (Vec::new(), Vec::new());
        let mut i = 0;
        while i < v.len() {
            if v[i] == 0.0 {
                i += 1;
                continue;
            }
            let start = i;
            while i < v.len() && v[i] != 0.0 {
                i += 1;
            }
            runs.push((start, i - start));
            values.extend_from_slice(&v[start..i]);
        }
        Self { runs, values }
    }
    /// self . r
    #[inline(always)]
    pub(crate) fn dot(&self, r: &[f64]) -> f64 {
        let mut at = 0;
        let mut s = 0.0;
        for &(start, len) in &self.runs {
            s += super::equations::dot(&self.values[at..at + len], &r[start..start + len]);
            at += len;
        }
        s
    }
    /// r += a self
    #[inline]
    pub(crate) fn add_to(&self, a: f64, r: &mut [f64]) {
        let mut at = 0;
        for &(start, len) in &self.runs {
            for (ri, v) in r[start..start + len]
                .iter_mut()
                .zip(&self.values[at..at + len])
            {
                *ri += a * v;
            }
            at += len;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Runs;

    #[test]
    fn runs_multiply_as_the_dense_vector() {
        let v = [0.0, 1.5, -2.0, 0.0, 0.0, 3.0, 0.0];
        let r: Vec<f64> = (0..v.len()).map(|i| 0.25 + i as f64).collect();
        let runs = Runs::new(&v);
        let dense: f64 = v.iter().zip(&r).map(|(a, b)| a * b).sum();
        assert!(runs.dot(&r).to_bits() == dense.to_bits());
        let mut acc = r.clone();
        runs.add_to(-2.0, &mut acc);
        for i in 0..v.len() {
            assert!(acc[i].to_bits() == (r[i] - 2.0 * v[i]).to_bits());
        }
    }
}
