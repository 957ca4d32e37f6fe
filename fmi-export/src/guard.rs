//! Every FMI call a [`Slave`] serves, checked against the allowed-state table before the model
//! sees it (Reference-FMUs' `BEGIN_FUNCTION`): the C API of [`crate::ffi`] calls these, never
//! the [`Slave`] methods directly, so a model implements only its physics and may assume that
//! its call is allowed in its phase.
//!
//! Setting a variable is checked by its causality in the model's [`Interface`]
//! ([`crate::Slave::interface`]): a parameter by [`Call::SetParameter`], an input by
//! [`Call::SetInput`]. A value reference that names no variable of the call's type, or an
//! output, passes here: the model's own error names it.

use crate::description::{Causality, Kind};
use crate::error::FmiError;
use crate::lifecycle::Call;
use crate::slave::Slave;

/// Checks `call` in the instance's phase under its FMI version's table.
#[inline]
fn require<M: Slave>(m: &M, call: Call) -> Result<(), FmiError> {
    call.require(m.phase(), m.version(), || "this call".into())
}

/// Checks that the variable `vr`, if it is one of the type `kind` accepts, may be set now.
#[inline]
fn require_set<M: Slave>(m: &M, vr: u32, kind: fn(&Kind) -> bool) -> Result<(), FmiError> {
    match M::interface().by_vr(vr).filter(|v| kind(&v.kind)) {
        // The message is formatted only on failure: inputs are set on every step.
        Some(v) if v.causality == Causality::Parameter => {
            Call::SetParameter
                .require(m.phase(), m.version(), || format!("setting parameter `{}`", v.name))
        }
        Some(v) if v.causality == Causality::Input => {
            Call::SetInput.require(m.phase(), m.version(), || format!("setting input `{}`", v.name))
        }
        _ => Ok(()),
    }
}

fn is_real(k: &Kind) -> bool {
    matches!(k, Kind::Real { .. })
}

fn is_integer(k: &Kind) -> bool {
    matches!(k, Kind::Integer { .. })
}

fn is_string(k: &Kind) -> bool {
    matches!(k, Kind::String { .. })
}

/// Checks a communication step (fmi2DoStep, fmi3DoStep): finite, positive in size, and starting
/// where the last one ended at `now`. The instance's time is the importer's last `t` plus its
/// `h`, so an importer whose clock is `k · h` or a sum in its own arithmetic differs from it
/// by a few roundings of `t`, never more: the allowance is 8 ulps of the time plus 1e-6 of the
/// step, absolute, so that it does not grow with the time (at t = 1e9 s a relative allowance
/// accepted steps half a second off).
#[inline]
pub fn check_step(now: f64, t: f64, h: f64) -> Result<(), FmiError> {
    if !(t.is_finite() && h.is_finite() && h > 0.0) {
        return Err(FmiError::error(format!(
            "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite and the step positive"
        )));
    }
    let ulp = |x: f64| (f64::from_bits(x.abs().to_bits() + 1) - x.abs()).max(f64::MIN_POSITIVE);
    let allowed = 8.0 * ulp(now.abs().max(t.abs())) + 1e-6 * h;
    if (t - now).abs() > allowed {
        return Err(FmiError::error(format!(
            "currentCommunicationPoint = {t} s is not the instance's time {now} s (a step must start where the last one ended)"
        )));
    }
    Ok(())
}

/// fmi2SetupExperiment.
pub fn setup_experiment<M: Slave>(m: &mut M, start_time: f64) -> Result<(), FmiError> {
    require(m, Call::SetupExperiment)?;
    if !start_time.is_finite() {
        return Err(FmiError::error("startTime is not finite"));
    }
    m.setup_experiment(start_time)
}

/// fmi2EnterInitializationMode.
pub fn enter_initialization<M: Slave>(m: &mut M) -> Result<(), FmiError> {
    require(m, Call::EnterInitializationMode)?;
    m.enter_initialization()
}

/// fmi2ExitInitializationMode.
pub fn exit_initialization<M: Slave>(m: &mut M) -> Result<(), FmiError> {
    require(m, Call::ExitInitializationMode)?;
    m.exit_initialization()
}

/// fmi2Terminate.
pub fn terminate<M: Slave>(m: &mut M) -> Result<(), FmiError> {
    require(m, Call::Terminate)?;
    m.terminate()
}

/// fmi2DoStep: in its phase, and a step that [`check_step`] accepts.
pub fn do_step<M: Slave>(m: &mut M, t: f64, h: f64) -> Result<(), FmiError> {
    require(m, Call::DoStep)?;
    check_step(m.time(), t, h)?;
    m.do_step(t, h)
}

/// fmi2GetReal.
pub fn get_reals<M: Slave>(m: &mut M, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
    require(m, Call::Get)?;
    m.get_reals(vrs, values)
}

/// fmi2SetReal of one variable.
pub fn set_real<M: Slave>(m: &mut M, vr: u32, value: f64) -> Result<(), FmiError> {
    require_set(m, vr, is_real)?;
    m.set_real(vr, value)
}

/// fmi2GetInteger of one variable.
pub fn get_integer<M: Slave>(m: &mut M, vr: u32) -> Result<i32, FmiError> {
    require(m, Call::Get)?;
    m.get_integer(vr)
}

/// fmi2SetInteger of one variable.
pub fn set_integer<M: Slave>(m: &mut M, vr: u32, value: i32) -> Result<(), FmiError> {
    require_set(m, vr, is_integer)?;
    m.set_integer(vr, value)
}

/// fmi2GetString of one variable.
pub fn get_string<M: Slave>(m: &M, vr: u32) -> Result<&str, FmiError> {
    require(m, Call::Get)?;
    m.get_string(vr)
}

/// fmi2SetString of one variable.
pub fn set_string<M: Slave>(m: &mut M, vr: u32, value: &str) -> Result<(), FmiError> {
    require_set(m, vr, is_string)?;
    m.set_string(vr, value)
}

/// fmi2GetFMUstate.
pub fn snapshot<M: Slave>(m: &M) -> Result<M::Snapshot, FmiError> {
    require(m, Call::GetFmuState)?;
    m.snapshot()
}

/// fmi2SetFMUstate.
pub fn restore<M: Slave>(m: &mut M, s: &M::Snapshot) -> Result<(), FmiError> {
    require(m, Call::SetFmuState)?;
    m.restore(s)
}

#[cfg(test)]
mod tests {
    use super::check_step;

    /// An importer's clock (k · h, or a running sum) is accepted for a million steps; a step
    /// off by a thousandth of itself is refused at t = 60 s, by half of itself at t = 1e9 s.
    #[test]
    fn a_step_starts_where_the_last_one_ended_to_a_few_roundings() {
        let h = 1e-3;
        // Each instance's time is its importer's last t plus h.
        let (mut now_a, mut now_b, mut sum) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..1_000_000u32 {
            let t = f64::from(k) * h;
            check_step(now_a, t, h).unwrap();
            check_step(now_b, sum, h).unwrap();
            now_a = t + h;
            now_b = sum + h;
            sum += h;
        }
        // At 60 s a thousandth of the step is 70 000 ulps of the time; at 1e9 s the time's
        // own resolution is 1.2e-7 s, so half a step is what a relative allowance let through.
        assert!(check_step(60.0, 60.0 + 1e-3 * h, h).is_err());
        for t0 in [60.0, 1e9] {
            assert!(check_step(t0, t0 + 0.5 * h, h).is_err(), "t = {t0}");
            assert!(check_step(t0, t0 + 0.5, h).is_err(), "t = {t0}");
            assert!(check_step(t0, t0, h).is_ok(), "t = {t0}");
        }
    }
}
