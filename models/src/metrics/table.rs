//! The metrics of table 5.1 by name: the [`Metric`] enum, their JSON objects (SI, and g and
//! inches for display) and the markdown table a recording carries.

use super::Metrics;
use serde_json::{Map, Value, json};

/// One of the ten performance metrics of table 5.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Metric {
    /// m1: 1st rocking mode, x.
    M1,
    /// m2: 1st rocking mode, y.
    M2,
    /// m3: 2nd rocking mode, x.
    M3,
    /// m4: 2nd rocking mode, y.
    M4,
    /// m5: vertical translation mode, z.
    M5,
    /// m6: yaw mode, f(x, y).
    M6,
    /// m7: high frequency, f(x, y, z).
    M7,
    /// m8: overall RMS acceleration, f(x, y, z).
    M8,
    /// m9: overall maximum acceleration, f(x, y, z).
    M9,
    /// m10: impingement, the maximum relative displacement.
    M10,
}

impl Metric {
    /// m1 … m10 in the order of table 5.1 (the order of [`Metrics::m`]).
    pub const ALL: [Metric; 10] = [
        Metric::M1,
        Metric::M2,
        Metric::M3,
        Metric::M4,
        Metric::M5,
        Metric::M6,
        Metric::M7,
        Metric::M8,
        Metric::M9,
        Metric::M10,
    ];

    /// Its position in [`Metrics::m`] (m1 is 0).
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its name in table 5.1 and in every JSON object: `m1` … `m10`.
    pub fn name(self) -> &'static str {
        ["m1", "m2", "m3", "m4", "m5", "m6", "m7", "m8", "m9", "m10"][self.index()]
    }

    /// What it measures, in table 5.1's words.
    pub fn description(self) -> &'static str {
        [
            "1st rocking mode, x",
            "1st rocking mode, y",
            "2nd rocking mode, x",
            "2nd rocking mode, y",
            "vertical translation mode, z",
            "yaw mode, f(x, y)",
            "high frequency, f(x, y, z)",
            "overall RMS accel., f(x, y, z)",
            "overall max. accel., f(x, y, z)",
            "impingement: max. relative displacement",
        ][self.index()]
    }

    /// Its display unit (`g`, or `in` for m10) and its SI unit (`m/s²`, or `m`).
    pub fn units(self) -> (&'static str, &'static str) {
        if self == Metric::M10 { ("in", "m") } else { ("g", "m/s²") }
    }
}

impl Metrics {
    /// One metric in SI units (m/s², m).
    pub fn si(&self, metric: Metric) -> f64 {
        self.m[metric.index()]
    }

    /// One metric in display units (g, in).
    pub fn shown(&self, metric: Metric) -> f64 {
        self.display()[metric.index()]
    }
}

/// `object` (a JSON object) with the metric fields every result carries: `metrics` (SI),
/// `metrics_display` (g, in), `metrics_hat` and `metrics_hat_band_rms` (the band-RMS m̂),
/// `metrics_hat_area_hz` (the m̂ of 6.4 as areas; an undefined one null) and
/// `metrics_hat_undefined` (why each undefined m̂ is, `crate::metrics::EMPTY_BAND_FRACTION`).
pub fn with_metrics(mut object: Value, m: &Metrics) -> Value {
    if let Value::Object(map) = &mut object {
        map.insert("metrics".into(), si_json(m));
        map.insert("metrics_display".into(), display_json(m));
        map.insert("metrics_hat".into(), hat_json(m.m_hat));
        map.insert("metrics_hat_band_rms".into(), hat_json(m.m_hat));
        map.insert("metrics_hat_area_hz".into(), hat_json(m.m_hat_area));
        map.insert("metrics_hat_undefined".into(), json!(m.m_hat_undefined));
    }
    object
}

/// `{"m1": …, …}` in SI (m/s², m).
pub fn si_json(m: &Metrics) -> Value {
    by_name(&m.m)
}

/// `{"m1": …, …}` in g and inches.
pub fn display_json(m: &Metrics) -> Value {
    by_name(&m.display())
}

fn by_name(values: &[f64; 10]) -> Value {
    Value::Object(
        Metric::ALL
            .iter()
            .map(|k| (k.name().to_string(), json!(values[k.index()])))
            .collect::<Map<_, _>>(),
    )
}

/// `{"m1_hat": …, …}`, or null without a floor input.
pub fn hat_json(values: Option<[f64; 7]>) -> Value {
    match values {
        None => Value::Null,
        Some(h) => Value::Object(
            h.iter()
                .enumerate()
                .map(|(k, v)| (format!("m{}_hat", k + 1), json!(v)))
                .collect::<Map<_, _>>(),
        ),
    }
}

/// The metrics (and the limit events of the run) as a markdown document for the recording.
pub fn markdown(m: &Metrics, events: &[crate::suspension::limits::Event]) -> String {
    let mut s = String::from(
        "# Metrics (table 5.1), top corner\n\n| | | value | SI |\n|---|---|---:|---:|\n",
    );
    for k in Metric::ALL {
        let (unit, si_unit) = k.units();
        s += &format!(
            "| {} | {} | {:.4} {unit} | {:.4} {si_unit} |\n",
            k.name(),
            k.description(),
            m.shown(k),
            m.si(k)
        );
    }
    if !events.is_empty() {
        s += "\n## Events\n\n";
        for e in events {
            s += &format!("- {:.3} s, {}: {}\n", e.time_s, e.element, e.kind);
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The enum's order is table 5.1's: each name carries its own index.
    #[test]
    fn names_follow_the_order_of_table_5_1() {
        for (k, metric) in Metric::ALL.iter().enumerate() {
            assert_eq!(metric.name(), format!("m{}", k + 1));
            assert_eq!(metric.index(), k);
        }
    }
}
