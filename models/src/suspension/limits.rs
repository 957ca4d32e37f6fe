//! The working limits of a suspension as events, not silent clipping: damper end stops (±3 in of
//! stroke about mid-stroke, 5.2.1.1) and the stability limits of 5.5.3 (spring deflection no
//! larger than the coil's 5.68 in outer diameter; the CG inside the perimeter of the springs).
//! Every plant (the reference plant and the Rapier scene) fills a [`LimitSample`] after each step,
//! and one [`LimitMonitor`], outside the plants, turns the samples into events.

use super::Suspension;
use crate::units::INCH_M;
use serde::{Deserialize, Serialize};

/// Half the damper stroke about mid-stroke [m] (5.2.1.1: 6 in in all).
pub const STROKE_HALF_M: f64 = 3.0 * INCH_M;
/// Largest spring deflection from its free length [m] (5.5.3: the coil's outer diameter, 5.68 in).
pub const SPRING_LIMIT_M: f64 = 5.68 * INCH_M;

/// Which working limit an event crossed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Limit {
    /// A damper's end stop, ±3 in from mid-stroke (5.2.1.1).
    EndStop,
    /// A spring deflected beyond the coil's outer diameter (5.5.3).
    Spring,
    /// The CG outside the perimeter of the spring attachments (5.5.3).
    CgPerimeter,
}

/// A limit crossed during a run (reported once per element, at its first crossing).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// Time of the first crossing [s].
    pub time_s: f64,
    /// Which limit.
    pub limit: Limit,
    /// What happened.
    pub kind: String,
    /// The leg, spring or body concerned.
    pub element: String,
}

/// What a plant reports of its state for the limit checks.
#[derive(Debug, Clone, Copy, Default)]
pub struct LimitReading<'a> {
    /// Each damper's stroke from its mid-stroke q* [m].
    pub stroke_from_mid_m: &'a [f64],
    /// Each spring's axial compression from its free length [m].
    pub spring_compression_m: &'a [f64],
    /// The CG's horizontal displacement relative to the floor [m] (x, y).
    pub cg_offset_m: [f64; 2],
}

/// A plant's readings for the limit checks, in buffers a plant refills after every step (no
/// allocation once they have grown to the suspension's size).
#[derive(Debug, Clone, Default)]
pub struct LimitSample {
    /// Each damper's stroke from its mid-stroke q* [m].
    pub stroke_from_mid_m: Vec<f64>,
    /// Each spring's axial compression from its free length [m].
    pub spring_compression_m: Vec<f64>,
    /// The CG's horizontal displacement relative to the floor [m] (x, y).
    pub cg_offset_m: [f64; 2],
}

impl LimitSample {
    /// The sample as a reading.
    pub fn reading(&self) -> LimitReading<'_> {
        LimitReading {
            stroke_from_mid_m: &self.stroke_from_mid_m,
            spring_compression_m: &self.spring_compression_m,
            cg_offset_m: self.cg_offset_m,
        }
    }
}

/// Watches the limits of one suspension and keeps the events.
#[derive(Debug, Clone)]
pub struct LimitMonitor {
    legs: Vec<String>,
    springs: usize,
    perimeter: Option<(f64, f64)>,
    events: Vec<Event>,
}

impl LimitMonitor {
    /// A monitor for `sus`: the CG perimeter is the rectangle through the spring seats about the
    /// CG (5.5.3).
    pub fn new(sus: &Suspension) -> Self {
        let cg = sus.cg();
        // No springs, no perimeter to leave.
        let perimeter = (!sus.springs.is_empty()).then(|| {
            sus.springs.iter().fold((0.0f64, 0.0f64), |(x, y), s| {
                let p = s.body_point.coords - cg;
                (x.max(p.x.abs()), y.max(p.y.abs()))
            })
        });
        Self {
            legs: sus.dampers.iter().map(|d| d.name.clone()).collect(),
            springs: sus.springs.len(),
            perimeter,
            events: Vec::new(),
        }
    }

    fn once(&mut self, time_s: f64, element: String, limit: Limit, kind: impl FnOnce() -> String) {
        if !self.events.iter().any(|e| e.element == element) {
            self.events.push(Event { time_s, limit, kind: kind(), element });
        }
    }

    /// Checks one reading at `time_s`.
    pub fn check(&mut self, time_s: f64, r: &LimitReading) {
        for (i, &q) in r.stroke_from_mid_m.iter().enumerate() {
            if q.abs() > STROKE_HALF_M {
                let name = self.legs.get(i).cloned().unwrap_or_else(|| format!("leg{}", i + 1));
                self.once(time_s, name, Limit::EndStop, || {
                    "end-stop contact: stroke beyond ±3 in from mid-stroke".into()
                });
            }
        }
        for (j, &d) in r.spring_compression_m.iter().enumerate() {
            if d.abs() > SPRING_LIMIT_M {
                self.once(time_s, format!("spring{}", j + 1), Limit::Spring, || {
                    format!(
                        "spring deflection {:.3} in beyond the coil's 5.68 in outer diameter (5.5.3)",
                        d / INCH_M
                    )
                });
            }
        }
        let [x, y] = r.cg_offset_m;
        if self.perimeter.is_some_and(|(px, py)| x.abs() > px || y.abs() > py) {
            self.once(time_s, "cabinet".into(), Limit::CgPerimeter, || {
                "CG outside the perimeter of the spring attachments (5.5.3)".into()
            });
        }
    }

    /// The events so far, in order of occurrence.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Replaces the events by `events` (a saved state's), after checking that each names an
    /// element of this suspension with its own limit, once at most; else an error naming the
    /// event, and no change.
    pub fn set_events(&mut self, events: Vec<Event>) -> Result<(), String> {
        for (k, e) in events.iter().enumerate() {
            let own = match e.limit {
                Limit::EndStop => self.legs.contains(&e.element),
                Limit::Spring => e
                    .element
                    .strip_prefix("spring")
                    .and_then(|j| j.parse().ok())
                    .is_some_and(|j: usize| (1..=self.springs).contains(&j)),
                Limit::CgPerimeter => e.element == "cabinet",
            };
            if !own || !e.time_s.is_finite() || events[..k].iter().any(|f| f.element == e.element) {
                return Err(format!(
                    "event {} ({:?} of `{}`) is not one this suspension can have",
                    k + 1,
                    e.limit,
                    e.element
                ));
            }
        }
        self.events = events;
        Ok(())
    }

    /// Takes the events.
    pub fn into_events(self) -> Vec<Event> {
        self.events
    }
}
