//! Centralized control (4.3.2): the damper Jacobian Γ (4.98), the delegation of a desired
//! generalized force to N semi-active dampers by exhaustive clipping-combination search
//! (4.104–4.110), and centralized Skyhook (4.111).

use super::Skyhook;
use super::sensors::CentralSignals;
use crate::suspension::Suspension;
use nalgebra::{DMatrix, DVector, Point3, Vector6};
use serde::Serialize;

/// Largest number of dampers the 2^N search accepts (65 536 combinations).
pub const MAX_DAMPERS: usize = 16;

/// Errors of centralized control.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// Γ and the signals disagree in size.
    #[error(
        "centralized control: Γ has {columns} columns but {strokes} stroke velocities were given"
    )]
    SizeMismatch {
        /// Columns of Γ (dampers).
        columns: usize,
        /// Stroke velocities given.
        strokes: usize,
    },
    /// Too many dampers for the exhaustive search.
    #[error("centralized control: {0} dampers exceed the exhaustive search limit of {MAX_DAMPERS}")]
    TooManyDampers(usize),
    /// No clipping combination satisfies (4.110). The all-off combination always does for finite
    /// inputs, so this reports non-finite sensor values or gains.
    #[error(
        "centralized control: no clipping combination is dissipative (4.110); inputs contain non-finite values"
    )]
    NoDissipativeCombination,
    /// The gains cannot be sized from the given suspension or gain.
    #[error("centralized Skyhook gains: {0}")]
    InvalidSizing(String),
    /// A damper has coincident attachment points.
    #[error("damper {0}: its body and floor attachment points coincide, so it has no axis")]
    DegenerateDamper(usize),
}

/// Attachment geometry of one damper at static equilibrium, in the global frame with the origin
/// at the body's CG: `body_point` is d_i, `floor_point` is D_i [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegGeometry {
    /// Upper attachment d_i relative to the CG [m].
    pub body_point: Point3<f64>,
    /// Lower attachment D_i relative to the CG [m].
    pub floor_point: Point3<f64>,
}

/// The (6 × N) Jacobian Γ of (4.98): column i is `[u_i; p_i × u_i]`, with u_i the unit vector from
/// D_i to d_i and p_i the position of d_i from the CG, so that `f̄_D = Γ f_d` (4.97).
pub fn gamma_matrix(legs: &[LegGeometry]) -> Result<DMatrix<f64>, ControlError> {
    let mut g = DMatrix::zeros(6, legs.len());
    for (i, leg) in legs.iter().enumerate() {
        let p = leg.body_point.coords;
        let l = p - leg.floor_point.coords;
        let len = l.norm();
        if len.is_nan() || len <= 0.0 {
            return Err(ControlError::DegenerateDamper(i));
        }
        let u = l / len;
        g.fixed_view_mut::<3, 1>(0, i).copy_from(&u);
        g.fixed_view_mut::<3, 1>(3, i).copy_from(&p.cross(&u));
    }
    Ok(g)
}

/// The outcome of delegating a desired generalized force to the dampers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Delegation {
    /// Command force of each damper on the body f̂_d [N] (4.110).
    pub forces: Vec<f64>,
    /// Which dampers the chosen combination H_j turns on.
    pub active: Vec<bool>,
    /// The chosen combination's error e_j = ‖ν̄ − Γ f̃_j‖ (4.109).
    pub error: f64,
    /// How many combinations were examined, in order of error, before one was dissipative.
    pub combinations_tried: usize,
}

/// Delegates the desired generalized force `desired` (ν̄, 6 × 1) to the N dampers of `gamma`
/// (4.104–4.110): every combination H_j of dampers on and off gives f̃_j = (Γ H_j)⁺ ν̄ (4.107);
/// in increasing error e_j the first with f̃_ij q̇_i ≤ 0 for all i (4.110) is chosen; among
/// dissipative combinations whose error equals it to 1e-9 of ‖ν̄‖, the smallest force vector.
/// A controller delegating every step keeps a [`Delegator`], which solves the pseudo-inverses
/// once.
pub fn delegate(
    gamma: &DMatrix<f64>,
    desired: &Vector6<f64>,
    q_dot: &[f64],
) -> Result<Delegation, ControlError> {
    if q_dot.len() != gamma.ncols() {
        return Err(ControlError::SizeMismatch { columns: gamma.ncols(), strokes: q_dot.len() });
    }
    Delegator::new(gamma.clone())?.delegate(desired, q_dot)
}

/// The delegation of [`delegate`] for one constant Γ (4.3.2 takes it at static equilibrium),
/// with the pseudo-inverse (Γ H_j)⁺ of every clipping combination solved once.
#[derive(Debug, Clone, PartialEq)]
pub struct Delegator {
    gamma: DMatrix<f64>,
    /// Per combination mask: the active dampers and the pseudo-inverse of their columns
    /// (`None` where it does not exist).
    combinations: Vec<(Vec<usize>, Option<DMatrix<f64>>)>,
}

impl Delegator {
    /// Prepares the 2^N combinations of `gamma`'s N dampers.
    pub fn new(gamma: DMatrix<f64>) -> Result<Self, ControlError> {
        let n = gamma.ncols();
        if n > MAX_DAMPERS {
            return Err(ControlError::TooManyDampers(n));
        }
        let eps = 1e-12 * gamma.amax().max(1.0);
        let combinations = (0..1usize << n)
            .map(|mask| {
                // (Γ H_j)⁺ ν̄ has zero rows for the switched-off dampers; solving on the active
                // columns alone gives exactly those zeros instead of round-off that could flip
                // the sign test of (4.110).
                let active: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
                let pinv = if active.is_empty() {
                    None
                } else {
                    gamma.select_columns(active.iter()).pseudo_inverse(eps).ok()
                };
                (active, pinv)
            })
            .collect();
        Ok(Self { gamma, combinations })
    }

    /// Γ.
    pub fn gamma(&self) -> &DMatrix<f64> {
        &self.gamma
    }

    /// [`delegate`] with this Γ.
    pub fn delegate(
        &self,
        desired: &Vector6<f64>,
        q_dot: &[f64],
    ) -> Result<Delegation, ControlError> {
        let (gamma, n) = (&self.gamma, self.gamma.ncols());
        if q_dot.len() != n {
            return Err(ControlError::SizeMismatch { columns: n, strokes: q_dot.len() });
        }
        let nu = DVector::from_column_slice(desired.as_slice());
        let mut candidates: Vec<(f64, usize, DVector<f64>)> = self
            .combinations
            .iter()
            .enumerate()
            .map(|(mask, (active, pinv))| {
                let mut f = DVector::zeros(n);
                if !active.is_empty() {
                    match pinv {
                        Some(pinv) => {
                            for (k, v) in (pinv * &nu).iter().enumerate() {
                                f[active[k]] = *v;
                            }
                        }
                        None => f.fill(f64::NAN),
                    }
                }
                let err = (&nu - gamma * &f).norm();
                (err, mask, f)
            })
            .collect();
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let dissipative = |(err, _, f): &(f64, usize, DVector<f64>)| {
            err.is_finite()
                && f.iter().all(|v| v.is_finite())
                && f.iter().zip(q_dot).all(|(fi, qd)| fi * qd <= 0.0)
        };
        let first = candidates
            .iter()
            .position(dissipative)
            .ok_or(ControlError::NoDissipativeCombination)?;
        // (4.109)-(4.110) take the smallest error; combinations that reach the same error (a
        // symmetric layout reaches a vertical force with either diagonal pair or all four
        // dampers) would otherwise be ordered by round-off. Among those equal to within 1e-9 of
        // the request, the smallest force vector wins: it spreads the load and saturates least.
        let tol = 1e-9 * nu.norm().max(f64::MIN_POSITIVE);
        let limit = candidates[first].0 + tol;
        let (tried, (err, mask, f)) = candidates
            .iter()
            .enumerate()
            .skip(first)
            .take_while(|(_, c)| c.0 <= limit)
            .filter(|(_, c)| dissipative(c))
            .min_by(|(_, a), (_, b)| a.2.norm().total_cmp(&b.2.norm()).then(a.1.cmp(&b.1)))
            .expect("the first dissipative combination qualifies");
        Ok(Delegation {
            forces: f.iter().copied().collect(),
            active: (0..n).map(|i| mask & (1 << i) != 0).collect(),
            error: *err,
            combinations_tried: tried + 1,
        })
    }
}

/// Centralized Skyhook (4.111): ν̄ = −G ẋ̄ with G = diag(C_sky,x … C_sky,ψ), delegated to the
/// dampers by a [`Delegator`].
#[derive(Debug, Clone, PartialEq)]
pub struct CentralizedSkyhook {
    /// Diagonal of G: [N s/m] for translations, [N m s/rad] for rotations.
    pub gains: [f64; 6],
    /// The delegation for Γ at static equilibrium (4.3.2 takes it constant).
    pub delegator: Delegator,
}

impl CentralizedSkyhook {
    /// Centralized Skyhook for `sus`, with gains sized from the decentralized Skyhook gain `g`
    /// of 5.4. Reconstructed: 4.3.2.1 and 6.3 give no values; this is the third reconstruction
    /// (docs/validation.md compares it with the earlier ones).
    ///
    /// - z: the vertical damping the decentralized law exerts, the (z, z) entry of
    ///   [`Skyhook::generalized_damping`], g Σ u_z,i. Where every damper has the same u_z and
    ///   equal forces are within Γ's reach (all five built-in layouts), pure vertical motion
    ///   then gives both laws the same damper forces — 6.3's reading of the equal m5.
    /// - φ, θ, ψ: one fictitious skyhook damper per rotation (fig. 4.9), sized by a damping ratio
    ///   as §3.4.2 sizes C_sky (there ζ = 1): the ratio ζ_z = C_z / c_z the z gain gives the
    ///   vertical DOF, so C_k = ζ_z c_k with c_k the diagonal critical damping of
    ///   [`Suspension::diagonal_critical_damping`]. The ratio holds for the diagonal entries; the
    ///   coupled rocking modes (x–θ, y–φ) get other modal ratios.
    /// - x, y: g (Γ Γᵀ)_kk, what a skyhook along each damper's own axis would exert. Sizing them
    ///   by ζ_z as well works against the rocking modes of the diagonal layouts (Pyramid,
    ///   Trapezoid): their dampers give a horizontal force at the CG only with a pitch or roll
    ///   moment of the opposite sense (Γ's x and θ rows are proportional with a negative factor),
    ///   so a strong horizontal demand cancels part of the rotational one in the delegation
    ///   (4.104–4.110). The same rule is used for every layout.
    ///
    /// Γ is taken at static equilibrium (4.3.2), the stiffness without the gravity (preload)
    /// term, as in the reference model of chapter 4. Without vertical stiffness or mass ζ_z is
    /// undefined and the rotational gains are zero.
    ///
    /// ```
    /// use models::control::{CentralizedSkyhook, Skyhook};
    /// use models::damper::DamperDataSet;
    /// use models::suspension::SuspensionSpec;
    /// let text = std::fs::read_to_string("../urdf/trapezoid.urdf").unwrap();
    /// let sus = SuspensionSpec::from_urdf("trapezoid.urdf", &text)
    ///     .unwrap()
    ///     .resolve(25.0, DamperDataSet::builtin)
    ///     .unwrap();
    /// let law = CentralizedSkyhook::for_suspension(&sus, Skyhook::default().gain_n_s_per_m).unwrap();
    /// let zeta = |k: usize| law.gains[k] / sus.diagonal_critical_damping()[k];
    /// assert!((zeta(4) - zeta(2)).abs() < 1e-12); // pitch damped like the vertical DOF
    /// ```
    pub fn for_suspension(sus: &Suspension, g: f64) -> Result<Self, ControlError> {
        if !(g.is_finite() && g >= 0.0) {
            return Err(ControlError::InvalidSizing(format!(
                "the decentralized gain must be finite and non-negative, not {g}"
            )));
        }
        let gamma = gamma_matrix(&sus.leg_geometry())?;
        let vertical = Skyhook { gain_n_s_per_m: g }.generalized_damping(sus)[(2, 2)];
        let critical = sus.diagonal_critical_damping();
        if critical.iter().any(|c| c.is_nan()) {
            return Err(ControlError::InvalidSizing(
                "the suspension's mass or stiffness matrix has non-finite entries".into(),
            ));
        }
        let zeta_z = if critical[2] > 0.0 { vertical / critical[2] } else { 0.0 };
        let along_axes = |k: usize| g * gamma.row(k).norm_squared();
        let gains = [
            along_axes(0),
            along_axes(1),
            vertical,
            zeta_z * critical[3],
            zeta_z * critical[4],
            zeta_z * critical[5],
        ];
        Ok(Self { gains, delegator: Delegator::new(gamma)? })
    }

    /// The desired generalized force ν̄ = −G ẋ̄ (4.111).
    pub fn desired_generalized_force(&self, s: &CentralSignals) -> Vector6<f64> {
        Vector6::from_fn(|k, _| -self.gains[k] * s.velocity[k])
    }

    /// Command forces for every damper this step (4.110–4.111).
    pub fn command_forces(&self, s: &CentralSignals) -> Result<Delegation, ControlError> {
        self.delegator.delegate(&self.desired_generalized_force(s), &s.q_dot)
    }
}
