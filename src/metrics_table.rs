//! The metrics of table 5.1 as printed tables and JSON objects (SI in JSON, g and inches in print).

use models::metrics::Metrics;
use serde_json::{Map, Value, json};

/// Names and descriptions of m1–m10 (table 5.1).
pub const NAMES: [(&str, &str); 10] = [
    ("m1", "1st rocking mode, x"),
    ("m2", "1st rocking mode, y"),
    ("m3", "2nd rocking mode, x"),
    ("m4", "2nd rocking mode, y"),
    ("m5", "vertical translation mode, z"),
    ("m6", "yaw mode, f(x, y)"),
    ("m7", "high frequency, f(x, y, z)"),
    ("m8", "overall RMS accel., f(x, y, z)"),
    ("m9", "overall max. accel., f(x, y, z)"),
    ("m10", "impingement: max. relative displacement"),
];

/// `object` (a JSON object) with the metric fields every result carries: `metrics` (SI),
/// `metrics_display` (g, in), `metrics_hat` and `metrics_hat_band_rms` (the band-RMS m̂),
/// `metrics_hat_area_hz` (the m̂ of 6.4 as areas).
pub fn with_metrics(mut object: Value, m: &Metrics) -> Value {
    if let Value::Object(map) = &mut object {
        map.insert("metrics".into(), si(m));
        map.insert("metrics_display".into(), display(m));
        map.insert("metrics_hat".into(), hat(m));
        map.insert("metrics_hat_band_rms".into(), hat(m));
        map.insert("metrics_hat_area_hz".into(), hat_area(m));
    }
    object
}

/// `{"m1": …, …}` in SI (m/s², m).
pub fn si(m: &Metrics) -> Value {
    Value::Object(
        NAMES.iter().zip(m.m).map(|((n, _), v)| (n.to_string(), json!(v))).collect::<Map<_, _>>(),
    )
}

/// `{"m1": …, …}` in g and inches.
pub fn display(m: &Metrics) -> Value {
    Value::Object(
        NAMES
            .iter()
            .zip(m.display())
            .map(|((n, _), v)| (n.to_string(), json!(v)))
            .collect::<Map<_, _>>(),
    )
}

/// `{"m1_hat": …, …}` in the band-RMS reading (dimensionless), or null.
pub fn hat(m: &Metrics) -> Value {
    hat_object(m.m_hat)
}

/// `{"m1_hat": …, …}` as 6.4 defines them: areas under the amplitude pseudo-transmissibility
/// [Hz], or null.
pub fn hat_area(m: &Metrics) -> Value {
    hat_object(m.m_hat_area)
}

fn hat_object(values: Option<[f64; 7]>) -> Value {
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

/// Prints the table of m1–m10 with display and SI values, and m̂ when present.
pub fn print(m: &Metrics) {
    let d = m.display();
    say!("  {:<5} {:<42} {:>12} {:>14}", "", "table 5.1", "value", "SI");
    for (k, (name, desc)) in NAMES.iter().enumerate() {
        let (unit, si_unit) = if k == 9 { ("in", "m") } else { ("g", "m/s²") };
        say!("  {name:<5} {desc:<42} {:>9.4} {unit:<2} {:>10.4} {si_unit}", d[k], m.m[k]);
    }
    if let Some(h) = m.m_hat_area {
        let text: Vec<String> =
            h.iter().enumerate().map(|(k, v)| format!("m̂{}={v:.3}", k + 1)).collect();
        say!("  pseudo-transmissibility areas (6.4) [Hz]: {}", text.join("  "));
    }
}

/// The metrics (and the events of the run) as a markdown document for the recording.
pub fn markdown(m: &Metrics, events: &[models::suspension::limits::Event]) -> String {
    let d = m.display();
    let mut s = String::from(
        "# Metrics (table 5.1), top corner\n\n| | | value | SI |\n|---|---|---:|---:|\n",
    );
    for (k, (name, desc)) in NAMES.iter().enumerate() {
        let (unit, si_unit) = if k == 9 { ("in", "m") } else { ("g", "m/s²") };
        s += &format!("| {name} | {desc} | {:.4} {unit} | {:.4} {si_unit} |\n", d[k], m.m[k]);
    }
    if !events.is_empty() {
        s += "\n## Events\n\n";
        for e in events {
            s += &format!("- {:.3} s, {}: {}\n", e.time_s, e.element, e.kind);
        }
    }
    s
}
