//! The two non-SI units the dissertation prints, as SI constants: everything inside is SI, and
//! these convert only at the display edge (tables in g and inches).

/// Standard gravity g [m/s²]: the g of tables 5.1–5.4 and of every weight.
pub const G: f64 = 9.80665;

/// One inch [m].
pub const INCH_M: f64 = 0.0254;
