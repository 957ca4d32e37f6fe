//! Modal analysis of a configuration URDF (6.2.1): the six modes at zero current, their damping
//! ratios and effectiveness factors (6.4), and the mean effectiveness (6.5).
//!
//! Run with `cargo run --example urdf_modes [NAME|PATH]` (default `pyramid`).

use anyhow::{Context, Result};

fn main() -> Result<()> {
    let spec = std::env::args().nth(1).unwrap_or_else(|| "pyramid".into());
    let sus = cosim::configurations::suspension(&spec, 25.0)?;
    let modes = sus.modes().context("singular mass matrix")?;
    println!("{} ({} dampers):", sus.name, sus.dampers.len());
    for m in modes.iter().take(6) {
        println!(
            "  {:<22} {:>6.3} Hz  zeta {:.3}  eps {:.2}",
            m.name, m.frequency_hz, m.damping_ratio, m.effectiveness
        );
    }
    let mean = modes.iter().take(6).map(|m| m.effectiveness).sum::<f64>() / 6.0;
    println!("  mean effectiveness (6.5): {mean:.2}");
    Ok(())
}
