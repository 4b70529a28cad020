//! Sample statistics shared by the sequencer's per-setting results and
//! the replicas of `shot` and `validate`.

/// Welford's running mean and variance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Running {
    n: u32,
    mean: f64,
    m2: f64,
}

impl Running {
    /// Add a sample.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }
    /// Number of samples.
    pub fn count(&self) -> u32 {
        self.n
    }
    /// Mean.
    pub fn mean(&self) -> f64 {
        self.mean
    }
    /// Sample standard deviation (0 for fewer than two samples).
    pub fn std(&self) -> f64 {
        if self.n < 2 {
            0.0
        } else {
            (self.m2 / (self.n - 1) as f64).sqrt()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean and sample standard deviation of known values; one value has
    /// no spread.
    #[test]
    fn mean_and_sample_standard_deviation() {
        let mut r = Running::default();
        [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]
            .iter()
            .for_each(|x| r.push(*x));
        assert_eq!((r.count(), r.mean()), (8, 5.0));
        assert!((r.std() - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        let mut one = Running::default();
        one.push(3.0);
        assert_eq!((one.mean(), one.std()), (3.0, 0.0));
    }
}
