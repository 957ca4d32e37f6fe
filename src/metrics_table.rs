//! The metrics of table 5.1 as printed tables (g and inches); their names and JSON objects are
//! `models::metrics::table`.

use models::metrics::Metrics;
pub use models::metrics::table::{Metric, markdown, with_metrics};

/// The names m1 … m10, as the radar plots label their axes.
pub fn names() -> Vec<&'static str> {
    Metric::ALL.iter().map(|k| k.name()).collect()
}

/// Prints the table of m1–m10 with display and SI values, and m̂ when present.
pub fn print(m: &Metrics) {
    say!("  {:<5} {:<42} {:>12} {:>14}", "", "table 5.1", "value", "SI");
    for k in Metric::ALL {
        let (unit, si_unit) = k.units();
        let (name, desc) = (k.name(), k.description());
        say!("  {name:<5} {desc:<42} {:>9.4} {unit:<2} {:>10.4} {si_unit}", m.shown(k), m.si(k));
    }
    if let Some(h) = m.m_hat_area {
        let text: Vec<String> =
            h.iter().enumerate().map(|(k, v)| format!("m̂{}={v:.3}", k + 1)).collect();
        say!("  pseudo-transmissibility areas (6.4) [Hz]: {}", text.join("  "));
    }
    for note in &m.m_hat_undefined {
        say!("  {note}");
    }
}

/// The centres of m1–m6's bands [Hz], comma-separated.
pub fn centres_text(freqs: &models::metrics::ModeFrequencies) -> String {
    freqs.as_array().iter().map(|v| format!("{v:.3}")).collect::<Vec<_>>().join(", ")
}

/// Prints the centres of m1–m6's bands and the rule that chose them.
pub fn print_centres(freqs: &models::metrics::ModeFrequencies, rule: &str) {
    say!("  bands of m1–m6 centred at {} Hz ({rule})", centres_text(freqs));
}
