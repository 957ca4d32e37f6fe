#!/usr/bin/env python3
"""Regenerates gse.toml and efv.toml from the reconstruction rules written in their headers.

The TOML files are the data the code reads; this script only documents, executably, how their
numbers follow from what the dissertation states (sections and equations are cited inline).
Run it from this folder: `python3 reconstruct.py` rewrites both files.
"""
import math

PHI_MAX = 2.5  # A, 5.4 and 2.3: the largest characterized current
INCH = 0.0254


def arrhenius_b(decay):
    """B [K] such that exp(B (1/T - 1/T0)) falls by `decay` from 0 to 100 degC."""
    return math.log(1.0 / (1.0 - decay)) / (1 / 273.15 - 1 / 373.15)


def arrhenius(b, t_c, t_ref_c):
    return math.exp(b * (1 / (t_c + 273.15) - 1 / (t_ref_c + 273.15)))


def gap_factor(phi):
    """(2.30): c_po ~ d^-3; field-attached particle chains narrow the gap (2.5.2.3), taken as
    6 % per ampere (15 % at 2.5 A)."""
    return 1.0 / (1.0 - 0.06 * phi) ** 3


def field_share(phi):
    """tau_y ~ H^1.5 below saturation with H proportional to the coil current (dipole model of
    MR fluids), normalized to 1 at PHI_MAX."""
    return (phi / PHI_MAX) ** 1.5


def fmt(xs, digits):
    return "[" + ", ".join(f"{x:.{digits}f}" for x in xs) + "]"


# ----------------------------------------------------------------------------- gse (chapter 5)
GSE_L, GSE_D, GSE_AP = 0.030, 1.3e-3, 18.86e-4  # 5.2.1.1: l, d, A_p
GSE_AR = math.pi * (0.625 * INCH) ** 2 / 4  # reconstructed: 5/8 in piston rod
TAU_Y_MAX = 20e3  # Pa, reconstructed: MRF-126 near 100 kA/m at 2.5 A in the Lord bobbin
GSE_FRICTION = 150.0  # N, 5.2.1.2: f_y near 150 N at 0 A (seal friction, 2.5.2.4)
GSE_C0 = 500.0  # N s/m, 5.2.1.2: c_po near 500 N s/m at 0 A
GSE_T_CHAR = 25.0  # degC, reconstructed: room-temperature characterization (not stated)
GSE_CURRENTS = [0.0, 0.25, 1.0, 2.5]  # 5.2.1.2
B80, B85 = arrhenius_b(0.80), arrhenius_b(0.85)


def dp_mr(phi):
    return 2 * GSE_L / GSE_D * TAU_Y_MAX * field_share(phi)  # (2.4)


def gse_table(t):
    dt = t - GSE_T_CHAR
    kd = [10000.0 * (1 + 0.03 * t) / (1 + 0.03 * GSE_T_CHAR) for _ in GSE_CURRENTS]
    cpo = [GSE_C0 * gap_factor(p) * arrhenius(B80 + (B85 - B80) * p / PHI_MAX, t, GSE_T_CHAR)
           for p in GSE_CURRENTS]
    field = [dp_mr(p) * (GSE_AP - GSE_AR) for p in GSE_CURRENTS]  # (2.21)
    beta = 0.003747  # 1/degC: the efv's 30 % loss of field-induced yield force (see below)
    fy = [GSE_FRICTION + f * (1 - beta * dt) for f in field]
    mf = [0.0, 0.4, 1.1, 1.8]
    l1_char = [1.0, 1.5, 2.5, 4.0]
    l1 = [l if p == 0 else l * (1 - 0.004 * dt) for l, p in zip(l1_char, GSE_CURRENTS)]
    l2 = [300.0, 200.0, 120.0, 80.0]
    return kd, cpo, fy, mf, l1, l2


def write_gse():
    out = [HEADER_GSE]
    for t in [0.0, 25.0, 100.0]:
        kd, cpo, fy, mf, l1, l2 = gse_table(t)
        out.append(f"""
[[table]]
temperature_c = {t:.1f}  # {'5.2.1.2 characterization (temperature reconstructed: room)' if t == GSE_T_CHAR else 'reconstructed: 6.4.3 perturbation temperature, trends of 2.5.2 (rules K, C, Y, L)'}
currents_a = {fmt(GSE_CURRENTS, 2)}  # 5.2.1.2: characterized at 0, 0.25, 1.0 and 2.5 A
f0_n = {fmt([0.0] * 4, 1)}  # (5.5) has no offset term and (5.8) balances the leg without one
k_d_n_per_m = {fmt(kd, 1)}  # fig. 5.7(a): 10 kN/m nearly independent of current; rule K in T
c_po_n_s_per_m = {fmt(cpo, 1)}  # 5.2.1.2: 500 N s/m at 0 A; rising with current by (2.30) rule G; rule C in T
m_f_kg = {fmt(mf, 3)}  # fig. 5.7(b): rising with current; 0 at 0 A (2.5.2.2); order of (2.20) I_f (A_p - A_r)^2 = 1.1 kg; constant in T (2.5.2.2)
f_y_n = {fmt(fy, 1)}  # 150 N at 0 A (5.2.1.2) + (2.21) with (2.4), rule Y; rule Y in T
lambda1_per_s = {fmt(l1, 3)}  # fig. 5.7(e): rising with current; rule L in T
lambda2_s_per_m = {fmt(l2, 1)}  # fig. 5.7(f): falling with current; constant in T (2.5.2.5)
""")
    open("gse.toml", "w").write("".join(out))


HEADER_GSE = f"""# gse: the four GSE cabinet dampers of chapter 5 (one representative damper).
#
# Every number's source stands beside it. The dissertation plots the identified parameters (fig. 5.7)
# but prints few numbers, so the tables are reconstructed from what it does state:
#   G  c_po rises with current: (2.30) c_po ~ d^-3 with the gap narrowed by field-attached particle
#      chains (2.5.2.3), taken as 6 % per ampere: c_po(phi) = c_po(0) / (1 - 0.06 phi)^3.
#   Y  f_y = friction + Delta P_MR (A_p - A_r) (2.21), Delta P_MR = 2 l tau_y / d (2.4), with the
#      valve of 5.2.1.1 (l = 30 mm, d = 1.3 mm from (5.4), A_p = 18.86 cm^2), a 5/8 in rod
#      (reconstructed: not stated), MRF-126 with tau_y = 20 kPa at 2.5 A (reconstructed: the Lord
#      bobbin's circuit assumed near 100 kA/m at full current) and tau_y ~ phi^1.5 below saturation.
#      In temperature the field-induced part falls linearly, 30 % from 0 to 100 degC (2.5.2.4,
#      beta = 0.003747 1/degC, the efv's rate); the 0 A friction is constant in T.
#   K  k_d is linear in T and rises 300 % from 0 to 100 degC (2.5.2.1: accumulator gas pressure),
#      scaled so that k_d = 10 kN/m at the characterization temperature.
#   C  c_po follows an Arrhenius viscosity (2.5.2.3): exp(B (1/T - 1/T_ref)), B = {B80:.1f} K at 0 A
#      (80 % decay from 0 to 100 degC) rising linearly to {B85:.1f} K at 2.5 A (85 %).
#   L  lambda1 falls 0.4 %/degC with temperature except at 0 A (2.5.2.5, fig. 3.7(a)).
# The magnitudes of m_f, lambda1 and lambda2 are reconstructed: fig. 5.7 gives only their trends.
# m_f is taken of the order of the gap-fluid inertia (2.20); lambda2 so that the fluid is fully
# yielded (lambda2 v = 2) at 7-25 mm/s, well below the 80 mm/s peak of the 2 Hz, 0.25 in
# characterization stroke; lambda1 so that the low-velocity hysteresis (lambda1 X) is 6-25 mm/s
# wide, at most a third of the peak velocity.
# The quadratic-in-current coefficients of (4.52) are fitted to each table by least squares.
# Regenerate with reconstruct.py in this folder.

name = "gse"
description = "GSE cabinet MR damper of chapter 5 (mixed-mode valve, MRF-126, 6 in stroke)"
phi_max_a = {PHI_MAX}  # 5.4: largest characterized current, the power supply's limit
coil_lag_s = 0.025  # 5.4, fig. 5.15: first-order coil and power-supply lag of 25 ms (4.42)
stroke_m = {6 * INCH:.4f}  # 5.2.1.1: 6 in available stroke
extended_length_m = {23.5 * INCH:.4f}  # 5.2.1.1: overall (fully extended) damper length l_d = 23.5 in
"""

# ----------------------------------------------------------------------------- efv (chapters 2-3)
EFV_CURRENTS = [0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 2.5]  # 2.3
EFV_FRICTION = 250.0  # N, reconstructed: seal friction that locks the seat below resonance (3.5.1)
EFV_FY50 = 4300.0  # N, 2.3: maximum yield force at 50 degC
EFV_C50 = 1000.0  # N s/m, 2.3: field-off damping at 50 degC
EFV_AR = math.pi * (0.625 * INCH) ** 2 / 4  # reconstructed: 5/8 in rod
EFV_P0 = 2.41e6  # Pa, 2.3: accumulator charge 350 psi, taken at 20 degC (reconstructed)
BETA = None


def efv_beta():
    # field part F falls linearly: f(100) = 0.7 f(0) at 2.5 A (2.5.2.4).
    f = EFV_FY50 - EFV_FRICTION
    return (EFV_FRICTION + f - 0.7 * (EFV_FRICTION + f)) / (50 * f * 1.7)


def efv_table(t):
    dt = t - 50.0
    beta = efv_beta()
    f0 = [EFV_P0 * (t + 273.15) / 293.15 * EFV_AR - 20.0 * p for p in EFV_CURRENTS]
    kd = [1200.0 * (1 + 0.03 * t) for _ in EFV_CURRENTS]
    cpo = [EFV_C50 * gap_factor(p) * arrhenius(B80 + (B85 - B80) * p / PHI_MAX, t, 50.0)
           for p in EFV_CURRENTS]
    fy = [EFV_FRICTION + (EFV_FY50 - EFV_FRICTION) * field_share(p) * (1 - beta * dt)
          for p in EFV_CURRENTS]
    mf = [0.0, 1.0, 1.8, 3.0, 3.5, 3.8, 4.0]
    l1_50 = [1.5, 2.0, 2.5, 3.5, 4.3, 5.0, 5.5]
    l1 = [l if p == 0 else l * (1 - 0.004 * dt) for l, p in zip(l1_50, EFV_CURRENTS)]
    l2 = [400.0, 300.0, 240.0, 180.0, 150.0, 130.0, 120.0]
    return f0, kd, cpo, fy, mf, l1, l2


def write_efv():
    out = [HEADER_EFV.format(beta=efv_beta())]
    for t in [0.0, 25.0, 50.0, 75.0, 100.0]:
        f0, kd, cpo, fy, mf, l1, l2 = efv_table(t)
        out.append(f"""
[[table]]
temperature_c = {t:.1f}  # 2.3: characterized from 0 to 100 degC
currents_a = {fmt(EFV_CURRENTS, 2)}  # 2.3: characterized at these currents
f0_n = {fmt(f0, 1)}  # (2.17) P0 A_r, P0 ideal gas in T (2.5.2.1), -20 N/A field shift (2.5.2.1), rule F
k_d_n_per_m = {fmt(kd, 1)}  # rule K: linear in T, +300 % from 0 to 100 degC (2.5.2.1), magnitude from 3.5.1
c_po_n_s_per_m = {fmt(cpo, 1)}  # 1.0 kN s/m at 0 A and 50 degC (2.3); rule G in current; rule C in T (2.5.2.3)
m_f_kg = {fmt(mf, 3)}  # 0 at 0 A, rising with current, constant in T (2.5.2.2); rule M
f_y_n = {fmt(fy, 1)}  # 4.3 kN at 2.5 A and 50 degC (2.3); rule Y
lambda1_per_s = {fmt(l1, 3)}  # rising with current, falling with T except at 0 A (2.5.2.5); rule L
lambda2_s_per_m = {fmt(l2, 1)}  # falling with current, constant in T (2.5.2.5); rule L
""")
    open("efv.toml", "w").write("".join(out))


HEADER_EFV = """# efv: the EFV seat damper of chapters 2-3 (Lord MRF-132DG, purely flow-mode valve), 0-100 degC.
#
# Every number's source stands beside it. Chapter 2 plots the identified parameters against
# temperature (figs. 3.6, 3.7) and states their trends; the tables reconstruct them by these rules:
#   F  f0 = P0 A_r (2.17): 350 psi nitrogen (2.3) taken at 20 degC and ideal-gas linear in T
#      (2.5.2.1), a 5/8 in rod (reconstructed: not stated); trend lines shift lower with field
#      (2.5.2.1), taken as -20 N per ampere.
#   K  k_d is linear in T, +300 % from 0 to 100 degC (2.5.2.1), independent of current (the text
#      reports the mean over fields). Magnitude: 1.2 kN/m at 0 degC and 4.8 kN/m at 100 degC
#      (reconstructed from 3.5.1: with k_a = 55 kN/m and the 68.7 kg 50th-percentile occupant of
#      3.4 these put the field-off resonances at the stated 3.2 Hz and 4.6 Hz).
#   G  c_po rises with current: (2.30) c_po ~ d^-3, gap narrowed by 6 % per ampere (2.5.2.3).
#   C  c_po decays in an Arrhenius way (2.5.2.3): 80 % from 0 to 100 degC at 0 A, 85 % at 2.5 A.
#   Y  f_y = 250 N friction (reconstructed: locks the seat below resonance, 3.5.1; nearly constant
#      in T at 0 and 0.25 A, 2.5.2.4) + a field part ~ phi^1.5 (tau_y ~ H^1.5) reaching 4.3 kN at
#      2.5 A and 50 degC (2.3); the field part falls linearly in T with beta = {beta:.6f} 1/degC so
#      that f_y(2.5 A) drops 30 % from 0 to 100 degC (2.5.2.4).
#   M  m_f (reconstructed magnitudes): at 4 Hz (the 2.3 test) gamma = k_d - omega^2 m_f (2.29) is
#      negative at 0 degC for 1.0 and 2.5 A (force overshoot, figs. 2.8, 2.14) and positive at
#      100 degC (no overshoot, 2.3), which bounds m_f(2.5 A) between 1.9 and 7.6 kg.
#   L  lambda1 falls 0.4 %/degC except at 0 A; lambda2 constant in T; magnitudes reconstructed so
#      that the fluid is fully yielded (lambda2 v = 2) at 5-17 mm/s, well below the 190 mm/s peak of
#      the 4 Hz, 0.3 in test of 2.3, with a 10-40 mm/s wide low-velocity hysteresis.
# The quadratic-in-current coefficients of (4.52) are fitted to each table by least squares.
# Regenerate with reconstruct.py in this folder.

name = "efv"
description = "EFV seat MR damper of chapters 2-3 (flow-mode valve, MRF-132DG)"
phi_max_a = 2.5  # 2.3: largest characterized current
coil_lag_s = 0.025  # reconstructed: the chapter 5 coil lag (5.4); chapter 3 does not state one
stroke_m = 0.1524  # reconstructed: chapter 3 does not state the seat damper's stroke
extended_length_m = 0.5969  # reconstructed: chapter 3 does not state the seat damper's length
"""

if __name__ == "__main__":
    write_gse()
    write_efv()
