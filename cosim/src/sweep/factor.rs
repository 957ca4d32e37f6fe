//! The factors a sweep varies, how a plan spreads each one (a value, levels, a range, a
//! distribution), and the value a case takes.

use statrs::distribution::{ContinuousCDF, Normal};

/// How the cases are drawn from the factors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Design {
    /// Every combination of the factors' levels.
    Factorial,
    /// `samples` cases by Latin hypercube: each factor's range cut into `samples` equally
    /// likely strata, each stratum drawn once.
    LatinHypercube,
    /// `samples` independent random cases.
    Random,
}

/// The factors a plan may name, in their canonical order (the order of the result table's
/// columns and of the factorial design's nesting, the first varying slowest).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FactorName {
    /// Configuration: a built-in name or a URDF path.
    Config,
    /// Control law.
    Control,
    /// Plant: `scene` or `reference`.
    Engine,
    /// Legs: `in-process` or `fmu` (our leg FMU, as `mrsim run` uses it).
    Legs,
    /// Payload mass [kg] (default: the configuration's).
    MassKg,
    /// CG height as a fraction of the cabinet height (default: the configuration's).
    CgFraction,
    /// Damper operating temperature [°C].
    TemperatureC,
    /// Controller characterization temperature [°C] (3.5.3).
    CharacterizationC,
    /// Built-in floor disturbance.
    FloorKind,
    /// A measured floor record (CSV, as `mrsim run --record` reads it) instead of a synthesized
    /// floor; empty: none. The run lasts the record.
    FloorRecord,
    /// Seed of the floor's random phases (default: the case seed).
    FloorSeed,
    /// Floor amplitude factor.
    FloorScale,
    /// Simulated time [s].
    DurationS,
    /// Communication step [s].
    DtS,
    /// The legs' sensing: `ideal` or `ic-box` (the IC box of 5.4, its noise seeded by the case).
    Sensing,
}

impl FactorName {
    /// Every factor in canonical order.
    pub const ALL: [FactorName; 15] = [
        Self::Config,
        Self::Control,
        Self::Engine,
        Self::Legs,
        Self::MassKg,
        Self::CgFraction,
        Self::TemperatureC,
        Self::CharacterizationC,
        Self::FloorKind,
        Self::FloorRecord,
        Self::FloorSeed,
        Self::FloorScale,
        Self::DurationS,
        Self::DtS,
        Self::Sensing,
    ];

    /// The key in the plan's `[factors]` table and the result table's column.
    pub fn key(self) -> &'static str {
        match self {
            Self::Config => "config",
            Self::Control => "control",
            Self::Engine => "engine",
            Self::Legs => "legs",
            Self::MassKg => "mass_kg",
            Self::CgFraction => "cg_fraction",
            Self::TemperatureC => "temperature_c",
            Self::CharacterizationC => "characterization_c",
            Self::FloorKind => "floor_kind",
            Self::FloorRecord => "floor_record",
            Self::FloorSeed => "floor_seed",
            Self::FloorScale => "floor_scale",
            Self::DurationS => "duration_s",
            Self::DtS => "dt_s",
            Self::Sensing => "sensing",
        }
    }

    /// The factor a plan key names.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.key() == key)
    }

    /// Whether the factor takes names (its table column is text).
    pub fn is_text(self) -> bool {
        matches!(
            self,
            Self::Config
                | Self::Control
                | Self::Engine
                | Self::Legs
                | Self::FloorKind
                | Self::FloorRecord
                | Self::Sensing
        )
    }

    /// The physical range of a numeric factor (temperatures: the data sets' range, checked by
    /// the plan).
    pub fn physical_range(self) -> (f64, f64) {
        match self {
            Self::MassKg | Self::FloorScale => (f64::MIN_POSITIVE, f64::INFINITY),
            Self::CgFraction => (0.0, 1.0),
            Self::DurationS => (models::signals::MIN_SPAN_S, f64::INFINITY),
            Self::DtS => (f64::MIN_POSITIVE, models::signals::MAX_STEP_S),
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    /// Why the physical range is what it is, for the error message (temperatures: the plan
    /// states the data sets' range).
    pub fn physical_note(self) -> &'static str {
        match self {
            Self::MassKg => "a mass must be positive",
            Self::FloorScale => "a floor scale must be positive",
            Self::CgFraction => "a CG fraction lies between 0 and 1",
            Self::DurationS => "a run lasts at least 1 s",
            Self::DtS => "a step lies in (0, 0.05] s",
            _ => "",
        }
    }

    /// Checks one value of a text factor.
    pub fn check_text(self, v: &str) -> Result<(), String> {
        let names = |all: Vec<&'static str>| all;
        let known: Vec<&str> = match self {
            Self::Control => names(Control::ALL.iter().map(|c| c.name()).collect()),
            Self::Engine => names(Engine::ALL.iter().map(|e| e.name()).collect()),
            Self::Legs => vec!["in-process", "fmu"],
            Self::Sensing => names(SensingKind::ALL.iter().map(|k| k.name()).collect()),
            Self::FloorKind => names(DisturbanceKind::ALL.iter().map(|k| k.name()).collect()),
            Self::FloorRecord if v.is_empty() || std::path::Path::new(v).is_file() => {
                return Ok(());
            }
            Self::FloorRecord => return Err(format!("there is no floor record file `{v}`")),
            _ => return Ok(()),
        };
        if known.contains(&v) {
            Ok(())
        } else {
            Err(format!("unknown value `{v}`: give one of {}", known.join(", ")))
        }
    }
}

use crate::control::Control;
use crate::plant::Engine;
use models::control::ic_box::SensingKind;
use models::signals::DisturbanceKind;

/// How a plan spreads a numeric factor.
#[derive(Debug, Clone, PartialEq)]
pub enum NumberSpread {
    /// The configuration's own value (mass and CG height when the plan does not name them).
    FromConfiguration,
    /// Levels.
    List(Vec<f64>),
    /// `min` to `max`: `levels` evenly spaced levels, or (sampled designs without `levels`)
    /// uniform.
    Range {
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
        /// Evenly spaced levels, if given.
        levels: Option<usize>,
    },
    /// A normal distribution truncated to `[min, max]` (sampled designs only).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sd: f64,
        /// Lower truncation.
        min: f64,
        /// Upper truncation.
        max: f64,
    },
}

/// How a plan spreads the floor seed.
#[derive(Debug, Clone, PartialEq)]
pub enum SeedSpread {
    /// Each case's own seed: a new floor realization per case.
    Case,
    /// Levels.
    List(Vec<u64>),
}

/// How a plan spreads one factor.
#[derive(Debug, Clone, PartialEq)]
pub enum Spread {
    /// Names.
    Text(Vec<String>),
    /// Numbers.
    Number(NumberSpread),
    /// Floor seeds.
    Seed(SeedSpread),
}

/// The value a case takes for one factor.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A name.
    Text(String),
    /// A number.
    Number(f64),
    /// The configuration's own value.
    FromConfiguration,
    /// A floor seed.
    Seed(u64),
    /// The case's own seed.
    CaseSeed,
}

/// One factor of a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// Which factor.
    pub name: FactorName,
    /// How the plan spreads it.
    pub spread: Spread,
}

impl Factor {
    /// The factor when the plan does not name it: `mrsim run`'s default.
    pub fn default_of(name: FactorName) -> Self {
        let text = |s: &str| Spread::Text(vec![s.to_string()]);
        let number = |v: f64| Spread::Number(NumberSpread::List(vec![v]));
        let spread = match name {
            FactorName::Config => text("pyramid"),
            FactorName::Control => text("skyhook"),
            FactorName::Engine => text("scene"),
            FactorName::Legs => text("in-process"),
            FactorName::MassKg | FactorName::CgFraction => {
                Spread::Number(NumberSpread::FromConfiguration)
            }
            FactorName::TemperatureC => number(models::leg::defaults::TEMPERATURE_C),
            FactorName::CharacterizationC => {
                number(models::leg::defaults::CHARACTERIZATION_TEMPERATURE_C)
            }
            FactorName::FloorKind => text("colored-delivered"),
            FactorName::FloorRecord => text(""),
            FactorName::FloorSeed => Spread::Seed(SeedSpread::Case),
            FactorName::FloorScale => number(1.0),
            FactorName::DurationS => number(60.0),
            FactorName::DtS => number(1e-3),
            FactorName::Sensing => text(SensingKind::Ideal.name()),
        };
        Self { name, spread }
    }

    /// Reads a factor from its plan value: a scalar, a non-empty list, or a table
    /// `{ min, max, levels }` / `{ distribution = "normal", mean, sd, min, max }`.
    pub fn parse(name: FactorName, v: &toml::Value, design: Design) -> Result<Self, String> {
        let items: Vec<&toml::Value> = match v {
            toml::Value::Array(a) if a.is_empty() => return Err("an empty list of levels".into()),
            toml::Value::Array(a) => a.iter().collect(),
            toml::Value::Table(t) => {
                return Ok(Self { name, spread: Spread::Number(parse_table(name, t, design)?) });
            }
            other => vec![other],
        };
        let spread = if name.is_text() {
            Spread::Text(items.iter().map(|i| text_of(i)).collect::<Result<_, _>>()?)
        } else if name == FactorName::FloorSeed {
            match items.as_slice() {
                [toml::Value::String(s)] if s == "case" => Spread::Seed(SeedSpread::Case),
                _ => Spread::Seed(SeedSpread::List(
                    items.iter().map(|i| seed_of(i)).collect::<Result<_, _>>()?,
                )),
            }
        } else {
            Spread::Number(NumberSpread::List(
                items.iter().map(|i| number_of(i)).collect::<Result<_, _>>()?,
            ))
        };
        Ok(Self { name, spread })
    }

    /// The names of a text factor.
    pub fn texts(&self) -> Vec<String> {
        match &self.spread {
            Spread::Text(t) => t.clone(),
            _ => Vec::new(),
        }
    }

    /// Number of levels in a factorial design (1 for a fixed factor).
    pub fn levels(&self) -> usize {
        match &self.spread {
            Spread::Text(t) => t.len(),
            Spread::Number(NumberSpread::List(l)) => l.len(),
            Spread::Number(NumberSpread::Range { levels, .. }) => levels.unwrap_or(1),
            Spread::Seed(SeedSpread::List(l)) => l.len(),
            _ => 1,
        }
    }

    /// Whether the factor takes more than one value.
    pub fn varies(&self) -> bool {
        self.levels() > 1
            || matches!(
                self.spread,
                Spread::Number(
                    NumberSpread::Range { levels: None, .. } | NumberSpread::Normal { .. }
                )
            )
    }

    /// Level `i` of a factorial design.
    pub fn level(&self, i: usize) -> Value {
        match &self.spread {
            Spread::Text(t) => Value::Text(t[i].clone()),
            Spread::Number(NumberSpread::FromConfiguration) => Value::FromConfiguration,
            Spread::Number(NumberSpread::List(l)) => Value::Number(l[i]),
            Spread::Number(NumberSpread::Range { min, max, levels }) => {
                let n = levels.unwrap_or(1);
                if n == 1 {
                    Value::Number(*min)
                } else {
                    Value::Number(min + (max - min) * i as f64 / (n - 1) as f64)
                }
            }
            Spread::Number(NumberSpread::Normal { mean, .. }) => Value::Number(*mean),
            Spread::Seed(SeedSpread::Case) => Value::CaseSeed,
            Spread::Seed(SeedSpread::List(l)) => Value::Seed(l[i]),
        }
    }

    /// The value at probability `u` ∈ [0, 1) of a sampled design: a level by index, a range
    /// uniformly, a truncated normal by its inverse distribution function.
    pub fn at_probability(&self, u: f64) -> Value {
        let pick = |n: usize| ((u * n as f64) as usize).min(n - 1);
        match &self.spread {
            Spread::Number(NumberSpread::Range { min, max, levels: None }) => {
                Value::Number(min + (max - min) * u)
            }
            Spread::Number(NumberSpread::Normal { mean, sd, min, max }) => {
                Value::Number(truncated_normal(*mean, *sd, *min, *max, u))
            }
            _ => self.level(pick(self.levels())),
        }
    }
}

/// The quantile `u` of a normal distribution (`mean`, `sd`) truncated to `[min, max]`.
pub fn truncated_normal(mean: f64, sd: f64, min: f64, max: f64, u: f64) -> f64 {
    let n = Normal::new(mean, sd).expect("sd checked positive by the plan");
    let (a, b) = (n.cdf(min), n.cdf(max));
    n.inverse_cdf(a + u * (b - a)).clamp(min, max)
}

fn text_of(v: &toml::Value) -> Result<String, String> {
    v.as_str().map(str::to_string).ok_or_else(|| format!("expected a name, got {v}"))
}

fn number_of(v: &toml::Value) -> Result<f64, String> {
    match v {
        toml::Value::Float(f) if f.is_finite() => Ok(*f),
        toml::Value::Float(f) => Err(format!("expected a finite number, got {f}")),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(format!("expected a number, got {other}")),
    }
}

fn seed_of(v: &toml::Value) -> Result<u64, String> {
    v.as_integer()
        .and_then(|i| u64::try_from(i).ok())
        .ok_or_else(|| format!("expected \"case\" or non-negative integers, got {v}"))
}

/// A range or distribution table.
fn parse_table(name: FactorName, t: &toml::Table, design: Design) -> Result<NumberSpread, String> {
    if name.is_text() || name == FactorName::FloorSeed {
        return Err("takes a value or a list, not a range".into());
    }
    let get = |k: &str| t.get(k).map(number_of).transpose();
    let allowed: &[&str] = match t.get("distribution") {
        None => &["min", "max", "levels"],
        Some(_) => &["distribution", "mean", "sd", "min", "max"],
    };
    if let Some(k) = t.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(format!("unknown key `{k}` (a range takes {})", allowed.join(", ")));
    }
    let (min, max) = (get("min")?, get("max")?);
    match t.get("distribution").map(|d| d.as_str()) {
        None => {
            let (Some(min), Some(max)) = (min, max) else {
                return Err("a range needs min and max".into());
            };
            if !(min.is_finite() && max.is_finite() && min <= max) {
                return Err(format!("an empty range: min {min} > max {max}"));
            }
            let levels = match t.get("levels") {
                None if design == Design::Factorial && min < max => {
                    return Err("a range in a factorial plan needs `levels`".into());
                }
                None => None,
                Some(l) => match l.as_integer() {
                    Some(n) if n >= 1 => Some(n as usize),
                    _ => return Err(format!("levels must be a positive integer, got {l}")),
                },
            };
            Ok(NumberSpread::Range { min, max, levels })
        }
        Some(Some("normal")) => parse_normal(min, max, get("mean")?, get("sd")?, design),
        Some(d) => {
            Err(format!("unknown distribution {d:?}: give \"normal\" (or a range for uniform)"))
        }
    }
}

fn parse_normal(
    min: Option<f64>,
    max: Option<f64>,
    mean: Option<f64>,
    sd: Option<f64>,
    design: Design,
) -> Result<NumberSpread, String> {
    if design == Design::Factorial {
        return Err("a distribution needs a sampled design (latin-hypercube or random)".into());
    }
    let (Some(mean), Some(sd)) = (mean, sd) else {
        return Err("a normal distribution needs mean and sd".into());
    };
    if !(mean.is_finite() && sd.is_finite() && sd > 0.0) {
        return Err(format!(
            "a normal distribution needs a finite mean and sd > 0, got {mean}, {sd}"
        ));
    }
    let (Some(min), Some(max)) = (min, max) else {
        return Err(
            "an unbounded normal distribution can produce non-physical values: truncate it with min and max"
                .into(),
        );
    };
    if !(min < max && (min..=max).contains(&mean)) {
        return Err(format!("the truncation [{min}, {max}] must contain the mean {mean}"));
    }
    Ok(NumberSpread::Normal { mean, sd, min, max })
}

impl NumberSpread {
    /// The smallest and largest value the spread can take (None: the configuration's).
    pub fn bounds(&self) -> Option<(f64, f64)> {
        match self {
            Self::FromConfiguration => None,
            Self::List(l) => Some(
                l.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v))),
            ),
            Self::Range { min, max, .. } | Self::Normal { min, max, .. } => Some((*min, *max)),
        }
    }

    /// Checks that every value lies in `[lo, hi]`.
    pub fn check_within(&self, lo: f64, hi: f64, why: &str) -> Result<(), String> {
        self.bounds_within(lo, hi).map_err(|what| format!("{what}; {why}"))
    }

    fn bounds_within(&self, lo: f64, hi: f64) -> Result<(), String> {
        let Some((a, b)) = self.bounds() else { return Ok(()) };
        if a.is_finite() && b.is_finite() && a >= lo && b <= hi {
            return Ok(());
        }
        let what = if matches!(self, Self::Normal { .. }) {
            "the distribution can produce"
        } else {
            "the plan gives"
        };
        Err(format!("{what} values in [{a}, {b}]"))
    }
}

/// Checks that the payload inertia rule ([`crate::configurations::payload_inertia`]) stays
/// positive over the plan's masses and CG heights, whenever either varies from the
/// configurations' own `(mass [kg], CG fraction)`.
pub fn check_inertia_rule(factors: &[Factor], configurations: &[(f64, f64)]) -> Result<(), String> {
    let bounds = |name: FactorName| match &factors[name as usize].spread {
        Spread::Number(n) => n.bounds(),
        _ => None,
    };
    let (mass, cg) = (bounds(FactorName::MassKg), bounds(FactorName::CgFraction));
    if mass.is_none() && cg.is_none() {
        return Ok(());
    }
    let masses: Vec<f64> = match mass {
        Some((a, b)) => vec![a, b],
        None => configurations.iter().map(|c| c.0).collect(),
    };
    let fractions: Vec<f64> = match cg {
        Some((a, b)) => vec![a, b],
        None => configurations.iter().map(|c| c.1).collect(),
    };
    for m in &masses {
        for f in &fractions {
            let i = crate::configurations::payload_inertia(*m, *f);
            if !i.iter().all(|v| *v > 0.0) {
                return Err(format!(
                    "mass_kg/cg_fraction: the payload inertia, interpolated through the dissertation's three \
                     payload variants, is not positive at {m} kg with the CG at {f} ({i:?} kg m²): \
                     narrow the ranges or give inertia_kg_m2"
                ));
            }
        }
    }
    Ok(())
}
