//! Damper parameter data sets: tables of identified parameters over current and temperature,
//! read from TOML, fitted quadratically in current (4.52) and interpolated linearly in
//! temperature.

use super::{CurrentQuadratic, LumpedParameters};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

const BUILTIN: [(&str, &str); 2] =
    [("gse", include_str!("../../data/gse.toml")), ("efv", include_str!("../../data/efv.toml"))];

/// Errors found in a damper data set, each naming the offending table or parameter.
#[derive(Debug, thiserror::Error)]
pub enum DataSetError {
    /// The text is not valid TOML or lacks a field.
    #[error("damper data set `{name}`: {source}")]
    Parse {
        /// Data-set name or path.
        name: String,
        /// The parser's message.
        #[source]
        source: toml::de::Error,
    },
    /// A value is out of its physical range or the tables are inconsistent.
    #[error("damper data set `{name}`: {message}")]
    Invalid {
        /// Data-set name or path.
        name: String,
        /// What is wrong, naming the table and parameter.
        message: String,
    },
    /// No built-in data set has that name.
    #[error(
        "unknown damper data set `{0}` (built-in data sets: gse, efv; or give a path to a .toml file)"
    )]
    Unknown(String),
    /// A temperature outside the tabulated range was requested.
    #[error(
        "damper data set `{name}`: temperature {temperature_c} °C is outside the characterized range {min_c} to {max_c} °C"
    )]
    TemperatureOutOfRange {
        /// Data-set name.
        name: String,
        /// The requested temperature [°C].
        temperature_c: f64,
        /// Lowest tabulated temperature [°C].
        min_c: f64,
        /// Highest tabulated temperature [°C].
        max_c: f64,
    },
}

/// Identified parameters at one temperature, one entry per characterized current.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemperatureTable {
    /// Operating temperature of this table [°C].
    pub temperature_c: f64,
    /// Characterized currents [A].
    pub currents_a: Vec<f64>,
    /// f0 [N] at each current.
    pub f0_n: Vec<f64>,
    /// k_d [N/m] at each current.
    pub k_d_n_per_m: Vec<f64>,
    /// c_po [N s/m] at each current.
    pub c_po_n_s_per_m: Vec<f64>,
    /// m_f [kg] at each current.
    pub m_f_kg: Vec<f64>,
    /// f_y [N] at each current.
    pub f_y_n: Vec<f64>,
    /// λ1 [1/s] at each current.
    pub lambda1_per_s: Vec<f64>,
    /// λ2 [s/m] at each current.
    pub lambda2_s_per_m: Vec<f64>,
}

impl TemperatureTable {
    fn columns(&self) -> [(&'static str, &Vec<f64>); 7] {
        [
            ("f0_n", &self.f0_n),
            ("k_d_n_per_m", &self.k_d_n_per_m),
            ("c_po_n_s_per_m", &self.c_po_n_s_per_m),
            ("m_f_kg", &self.m_f_kg),
            ("f_y_n", &self.f_y_n),
            ("lambda1_per_s", &self.lambda1_per_s),
            ("lambda2_s_per_m", &self.lambda2_s_per_m),
        ]
    }

    /// The tabulated parameters at the `i`-th characterized current.
    pub fn point(&self, i: usize) -> LumpedParameters {
        let c = self.columns();
        LumpedParameters::from_array(std::array::from_fn(|k| c[k].1[i]))
    }

    /// Least-squares fit of each parameter quadratic in current, the form of (4.52).
    fn fit(&self) -> CurrentQuadratic {
        let n = self.currents_a.len();
        let v = DMatrix::from_fn(n, 3, |r, c| self.currents_a[r].powi(c as i32));
        let svd = v.svd(true, true);
        let mut coefficients = [[0.0; 3]; 7];
        for (k, (_, col)) in self.columns().iter().enumerate() {
            let b = DVector::from_column_slice(col);
            let x = svd.solve(&b, 1e-12).expect("SVD computed with U and V");
            coefficients[k] = [x[0], x[1], x[2]];
        }
        CurrentQuadratic { coefficients }
    }
}

/// What a data set says besides its tables: its name and the damper's limits.
#[derive(Debug, Clone, PartialEq)]
pub struct DataSetLimits {
    /// Short name.
    pub name: String,
    /// What the data set describes.
    pub description: String,
    /// Largest admissible current φ_max [A].
    pub phi_max_a: f64,
    /// Coil and power-supply time constant τ [s] of (4.42).
    pub coil_lag_s: f64,
    /// Total available stroke [m].
    pub stroke_m: f64,
    /// Fully extended damper length l_d [m] (5.9).
    pub extended_length_m: f64,
}

/// A damper data set: its limits and its parameter tables over temperature.
///
/// ```
/// use models::damper::DamperDataSet;
/// let efv = DamperDataSet::builtin("efv").unwrap();
/// let hot = efv.model_at(100.0).unwrap().at(0.0);
/// let cold = efv.model_at(0.0).unwrap().at(0.0);
/// assert!(hot.c_po < 0.25 * cold.c_po); // viscosity falls 80 % (2.5.2.3)
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamperDataSet {
    /// Short name (`gse`, `efv`, or the user's).
    pub name: String,
    /// What the data set describes.
    pub description: String,
    /// Largest admissible current φ_max [A], the saturation of (4.56).
    pub phi_max_a: f64,
    /// Coil and power-supply time constant τ [s] of (4.42).
    pub coil_lag_s: f64,
    /// Total available stroke [m].
    pub stroke_m: f64,
    /// Fully extended damper length l_d [m] (5.9).
    pub extended_length_m: f64,
    /// Parameter tables in increasing temperature.
    pub table: Vec<TemperatureTable>,
    /// Quadratic fits of each table, computed on load.
    #[serde(skip)]
    fits: Vec<CurrentQuadratic>,
}

impl DamperDataSet {
    /// Names of the built-in data sets.
    pub fn builtin_names() -> impl Iterator<Item = &'static str> {
        BUILTIN.iter().map(|(n, _)| *n)
    }

    /// The TOML text of every built-in data set, by name.
    pub fn builtin_sources() -> impl Iterator<Item = (&'static str, &'static str)> {
        BUILTIN.iter().copied()
    }

    /// A built-in data set by name (`gse` or `efv`).
    pub fn builtin(name: &str) -> Result<Self, DataSetError> {
        let (_, text) = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| DataSetError::Unknown(name.to_string()))?;
        Self::from_toml(name, text)
    }

    /// Parses and validates a data set from TOML text; `origin` names it in errors.
    pub fn from_toml(origin: &str, text: &str) -> Result<Self, DataSetError> {
        let set: Self = toml::from_str(text)
            .map_err(|source| DataSetError::Parse { name: origin.to_string(), source })?;
        set.checked(origin)
    }

    /// A data set from its parts, validated as a file of them would be: the one constructor
    /// of a data set built in code (an identification, a study's linear damper).
    pub fn new(limits: DataSetLimits, table: Vec<TemperatureTable>) -> Result<Self, DataSetError> {
        let origin = limits.name.clone();
        let DataSetLimits { name, description, phi_max_a, coil_lag_s, stroke_m, extended_length_m } =
            limits;
        let set = Self {
            name,
            description,
            phi_max_a,
            coil_lag_s,
            stroke_m,
            extended_length_m,
            table,
            fits: Vec::new(),
        };
        set.checked(&origin)
    }

    /// The data set as the TOML text [`DamperDataSet::from_toml`] reads back to the bit.
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(self)
    }

    fn checked(mut self, origin: &str) -> Result<Self, DataSetError> {
        self.validate(origin)?;
        self.fits = self.table.iter().map(TemperatureTable::fit).collect();
        self.validate_fits(origin)?;
        Ok(self)
    }

    fn validate(&self, origin: &str) -> Result<(), DataSetError> {
        let bad = |message: String| DataSetError::Invalid { name: origin.to_string(), message };
        for (what, v) in [
            ("phi_max_a", self.phi_max_a),
            ("coil_lag_s", self.coil_lag_s),
            ("stroke_m", self.stroke_m),
            ("extended_length_m", self.extended_length_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(format!("`{what}` must be positive and finite, got {v}")));
            }
        }
        if self.table.is_empty() {
            return Err(bad("no `[[table]]` of parameters".into()));
        }
        for w in self.table.windows(2) {
            if w[1].temperature_c.partial_cmp(&w[0].temperature_c)
                != Some(std::cmp::Ordering::Greater)
            {
                return Err(bad(format!(
                    "tables must be in strictly increasing temperature ({} °C follows {} °C)",
                    w[1].temperature_c, w[0].temperature_c
                )));
            }
        }
        for t in &self.table {
            let at = format!("table at {} °C", t.temperature_c);
            if !t.temperature_c.is_finite() {
                return Err(bad(format!("{at}: temperature must be finite")));
            }
            let n = t.currents_a.len();
            if n < 3 {
                return Err(bad(format!(
                    "{at}: a quadratic in current (4.52) needs at least 3 currents, got {n}"
                )));
            }
            for (i, &c) in t.currents_a.iter().enumerate() {
                if !(c.is_finite() && (0.0..=self.phi_max_a).contains(&c)) {
                    return Err(bad(format!("{at}: current {c} A is outside [0, phi_max_a]")));
                }
                if i > 0 && c <= t.currents_a[i - 1] {
                    return Err(bad(format!("{at}: currents must be strictly increasing")));
                }
            }
            for (col, values) in t.columns() {
                if values.len() != n {
                    return Err(bad(format!(
                        "{at}: `{col}` has {} values for {n} currents",
                        values.len()
                    )));
                }
                for &v in values {
                    let negative_ok = col == "f0_n";
                    if !v.is_finite() || (!negative_ok && v < 0.0) {
                        return Err(bad(format!(
                            "{at}: `{col}` = {v} must be finite and non-negative (2.22 constrains all parameters positive)"
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// The quadratic fit must stay physical between tabulated currents.
    fn validate_fits(&self, origin: &str) -> Result<(), DataSetError> {
        let names = ["f0", "k_d", "c_po", "m_f", "f_y", "lambda1", "lambda2"];
        for (t, fit) in self.table.iter().zip(&self.fits) {
            for k in 0..=50 {
                let phi = self.phi_max_a * k as f64 / 50.0;
                let p = fit.at(phi).to_array();
                // m_f may dip marginally below zero where the data say it is zero (2.5.2.2).
                let tolerance = [f64::NEG_INFINITY, 0.0, 0.0, -0.05, 0.0, 0.0, 0.0];
                for (i, name) in names.iter().enumerate().skip(1) {
                    if p[i] < tolerance[i] {
                        return Err(DataSetError::Invalid {
                            name: origin.to_string(),
                            message: format!(
                                "table at {} °C: the quadratic fit (4.52) of `{name}` is {:.4} at {phi:.3} A; it must stay non-negative over [0, phi_max_a]",
                                t.temperature_c, p[i]
                            ),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Tabulated temperature range [°C].
    pub fn temperature_range(&self) -> (f64, f64) {
        (self.table[0].temperature_c, self.table[self.table.len() - 1].temperature_c)
    }

    /// The current-quadratic model (4.52) at `temperature_c`, interpolated linearly between the
    /// fits of the neighbouring tables; a data set with one table is temperature independent.
    pub fn model_at(&self, temperature_c: f64) -> Result<CurrentQuadratic, DataSetError> {
        let (min_c, max_c) = self.temperature_range();
        if self.table.len() == 1 && temperature_c.is_finite() {
            return Ok(self.fits[0]);
        }
        if !(temperature_c >= min_c && temperature_c <= max_c) {
            return Err(DataSetError::TemperatureOutOfRange {
                name: self.name.clone(),
                temperature_c,
                min_c,
                max_c,
            });
        }
        let i =
            self.table.windows(2).position(|w| temperature_c <= w[1].temperature_c).unwrap_or(0);
        let (t0, t1) = (self.table[i].temperature_c, self.table[i + 1].temperature_c);
        let s = (temperature_c - t0) / (t1 - t0);
        let (a, b) = (&self.fits[i], &self.fits[i + 1]);
        let mut coefficients = [[0.0; 3]; 7];
        for (k, c) in coefficients.iter_mut().enumerate() {
            for (p, v) in c.iter_mut().enumerate() {
                *v = a.coefficients[k][p] + s * (b.coefficients[k][p] - a.coefficients[k][p]);
            }
        }
        Ok(CurrentQuadratic { coefficients })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two paths to one data set: a built-in file read, written by `to_toml` and read back
    /// gives the same set to the bit, and `new` from its parts gives it too.
    #[test]
    fn a_data_set_written_reads_back_to_the_bit() {
        for name in DamperDataSet::builtin_names() {
            let set = DamperDataSet::builtin(name).unwrap();
            let text = set.to_toml().unwrap();
            assert_eq!(DamperDataSet::from_toml(name, &text).unwrap(), set);
            let limits = DataSetLimits {
                name: set.name.clone(),
                description: set.description.clone(),
                phi_max_a: set.phi_max_a,
                coil_lag_s: set.coil_lag_s,
                stroke_m: set.stroke_m,
                extended_length_m: set.extended_length_m,
            };
            assert_eq!(DamperDataSet::new(limits, set.table.clone()).unwrap(), set);
        }
    }
}
