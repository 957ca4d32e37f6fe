//! Standard gravity and the inch, in SI: gravity in the physics (every weight), and the two units
//! the dissertation's tables print (g, inches), which the code converts only at the display edge.

/// Standard gravity g [m/s²]: the g of tables 5.1–5.4 and of every weight.
pub const G: f64 = 9.80665;

/// One inch [m].
pub const INCH_M: f64 = 0.0254;
