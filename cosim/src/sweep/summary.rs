//! What a sweep's table says per control law and configuration: the distribution of the
//! overall RMS m8 and the peak relative displacement m10, and how often the suspension left
//! its working range.

use super::case::CaseRow;
use super::factor::FactorName;
use serde::Serialize;

/// Median and 5th/95th percentiles of one metric over a group's cases.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Percentiles {
    /// 5th percentile.
    pub p5: f64,
    /// Median.
    pub median: f64,
    /// 95th percentile.
    pub p95: f64,
}

/// The summary of one (control law, configuration) group.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupSummary {
    /// Control law.
    pub control: String,
    /// Configuration.
    pub config: String,
    /// Cases in the group.
    pub cases: usize,
    /// Cases whose co-simulation failed (not in the distributions).
    pub failed: usize,
    /// m8, overall RMS acceleration at the top corner [m/s²].
    pub m8_mps2: Option<Percentiles>,
    /// m10, peak displacement of the top corner relative to the floor [m].
    pub m10_m: Option<Percentiles>,
    /// Share of the cases that ran and crossed a working limit (5.5.3).
    pub probability_left_working_range: f64,
    /// Share of the cases whose co-simulation failed (e.g. a statically unstable payload).
    pub probability_failed: f64,
    /// Cases that ran but whose m8 or m10 is not a finite number (flagged, left out of the
    /// percentiles: a row read back from an edited journal, say).
    pub non_finite: usize,
    /// The group's rows: indices into the rows summarized.
    #[serde(skip)]
    pub rows: Vec<usize>,
}

/// The `q`-quantile (0–1) of sorted `x` by linear interpolation between order statistics
/// (NumPy's default, "linear"); NaN for no values.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

fn spread(mut x: Vec<f64>) -> Option<Percentiles> {
    if x.is_empty() {
        return None;
    }
    x.sort_by(f64::total_cmp);
    Some(Percentiles { p5: quantile(&x, 0.05), median: quantile(&x, 0.5), p95: quantile(&x, 0.95) })
}

/// The groups of `rows` by control law and configuration, in order of first appearance.
pub fn summarize(rows: &[CaseRow]) -> Vec<GroupSummary> {
    let mut groups: Vec<((String, String), Vec<usize>)> = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let key = (r.text(FactorName::Control), r.text(FactorName::Config));
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    groups
        .into_iter()
        .map(|((control, config), members)| group(rows, control, config, members))
        .collect()
}

/// The summary of the rows `members` of one control law and configuration.
fn group(rows: &[CaseRow], control: String, config: String, members: Vec<usize>) -> GroupSummary {
    let ran: Vec<&CaseRow> =
        members.iter().map(|&i| &rows[i]).filter(|r| r.error.is_empty()).collect();
    let left = ran.iter().filter(|r| r.left_working_range).count();
    let failed = members.len() - ran.len();
    let finite =
        |column: usize| ran.iter().map(move |r| r.metrics[column]).filter(|v| v.is_finite());
    let non_finite =
        ran.iter().filter(|r| !(r.metrics[7].is_finite() && r.metrics[9].is_finite())).count();
    GroupSummary {
        cases: members.len(),
        failed,
        non_finite,
        m8_mps2: spread(finite(7).collect()),
        m10_m: spread(finite(9).collect()),
        probability_left_working_range: if ran.is_empty() {
            f64::NAN
        } else {
            left as f64 / ran.len() as f64
        },
        probability_failed: failed as f64 / members.len() as f64,
        control,
        config,
        rows: members,
    }
}

impl GroupSummary {
    /// The finite values of metric column `column` (m1 is 0) over the group's cases that ran,
    /// each divided by `unit`: what a box plot of the group draws.
    pub fn finite_values(&self, rows: &[CaseRow], column: usize, unit: f64) -> Vec<f64> {
        self.rows
            .iter()
            .map(|&i| &rows[i])
            .filter(|r| r.error.is_empty())
            .map(|r| r.metrics[column] / unit)
            .filter(|v| v.is_finite())
            .collect()
    }
}
