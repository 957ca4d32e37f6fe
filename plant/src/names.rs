//! The names by which plans, plant FMU parameters and the command line give a control law, a
//! floor and an engine: one table each.

use crate::control::Control;
use crate::engine::Engine;
use models::signals::DisturbanceKind;

/// The control laws by plan name.
pub const CONTROLS: [(&str, Control); 5] = [
    ("off", Control::Off),
    ("on", Control::On),
    ("skyhook", Control::Skyhook),
    ("smc", Control::Smc),
    ("central-skyhook", Control::CentralSkyhook),
];

/// The built-in floors by plan name (the names of `mrsim disturbance --kind`).
pub const FLOORS: [(&str, DisturbanceKind); 4] = [
    ("colored", DisturbanceKind::Colored),
    ("colored-measured", DisturbanceKind::ColoredMeasured),
    ("colored-delivered", DisturbanceKind::ColoredDelivered),
    ("launch", DisturbanceKind::Launch),
];

/// The control law named `name`.
pub fn control(name: &str) -> Option<Control> {
    CONTROLS.iter().find(|c| c.0 == name).map(|c| c.1)
}

/// The floor named `name`.
pub fn floor(name: &str) -> Option<DisturbanceKind> {
    FLOORS.iter().find(|c| c.0 == name).map(|c| c.1)
}

/// The engine named `name`.
pub fn engine(name: &str) -> Option<Engine> {
    match name {
        "scene" => Some(Engine::Scene),
        "reference" => Some(Engine::Reference),
        _ => None,
    }
}

/// The plan name of the floor `kind`.
pub fn floor_name(kind: DisturbanceKind) -> &'static str {
    FLOORS.iter().find(|c| c.1 == kind).map_or("colored-delivered", |c| c.0)
}

/// The name of `engine` (`scene`, `reference`).
pub fn engine_name(engine: Engine) -> &'static str {
    match engine {
        Engine::Scene => "scene",
        Engine::Reference => "reference",
    }
}
