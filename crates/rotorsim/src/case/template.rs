//! The complete, commented default case file printed by `rotorsim case --print-default`.

/// Every field with its unit and its default (Table 1 of the paper; the fig9 case).
/// A test checks that it parses to `CaseFile::default()`.
pub fn default_case_template() -> &'static str {
    r#"# rotorsim case file. Every field is optional except `name`; the values below are the
# defaults (Table 1 of the paper, its Fig. 9 case). Units are in the field names.
name = "my-case"                     # not a built-in case's name: its results go to out/my-case
model = "lateral-torsional"          # "lateral-torsional" (theta, psi, X, Y) or "lateral" (theta, X, Y)
formulation = "paper"                # "paper" (linearised A(psi), eq 10-21) or "exact-rotation"

[rotor]
disk_mass_kg = 16.47                 # modal disk mass M
disk_inertia_kg_m2 = 0.1861          # disk polar moment of inertia J_D
motor_inertia_kg_m2 = 0.36           # motor polar moment of inertia J_M
disk_radius_m = 0.15                 # disk radius R_D: lever arm of the rub friction torque
unbalance_mass_kg = 1e-4             # unbalance mass m_u
unbalance_eccentricity_m = [0.15, 0.0]   # unbalance position (e_x, e_y) in the disk frame
lateral_stiffness_n_per_m = 5e5      # k = k_XX = k_YY
lateral_damping_ratio = 0.0175       # zeta_l: C = 2 zeta_l sqrt(k (M + m_u)), in [0, 1)
torsional_stiffness_nm_per_rad = 25e3    # k_T, or "tuned-to-lateral" for omega_T = omega_L
torsional_damping_ratio = 1.23e-3    # zeta_T: C_psipsi = 2 zeta_T sqrt(k_T J_red), in [0, 1)
gravity_m_s2 = 0.0                   # g along -Y on disk and unbalance, in [0, 100]; 9.81 for a
                                     # horizontal rotor: static sag (M + m_u) g / k (docs/contacts.md)
side_load_n = [0.0, 0.0]             # constant force (F_x, F_y) on the disk centre
# stiffness_xx_n_per_m = 5e5         # anisotropic supports (not with cross_coupling): k_XX,
# stiffness_yy_n_per_m = 4e5         # k_YY (default k), omega_X,Y = sqrt(k_ii / (M + m_u))
# damping_xx_n_s_per_m = 100.0       # C_XX, C_YY (default 2 zeta_l sqrt(k_ii (M + m_u)))
# damping_yy_n_s_per_m = 100.0

[stator]                             # omit this table for a run without rub
clearance_m = 1.7e-5                 # radial clearance Delta, > 0
stiffness_n_per_m = 5e8              # contact stiffness k_s
friction_coefficient = 0.2           # Coulomb sliding friction, in [0, 2]
friction_law = "paper"               # "paper": eq (24) as printed, friction against forward
                                     # sliding always (injects energy if the sliding reverses);
                                     # "sliding" (the default when omitted): friction against
                                     # the sliding velocity v_rel, mu F_N tanh(v_rel / v_eps)
# sliding_velocity_scale_m_s = 1e-3  # v_eps of the "sliding" law (m/s), > 0
contact_damping = { model = "none" } # the paper's elastic F_N = k_s delta, delta = R_rel - Delta;
                                     # { model = "kelvin-voigt", damping_n_s_per_m = c }:
                                     # F_N = max(0, k_s delta + c delta'), released where F_N = 0;
                                     # { model = "hunt-crossley", damping_s_per_m = chi }:
                                     # F_N = k_s delta (1 + chi delta') (docs/contacts.md)
centre_offset_m = [0.0, 0.0]         # stator centre (x, y) off the bearing axis, |offset| < Delta
# mass_kg = 20.0                     # a moving stator: mass m_s on a support spring and damper,
                                     # the contact on the rotor-minus-stator displacement
                                     # (docs/contacts.md); omitted: the paper's fixed stator
# support_stiffness_n_per_m = 2e6    # k_sx = k_sy (N/m, > 0), or the pair below
# support_stiffness_x_n_per_m = 2e6  # k_sx
# support_stiffness_y_n_per_m = 3e6  # k_sy
# support_damping_n_s_per_m = 100.0  # c_sx = c_sy (N s/m, >= 0; default 0), or the pair below
# support_damping_x_n_s_per_m = 100.0
# support_damping_y_n_s_per_m = 100.0
                                     # (a finite-element case's [[stator]] takes the same
                                     # fields, docs/fe_transient.md)

[bearing]
cross_coupling = false               # false, true (Tam et al.: lambda 0.125, m_f 4.6 kg)
                                     # or { lambda = 0.125, fluid_mass_kg = 4.6 }
fluid_inertia = false                # true: the full Tam/Muszynska film, adding m_f Z'' and
                                     # -m_f lambda^2 Omega^2 Z (threshold omega_n / lambda)

[drive]
profile = "ramp"                     # "ramp" | "cycloid": torque by inverse dynamics of the
                                     # speed profile; "constant-torque" (needs torque_nm);
                                     # "prescribed-speed": theta(t) prescribed, linear ramp;
                                     # real motors (docs/drives.md): "linear-torque-speed",
                                     # "induction-motor", "pi-speed-control", "table"
target_speed_rpm = 10000.0           # speed at the end of the ramp
initial_speed_rpm = 0.0              # speed at t = 0
ramp_time_s = 20.0                   # duration of the speed ramp
initial_orbit = "rest"               # "rest", or "steady": start on the linear steady unbalance
                                     # orbit at initial_speed_rpm (a run-down without transient)
# torque_nm = 1.0                    # motor torque for "constant-torque"
# "linear-torque-speed": T = stall_torque_nm (1 - speed / no_load_speed_rpm)
# stall_torque_nm = 10.0             # torque at rest, > 0
# no_load_speed_rpm = 2000.0         # speed of zero torque, > 0
# "induction-motor": Kloss curve T = 2 T_b s s_b / (s^2 + s_b^2), s = 1 - speed / synchronous
# synchronous_speed_rpm = 3000.0     # > 0
# breakdown_torque_nm = 50.0         # T_b, > 0
# breakdown_slip = 0.2               # s_b, in (0, 1]
# "pi-speed-control": T = clamp(K_p (ref - speed) + K_i (integral of ref - speed), +-limit),
# tracking a ramp from initial_speed_rpm to target_speed_rpm over ramp_time_s (0: a step)
# reference = "ramp"                 # "ramp" or "cycloid"
# proportional_gain_nm_s_per_rad = 7.6   # K_p, >= 0
# integral_gain_nm_per_rad = 55.0    # K_i, >= 0
# torque_limit_nm = 100.0            # |T| <= limit, > 0
# "table": CSV with header `t_s,torque_nm` or `t_s,speed_rpm`, times ascending from 0,
# linear between rows, covering solver.end_time_s (a speed table: torque J_rb dOmega/dt)
# table_file = "drive.csv"           # relative to the case file

# [drive.load]                       # a load torque opposing the rotation, for every profile:
# constant_torque_nm = 0.0           # T_c tanh(speed / band), >= 0 (friction, a brake)
# zero_speed_band_rpm = 10.0         # band over which T_c fades to 0 at rest, > 0
# quadratic_coefficient_nm_s2 = 0.0  # + k_q speed |speed| (N m per (rad/s)^2), fans and pumps

[solver]
method = "dop853"                    # "dop853" | "dopri5" | "abm" (Adams PECE) | "rk4"
rtol = 1e-9                          # relative tolerance, in [1e-14, 1e-2]
output_step_s = 1e-3                 # recording interval of timeseries.csv
end_time_s = 20.0                    # simulated time
# max_step_s = 1e-4                  # largest internal step (default: unlimited)
# fixed_step_s = 1e-6                # step for "rk4" (required there)
event_samples = 4                    # samples of each switching function per step
max_steps = 100000000                # internal steps before the run stops as a solver failure

[stop]
runaway_clearance_multiple = 3.0     # stop when R > this multiple of the clearance
dry_whip_contact_s = 0.02            # stop after this long in contact with backward whirl
"#
}
