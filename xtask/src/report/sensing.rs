//! Table 5.4 with the sensing the rig had — each damper's IC box (5.4, fig. 5.22;
//! `models::control::ic_box`) — and how the metrics move with the box's three least-known
//! figures: its high-pass corner, its noise and its sample rate. None of these runs chose a
//! parameter: the box's figures are reconstructed from the text and data sheets before any run.

use super::{Values, run_in_process};
use anyhow::{Context, Result};
use cosim::Scenario;
use cosim::plant::Engine;
use cosim::study::Control;
use models::control::ic_box::SensingSettings;
use models::signals::FloorRecord;
use rayon::prelude::*;

/// The controls of table 5.4, by key.
const CONTROLS: [(&str, Control); 3] =
    [("off", Control::Off), ("skyhook", Control::Skyhook), ("smc", Control::Smc)];

/// The box's figure a sensitivity row varies.
#[derive(Debug, Clone, Copy)]
enum Figure {
    Highpass,
    Noise,
    Rate,
}

/// The plausible range of each figure, one at a time about the data-sheet box, and why:
/// - the corner from a decade below the default (0.1 Hz) to the 1st rocking x mode the experiment
///   measured (0.4 Hz, 5.6.1), above which the filter would cut the mode it is to control;
/// - the noise from none to four times the data sheets' (installed boards see the supply's ripple
///   and the cabling's pick-up on top of the part's own noise);
/// - the rate from ten samples per period at the Colored band's top (10 Hz, 5.5.3) to the run's
///   own 1 ms step.
const SWEEP: [(Figure, &str, &[f64]); 3] = [
    (Figure::Highpass, "high-pass corner [Hz]", &[0.02, 0.05, 0.1, 0.2, 0.4]),
    (Figure::Noise, "noise [× data sheet]", &[0.0, 0.5, 1.0, 2.0, 4.0]),
    (Figure::Rate, "sample rate [Hz]", &[100.0, 250.0, 500.0, 1000.0]),
];

/// The metrics the sensitivity table shows.
const SHOWN: [usize; 4] = [1, 5, 7, 8];

impl Figure {
    fn key(self) -> &'static str {
        match self {
            Self::Highpass => "highpass",
            Self::Noise => "noise",
            Self::Rate => "rate",
        }
    }

    fn apply(self, value: f64) -> SensingSettings {
        let s = SensingSettings::ic_box();
        match self {
            Self::Highpass => SensingSettings { highpass_hz: value, ..s },
            Self::Noise => SensingSettings { noise_scale: value, ..s },
            Self::Rate => SensingSettings { sample_rate_hz: value, ..s },
        }
    }

    /// The figure's value in `s`.
    fn value_in(self, s: &SensingSettings) -> f64 {
        match self {
            Self::Highpass => s.highpass_hz,
            Self::Noise => s.noise_scale,
            Self::Rate => s.sample_rate_hz,
        }
    }
}

/// One IC-box co-simulation: its key, control and sensing.
type Job = (String, Control, SensingSettings);

fn jobs() -> Vec<Job> {
    let mut jobs: Vec<Job> = CONTROLS
        .iter()
        .map(|(c, control)| (format!("t54_icbox.scene.{c}"), *control, SensingSettings::ic_box()))
        .collect();
    for (c, control) in &CONTROLS[1..] {
        for (figure, _, values) in SWEEP {
            for (i, value) in values.iter().enumerate() {
                let key = format!("icbox_sens.{c}.{}.{i}", figure.key());
                jobs.push((key, *control, figure.apply(*value)));
            }
        }
    }
    jobs
}

/// Runs table 5.4's three laws with the IC box and the sensitivity sweep on the scene, on the
/// delivered floor; sets their metrics and the `icbox_sensitivity` block.
pub(super) fn runs(v: &mut Values, floor: &FloorRecord) -> Result<()> {
    let results = jobs()
        .par_iter()
        .map(|(key, control, sensing)| {
            let scenario = Scenario::new("pyramid", *control)?.with_sensing(*sensing);
            let out =
                run_in_process(&scenario, floor, Engine::Scene).with_context(|| key.clone())?;
            Ok((key.clone(), out))
        })
        .collect::<Result<Vec<_>>>()?;
    for (key, out) in &results {
        v.metrics(key, &out.metrics);
        v.set(format!("{key}.events"), out.events.len() as f64);
    }
    let table = sensitivity_table(v)?;
    v.1.insert("icbox_sensitivity".into(), table);
    Ok(())
}

/// The sensitivity table: for each figure and value, m1, m5, m7, m8 under Skyhook and SMC, with
/// ideal sensing's row first.
fn sensitivity_table(v: &Values) -> Result<String> {
    let mut s = String::from(
        "| box figure | value | Sky m1 | Sky m5 | Sky m7 | Sky m8 | SMC m1 | SMC m5 | SMC m7 | SMC m8 |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    let row = |s: &mut String, label: &str, value: &str, case: &dyn Fn(&str) -> String| {
        let mut cells = Vec::new();
        for c in ["skyhook", "smc"] {
            for k in SHOWN {
                cells.push(format!("{:.3}", v.get(&format!("{}.m{k}", case(c)))?));
            }
        }
        s.push_str(&format!("| {label} | {value} | {} |\n", cells.join(" | ")));
        anyhow::Ok(())
    };
    row(&mut s, "ideal sensing", "—", &|c| format!("t54.scene.{c}"))?;
    for (figure, label, values) in SWEEP {
        for (i, value) in values.iter().enumerate() {
            let shown = if *value == figure.value_in(&SensingSettings::ic_box()) {
                format!("**{value}**")
            } else {
                value.to_string()
            };
            row(&mut s, label, &shown, &|c| format!("icbox_sens.{c}.{}.{i}", figure.key()))?;
        }
    }
    Ok(s)
}
