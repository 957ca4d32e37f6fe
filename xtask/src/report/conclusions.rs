//! The conclusions table of docs/validation.md: every conclusion the dissertation draws in 3.5,
//! 5.6–5.8 and 6.2–6.4, its number, ours, and whether ours reproduces it. The status is computed
//! from our numbers by the rule stated with each row, so a change of the physics changes the
//! table; the cause is printed only where a conclusion is not (fully) reproduced.

use super::Values;
use super::dissertation::T54_EXPERIMENT;
use anyhow::Result;

/// Whether our numbers reproduce a conclusion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    Reproduced,
    Partly,
    Not,
}

impl Status {
    /// All of `n` checks hold: reproduced; at least half: partly; fewer: not.
    fn of(held: usize, n: usize) -> Self {
        if held == n {
            Self::Reproduced
        } else if 2 * held >= n {
            Self::Partly
        } else {
            Self::Not
        }
    }

    fn text(self) -> &'static str {
        match self {
            Self::Reproduced => "reproduced",
            Self::Partly => "partly",
            Self::Not => "**not reproduced**",
        }
    }
}

/// One row of the table.
struct Row {
    source: &'static str,
    claim: &'static str,
    theirs: String,
    ours: String,
    status: Status,
    /// Why ours differs, shown when the status is not `Reproduced`.
    cause: &'static str,
}

/// Reads our values by key.
struct Ours<'a>(&'a Values);

impl Ours<'_> {
    fn get(&self, key: &str) -> Result<f64> {
        self.0.get(key)
    }

    /// Metric m_k (display units) of a case.
    fn m(&self, case: &str, k: usize) -> Result<f64> {
        self.get(&format!("{case}.m{k}"))
    }

    /// m̂_k (areas, 6.4) of a case.
    fn hat(&self, case: &str, k: usize) -> Result<f64> {
        self.get(&format!("{case}.mhat{k}"))
    }

    /// ε_j of a configuration (j from 1).
    fn eps(&self, config: &str, j: usize) -> Result<f64> {
        self.get(&format!("modes.{config}.{}.eps", j - 1))
    }
}

fn pct(x: f64) -> String {
    format!("{:+.0} %", 100.0 * x).replace('-', "−")
}

fn count(checks: &[bool]) -> usize {
    checks.iter().filter(|c| **c).count()
}

const CONFIGS: [&str; 5] = ["pyramid", "vertical", "trapezoid", "vee", "hexapod"];
const CONFIG_NAMES: [&str; 5] = ["Pyramid", "Vertical", "Trapezoid", "Vee", "Hexapod"];

/// Index of the smallest (or largest) of the five configurations' values.
fn arg_extreme(values: &[f64; 5], largest: bool) -> usize {
    let mut best = 0;
    for (i, v) in values.iter().enumerate() {
        if (largest && *v > values[best]) || (!largest && *v < values[best]) {
            best = i;
        }
    }
    best
}

fn configurations(o: &Ours, k: usize) -> Result<[f64; 5]> {
    let mut out = [0.0; 5];
    for (i, slot) in out.iter_mut().enumerate() {
        *slot = o.m(&format!("study.configurations.{i}"), k)?;
    }
    Ok(out)
}

/// The seat study's conclusions (3.5).
fn seat(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    seat_temperature(o, rows)?;
    seat_occupants(o, rows)?;
    seat_characterization(o, rows)
}

/// The seat study's `what` (`peak` or `f`) under control `c` at `t` °C with the controller
/// characterized at `ch` °C.
fn seat_value(o: &Ours, c: &str, t: u32, ch: u32, what: &str) -> Result<f64> {
    o.get(&format!("seat.{c}.{t}.{ch}.{what}"))
}

/// 3.5.1: the resonant peak from 0 to 100 °C without control and with Skyhook, and the passive
/// resonance frequency.
fn seat_temperature(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let peak = |c: &str, t: u32, ch: u32| seat_value(o, c, t, ch, "peak");
    let f = |c: &str, t: u32, ch: u32| seat_value(o, c, t, ch, "f");
    let off_rise = peak("off", 100, 50)? / peak("off", 0, 50)? - 1.0;
    let sky_rise = peak("skyhook", 100, 50)? / peak("skyhook", 0, 50)? - 1.0;
    rows.push(Row {
        source: "3.5.1",
        claim: "without control the resonant peak rises steeply from 0 to 100 °C",
        theirs: "1.2 → 3.9 (+225 %)".into(),
        ours: format!(
            "{:.2} → {:.2} ({})",
            peak("off", 0, 50)?,
            peak("off", 100, 50)?,
            pct(off_rise)
        ),
        status: Status::of(count(&[off_rise > 1.0]) + count(&[off_rise > 0.0]), 2),
        cause: "",
    });
    rows.push(Row {
        source: "3.5.1",
        claim: "Skyhook keeps the resonant peak nearly unchanged over 0–100 °C",
        theirs: "1.1 → 1.27 (+15 %)".into(),
        ours: format!(
            "{:.2} → {:.2} ({})",
            peak("skyhook", 0, 50)?,
            peak("skyhook", 100, 50)?,
            pct(sky_rise)
        ),
        status: Status::of(count(&[sky_rise < 0.3, sky_rise < off_rise / 3.0]), 2),
        cause: "",
    });
    let (f0, f100) = (f("off", 0, 50)?, f("off", 100, 50)?);
    rows.push(Row {
        source: "3.5.1",
        claim: "the passive resonance moves up in frequency with temperature (stiffer damper)",
        theirs: "3.2 → 4.6 Hz".into(),
        ours: format!("{f0:.2} → {f100:.2} Hz"),
        status: Status::of(count(&[f100 > f0]), 1),
        cause: "",
    });
    Ok(())
}

/// 3.5.2: the 95th-percentile male against the 5th-percentile female under Skyhook.
fn seat_occupants(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let occ = |who: &str, t: u32, what: &str| o.get(&format!("seat.{who}.skyhook.{t}.50.{what}"));
    let mut checks = Vec::new();
    let mut ours = Vec::new();
    for t in [0, 100] {
        let (fl, fh) = (occ("5th-female", t, "f")?, occ("95th-male", t, "f")?);
        let (pl, ph) = (occ("5th-female", t, "peak")?, occ("95th-male", t, "peak")?);
        checks.extend([fh < fl, ph >= pl * 0.98, ph < 1.2 * pl]);
        ours.push(format!("{t} °C: {fl:.2} → {fh:.2} Hz, peak {pl:.2} → {ph:.2}"));
    }
    rows.push(Row {
        source: "3.5.2",
        claim: "a 95th-percentile male instead of a 5th-percentile female (Skyhook) lowers the \
                resonance and raises the peak slightly: a benign effect at 0 and 100 °C",
        theirs: "lower frequency, slightly larger peak (fig. 3.13)".into(),
        ours: ours.join("; "),
        status: Status::of(count(&checks), checks.len()),
        cause: "The reconstructed yield force holds the 5th-percentile female's seat nearly \
                locked at both temperatures (her 'resonance' is the lowest frequency swept, 0.5 Hz, \
                at a peak of 1.00; see the seat section), so there is no resonance to move; the \
                95th-percentile male's appears at 100 °C",
    });
    let mut checks = Vec::new();
    let mut ours = Vec::new();
    for t in [0, 100] {
        let (tl, th) = (occ("5th-female", t, "t_high")?, occ("95th-male", t, "t_high")?);
        checks.push(th < tl);
        ours.push(format!("{t} °C: {tl:.3} → {th:.3}"));
    }
    rows.push(Row {
        source: "3.5.2",
        claim: "the heavier occupant is isolated better at high frequency",
        theirs: "superior isolation above resonance (fig. 3.13)".into(),
        ours: format!("transmissibility at 15 Hz, {}", ours.join("; ")),
        status: Status::of(count(&checks), checks.len()),
        cause: "",
    });
    Ok(())
}

/// 3.5.3: the controller characterized at 0 °C against 50 °C, run at 100 °C.
fn seat_characterization(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let peak = |c: &str, t: u32, ch: u32| seat_value(o, c, t, ch, "peak");
    let (cold, warm) = (peak("skyhook", 100, 0)?, peak("skyhook", 100, 50)?);
    rows.push(Row {
        source: "3.5.3",
        claim: "a controller characterized at 0 °C and run at 100 °C isolates worse at resonance \
                than one characterized at 50 °C",
        theirs: "\"relatively poor\" (fig. 3.15b)".into(),
        ours: format!("peak {cold:.2} against {warm:.2}"),
        status: Status::of(count(&[cold > warm]), 1),
        cause: "",
    });
    Ok(())
}

/// How far 5.7/5.8 say the model's m8 lies from the experiment's: Off, Skyhook, SMC.
const MODEL_M8_DIFFERENCE: [f64; 3] = [0.18, 0.10, 0.03];

/// The runs the experiment's conclusions are graded on: table 5.4's scene runs with the IC box,
/// the sensing the experiment had (5.4).
const EXPERIMENT_RUNS: &str = "t54_icbox.scene";

/// The runs the model's conclusions are graded on: table 5.4's scene runs with ideal sensing, as
/// the dissertation's model had.
const MODEL_RUNS: &str = "t54.scene";

/// The Colored-floor experiment's conclusions (5.6.2.1, 5.8; table 5.4, scene, IC box).
fn colored_experiment(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    colored_resonant_cuts(o, rows, EXPERIMENT_RUNS)?;
    colored_m1_and_m7(o, rows, EXPERIMENT_RUNS)?;
    colored_overall(o, rows, EXPERIMENT_RUNS)
}

/// Skyhook's and SMC's cuts of the resonant metrics m3–m6 against Control Off.
fn colored_resonant_cuts(o: &Ours, rows: &mut Vec<Row>, runs: &str) -> Result<()> {
    let case = |c: &str| format!("{runs}.{c}");
    let mut cuts = Vec::new();
    let mut positive = Vec::new();
    for c in ["skyhook", "smc"] {
        for k in 3..=6 {
            let cut = 1.0 - o.m(&case(c), k)? / o.m(&case("off"), k)?;
            positive.push(cut > 0.0);
            cuts.push(cut);
        }
    }
    let best = cuts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let theirs_best = (1..3)
        .flat_map(|c| (2..6).map(move |k| 1.0 - T54_EXPERIMENT[c][k] / T54_EXPERIMENT[0][k]))
        .fold(f64::NEG_INFINITY, f64::max);
    rows.push(Row {
        source: "5.6.2.1, 5.8",
        claim: "Skyhook and SMC cut the resonant metrics m3–m6 against Control Off",
        theirs: format!("up to 57 % (table 5.4 experiment: up to {:.0} %)", 100.0 * theirs_best),
        ours: format!("{} of 8 cut, up to {:.0} %", count(&positive), 100.0 * best),
        status: Status::of(count(&positive) + count(&[(0.35..0.8).contains(&best)]), 9),
        cause: "The misses are in the yaw band m6 on the scene, where it holds rocking fed into \
                yaw by the finite rotations; control hardly cuts that (on the reference plant, \
                with exact states, it cuts m6 by about a quarter). The identified Pyramid has no \
                yaw authority of its own (ε6 = 0).",
    });
    Ok(())
}

/// m1 with and without control, and Control Off's high-frequency isolation m7.
fn colored_m1_and_m7(o: &Ours, rows: &mut Vec<Row>, runs: &str) -> Result<()> {
    let case = |c: &str| format!("{runs}.{c}");
    let (off1, sky1, smc1) =
        (o.m(&case("off"), 1)?, o.m(&case("skyhook"), 1)?, o.m(&case("smc"), 1)?);
    let near = |r: f64| (0.8..1.2).contains(&r);
    rows.push(Row {
        source: "5.6.2.1, 5.8",
        claim: "m1 (1st rocking x) is about the same with and without control: the dampers barely \
                stroke in that mode",
        theirs: "0.125 / 0.113 / 0.121 g (Off / Sky / SMC)".into(),
        ours: format!("{off1:.3} / {sky1:.3} / {smc1:.3} g"),
        status: Status::of(count(&[near(sky1 / off1), near(smc1 / off1)]), 2),
        cause: "Neither the identified ε1 = 0.19 (table 6.1: 0.20) nor the IC box's sensing \
                gives back the experiment's uncontrolled m1: with the box, as with exact states, \
                our dampers stroke enough in the 1st rocking x mode for control to halve m1, over \
                the box's whole plausible range of corner, noise and rate (the sensitivity table \
                of the table 5.4 section). The dissertation's own model, with exact states, also \
                dropped m1 under Skyhook (0.124 to 0.089 g, table 5.4); why the experiment's \
                hardly moved stays open.",
    });
    let (off7, sky7, smc7) =
        (o.m(&case("off"), 7)?, o.m(&case("skyhook"), 7)?, o.m(&case("smc"), 7)?);
    let lower = 1.0 - off7 / sky7.max(smc7);
    rows.push(Row {
        source: "5.6.2.1, 5.8",
        claim: "Control Off isolates best at high frequency (m7), up to 45 % below the worst \
                controlled system: the parasitic damping of clipping and coil lag",
        theirs: "0.040 against 0.072 / 0.059 g (44 % lower)".into(),
        ours: format!("{off7:.3} against {sky7:.3} / {smc7:.3} g ({:.0} % lower)", 100.0 * lower),
        status: Status::of(count(&[off7 < sky7 && off7 < smc7, (0.25..0.65).contains(&lower)]), 2),
        cause: "",
    });
    Ok(())
}

/// The overall RMS m8 and the maximum acceleration m9 of the three laws.
fn colored_overall(o: &Ours, rows: &mut Vec<Row>, runs: &str) -> Result<()> {
    let case = |c: &str| format!("{runs}.{c}");
    let (off8, sky8, smc8) =
        (o.m(&case("off"), 8)?, o.m(&case("skyhook"), 8)?, o.m(&case("smc"), 8)?);
    rows.push(Row {
        source: "5.6.2.1, 5.8, table 5.2",
        claim: "on the Colored floor Control Off is only slightly worse on the overall RMS m8: \
                Skyhook and SMC improve it by 4 % and 11 %",
        theirs: "0.489 / 0.469 / 0.434 g (table 5.2)".into(),
        ours: format!("{off8:.3} / {sky8:.3} / {smc8:.3} g"),
        status: Status::of(count(&[sky8 < off8, smc8 < off8, off8 / sky8.min(smc8) < 1.25]), 3),
        cause: "Our controlled systems come out slightly above Control Off (with the IC box both, \
                with exact states Skyhook): their m7, about twice Off's, costs more than their \
                resonance cuts gain on a floor whose power rises with frequency, and the box's \
                estimates raise m5 and m7 a little more. The dissertation's own model shows the \
                same for Skyhook (table 5.4: 0.492 against Off 0.406 g); only its experiment had \
                both below Off.",
    });
    let (off9, sky9, smc9) =
        (o.m(&case("off"), 9)?, o.m(&case("skyhook"), 9)?, o.m(&case("smc"), 9)?);
    rows.push(Row {
        source: "5.6.2.1, table 5.2",
        claim: "SMC gives the smallest overall RMS and maximum acceleration (m8, m9)",
        theirs: "m8 0.434 g, m9 1.08 g, both lowest".into(),
        ours: format!("m8 {smc8:.3} g, m9 {smc9:.2} g (Off {off9:.2}, Sky {sky9:.2} g)"),
        status: Status::of(count(&[smc8 <= off8.min(sky8), smc9 <= off9.min(sky9)]), 2),
        cause: "Our floor is Gaussian with no shocks, so the peaks m9 are set by the broadband \
                response rather than by single transients.",
    });
    rows.push(Row {
        source: "5.6.2.1, table 5.2",
        claim: "Skyhook has the worst maximum acceleration (one large transient on z, fig. 5.35)",
        theirs: "2.48 g against 1.38 / 1.08 g".into(),
        ours: format!("{sky9:.2} g against {off9:.2} / {smc9:.2} g"),
        status: Status::of(count(&[sky9 > off9.max(smc9)]), 1),
        cause: "A single transient of the real table; our synthesized floor has none.",
    });
    Ok(())
}

/// The model's m8 against the experiment's, under control and on the rigid path.
fn colored_model_and_rigid(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let case = |c: &str| format!("{MODEL_RUNS}.{c}");
    let mut diffs = Vec::new();
    for (i, c) in ["off", "skyhook", "smc"].iter().enumerate() {
        diffs.push(o.m(&case(c), 8)? / T54_EXPERIMENT[i][7] - 1.0);
    }
    rows.push(Row {
        source: "5.7, 5.8",
        claim: "the model predicts the overall RMS m8 of the experiment within 18 %, 10 %, 3 % \
                (Off, Skyhook, SMC)",
        theirs: "−18 % / +10 % / −3 % (model against experiment)".into(),
        ours: diffs.iter().map(|d| pct(*d)).collect::<Vec<_>>().join(" / "),
        // Within each law's stated difference (to its rounding, half a percent) reproduces it;
        // within 25 % is partly.
        status: Status::of(
            count(
                &diffs
                    .iter()
                    .zip(MODEL_M8_DIFFERENCE)
                    .map(|(d, stated)| d.abs() <= stated + 0.005)
                    .collect::<Vec<_>>(),
            ) + count(&diffs.iter().map(|d| d.abs() < 0.25).collect::<Vec<_>>()),
            6,
        ),
        cause: "Within 25 % of the experiment, not within the dissertation's own 10 % and 3 % \
                under control: our controlled m7 is higher (the parasitic damping of the \
                reconstructed coil lag and clipping); see the table 5.4 section.",
    });
    let rigid = o.m("rigid.delivered", 8)?;
    let diff = rigid / 1.016 - 1.0;
    rows.push(Row {
        source: "5.7",
        claim: "the rigid path (the floor itself): model and experiment agree, m8 within 2 %",
        theirs: "0.996 against 1.016 g".into(),
        ours: format!("{rigid:.3} g ({} against the experiment)", pct(diff)),
        status: Status::of(count(&[diff.abs() < 0.02]) + count(&[diff.abs() < 0.05]), 2),
        cause: "The delivered floor's m8 is set to the geometric mean of table 5.4's 1.016 g \
                and table 5.2's 1.07 g, which the dissertation reports for the same floor: 2.7 % \
                from each.",
    });
    Ok(())
}

fn launch(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let case = |c: &str| format!("t53.scene.{c}");
    let m8: Vec<f64> =
        ["off", "skyhook", "smc"].iter().map(|c| o.m(&case(c), 8)).collect::<Result<_>>()?;
    let m9: Vec<f64> =
        ["off", "skyhook", "smc"].iter().map(|c| o.m(&case(c), 9)).collect::<Result<_>>()?;
    rows.push(Row {
        source: "5.6.2.2, 5.8",
        claim: "on the Rep. Launch floor (mostly above 4 Hz) Control Off is best on m8 and m9",
        theirs: "m8 0.59 / 0.644 / 0.625 g, m9 1.36 / 1.73 / 1.48 g (Off / Sky / SMC)".into(),
        ours: format!(
            "m8 {:.3} / {:.3} / {:.3} g, m9 {:.2} / {:.2} / {:.2} g",
            m8[0], m8[1], m8[2], m9[0], m9[1], m9[2]
        ),
        status: Status::of(count(&[m8[0] < m8[1].min(m8[2]), m9[0] < m9[1].min(m9[2])]), 2),
        cause: "Not established. On the Launch floor as the table delivered it (the Colored \
                floor's delivery factor applied to the reconstructed specification, which halves \
                the 2nd rocking x band) our Control Off still transmits about 1.7 times table \
                5.3's RMS, and control still lowers m8 and m9 instead of raising them: the \
                remaining power below 4 Hz (6–14 % of each axis) passes the 2nd rocking and \
                vertical modes, which control damps. The shape of fig. 5.24 itself is a \
                reconstruction from the text's words (1–10 Hz, dominated above 4 Hz).",
    });
    rows.push(Row {
        source: "5.6.2.2",
        claim: "SMC is next best and Skyhook worst on m8 and m9 (Rep. Launch)",
        theirs: "SMC 0.625 < Sky 0.644 g; 1.48 < 1.73 g".into(),
        ours: format!("SMC {:.3}, Sky {:.3} g; {:.2}, {:.2} g", m8[2], m8[1], m9[2], m9[1]),
        status: Status::of(count(&[m8[2] < m8[1], m9[2] < m9[1]]), 2),
        cause: "Skyhook and SMC come out within 1 % of each other on m8 and in the other order \
                on m9; the order rests on the reconstructed damper data and control gains.",
    });
    let rigid8 = o.m("rigid.launch_delivered", 8)?;
    let rigid9 = o.m("rigid.launch_delivered", 9)?;
    let (cut8, cut9) = (1.0 - m8[0] / rigid8, 1.0 - m9[0] / rigid9);
    rows.push(Row {
        source: "5.6.2.2, 5.8",
        claim: "on the Rep. Launch floor the suspension cuts the RMS by up to 72 % and the \
                maximum by up to 76 % (Control Off)",
        theirs: "72 % and 76 %".into(),
        ours: format!("{:.0} % and {:.0} %", 100.0 * cut8, 100.0 * cut9),
        status: Status::of(count(&[(cut8 - 0.72).abs() < 0.15, (cut9 - 0.76).abs() < 0.15]), 2),
        cause: "Follows from the first Rep. Launch row: our Control Off transmits about 1.7 \
                times what table 5.3 measured.",
    });
    let smc = "t54.scene.smc";
    let (c8, c9) = (
        1.0 - o.m(smc, 8)? / o.m("rigid.delivered", 8)?,
        1.0 - o.m(smc, 9)? / o.m("rigid.delivered", 9)?,
    );
    rows.push(Row {
        source: "5.6.2.1, 5.8",
        claim: "on the Colored floor SMC cuts the RMS by 59 % and the maximum by 69 %",
        theirs: "59 % and 69 % (table 5.2)".into(),
        ours: format!("{:.0} % and {:.0} %", 100.0 * c8, 100.0 * c9),
        status: Status::of(count(&[(c8 - 0.59).abs() < 0.15, (c9 - 0.69).abs() < 0.15]), 2),
        cause: "The experiment's floor peaks (3.46 g rigid) come from a non-Gaussian table \
                motion; our Gaussian floor's peaks are smaller, so less is cut from them.",
    });
    Ok(())
}

/// The modal effectiveness conclusions (6.2.1, 6.2.2).
fn effectiveness(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let (p, v) = pyramid_and_vertical_eps(o, rows)?;
    trapezoid_and_vee_eps(o, &p, &v, rows)?;
    hexapod_eps(o, rows)?;
    pyramid_controllability(o, rows)
}

/// ε1–ε6 of a configuration.
fn eps_of(o: &Ours, c: &str) -> Result<[f64; 6]> {
    let mut v = [0.0; 6];
    for (j, slot) in v.iter_mut().enumerate() {
        *slot = o.eps(c, j + 1)?;
    }
    Ok(v)
}

/// Effectivenesses to two decimals, comma-separated.
fn fmt_eps(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x:.2}")).collect::<Vec<_>>().join(", ")
}

/// The mean of ε1–ε6.
fn mean_eps(x: &[f64; 6]) -> f64 {
    x.iter().sum::<f64>() / 6.0
}

/// The Pyramid's and the Vertical layout's effectiveness rows; returns their ε1–ε6.
fn pyramid_and_vertical_eps(o: &Ours, rows: &mut Vec<Row>) -> Result<([f64; 6], [f64; 6])> {
    let p = eps_of(o, "pyramid")?;
    rows.push(Row {
        source: "6.2.1",
        claim: "the Pyramid has little authority over the 1st rocking modes and less over yaw; \
                ε3–ε5 are much better",
        theirs: "ε1–ε6 0.20, 0.33, 0.64, 0.64, 0.74, 0.01".into(),
        ours: format!("ε1–ε6 {}", fmt_eps(&p)),
        status: Status::of(
            count(&[
                p[0] < 0.4,
                p[1] < 0.45,
                p[5] < 0.1,
                p[2].min(p[3]).min(p[4]) > p[0].max(p[1]),
            ]),
            4,
        ),
        cause: "",
    });
    let v = eps_of(o, "vertical")?;
    rows.push(Row {
        source: "6.2.2",
        claim: "the Vertical layout raises ε1, ε2 dramatically and loses ε3, ε4",
        theirs: "ε1, ε2 0.66, 0.82; ε3, ε4 0.20, 0.25".into(),
        ours: format!("ε1, ε2 {}; ε3, ε4 {}", fmt_eps(&v[..2]), fmt_eps(&v[2..4])),
        status: Status::of(
            count(&[v[0] > 2.0 * p[0], v[1] > 2.0 * p[1], v[2] < 0.5 * p[2], v[3] < 0.5 * p[3]]),
            4,
        ),
        cause: "",
    });
    Ok((p, v))
}

/// The Trapezoid's and the Vee's effectiveness rows, against the Pyramid's `p` and the
/// Vertical's `v`.
fn trapezoid_and_vee_eps(o: &Ours, p: &[f64; 6], v: &[f64; 6], rows: &mut Vec<Row>) -> Result<()> {
    let t = eps_of(o, "trapezoid")?;
    rows.push(Row {
        source: "6.2.2",
        claim: "the Trapezoid's ε1, ε2, ε5 nearly match the Vertical's while ε3, ε4 are higher; \
                mean 0.51 above the Vertical's 0.49",
        theirs: "ε1, ε2, ε5 0.61, 0.76, 0.99; ε3, ε4 0.36, 0.30; mean 0.51".into(),
        ours: format!(
            "ε1, ε2, ε5 {}, {:.2}; ε3, ε4 {}; mean {:.2} (Vertical {:.2})",
            fmt_eps(&t[..2]),
            t[4],
            fmt_eps(&t[2..4]),
            mean_eps(&t),
            mean_eps(v)
        ),
        status: Status::of(
            count(&[
                t[0] > 0.8 * v[0],
                t[1] > 0.8 * v[1],
                t[4] > 0.9 * v[4],
                t[2] > v[2] && t[3] > v[3],
                mean_eps(&t) > mean_eps(v),
            ]),
            5,
        ),
        cause: "The Trapezoid's radii are identified from table 6.1 \
                with the other layouts'; see the identification's residuals.",
    });
    let vee = eps_of(o, "vee")?;
    rows.push(Row {
        source: "6.2.2",
        claim: "the Vee enhances yaw (ε6) and keeps ε2, ε3, ε5 high; ε1 and ε4 are poor",
        theirs: "ε6 0.39; ε2, ε3, ε5 0.70, 0.72, 0.84; ε1, ε4 0.23, 0.21".into(),
        ours: format!(
            "ε6 {:.2}; ε2, ε3, ε5 {:.2}, {:.2}, {:.2}; ε1, ε4 {:.2}, {:.2}",
            vee[5], vee[1], vee[2], vee[4], vee[0], vee[3]
        ),
        status: Status::of(
            count(&[
                vee[5] > 3.0 * p[5].max(0.05),
                vee[1].min(vee[2]).min(vee[4]) > 0.5,
                vee[0].max(vee[3]) < 0.35,
            ]),
            3,
        ),
        cause: "",
    });
    Ok(())
}

/// The Hexapod's uniformity, yaw effectiveness and mean against the other layouts.
fn hexapod_eps(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let all: Vec<[f64; 6]> = CONFIGS.iter().map(|c| eps_of(o, c)).collect::<Result<_>>()?;
    let spread = |x: &[f64; 6]| {
        x.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - x.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let means: [f64; 5] = std::array::from_fn(|i| mean_eps(&all[i]));
    let spreads: [f64; 5] = std::array::from_fn(|i| spread(&all[i]));
    let yaws: [f64; 5] = std::array::from_fn(|i| all[i][5]);
    rows.push(Row {
        source: "6.2.2",
        claim: "the cubic Hexapod is the most uniform, has the best ε6 and the best mean (0.54)",
        theirs: "mean 0.54, ε6 0.71".into(),
        ours: format!(
            "mean {:.2} (highest: {}), ε6 {:.2}, spread {:.2} (smallest: {})",
            means[4],
            CONFIG_NAMES[arg_extreme(&means, true)],
            yaws[4],
            spreads[4],
            CONFIG_NAMES[arg_extreme(&spreads, false)]
        ),
        status: Status::of(
            count(&[
                arg_extreme(&means, true) == 4,
                arg_extreme(&yaws, true) == 4,
                arg_extreme(&spreads, false) == 4,
            ]),
            3,
        ),
        cause: "",
    });
    Ok(())
}

/// The Pyramid's controllability rank on the yaw mode (6.2.1).
fn pyramid_controllability(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let (rank, states) = (o.get("modes.pyramid.5.rank")?, o.get("modes.pyramid.states")?);
    rows.push(Row {
        source: "6.2.1",
        claim: "the Pyramid is controllable (Q_c of full rank) on all six modes",
        theirs: "full rank".into(),
        ours: format!("rank {rank:.0} of {states:.0} on the yaw mode"),
        status: Status::of(count(&[rank == states]), 1),
        cause: "With f0 = 0 and every damper in a vertical plane through the centre, the yaw mode \
                strokes no damper (q̇ = 0), so every β_i of (4.35) vanishes and the current \
                commands reach only the coil-lag states: all twelve mechanical states are then \
                uncontrollable on that mode's linearization. \
                The dissertation's small ε6 = 0.01 says its installation was slightly asymmetric.",
    });
    Ok(())
}

/// The rows of 6.2.3's reading of table 6.2, each a rule of its own so that it can also be
/// applied to the dissertation's numbers (a row whose inputs table 6.2 does not give, m2, is
/// then skipped).
fn configuration_rules() -> [fn(&Ours) -> Result<Row>; 4] {
    [pyramid_worst, vertical_and_vee_worst, hexapod_best, trapezoid_best]
}

fn configurations_rows(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    for rule in configuration_rules() {
        rows.push(rule(o)?);
    }
    Ok(())
}

fn worst(o: &Ours, k: usize) -> Result<usize> {
    Ok(arg_extreme(&configurations(o, k)?, true))
}

fn best(o: &Ours, k: usize) -> Result<usize> {
    Ok(arg_extreme(&configurations(o, k)?, false))
}

fn pyramid_worst(o: &Ours) -> Result<Row> {
    let name = |i: usize| CONFIG_NAMES[i];
    let w = [worst(o, 1)?, worst(o, 2)?, worst(o, 6)?];
    Ok(Row {
        source: "6.2.3",
        claim: "the Pyramid attenuates the 1st rocking modes (m1, m2) and yaw (m6) worst",
        theirs: "highest m1, m2, m6: Pyramid".into(),
        ours: format!("highest m1 {}, m2 {}, m6 {}", name(w[0]), name(w[1]), name(w[2])),
        status: Status::of(count(&w.map(|i| i == 0)), 3),
        cause: "The identified Vee has ε1 = 0.13 against table 6.1's 0.23 (its elevation bound \
                binds in the identification), which leaves its 1st rocking x mode the least \
                damped of the five and its m1 the highest. Which layout has the highest yaw band \
                m6 is not established: the Pyramid, Vertical and Trapezoid all have ε6 = 0 in \
                the identified geometry.",
    })
}

fn vertical_and_vee_worst(o: &Ours) -> Result<Row> {
    let name = |i: usize| CONFIG_NAMES[i];
    let (w3, w4) = (worst(o, 3)?, worst(o, 4)?);
    Ok(Row {
        source: "6.2.3",
        claim: "the Vertical layout attenuates the 2nd rocking x mode (m3) worst, the Vee the \
                2nd rocking y mode (m4)",
        theirs: "highest m3 Vertical, highest m4 Vee".into(),
        ours: format!("highest m3 {}, m4 {}", name(w3), name(w4)),
        status: Status::of(count(&[w3 == 1, w4 == 3]), 2),
        cause: "",
    })
}

/// How close to the best of the five layouts "attenuates best" allows, relative: table 6.2
/// has the Hexapod lowest only in m6 and within 6 % of the lowest in m1, m3, m4 and m5, which
/// 6.2.3 reads as the Hexapod "generally" attenuating best.
const NEAR_BEST: f64 = 0.10;

fn hexapod_best(o: &Ours) -> Result<Row> {
    // The metrics of m1–m6 the values give (table 6.2 gives no m2).
    let tabled: Vec<(usize, [f64; 5])> =
        (1..=6).filter_map(|k| configurations(o, k).ok().map(|v| (k, v))).collect();
    anyhow::ensure!(tabled.len() >= 5, "too few of m1–m6 to grade the Hexapod row");
    let near: Vec<usize> = tabled
        .iter()
        .filter(|(_, v)| {
            let lowest = v.iter().copied().fold(f64::INFINITY, f64::min);
            v[4] <= (1.0 + NEAR_BEST) * lowest
        })
        .map(|(k, _)| *k)
        .collect();
    let n = tabled.len();
    let names: Vec<String> = near.iter().map(|k| format!("m{k}")).collect();
    Ok(Row {
        source: "6.2.3",
        claim: "the Hexapod generally attenuates m1–m6 best",
        theirs: "lowest or within 10 % of the lowest in most of m1–m6 (table 6.2: all five tabled)"
            .into(),
        ours: format!(
            "lowest or within 10 % in {} of {n} ({})",
            near.len(),
            if names.is_empty() { "none".into() } else { names.join(", ") }
        ),
        status: if 2 * near.len() > n {
            Status::Reproduced
        } else if near.len() >= 2 {
            Status::Partly
        } else {
            Status::Not
        },
        cause: "Not established. With its forces scaled by 4/6 (6.2.3; here the whole damper \
                force, zero-field part included, since the text does not say which) the Hexapod \
                is not near the best in most of m1–m6: the Vertical layout leads m1 and m2 and \
                the Pyramid m3–m6. Its cube geometry has no free parameter in the \
                identification.",
    })
}

fn trapezoid_best(o: &Ours) -> Result<Row> {
    let name = |i: usize| CONFIG_NAMES[i];
    let (b8, b10) = (best(o, 8)?, best(o, 10)?);
    let m7 = configurations(o, 7)?;
    let mut order: Vec<usize> = (0..5).collect();
    order.sort_by(|a, b| m7[*a].total_cmp(&m7[*b]));
    let rank = order.iter().position(|i| *i == 2).unwrap_or(4) + 1;
    Ok(Row {
        source: "6.2.3",
        claim: "the Trapezoid has the lowest overall RMS m8 and relative displacement m10, and \
                excellent high-frequency isolation m7",
        theirs: "lowest m8 (0.390 g) and m10 (5.0 in); m7 0.065 g, second lowest".into(),
        ours: format!("lowest m8 {}, m10 {}; Trapezoid m7 ranks {rank} of 5", name(b8), name(b10)),
        status: Status::of(count(&[b8 == 2, b10 == 2, rank <= 2]), 3),
        cause: "The Trapezoid's rank rests on its identified radii; see \
                table 6.2.",
    })
}

fn baseline(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let b = |i: usize, k: usize| o.m(&format!("study.baseline.{i}"), k);
    let mut better = Vec::new();
    let mut exceptions = Vec::new();
    for k in 1..=10 {
        let ok = b(1, k)? < b(0, k)?;
        if [3, 4].contains(&k) {
            exceptions.push(!ok);
        } else {
            better.push(ok);
        }
    }
    rows.push(Row {
        source: "6.2.4",
        claim: "even passive, the Trapezoid beats the Klembczyk–Mosher suspension on every metric \
                but the 2nd rocking m3, m4",
        theirs: "8 of 8 better, m3 and m4 worse".into(),
        ours: format!("{} of 8 better; m3, m4 worse: {}", count(&better), count(&exceptions)),
        status: Status::of(count(&better) + count(&exceptions), 10),
        cause: "Our passive Trapezoid is also better on m3 and m4, the dissertation's two \
                exceptions: the reconstructed Klembczyk–Mosher baseline ([47] is not reproduced; \
                the Trapezoid geometry with linear dampers at 3.5 Hz and ζ = 0.22 vertically) \
                damps the 2nd rocking modes less than the dissertation's did.",
    });
    let mut semi = 0;
    for i in [2, 3] {
        for k in 1..=10 {
            semi += usize::from(b(i, k)? < b(0, k)?);
        }
    }
    rows.push(Row {
        source: "6.2.4",
        claim: "semi-active control (Skyhook or SMC) beats Klembczyk–Mosher on all ten metrics",
        theirs: "20 of 20".into(),
        ours: format!("{semi} of 20"),
        status: Status::of(semi, 20),
        cause: "The reconstructed baseline's stiff springs give it a low m10 and strong 2nd \
                rocking damping; see table 6.3.",
    });
    let drop = 1.0 - b(2, 8)? / b(0, 8)?;
    rows.push(Row {
        source: "6.2.4",
        claim: "Skyhook improves the top-corner RMS m8 by 62 % over Klembczyk–Mosher",
        theirs: "62 %".into(),
        ours: format!("{:.0} %", 100.0 * drop),
        status: Status::of(count(&[(drop - 0.62).abs() < 0.1]) + count(&[drop > 0.3]), 2),
        cause: "The Klembczyk–Mosher baseline is a reconstruction ([47] is not reproduced: linear dampers \
                and springs tuned to 3.5 Hz and ζ = 0.22 vertically on the Trapezoid geometry), \
                and ours transmits more than the dissertation's (m8 in table 6.3).",
    });
    let m7: Vec<f64> = (0..4).map(|i| b(i, 7)).collect::<Result<_>>()?;
    let lowest = m7.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).map_or(0, |x| x.0);
    rows.push(Row {
        source: "6.2.4",
        claim: "only m7 is best for the passive Trapezoid (semi-active clipping delay)",
        theirs: "m7 0.028 g, lowest of the four".into(),
        ours: format!("Trapezoid Off m7 {:.3} g, lowest: {}", m7[1], lowest == 1),
        status: Status::of(count(&[lowest == 1]), 1),
        cause: "",
    });
    Ok(())
}

fn control(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let r =
        |k: usize| -> Result<f64> { Ok(o.m("study.control.1", k)? / o.m("study.control.0", k)?) };
    let rot: Vec<f64> = [1, 2, 3, 4, 6].iter().map(|k| r(*k)).collect::<Result<_>>()?;
    rows.push(Row {
        source: "6.3",
        claim: "centralized Skyhook attenuates every rotational mode (m1–m4, m6) better",
        theirs: "all five lower (fig. 6.8)".into(),
        ours: format!(
            "ratios {} (centralized / decentralized)",
            rot.iter().map(|x| format!("{x:.2}")).collect::<Vec<_>>().join(", ")
        ),
        status: Status::of(count(&rot.iter().map(|x| *x < 1.0).collect::<Vec<_>>()), 5),
        cause: "Depends on the reconstructed centralized gains (6.3 gives none); see fig. 6.8.",
    });
    let (r5, r7) = (r(5)?, r(7)?);
    rows.push(Row {
        source: "6.3",
        claim: "the vertical mode m5 and high frequency m7 are the same for both laws",
        theirs: "same".into(),
        ours: format!("ratios {r5:.2}, {r7:.2}"),
        status: Status::of(count(&[(r5 - 1.0).abs() < 0.05, (r7 - 1.0).abs() < 0.05]), 2),
        cause: "Both ratios depend on the reconstructed centralized gains (6.3 gives none): \
                rotations at about three times the decentralized law's rocking damping make the \
                centralized law command force more of the time, so the clipped, lagging dampers \
                transmit more at high frequency (m7), and the extra damping of the rocking \
                motion that leaks into the vertical band lowers m5.",
    });
    let (r8, r9, r10) = (r(8)?, r(9)?, r(10)?);
    rows.push(Row {
        source: "6.3",
        claim: "m8 and m9 are about the same; m10 is better for the centralized law",
        theirs: "m8, m9 about equal; m10 lower".into(),
        ours: format!("ratios m8 {r8:.2}, m9 {r9:.2}, m10 {r10:.2}"),
        status: Status::of(
            count(&[(r8 - 1.0).abs() < 0.1, (r9 - 1.0).abs() < 0.15, r10 < 0.99]),
            3,
        ),
        cause: "",
    });
    Ok(())
}

/// Perturbation cases: 0–4 Control Off (1200 lb, 600 lb, CG 1/2, 0 °C, 100 °C), 5–9 Skyhook.
fn perturbations(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    payload_resonant(o, rows)?;
    payload_isolation(o, rows)?;
    cg_and_temperature(o, rows)
}

/// The key prefix of perturbation case `i`.
fn perturbation_case(i: usize) -> String {
    format!("study.perturbations.{i}")
}

/// 6.4.1: the payload's effect on the resonant metrics without control, and on m̂5 with Skyhook.
fn payload_resonant(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let p = perturbation_case;
    let mut worse = Vec::new();
    for k in 1..=6 {
        worse.push(o.hat(&p(0), k)? > o.hat(&p(1), k)?);
    }
    rows.push(Row {
        source: "6.4.1",
        claim: "without control, doubling the payload (600 → 1200 lb) worsens every resonant \
                metric m̂1–m̂6",
        theirs: "6 of 6 (table 6.4)".into(),
        ours: format!("{} of 6", count(&worse)),
        status: Status::of(count(&worse), 6),
        cause: "The m̂ are ratios to the floor's own spectrum; where the heavier payload's modes \
                move to frequencies where the floor is stronger, a ratio can fall.",
    });
    let off5 = o.hat(&p(0), 5)? / o.hat(&p(1), 5)? - 1.0;
    let sky5 = o.hat(&p(5), 5)? / o.hat(&p(6), 5)? - 1.0;
    rows.push(Row {
        source: "6.4.1",
        claim: "doubling the payload degrades Skyhook's m̂5 by only 5 % against 13 % without control",
        theirs: "+5 % and +13 %".into(),
        ours: format!("{} and {}", pct(sky5), pct(off5)),
        status: Status::of(count(&[sky5 < off5, sky5.abs() < 0.15]), 2),
        cause: "Not established. Our 600 lb Skyhook m̂5 is at the dissertation's level (table \
                6.4); the excess is in the 1200 lb case, and with it the degradation. Without \
                control ours degrades by about the dissertation's 13 %.",
    });
    Ok(())
}

/// 6.4.1: the payload's effect on high-frequency isolation, m8, m10 and Skyhook's m̂1, m̂2.
fn payload_isolation(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let p = perturbation_case;
    let hat7 = [o.hat(&p(0), 7)? < o.hat(&p(1), 7)?, o.hat(&p(5), 7)? < o.hat(&p(6), 7)?];
    let (s8h, s8l) = (o.m(&p(5), 8)?, o.m(&p(6), 8)?);
    rows.push(Row {
        source: "6.4.1",
        claim: "the heavier payload isolates better at high frequency (m̂7), and with Skyhook its \
                overall RMS m8 is lower",
        theirs: "m̂7 0.09 < 0.14, 0.25 < 0.34; Sky m8 0.39 < 0.45 g".into(),
        ours: format!(
            "m̂7 {:.3} vs {:.3}, {:.3} vs {:.3}; Sky m8 {s8h:.3} vs {s8l:.3} g",
            o.hat(&p(0), 7)?,
            o.hat(&p(1), 7)?,
            o.hat(&p(5), 7)?,
            o.hat(&p(6), 7)?
        ),
        status: Status::of(count(&hat7) + count(&[s8h < s8l]), 3),
        cause: "",
    });
    let m10 = [o.m(&p(0), 10)? > o.m(&p(1), 10)?, o.m(&p(5), 10)? > o.m(&p(6), 10)?];
    rows.push(Row {
        source: "6.4.1",
        claim: "the heavier payload has the larger relative displacement m10, Skyhook still \
                below Control Off",
        theirs: "9.84 > 6.06 in (Off), 5.04 > 3.88 in (Sky)".into(),
        ours: format!(
            "{:.2} vs {:.2} in (Off), {:.2} vs {:.2} in (Sky)",
            o.m(&p(0), 10)?,
            o.m(&p(1), 10)?,
            o.m(&p(5), 10)?,
            o.m(&p(6), 10)?
        ),
        status: Status::of(count(&m10) + count(&[o.m(&p(5), 10)? < o.m(&p(0), 10)?]), 3),
        cause: "",
    });
    let mut sky_better_12 = Vec::new();
    for k in 1..=2 {
        sky_better_12.push(o.hat(&p(5), k)? < o.hat(&p(0), k)?);
        sky_better_12.push(o.hat(&p(5), k)? > o.hat(&p(6), k)?);
    }
    rows.push(Row {
        source: "6.4.1",
        claim: "with Skyhook, m̂1 and m̂2 worsen with payload mass but stay far better than \
                without control",
        theirs: "1.51 > 1.08, 1.09 > 0.85; Off 2.66, 1.87".into(),
        ours: format!(
            "{:.2} vs {:.2}, {:.2} vs {:.2}; Off {:.2}, {:.2}",
            o.hat(&p(5), 1)?,
            o.hat(&p(6), 1)?,
            o.hat(&p(5), 2)?,
            o.hat(&p(6), 2)?,
            o.hat(&p(0), 1)?,
            o.hat(&p(0), 2)?
        ),
        status: Status::of(count(&sky_better_12), 4),
        cause: "",
    });
    Ok(())
}

/// The CG height (6.4.2) and temperature (6.4.3) conclusions.
fn cg_and_temperature(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    cg_height(o, rows)?;
    temperature(o, rows)
}

/// 6.4.2: CG 1/2 against CG 1/3, with and without control.
fn cg_height(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let p = perturbation_case;
    // Table 6.5's ten: m̂1–m̂7, m8–m10; CG 1/2 (case 2, 7) against CG 1/3 (0, 5).
    let value = |i: usize, k: usize| if k <= 7 { o.hat(&p(i), k) } else { o.m(&p(i), k) };
    let mut improved = 0;
    for (high, low) in [(2, 0), (7, 5)] {
        for k in 1..=10 {
            improved += usize::from(value(high, k)? < value(low, k)?);
        }
    }
    rows.push(Row {
        source: "6.4.2",
        claim: "raising the CG to 1/2 (larger I_xx, I_yy) improves nearly every metric, with and \
                without control",
        theirs: "19 of 20 lower (table 6.5)".into(),
        ours: format!("{improved} of 20 lower"),
        status: if improved >= 17 {
            Status::Reproduced
        } else if improved >= 10 {
            Status::Partly
        } else {
            Status::Not
        },
        cause: "",
    });
    let (off5, sky5) = (value(2, 5)? / value(0, 5)? - 1.0, value(7, 5)? / value(5, 5)? - 1.0);
    rows.push(Row {
        source: "6.4.2",
        claim: "m̂5, the purely translational mode, is roughly the same at either CG height",
        theirs: "0.79 vs 0.76, 0.37 vs 0.36".into(),
        ours: format!("{} (Off), {} (Sky)", pct(off5), pct(sky5)),
        status: Status::of(count(&[off5.abs() < 0.1, sky5.abs() < 0.1]), 2),
        cause: "Without control our m̂5 falls 16 % with the higher CG. Not established; the \
                vertical band (1.93 Hz) neighbours the yaw band in our Trapezoid, whose motion \
                the larger rocking inertia changes.",
    });
    let mut sky_better = Vec::new();
    for (sky, off) in [(5, 0), (7, 2)] {
        for k in 1..=6 {
            let expect_better = !(sky == 7 && k == 6);
            sky_better.push((value(sky, k)? < value(off, k)?) == expect_better);
        }
    }
    rows.push(Row {
        source: "6.4.2",
        claim: "Skyhook attenuates every resonant mode better than Control Off at both CG \
                heights, except yaw at CG 1/2",
        theirs: "11 of 12 better, m̂6 at CG 1/2 the exception".into(),
        ours: format!("{} of 12 as stated", count(&sky_better)),
        status: Status::of(count(&sky_better), 12),
        cause: "The yaw exception rests on small differences (0.48 against 0.57 in table 6.5).",
    });
    Ok(())
}

/// 6.4.3: 0 °C against 100 °C, with and without control.
fn temperature(o: &Ours, rows: &mut Vec<Row>) -> Result<()> {
    let p = perturbation_case;
    let rise =
        |cold: usize, hot: usize| -> Result<f64> { Ok(o.m(&p(hot), 5)? / o.m(&p(cold), 5)? - 1.0) };
    let (off, sky) = (rise(3, 4)?, rise(8, 9)?);
    rows.push(Row {
        source: "6.4.3",
        claim: "from 0 to 100 °C m5 rises only 50 % with Skyhook against 130 % without control",
        theirs: "+50 % and +130 %".into(),
        ours: format!("{} and {}", pct(sky), pct(off)),
        status: Status::of(count(&[sky < off, sky < 1.0, off > 0.6]), 3),
        cause: "",
    });
    let m7 = [o.m(&p(4), 7)? < o.m(&p(3), 7)?, o.m(&p(9), 7)? < o.m(&p(8), 7)?];
    rows.push(Row {
        source: "6.4.3",
        claim: "high-frequency isolation m7 benefits from the higher temperature",
        theirs: "0.044 → 0.022 (Off), 0.071 → 0.035 g (Sky)".into(),
        ours: format!(
            "{:.3} → {:.3} (Off), {:.3} → {:.3} g (Sky)",
            o.m(&p(3), 7)?,
            o.m(&p(4), 7)?,
            o.m(&p(8), 7)?,
            o.m(&p(9), 7)?
        ),
        status: Status::of(count(&m7), 2),
        cause: "",
    });
    let mut robust = Vec::new();
    let mut text = Vec::new();
    for k in [8, 9, 10] {
        let off = o.m(&p(4), k)? / o.m(&p(3), k)? - 1.0;
        let sky = o.m(&p(9), k)? / o.m(&p(8), k)? - 1.0;
        robust.push(sky.abs() < off.abs());
        text.push(format!("m{k} {} vs {}", pct(sky), pct(off)));
    }
    rows.push(Row {
        source: "6.4.3",
        claim: "Skyhook is more robust to temperature than Control Off in m8–m10",
        theirs: "m8 +17 % vs +80 %, m9 +21 % vs +71 %, m10 +72 % vs +97 %".into(),
        ours: format!("{} (Sky vs Off)", text.join(", ")),
        status: Status::of(count(&robust), 3),
        cause: "",
    });
    Ok(())
}

/// The conclusions table as markdown.
pub(super) fn table(v: &Values) -> Result<String> {
    let o = Ours(v);
    let mut rows = Vec::new();
    seat(&o, &mut rows)?;
    let ic_box = rows.len();
    colored_experiment(&o, &mut rows)?;
    let ic_box = ic_box..rows.len();
    colored_model_and_rigid(&o, &mut rows)?;
    launch(&o, &mut rows)?;
    let modal = rows.len();
    effectiveness(&o, &mut rows)?;
    let modal = modal..rows.len();
    configurations_rows(&o, &mut rows)?;
    baseline(&o, &mut rows)?;
    control(&o, &mut rows)?;
    perturbations(&o, &mut rows)?;
    let mut s = String::from(
        "| § | conclusion | dissertation | mrsim | sensing | status | cause where not reproduced |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for (i, r) in rows.iter().enumerate() {
        // The experiment's conclusions with the IC box it had, the modal ones without a
        // controller, the rest as the dissertation's models ran: ideal.
        let sensing = if ic_box.contains(&i) {
            "IC box"
        } else if modal.contains(&i) {
            "—"
        } else {
            "ideal"
        };
        anyhow::ensure!(
            r.status == Status::Reproduced
                || !r.cause.is_empty()
                || std::env::var_os("DRAFT").is_some(),
            "the conclusion `{}` ({}) is {} and conclusions.rs gives no cause",
            r.claim,
            r.source,
            r.status.text()
        );
        let cause = if r.status == Status::Reproduced { "" } else { r.cause };
        s += &format!(
            "| {} | {} | {} | {} | {sensing} | {} | {} |\n",
            r.source,
            r.claim,
            r.theirs,
            r.ours,
            r.status.text(),
            cause
        );
    }
    let n = |st: Status| rows.iter().filter(|r| r.status == st).count();
    s += &format!(
        "\n{} conclusions: {} reproduced, {} partly, {} not reproduced.\n",
        rows.len(),
        n(Status::Reproduced),
        n(Status::Partly),
        n(Status::Not)
    );
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grading rule must be one the dissertation's own numbers pass: every rule of 6.2.3's
    /// reading of table 6.2 whose inputs the table gives grades table 6.2 itself as reproduced
    /// (the rule needing m2, which it does not give, is skipped — and only that one).
    #[test]
    fn every_rule_passes_the_dissertations_own_table() {
        let mut v = Values::default();
        super::super::dissertation::set_table_6_2(&mut v, "study.configurations");
        let o = Ours(&v);
        let mut graded = 0;
        for rule in configuration_rules() {
            match rule(&o) {
                Ok(row) => {
                    assert_eq!(row.status, Status::Reproduced, "{}: {}", row.claim, row.ours);
                    graded += 1;
                }
                Err(e) => assert!(e.to_string().contains(".m2`"), "{e}"),
            }
        }
        assert_eq!(graded, 3, "the rules that table 6.2 can grade");
    }

    /// Every row is reproduced, its claim and numbers named otherwise.
    fn all_reproduced(rows: &[Row]) {
        assert!(!rows.is_empty());
        for row in rows {
            assert_eq!(row.status, Status::Reproduced, "{}: {}", row.claim, row.ours);
        }
    }

    /// The Rep. Launch and Colored composite rules (5.6.2, 5.8) grade tables 5.2 and 5.3
    /// themselves as reproduced.
    #[test]
    fn the_launch_rules_pass_tables_5_2_and_5_3() {
        let mut v = Values::default();
        super::super::dissertation::set_composites_as_ours(&mut v);
        let mut rows = Vec::new();
        launch(&Ours(&v), &mut rows).unwrap();
        all_reproduced(&rows);
    }

    /// Table 5.4 (with table 5.2's m8 and m9, which its composite rows quote) graded by the
    /// Colored-floor rules of 5.6.2.1, 5.7 and 5.8: the experiment's conclusions on the
    /// experiment's columns, the model's on the model's column and the rigid row (0.996 g).
    #[test]
    fn the_colored_rules_pass_table_5_4() {
        let mut v = Values::default();
        let table = |v: &mut Values, t: &[[f64; 8]; 3]| {
            for (c, row) in ["off", "skyhook", "smc"].iter().zip(t) {
                for (k, x) in row.iter().enumerate().filter(|(_, x)| x.is_finite()) {
                    v.set(format!("t54.scene.{c}.m{}", k + 1), *x);
                }
            }
        };
        table(&mut v, &T54_EXPERIMENT);
        super::super::dissertation::set_composites_as_ours(&mut v);
        let mut rows = Vec::new();
        colored_resonant_cuts(&Ours(&v), &mut rows, MODEL_RUNS).unwrap();
        colored_m1_and_m7(&Ours(&v), &mut rows, MODEL_RUNS).unwrap();
        colored_overall(&Ours(&v), &mut rows, MODEL_RUNS).unwrap();
        all_reproduced(&rows);
        table(&mut v, &super::super::dissertation::T54_MODEL);
        v.set("rigid.delivered.m8", 0.996);
        let mut rows = Vec::new();
        colored_model_and_rigid(&Ours(&v), &mut rows).unwrap();
        all_reproduced(&rows);
    }

    /// Table 6.3 graded by the baseline rules of 6.2.4.
    #[test]
    fn the_baseline_rules_pass_table_6_3() {
        let mut v = Values::default();
        super::super::dissertation::set_table_6_3(&mut v, "study.baseline");
        let mut rows = Vec::new();
        baseline(&Ours(&v), &mut rows).unwrap();
        all_reproduced(&rows);
    }

    /// Tables 6.4–6.6 graded by the perturbation rules of 6.4.
    #[test]
    fn the_perturbation_rules_pass_tables_6_4_to_6_6() {
        let mut v = Values::default();
        super::super::dissertation::set_perturbations(&mut v, "study.perturbations");
        let mut rows = Vec::new();
        perturbations(&Ours(&v), &mut rows).unwrap();
        all_reproduced(&rows);
    }

    /// The effectiveness rules of 6.2.1–6.2.2 grade table 6.1 itself as reproduced (the
    /// controllability row needs ranks the table does not give, and is left out).
    #[test]
    fn the_effectiveness_rules_pass_table_6_1() {
        let mut v = Values::default();
        super::super::dissertation::set_table_6_1(&mut v, "modes").unwrap();
        let o = Ours(&v);
        let mut rows = Vec::new();
        let (p, vertical) = pyramid_and_vertical_eps(&o, &mut rows).unwrap();
        trapezoid_and_vee_eps(&o, &p, &vertical, &mut rows).unwrap();
        hexapod_eps(&o, &mut rows).unwrap();
        all_reproduced(&rows);
    }
}
