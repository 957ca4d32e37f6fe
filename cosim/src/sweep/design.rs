//! The cases of a plan: its design turned into one value per factor per case, and each case's
//! seed. Everything derives from the plan seed and the case index, so any case can be drawn
//! again alone.

use super::factor::{FactorName, Value};
use super::plan::{Design, Plan, SCATTER_TRUNCATION_SD};
use models::damper::DamperScatter;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The random stream the design's samples are drawn from (each case's own stream is its index).
const DESIGN_STREAM: u64 = u64::MAX;

/// The number of combinations of `factors`' levels, if it fits in a `usize`.
pub(super) fn factorial_count(factors: &[super::factor::Factor]) -> Option<usize> {
    factors.iter().try_fold(1usize, |n, f| n.checked_mul(f.levels()))
}

/// One case of a plan: its index, its seed and one value per factor (canonical order).
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpec {
    /// Index in the plan, from 0.
    pub index: usize,
    /// The case seed, from the plan seed and the index.
    pub seed: u64,
    /// One value per [`FactorName::ALL`].
    pub values: Vec<Value>,
}

impl CaseSpec {
    /// The value of `name`.
    pub fn value(&self, name: FactorName) -> &Value {
        &self.values[name as usize]
    }
}

impl Plan {
    /// The number of cases: the product of the factors' levels, or `samples` (at most
    /// [`super::plan::MAX_CASES`], checked by [`Plan::parse`]).
    pub fn case_count(&self) -> usize {
        match self.design {
            Design::Factorial => {
                factorial_count(&self.factors).expect("Plan::parse caps the case count")
            }
            _ => self.samples,
        }
    }

    /// Every case of the plan, in index order.
    pub fn cases(&self) -> Vec<CaseSpec> {
        let n = self.case_count();
        let values: Vec<Vec<Value>> = match self.design {
            Design::Factorial => (0..n).map(|i| self.factorial_values(i)).collect(),
            Design::LatinHypercube => self.sampled_values(n, true),
            Design::Random => self.sampled_values(n, false),
        };
        values
            .into_iter()
            .enumerate()
            .map(|(index, values)| CaseSpec { index, seed: self.case_seed(index), values })
            .collect()
    }

    /// Case `index` alone, as [`Plan::cases`] gives it, without building the others (a sampled
    /// design draws its columns again, keeping one value of each); `None` beyond the plan.
    pub fn case(&self, index: usize) -> Option<CaseSpec> {
        let n = self.case_count();
        if index >= n {
            return None;
        }
        let values = match self.design {
            Design::Factorial => self.factorial_values(index),
            Design::LatinHypercube | Design::Random => {
                let latin = self.design == Design::LatinHypercube;
                let mut values = vec![Value::CaseSeed; self.factors.len()];
                self.draw_columns(n, latin, |k, case, value| {
                    if case == index {
                        values[k] = value();
                    }
                });
                values
            }
        };
        Some(CaseSpec { index, seed: self.case_seed(index), values })
    }

    /// The seed of case `index`: the first draw of its own stream of the plan-seeded ChaCha8
    /// generator, kept to 63 bits so that it is a valid TOML (and int64) integer.
    pub fn case_seed(&self, index: usize) -> u64 {
        self.case_stream(index).random::<u64>() >> 1
    }

    fn case_stream(&self, index: usize) -> ChaCha8Rng {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index as u64);
        rng
    }

    /// Case `i` of the factorial design: the first factor varies slowest.
    fn factorial_values(&self, mut i: usize) -> Vec<Value> {
        let mut values = vec![Value::CaseSeed; self.factors.len()];
        for (k, f) in self.factors.iter().enumerate().rev() {
            let n = f.levels();
            values[k] = f.level(i % n);
            i /= n;
        }
        values
    }

    /// `n` cases of a sampled design, as rows.
    fn sampled_values(&self, n: usize, latin: bool) -> Vec<Vec<Value>> {
        let mut rows = vec![vec![Value::CaseSeed; self.factors.len()]; n];
        self.draw_columns(n, latin, |k, case, value| rows[case][k] = value());
        rows
    }

    /// The columns of `n` cases of a sampled design, handed to `each(factor, case, value)`
    /// factor by factor: per factor a Latin hypercube column (a random permutation of the `n`
    /// strata, a uniform draw inside each) or independent uniforms, mapped through the factor's
    /// spread. The draws come from the design stream in one fixed order, so every case sees the
    /// same values whichever of them are kept; memory is one column of strata at a time.
    fn draw_columns(
        &self,
        n: usize,
        latin: bool,
        mut each: impl FnMut(usize, usize, &dyn Fn() -> Value),
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(DESIGN_STREAM);
        for (k, f) in self.factors.iter().enumerate() {
            if !f.varies() {
                for case in 0..n {
                    each(k, case, &|| f.level(0));
                }
                continue;
            }
            if latin {
                // Strata as u32: Plan::parse caps the cases at MAX_CASES, far below 2³².
                let mut strata: Vec<u32> = (0..n as u32).collect();
                // Fisher–Yates with the design stream.
                for i in (1..n).rev() {
                    strata.swap(i, rng.random_range(0..=i));
                }
                for (case, s) in strata.iter().enumerate() {
                    let u = (*s as f64 + rng.random::<f64>()) / n as f64;
                    each(k, case, &|| f.at_probability(u));
                }
            } else {
                for case in 0..n {
                    let u = rng.random::<f64>();
                    each(k, case, &|| f.at_probability(u));
                }
            }
        }
    }

    /// The scatter of each of `dampers` dampers of case `index`: per damper and lumped
    /// parameter a factor 1 + rsd·z, z standard normal truncated at ±3, drawn from the case's
    /// stream after its seed.
    pub fn damper_scatter(&self, index: usize, dampers: usize) -> Vec<DamperScatter> {
        let mut rng = self.case_stream(index);
        let _seed: u64 = rng.random();
        (0..dampers)
            .map(|_| DamperScatter {
                factors: std::array::from_fn(|k| {
                    let u: f64 = rng.random();
                    let rsd = self.scatter_rsd[k];
                    if rsd == 0.0 {
                        return 1.0;
                    }
                    let t = SCATTER_TRUNCATION_SD;
                    1.0 + rsd * super::factor::truncated_normal(0.0, 1.0, -t, t, u)
                }),
            })
            .collect()
    }
}
