//! A sweep plan as its TOML file gives it: the design, the plan seed, the factors (each one
//! value, a list of levels, a range or a distribution) and the damper-to-damper scatter. Every
//! problem is found before any case runs and reported with the line it is on.

pub use super::factor::Design;
use super::factor::{Factor, FactorName, Spread};
use std::collections::BTreeMap;
use toml::Spanned;

/// A bad plan: what is wrong and the line it is on (1-based).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct PlanError {
    /// The line of the plan file.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// The `[scatter]` keys: the lumped parameters of (2.16) in [`models::damper::DamperScatter`]
/// order (f0, k_d, c_po, m_f, f_y, λ1, λ2).
pub const SCATTER_NAMES: [&str; 7] = ["f0", "k_d", "c_po", "m_f", "f_y", "lambda1", "lambda2"];

/// The scatter is a normal factor truncated at this many standard deviations.
pub const SCATTER_TRUNCATION_SD: f64 = 3.0;

/// The most cases a plan may have (a larger design is almost certainly a mistake in `levels`
/// or `samples`, and its case list would not fit in memory).
pub const MAX_CASES: usize = 10_000_000;

/// What a plan needs to know of a configuration it names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfigurationFacts {
    /// The temperatures every damper's data set is characterized over [°C].
    pub temperature_range_c: (f64, f64),
    /// The configuration's payload mass [kg].
    pub mass_kg: f64,
    /// The configuration's CG height as a fraction of the cabinet height.
    pub cg_fraction: f64,
}

/// A checked sweep plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// How the cases are drawn.
    pub design: Design,
    /// Number of cases of a sampled design.
    pub samples: usize,
    /// The plan seed every case's seed derives from.
    pub seed: u64,
    /// The factors, one per [`FactorName`] in its canonical order (defaults for those the plan
    /// does not name).
    pub factors: Vec<Factor>,
    /// Relative standard deviation of each lumped parameter (order of [`SCATTER_NAMES`]).
    pub scatter_rsd: [f64; 7],
    /// A fixed inertia diagonal about the CG [kg m²], if the plan gives one.
    pub inertia_kg_m2: Option<[f64; 3]>,
    /// A hash of the plan text, which ties result files to their plan.
    pub fingerprint: String,
}

/// The plan file's top level, with spans for the line numbers.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPlan {
    description: Option<String>,
    design: Option<Spanned<String>>,
    samples: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
    inertia_kg_m2: Option<Spanned<[f64; 3]>>,
    #[serde(default)]
    factors: BTreeMap<Spanned<String>, Spanned<toml::Value>>,
    #[serde(default)]
    scatter: BTreeMap<Spanned<String>, Spanned<f64>>,
}

/// The 1-based line of byte offset `at` in `text`.
fn line_of(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].bytes().filter(|b| *b == b'\n').count() + 1
}

impl Plan {
    /// Parses and checks a plan; `configuration` tells what a configuration name resolves to
    /// (or why it cannot be resolved).
    pub fn parse(
        text: &str,
        configuration: &dyn Fn(&str) -> Result<ConfigurationFacts, String>,
    ) -> Result<Self, PlanError> {
        let raw: RawPlan = toml::from_str(text).map_err(|e| PlanError {
            line: e.span().map_or(1, |s| line_of(text, s.start)),
            message: e.message().to_string(),
        })?;
        let _ = raw.description;
        let at = |span: std::ops::Range<usize>| line_of(text, span.start);
        let err =
            |span: std::ops::Range<usize>, message: String| PlanError { line: at(span), message };
        let design = match &raw.design {
            None => Design::Factorial,
            Some(d) => match d.get_ref().as_str() {
                "factorial" => Design::Factorial,
                "latin-hypercube" => Design::LatinHypercube,
                "random" => Design::Random,
                other => {
                    return Err(err(
                        d.span(),
                        format!(
                            "unknown design `{other}`: give factorial, latin-hypercube or random"
                        ),
                    ));
                }
            },
        };
        let samples = check_samples(text, &raw, design, &err)?;
        let seed = match &raw.seed {
            None => 1,
            Some(s) => u64::try_from(*s.get_ref()).map_err(|_| {
                err(s.span(), format!("seed must not be negative, got {}", s.get_ref()))
            })?,
        };
        let mut given = BTreeMap::new();
        for (key, value) in &raw.factors {
            let name = FactorName::from_key(key.get_ref()).ok_or_else(|| {
                err(
                    key.span(),
                    format!(
                        "unknown factor `{}`: the factors are {}",
                        key.get_ref(),
                        FactorName::ALL.map(|f| f.key()).join(", ")
                    ),
                )
            })?;
            let factor = Factor::parse(name, value.get_ref(), design)
                .map_err(|message| err(value.span(), format!("{}: {message}", name.key())))?;
            given.insert(name, (factor, value.span()));
        }
        let scatter_rsd = parse_scatter(&raw, &err)?;
        check_fmu_scatter(&given, &scatter_rsd, &err)?;
        let inertia_kg_m2 = match &raw.inertia_kg_m2 {
            None => None,
            Some(i) if i.get_ref().iter().all(|v| v.is_finite() && *v > 0.0) => Some(*i.get_ref()),
            Some(i) => {
                return Err(err(i.span(), "inertia_kg_m2 must be three positive values".into()));
            }
        };
        let factors = FactorName::ALL
            .iter()
            .map(|name| {
                given.get(name).map_or_else(|| Factor::default_of(*name), |(f, _)| f.clone())
            })
            .collect::<Vec<_>>();
        check_physical(&factors, &given, inertia_kg_m2, configuration, &err)?;
        check_case_count(&factors, &given, design, &err)?;
        check_run_length(&factors, &given, &err)?;
        Ok(Self {
            design,
            samples,
            seed,
            factors,
            scatter_rsd,
            inertia_kg_m2,
            fingerprint: fingerprint(text),
        })
    }

    /// The factor `name`.
    pub fn factor(&self, name: FactorName) -> &Factor {
        &self.factors[name as usize]
    }
}

/// The number of cases of a sampled design (0 for a factorial one, which must not give it).
fn check_samples(
    text: &str,
    raw: &RawPlan,
    design: Design,
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<usize, PlanError> {
    match (&raw.samples, design) {
        (Some(s), Design::Factorial) => Err(err(
            s.span(),
            "samples is for design = latin-hypercube or random; a factorial plan runs every combination"
                .into(),
        )),
        (None, Design::Factorial) => Ok(0),
        (Some(s), _) if *s.get_ref() as u64 > MAX_CASES as u64 => Err(err(
            s.span(),
            format!("samples = {} is more than the {MAX_CASES} cases a plan may have", s.get_ref()),
        )),
        (Some(s), _) if *s.get_ref() >= 1 => Ok(*s.get_ref() as usize),
        (Some(s), _) => Err(err(s.span(), format!("samples must be at least 1, got {}", s.get_ref()))),
        (None, _) => Err(PlanError {
            line: raw.design.as_ref().map_or(1, |d| line_of(text, d.span().start)),
            message: "a sampled design needs `samples = N`".into(),
        }),
    }
}

/// A factorial plan's cases must not exceed [`MAX_CASES`]; the error names the factor with the
/// most levels.
fn check_case_count(
    factors: &[Factor],
    given: &BTreeMap<FactorName, (Factor, std::ops::Range<usize>)>,
    design: Design,
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<(), PlanError> {
    if design != Design::Factorial {
        return Ok(());
    }
    if super::design::factorial_count(factors).is_some_and(|n| n <= MAX_CASES) {
        return Ok(());
    }
    let widest = factors.iter().max_by_key(|f| f.levels()).expect("13 factors");
    let span = given.get(&widest.name).map_or(0..0, |(_, s)| s.clone());
    Err(err(
        span,
        format!("the factorial plan has more than the {MAX_CASES} cases a plan may have"),
    ))
}

/// The longest run at the smallest step must fit a floor (models::signals::grid_samples, the
/// check every floor passes); the error names the duration's line.
fn check_run_length(
    factors: &[Factor],
    given: &BTreeMap<FactorName, (Factor, std::ops::Range<usize>)>,
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<(), PlanError> {
    let bounds = |name: FactorName| match &factors[name as usize].spread {
        Spread::Number(n) => n.bounds(),
        _ => None,
    };
    let (Some((_, longest)), Some((smallest, _))) =
        (bounds(FactorName::DurationS), bounds(FactorName::DtS))
    else {
        return Ok(());
    };
    models::signals::grid_samples(longest, smallest).map(|_| ()).map_err(|e| {
        let span = given
            .get(&FactorName::DurationS)
            .or_else(|| given.get(&FactorName::DtS))
            .map_or(0..0, |(_, s)| s.clone());
        err(span, format!("duration_s up to {longest:?} s at dt_s down to {smallest:?} s: {e}"))
    })
}

/// FMU legs take no scatter: a plan must not ask for both.
fn check_fmu_scatter(
    given: &BTreeMap<FactorName, (Factor, std::ops::Range<usize>)>,
    scatter_rsd: &[f64; 7],
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<(), PlanError> {
    if let Some((legs, span)) = given.get(&FactorName::Legs)
        && scatter_rsd.iter().any(|s| *s > 0.0)
        && legs.texts().iter().any(|l| l == "fmu")
    {
        return Err(err(
        span.clone(),
        "legs: a scattered damper runs only in process (the leg FMU has no scatter parameters); \
         drop \"fmu\" or the [scatter] table"
            .into(),
        ));
    }
    Ok(())
}

/// The scatter table: a relative standard deviation per lumped parameter, each small enough
/// that the truncated normal factor stays positive.
fn parse_scatter(
    raw: &RawPlan,
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<[f64; 7], PlanError> {
    let mut rsd = [0.0; 7];
    for (key, value) in &raw.scatter {
        let Some(k) = SCATTER_NAMES.iter().position(|n| n == key.get_ref()) else {
            return Err(err(
                key.span(),
                format!(
                    "unknown lumped parameter `{}` in [scatter]: give {}",
                    key.get_ref(),
                    SCATTER_NAMES.join(", ")
                ),
            ));
        };
        let v = *value.get_ref();
        let limit = 1.0 / SCATTER_TRUNCATION_SD;
        if !(v.is_finite() && (0.0..limit).contains(&v)) {
            return Err(err(
                value.span(),
                format!(
                    "scatter {}: a relative standard deviation of {v} can make the parameter zero or negative \
                     (the factor 1 + rsd·z is truncated at |z| = {SCATTER_TRUNCATION_SD}); give 0 ≤ rsd < {limit:.3}",
                    key.get_ref()
                ),
            ));
        }
        rsd[k] = v;
    }
    Ok(rsd)
}

/// Checks that every value a factor can take is physical: positive masses, CG fractions in
/// [0, 1], temperatures the configurations' data sets cover, and so on.
fn check_physical(
    factors: &[Factor],
    given: &BTreeMap<FactorName, (Factor, std::ops::Range<usize>)>,
    inertia: Option<[f64; 3]>,
    configuration: &dyn Fn(&str) -> Result<ConfigurationFacts, String>,
    err: &dyn Fn(std::ops::Range<usize>, String) -> PlanError,
) -> Result<(), PlanError> {
    let span_of = |name: FactorName| given.get(&name).map_or(0..0, |(_, s)| s.clone());
    let mut temperature_range = (f64::NEG_INFINITY, f64::INFINITY);
    let mut payloads = Vec::new();
    for c in factors[FactorName::Config as usize].texts() {
        let facts = configuration(&c).map_err(|m| err(span_of(FactorName::Config), m))?;
        let (lo, hi) = facts.temperature_range_c;
        temperature_range = (temperature_range.0.max(lo), temperature_range.1.min(hi));
        payloads.push((facts.mass_kg, facts.cg_fraction));
    }
    for f in factors {
        let name = f.name;
        let (lo, hi) = match name {
            FactorName::TemperatureC | FactorName::CharacterizationC => temperature_range,
            _ => name.physical_range(),
        };
        let why = match name {
            FactorName::TemperatureC | FactorName::CharacterizationC => format!(
                "the configurations' damper data sets are characterized over [{lo}, {hi}] °C"
            ),
            _ => name.physical_note().to_string(),
        };
        if let Spread::Number(spec) = &f.spread {
            spec.check_within(lo, hi, &why)
                .map_err(|m| err(span_of(name), format!("{}: {m}", name.key())))?;
        }
        if let Spread::Text(values) = &f.spread {
            for v in values {
                name.check_text(v)
                    .map_err(|m| err(span_of(name), format!("{}: {m}", name.key())))?;
            }
        }
    }
    if inertia.is_none() {
        let span = match given.contains_key(&FactorName::MassKg) {
            true => span_of(FactorName::MassKg),
            false => span_of(FactorName::CgFraction),
        };
        super::factor::check_inertia_rule(factors, &payloads).map_err(|m| err(span, m))?;
    }
    Ok(())
}

/// A short hash of the plan text (FNV-1a, 64 bit), written into every result file so that
/// parts of different plans are never merged.
fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}
