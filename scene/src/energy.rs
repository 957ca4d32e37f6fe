//! The scene's mechanical energy relative to static equilibrium, for conservation checks.

use crate::statics::G;
use crate::world::{Scene, dynamic_handles};
use rapier3d_f64::prelude::RigidBodyHandle;

/// Mechanical energy relative to the static equilibrium [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energy {
    /// Kinetic energy of the cabinet and the leg links.
    pub kinetic_j: f64,
    /// Strain energy of the coil springs.
    pub spring_j: f64,
    /// Gravitational potential energy of all bodies.
    pub gravity_j: f64,
}

impl Energy {
    /// The sum.
    pub fn total_j(&self) -> f64 {
        self.kinetic_j + self.spring_j + self.gravity_j
    }
}

impl Scene {
    /// Spring and gravitational energy as they stand, which [`Scene::energy`] measures from
    /// their values at equilibrium.
    pub(crate) fn raw_energies(&self) -> (f64, f64) {
        (self.raw_spring_energy(), self.raw_gravity_energy())
    }

    fn raw_spring_energy(&self) -> f64 {
        let (f, c) = (self.floor_pose(), self.cabinet_pose());
        self.springs.iter().map(|s| s.energy(&f, &c)).sum()
    }

    fn dynamic_bodies(&self) -> impl Iterator<Item = RigidBodyHandle> + '_ {
        dynamic_handles(self.cabinet, &self.legs)
    }

    fn raw_gravity_energy(&self) -> f64 {
        self.dynamic_bodies()
            .map(|h| {
                let b = self.body(h);
                b.mass() * G * b.center_of_mass().z
            })
            .sum()
    }

    /// Mechanical energy relative to the static equilibrium (the damper forces' work is the
    /// caller's: they come from outside the scene).
    pub fn energy(&self) -> Energy {
        Energy {
            kinetic_j: self.dynamic_bodies().map(|h| self.body(h).kinetic_energy()).sum(),
            spring_j: self.raw_spring_energy() - self.equilibrium_energy.0,
            gravity_j: self.raw_gravity_energy() - self.equilibrium_energy.1,
        }
    }
}
