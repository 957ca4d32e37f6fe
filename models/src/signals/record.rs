//! Floor motion records: displacement, velocity and acceleration per axis on a uniform time grid,
//! synthesized or built from a measured record resampled to the simulation step.

use serde::{Deserialize, Serialize};

/// The most samples a floor record may have: 2000 s at 1 ms (nine series of f64, about 150 MB).
/// Every path that builds a floor (a measured record, a synthesized floor, the plant FMU's)
/// refuses more, so that an allocation past memory, which aborts the process instead of
/// returning an error, never happens.
pub const MAX_SAMPLES: usize = 2_000_000;

/// The shortest span a measured record may cover [s]: the metrics of table 5.1 need its lowest
/// bands (about 0.2 Hz) spanned at least once.
pub const MIN_SPAN_S: f64 = 1.0;

/// A floor motion record on a uniform grid of step `dt`, starting at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FloorRecord {
    /// Sample period [s].
    pub dt: f64,
    /// Displacement per axis [m].
    pub disp: [Vec<f64>; 3],
    /// Velocity per axis [m/s].
    pub vel: [Vec<f64>; 3],
    /// Acceleration per axis [m/s²].
    pub acc: [Vec<f64>; 3],
}

/// Which quantity a measured record holds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum RecordQuantity {
    /// Displacement [m]; velocity and acceleration by central differences (5.7 found
    /// differentiating the measured table displacement accurate).
    Displacement,
    /// Acceleration [m/s²]; velocity and displacement by frequency-domain integration with the
    /// band below `highpass_hz` removed to stop drift.
    Acceleration {
        /// Corner below which content is removed [Hz].
        highpass_hz: f64,
    },
}

/// Errors in a measured record.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    /// Too few samples.
    #[error("the record needs at least 4 samples, it has {0}")]
    TooShort(usize),
    /// Times not strictly increasing.
    #[error("times must increase strictly: row {row} has t = {t} after {previous}")]
    Unsorted {
        /// 1-based data row.
        row: usize,
        /// Its time.
        t: f64,
        /// The previous time.
        previous: f64,
    },
    /// A sample period that is not a positive finite number.
    #[error("the sample period dt = {0:?} s must be a positive finite number")]
    BadStep(f64),
    /// A record spanning less than [`MIN_SPAN_S`].
    #[error("the record spans {span_s:?} s; it must span at least {MIN_SPAN_S} s for the metrics")]
    TooBrief {
        /// Last time minus first time [s].
        span_s: f64,
    },
    /// A record that would need more than [`MAX_SAMPLES`] at the step.
    #[error(
        "a floor of {span_s:?} s at dt = {dt:?} s needs {samples:.3e} samples, more than the {MAX_SAMPLES} a floor may have"
    )]
    TooLong {
        /// Last time minus first time [s].
        span_s: f64,
        /// The step [s].
        dt: f64,
        /// Samples it would need.
        samples: f64,
    },
    /// Values whose resampled, differentiated or integrated motion is not finite (they are too
    /// large for f64 arithmetic).
    #[error("the floor's {quantity} is not finite after resampling or scaling (values too large)")]
    NotFiniteMotion {
        /// Displacement, velocity or acceleration.
        quantity: &'static str,
    },
    /// A NaN or infinite value.
    #[error("row {row}, column `{column}`: {value} is not a finite number")]
    NonFinite {
        /// 1-based data row.
        row: usize,
        /// Column name.
        column: String,
        /// The value.
        value: f64,
    },
}

impl FloorRecord {
    /// The same motion scaled by a checked `factor` ([`super::check_scale`]), refused if a
    /// scaled sample is no longer finite (a scale of 1e308 on a floor of millimetres).
    pub fn checked_scaled(self, factor: f64) -> Result<Self, RecordError> {
        let scaled = self.scaled(factor);
        scaled.check_finite()?;
        Ok(scaled)
    }

    /// The same motion with displacement, velocity and acceleration multiplied by `factor`.
    pub fn scaled(mut self, factor: f64) -> Self {
        if factor != 1.0 {
            for axis in self.disp.iter_mut().chain(self.vel.iter_mut()).chain(self.acc.iter_mut()) {
                axis.iter_mut().for_each(|v| *v *= factor);
            }
        }
        self
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.acc[0].len()
    }

    /// Whether the record is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Duration [s].
    pub fn duration(&self) -> f64 {
        self.len().saturating_sub(1) as f64 * self.dt
    }

    /// How long a run on this record lasts [s]: one step per sample, the last holding the
    /// record's last sample ([`FloorRecord::at`]) — as a synthesized floor of the same samples
    /// runs, so a floor written by `mrsim disturbance --csv` and read back runs as many steps.
    pub fn run_length_s(&self) -> f64 {
        self.len() as f64 * self.dt
    }

    /// (w, ẇ, ẅ) at time `t`, interpolated linearly between samples and held at the ends.
    pub fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let n = self.len();
        let x = (t / self.dt).clamp(0.0, (n - 1) as f64);
        let i = (x.floor() as usize).min(n.saturating_sub(2));
        let s = x - i as f64;
        let lerp = |v: &Vec<f64>| v[i] + s * (v[i + 1] - v[i]);
        (
            self.disp.each_ref().map(lerp),
            self.vel.each_ref().map(lerp),
            self.acc.each_ref().map(lerp),
        )
    }

    /// A record resampled to step `dt` from measured samples `(t, [x, y, z])` of `quantity`
    /// (SI units), checking the times and values. `columns` names the three value columns in
    /// errors.
    pub fn from_samples(
        times: &[f64],
        values: &[[f64; 3]],
        quantity: RecordQuantity,
        dt: f64,
        columns: [&str; 3],
    ) -> Result<Self, RecordError> {
        if times.len() < 4 {
            return Err(RecordError::TooShort(times.len()));
        }
        for (row, (t, v)) in times.iter().zip(values).enumerate() {
            if !t.is_finite() {
                return Err(RecordError::NonFinite {
                    row: row + 1,
                    column: "time_s".into(),
                    value: *t,
                });
            }
            for (k, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    return Err(RecordError::NonFinite {
                        row: row + 1,
                        column: columns[k].into(),
                        value: *x,
                    });
                }
            }
            if row > 0 && *t <= times[row - 1] {
                return Err(RecordError::Unsorted {
                    row: row + 1,
                    t: *t,
                    previous: times[row - 1],
                });
            }
        }
        let t0 = times[0];
        let n = grid_samples(times[times.len() - 1] - t0, dt)?;
        let mut grid = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut j = 0;
        for k in 0..n {
            let t = t0 + k as f64 * dt;
            while j + 2 < times.len() && times[j + 1] < t {
                j += 1;
            }
            let s = ((t - times[j]) / (times[j + 1] - times[j])).clamp(0.0, 1.0);
            for (a, axis) in grid.iter_mut().enumerate() {
                axis[k] = values[j][a] + s * (values[j + 1][a] - values[j][a]);
            }
        }
        let record = match quantity {
            RecordQuantity::Displacement => {
                let diff = |x: &Vec<f64>| -> Vec<f64> {
                    (0..x.len())
                        .map(|k| {
                            let (a, b) = (k.saturating_sub(1), (k + 1).min(x.len() - 1));
                            (x[b] - x[a]) / ((b - a) as f64 * dt)
                        })
                        .collect()
                };
                // Second differences for the acceleration: accurate to (ωh)²/12 rather than the
                // (ωh)²/3 of differencing twice.
                let second = |x: &Vec<f64>| -> Vec<f64> {
                    let n = x.len();
                    (0..n)
                        .map(|k| {
                            let k = k.clamp(1, n - 2);
                            (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (dt * dt)
                        })
                        .collect()
                };
                let vel = grid.each_ref().map(diff);
                let acc = grid.each_ref().map(second);
                FloorRecord { dt, disp: grid, vel, acc }
            }
            RecordQuantity::Acceleration { highpass_hz } => integrate(grid, dt, highpass_hz),
        };
        record.check_finite()?;
        Ok(record)
    }

    /// Refuses a motion with a non-finite sample (large values overflow in the differences).
    fn check_finite(&self) -> Result<(), RecordError> {
        for (quantity, series) in
            [("displacement", &self.disp), ("velocity", &self.vel), ("acceleration", &self.acc)]
        {
            if !series.iter().flatten().all(|v| v.is_finite()) {
                return Err(RecordError::NotFiniteMotion { quantity });
            }
        }
        Ok(())
    }
}

/// The samples a floor spanning `span_s` takes at step `dt`, checked against [`MIN_SPAN_S`]
/// and [`MAX_SAMPLES`] before anything is allocated: the one check of a floor's length, for a
/// measured record and for a run's duration and step alike.
pub fn grid_samples(span_s: f64, dt: f64) -> Result<usize, RecordError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(RecordError::BadStep(dt));
    }
    if span_s < MIN_SPAN_S {
        return Err(RecordError::TooBrief { span_s });
    }
    let samples = (span_s / dt).floor() + 1.0;
    if samples > MAX_SAMPLES as f64 {
        return Err(RecordError::TooLong { span_s, dt, samples });
    }
    Ok(samples as usize)
}

/// Frequency-domain integration of acceleration to velocity and displacement, removing content
/// below `highpass_hz`.
fn integrate(acc: [Vec<f64>; 3], dt: f64, highpass_hz: f64) -> FloorRecord {
    use num_complex::Complex;
    let n = acc[0].len();
    let mut planner = realfft::RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let df = 1.0 / (n as f64 * dt);
    let mut out_v = [vec![], vec![], vec![]];
    let mut out_d = [vec![], vec![], vec![]];
    let mut out_a = [vec![], vec![], vec![]];
    for axis in 0..3 {
        let mut buf = acc[axis].clone();
        let mut spec = fwd.make_output_vec();
        fwd.process(&mut buf, &mut spec).expect("buffer sizes from the plan");
        let mut sa = spec.clone();
        let mut sv = spec.clone();
        let mut sd = spec;
        for k in 0..sa.len() {
            let f = k as f64 * df;
            let last_even = n.is_multiple_of(2) && k == sa.len() - 1;
            if f < highpass_hz || k == 0 || last_even {
                sa[k] = Complex::new(0.0, 0.0);
                sv[k] = Complex::new(0.0, 0.0);
                sd[k] = Complex::new(0.0, 0.0);
                continue;
            }
            let w = 2.0 * std::f64::consts::PI * f;
            sv[k] = sa[k] / Complex::new(0.0, w);
            sd[k] = -sa[k] / (w * w);
        }
        for (s, dst) in
            [(&mut sa, &mut out_a[axis]), (&mut sv, &mut out_v[axis]), (&mut sd, &mut out_d[axis])]
        {
            let mut t = inv.make_output_vec();
            inv.process(s, &mut t).expect("buffer sizes from the plan");
            *dst = t.iter().map(|v| v / n as f64).collect();
        }
    }
    FloorRecord { dt, disp: out_d, vel: out_v, acc: out_a }
}
