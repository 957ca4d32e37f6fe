//! The parameter values of an instance, by value reference, starting from the interface's start
//! values.

use crate::variables::interface;
use fmi_export::{Causality, Kind};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};

/// The parameters of an instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    reals: BTreeMap<u32, f64>,
    integers: BTreeMap<u32, i32>,
    strings: BTreeMap<u32, String>,
    /// The parameters the importer set (the payload applies only where given).
    given: BTreeSet<u32>,
}

impl Parameters {
    /// The start values of the model description.
    pub fn start() -> Self {
        let mut p = Self {
            reals: BTreeMap::new(),
            integers: BTreeMap::new(),
            strings: BTreeMap::new(),
            given: BTreeSet::new(),
        };
        for v in interface().variables.iter().filter(|v| v.causality == Causality::Parameter) {
            match v.kind {
                Kind::Real { start: Some(s), .. } => {
                    p.reals.insert(v.vr, s);
                }
                Kind::Integer { start: Some(s), .. } => {
                    p.integers.insert(v.vr, s);
                }
                Kind::String { start } => {
                    p.strings.insert(v.vr, start.into());
                }
                Kind::Real { start: None, .. } | Kind::Integer { start: None, .. } => {}
            }
        }
        p
    }

    /// The Real parameter `vr` (every one has a start value).
    pub fn real(&self, vr: u32) -> f64 {
        self.reals[&vr]
    }

    /// The Integer parameter `vr`.
    pub fn integer(&self, vr: u32) -> i32 {
        self.integers[&vr]
    }

    /// The String parameter `vr`.
    pub fn string(&self, vr: u32) -> &str {
        &self.strings[&vr]
    }

    /// The Real parameter `vr` if the importer set it.
    pub fn given_real(&self, vr: u32) -> Option<f64> {
        self.given.contains(&vr).then(|| self.real(vr))
    }

    /// Mutable access to the Real parameter `vr`, if it is one; it counts as given.
    pub fn real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        let v = self.reals.get_mut(&vr)?;
        self.given.insert(vr);
        Some(v)
    }

    /// Mutable access to the Integer parameter `vr`, if it is one; it counts as given.
    pub fn integer_mut(&mut self, vr: u32) -> Option<&mut i32> {
        let v = self.integers.get_mut(&vr)?;
        self.given.insert(vr);
        Some(v)
    }

    /// Mutable access to the String parameter `vr`, if it is one; it counts as given.
    pub fn string_mut(&mut self, vr: u32) -> Option<&mut String> {
        let v = self.strings.get_mut(&vr)?;
        self.given.insert(vr);
        Some(v)
    }

    /// Whether `other` holds the same parameters (a state of this FMU's interface).
    pub fn same_variables(&self, other: &Self) -> bool {
        self.reals.keys().eq(other.reals.keys())
            && self.integers.keys().eq(other.integers.keys())
            && self.strings.keys().eq(other.strings.keys())
            && other.given.iter().all(|vr| {
                self.reals.contains_key(vr)
                    || self.integers.contains_key(vr)
                    || self.strings.contains_key(vr)
            })
    }
}
