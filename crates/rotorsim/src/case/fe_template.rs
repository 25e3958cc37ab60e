//! The complete, commented finite-element case printed by
//! `rotorsim case --print-default --model finite-element`.

/// A finite-element case with every section and field, each with its unit and default (the
/// two-disk rotor with a light rub at its first disk: examples/rotors/two-disk-rub.toml).
/// Optional fields not set are shown commented out. A test checks that it is a valid case and
/// start-up, and that it names every field of the schema.
pub fn default_fe_case_template() -> &'static str {
    r#"# rotorsim finite-element case file. Nodes are numbered from 0 at the left end; each
# [[shaft]] section adds `elements` equal Timoshenko elements. Units are in the field names.
# `rotorsim run` integrates the start-up; `modes`, `static`, `campbell`, `unbalance-response`
# and `critical-speeds` analyse the same rotor (docs/fe_transient.md).
name = "my-rotor"                    # its results go to out/my-rotor
model = "finite-element"
gravity_m_s2 = 0.0                   # g along -y on every mass in the start-up (default 0;
                                     # 9.81 with fluid-film bearings, which carry the weight)

[[material]]                         # one table per material
name = "steel"                       # what [[shaft]] and [[disk]] refer to
density_kg_m3 = 7810.0
youngs_modulus_pa = 2.11e11          # E
shear_modulus_pa = 8.12e10           # G; Poisson's ratio E / (2 G) - 1

[[shaft]]                            # one table per uniform section, left to right
length_m = 1.5
outer_diameter_m = 0.05
inner_diameter_m = 0.0               # bore; 0 for a solid shaft (default)
material = "steel"
elements = 12                        # equal elements in the section (default 1): nodes 0..12
rayleigh_alpha_per_s = 0.0           # shaft damping alpha M + beta K (default 0, 0)
rayleigh_beta_s = 0.0

[[disk]]                             # a rigid disk, by geometry...
node = 4
width_m = 0.07
outer_diameter_m = 0.28
inner_diameter_m = 0.05              # bore (default 0)
material = "steel"
unbalance_kg_m = 1e-4                # m_u e (default 0)
unbalance_phase_rad = 0.0            # angle of the unbalance (default 0)

[[disk]]                             # ... or by its inertias
node = 8
mass_kg = 32.59
polar_inertia_kg_m2 = 0.3296
diametral_inertia_kg_m2 = 0.1781
unbalance_kg_m = 1e-4
unbalance_phase_rad = 3.14159265

[[bearing]]                          # a linear bearing: force -K q - C q' on the node's x, y
node = 0
kxx_n_per_m = 1e6                    # every coefficient defaults to 0 (damping only: a damper)
kxy_n_per_m = 0.0                    # x force per y displacement (cross-coupled stiffness)
kyx_n_per_m = 0.0
kyy_n_per_m = 1e6
cxx_n_s_per_m = 500.0
cxy_n_s_per_m = 0.0
cyx_n_s_per_m = 0.0
cyy_n_s_per_m = 500.0
# tam = { lambda = 0.125, fluid_mass_kg = 4.6 }   # Tam's fluid film (the paper's eq 25):
                                     # adds k_xy = -k_yx = c_xx lambda Omega, c_xy = -c_yx =
                                     # 2 m_f lambda Omega

[[bearing]]                          # coefficients against speed: arrays, one per speed_rpm
node = 12                            # entry, interpolated linearly, held beyond the ends
speed_rpm = [0.0, 10000.0]
kxx_n_per_m = [1e6, 1e6]
kyy_n_per_m = [1e6, 1e6]
cxx_n_s_per_m = 500.0                # a single number is the same at every speed
cyy_n_s_per_m = 500.0

# [[bearing]]                        # a short plain journal bearing (Ocvirk), in place of
# node = 6                           # typed coefficients (docs/fluid-film.md)
# [bearing.fluid_film]
# theory = "short"                   # the only theory yet
# diameter_m = 0.05                  # journal diameter D
# length_m = 0.025                   # bearing length L (the theory is meant for L/D <= 0.5)
# radial_clearance_m = 5e-5          # c
# viscosity_pa_s = 0.02              # mu
# static_load_n = 130.0              # load in -y (default: the rotor's weight's reaction)
# contact_eccentricity = 0.98        # beyond it the journal meets the bush (default 0.98)
# bush_stiffness_n_per_m = 1e9       # the bush's radial stiffness there (default 1e9)
# reference_speed_rpm = 3000.0       # whose film stiffness the start-up's modal basis carries
                                     # (default: where the eccentricity ratio is 0.5)

# [[point_mass]]                     # a lumped mass on a node's x and y
# node = 6
# mass_kg = 1.0

# [[element]]                        # a force element at a node, of a kind registered with
# kind = "..."                       # the library (rotorsim::elements::register_kind); its
# node = 3                           # other keys are the kind's own

[motor]                              # omit for a rotor without a motor (node 0's torsion is
node = 0                             # then the reference rotation)
inertia_kg_m2 = 0.5
coupling_stiffness_nm_per_rad = 2e4
coupling_damping_nm_s_per_rad = 1.0  # default 0

[[stator]]                           # rub: a stator around a node (none: no rub)
node = 4
contact_radius_m = 0.14              # lever arm of the friction torque (the rubbing radius)
clearance_m = 1.5e-6                 # radial clearance Delta, > 0 (default 1.7e-5)
stiffness_n_per_m = 1e8              # contact stiffness k_s (default 5e8)
friction_coefficient = 0.02          # Coulomb friction mu, in [0, 2] (default 0.2)
friction_law = "sliding"             # "sliding" (default): mu F_N tanh(v_rel / v_eps);
                                     # "paper": eq (24) as printed
sliding_velocity_scale_m_s = 1e-3    # v_eps (default 1e-3)
contact_damping = { model = "none" } # or { model = "kelvin-voigt", damping_n_s_per_m = c },
                                     # { model = "hunt-crossley", damping_s_per_m = chi }
centre_offset_m = [0.0, 0.0]         # stator centre off the bearing axis, |offset| < Delta
# mass_kg = 20.0                     # a moving stator on a support spring and damper:
# support_stiffness_n_per_m = 2e6    # k_sx = k_sy, or the pair below
# support_stiffness_x_n_per_m = 2e6
# support_stiffness_y_n_per_m = 3e6
# support_damping_n_s_per_m = 100.0  # c_sx = c_sy (default 0), or the pair below
# support_damping_x_n_s_per_m = 100.0
# support_damping_y_n_s_per_m = 100.0

[[probe]]                            # recorded nodes (default: the disks' and stators' nodes)
node = 4

[[probe]]
node = 8

[drive]                              # the same fields as a 4-DOF case's [drive]
profile = "ramp"                     # "ramp" | "cycloid": torque by inverse dynamics of the
                                     # speed profile; "constant-torque" (needs torque_nm);
                                     # "prescribed-speed": theta(t) prescribed;
                                     # real motors (docs/drives.md): "linear-torque-speed",
                                     # "induction-motor", "pi-speed-control", "table"
target_speed_rpm = 10000.0           # speed at the end of the ramp
initial_speed_rpm = 0.0              # speed at t = 0
ramp_time_s = 20.0                   # duration of the speed ramp
initial_orbit = "rest"               # "rest" or "steady"
# torque_nm = 1.0                    # motor torque for "constant-torque"
# stall_torque_nm = 10.0             # "linear-torque-speed": T = T_stall (1 - speed / no-load)
# no_load_speed_rpm = 2000.0
# synchronous_speed_rpm = 3000.0     # "induction-motor": Kloss curve, slip from synchronous
# breakdown_torque_nm = 50.0         # T_b
# breakdown_slip = 0.2               # s_b, in (0, 1]
# reference = "ramp"                 # "pi-speed-control": the reference, "ramp" or "cycloid"
# proportional_gain_nm_s_per_rad = 7.6
# integral_gain_nm_per_rad = 55.0
# torque_limit_nm = 100.0
# table_file = "drive.csv"           # "table": `t_s,torque_nm` or `t_s,speed_rpm` rows
# [drive.load]                       # a load torque opposing the rotation
# constant_torque_nm = 0.0
# zero_speed_band_rpm = 10.0
# quadratic_coefficient_nm_s2 = 0.0

[solver]
method = "dop853"                    # "dop853" | "dopri5" | "abm"
rtol = 1e-6                          # relative tolerance (default 1e-9)
output_step_s = 1e-3                 # recording interval
end_time_s = 20.0                    # simulated time
# max_step_s = 1e-4                  # largest internal step (default: unlimited)
event_samples = 4                    # samples of each switching function per step
max_steps = 100000000                # steps before the run stops as a solver failure
reduction = "modal"                  # "modal" (default) or "none" (every DOF)
modal_cutoff_rad_s = 10000.0         # highest natural frequency kept (rotor angle held)
static_correction = true             # the dropped modes' residual flexibility (default true)
gyroscopic_correction = false        # their gyroscopic feedback too (default false)
reduction_tolerance = 1e-4           # warn when the reduction's estimated error exceeds it

[stop]
runaway_clearance_multiple = 3.0     # stop when R > this multiple of the clearance
dry_whip_contact_s = 0.02            # stop after this long in contact with backward whirl
"#
}
