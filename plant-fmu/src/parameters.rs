//! The parameter values of an instance, by value reference, starting from the interface's start
//! values.

use crate::variables::interface;
use fmi_export::{Causality, Kind};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The parameters of an instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    reals: BTreeMap<u32, f64>,
    integers: BTreeMap<u32, i32>,
    strings: BTreeMap<u32, String>,
}

impl Parameters {
    /// The start values of the model description.
    pub fn start() -> Self {
        let mut p =
            Self { reals: BTreeMap::new(), integers: BTreeMap::new(), strings: BTreeMap::new() };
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
                Kind::Real { start: None, .. }
                | Kind::Integer { start: None, .. }
                | Kind::Enumeration { .. } => {}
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

    /// Mutable access to the Real parameter `vr`, if it is one.
    pub fn real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        self.reals.get_mut(&vr)
    }

    /// Mutable access to the Integer parameter `vr`, if it is one.
    pub fn integer_mut(&mut self, vr: u32) -> Option<&mut i32> {
        self.integers.get_mut(&vr)
    }

    /// Mutable access to the String parameter `vr`, if it is one.
    pub fn string_mut(&mut self, vr: u32) -> Option<&mut String> {
        self.strings.get_mut(&vr)
    }
}
