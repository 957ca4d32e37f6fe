//! Colour maps for forces and currents.

/// Linear blend from `a` to `b` for `t` in [0, 1].
fn blend(a: [u8; 3], b: [u8; 3], t: f64) -> [u8; 4] {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let c = |k: usize| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8;
    [c(0), c(1), c(2), 255]
}

/// Coil current from 0 (grey) to the maximum (orange).
pub(crate) fn current(phi: f64, max: f64) -> [u8; 4] {
    blend([150, 150, 160], [255, 120, 0], phi / max.max(1e-9))
}

/// Force magnitude from 0 (blue) to `max` (red).
pub(crate) fn force(f: f64, max: f64) -> [u8; 4] {
    blend([60, 110, 230], [230, 40, 40], f.abs() / max.max(1e-9))
}
