//! A payload variant (5.5.2, 6.4): the cabinet's mass, CG height and inertia as overrides of the
//! URDF's payload, checked once by [`Payload::new`] — the constructor every path takes (the
//! command line, scenario files, studies, sweeps and the plant FMU's parameters).

use crate::configurations::{dissertation_inertia, payload_inertia};
use crate::error::{CoSimError, Result};
use models::suspension::Suspension;
use serde::Serialize;

/// A payload: mass [kg], CG height as a fraction of the cabinet height, and inertia diagonal
/// about the CG [kg m²].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Payload {
    /// Mass [kg].
    pub mass_kg: f64,
    /// CG height as a fraction of the cabinet height (0 bottom, 1 top).
    pub cg_fraction: f64,
    /// Inertia diagonal about the CG: Ixx, Iyy, Izz [kg m²].
    pub inertia_kg_m2: [f64; 3],
}

/// Where a payload's inertia comes from when not given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaRule {
    /// Only the dissertation's variants (544 kg at 1/3 or 1/2, 272 kg at 1/3); another
    /// payload must give its inertia.
    Dissertation,
    /// The dissertation's value for its variants, else reconstructed
    /// ([`payload_inertia`]: the plane through the three variants), as sweeps vary payloads.
    Reconstructed,
}

impl Payload {
    /// A checked payload: a positive finite mass, a CG fraction in [0, 1], a positive finite
    /// inertia.
    pub fn new(mass_kg: f64, cg_fraction: f64, inertia_kg_m2: [f64; 3]) -> Result<Self> {
        let bad = |m: String| Err(CoSimError::Options(m));
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return bad(format!("the payload mass must be positive, got {mass_kg} kg"));
        }
        if !(0.0..=1.0).contains(&cg_fraction) {
            return bad(format!("the CG fraction must lie between 0 and 1, got {cg_fraction}"));
        }
        if !inertia_kg_m2.iter().all(|v| v.is_finite() && *v > 0.0) {
            return bad(format!(
                "the payload inertia must be positive, got {inertia_kg_m2:?} kg m² for {mass_kg} kg with the CG at {cg_fraction} of the height"
            ));
        }
        Ok(Self { mass_kg, cg_fraction, inertia_kg_m2 })
    }

    /// The payload of `sus` with what is given overridden, or None when nothing is: the mass
    /// and CG fraction default to the file's; the inertia, when not given, follows `rule`.
    pub fn overriding(
        sus: &Suspension,
        mass_kg: Option<f64>,
        cg_fraction: Option<f64>,
        inertia_kg_m2: Option<[f64; 3]>,
        rule: InertiaRule,
    ) -> Result<Option<Self>> {
        if mass_kg.is_none() && cg_fraction.is_none() && inertia_kg_m2.is_none() {
            return Ok(None);
        }
        let mass = mass_kg.unwrap_or(sus.payload.mass_kg);
        let fraction = cg_fraction.unwrap_or(sus.cg_fraction());
        let inertia = match (inertia_kg_m2, rule) {
            (Some(i), _) => i,
            (None, InertiaRule::Reconstructed) => payload_inertia(mass, fraction),
            (None, InertiaRule::Dissertation) => dissertation_inertia(mass, fraction)
                .ok_or_else(|| {
                    CoSimError::Options(format!(
                        "no inertia is known for {mass} kg with the CG at {fraction} of the height: give --inertia IXX,IYY,IZZ (`inertia` in a scenario file)"
                    ))
                })?,
        };
        Self::new(mass, fraction, inertia).map(Some)
    }

    /// One of the dissertation's variants (5.5.2, 6.4.1, 6.4.2), with its inertia.
    pub fn dissertation(mass_kg: f64, cg_fraction: f64) -> Result<Self> {
        let inertia = dissertation_inertia(mass_kg, cg_fraction).ok_or_else(|| {
            CoSimError::Options(format!(
                "{mass_kg} kg with the CG at {cg_fraction} is none of the dissertation's payloads"
            ))
        })?;
        Self::new(mass_kg, cg_fraction, inertia)
    }

    /// `sus` carrying this payload.
    pub fn apply(&self, sus: &Suspension) -> Suspension {
        let height = self.cg_fraction * sus.payload_size_m[2];
        sus.with_payload(self.mass_kg, height, self.inertia_kg_m2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bounds of `new`, and the inertia rules: the dissertation's variants have one, other
    /// payloads only when reconstructed or given.
    #[test]
    fn payloads_are_checked_once() {
        assert!(Payload::new(544.0, 1.0 / 3.0, [200.0, 214.0, 68.0]).is_ok());
        for (m, f, i) in [
            (0.0, 0.3, [1.0; 3]),
            (f64::NAN, 0.3, [1.0; 3]),
            (500.0, 1.5, [1.0; 3]),
            (500.0, 0.3, [1.0, -1.0, 1.0]),
            (500.0, 0.3, [1.0, f64::INFINITY, 1.0]),
        ] {
            assert!(Payload::new(m, f, i).is_err(), "{m} {f} {i:?}");
        }
        let sus = crate::configurations::suspension("pyramid", 25.0).unwrap();
        let none = Payload::overriding(&sus, None, None, None, InertiaRule::Dissertation);
        assert_eq!(none.unwrap(), None);
        let odd = Payload::overriding(&sus, Some(300.0), None, None, InertiaRule::Dissertation);
        assert!(odd.unwrap_err().to_string().contains("--inertia"));
        let rule = InertiaRule::Reconstructed;
        let p = Payload::overriding(&sus, Some(300.0), None, None, rule).unwrap().unwrap();
        assert_eq!(p.inertia_kg_m2, payload_inertia(300.0, sus.cg_fraction()));
        let half = Payload::dissertation(544.0, 0.5).unwrap().apply(&sus);
        assert!((half.cg_fraction() - 0.5).abs() < 1e-12);
    }
}
