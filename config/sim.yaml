# Physics of the pybullet stand-in for Gazebo classic (ODE): the simulator's numbers, in one place,
# read by my_gurdy_description.sim.params. Each value is Gazebo's default, or the pybullet setting
# that reproduces it, except joints.default_friction_share and contact.friction_anchor (see there).
# Measurements behind these values: docs/tuning.md (python3 -m my_gurdy_description.bench.tuning).

physics:
  time_step: 0.001            # s: Gazebo's max_step_size
  gravity: [0.0, 0.0, -9.8]   # m/s^2: Gazebo's
  solver_iterations: 50       # Gazebo ODE quickstep iters; fixed, so runs are deterministic
  erp: 0.2                    # joints and limits: Gazebo ODE's erp
  contact_erp: 0.2            # contacts without kp/kd: the same
  friction_erp: 0.2           # friction constraints: the same

ground:
  # pybullet multiplies two surfaces' friction where ODE takes min(): the plane gets 1 and each
  # link min(link mu, ground mu), so the product is ODE's min()
  mu: 100.0                   # Gazebo's ground_plane mu
  mu2: 50.0                   # Gazebo's ground_plane mu2
  kp: 1.0e+12                 # Gazebo's plane kp (ODE default); combined in series, as ODE
  kd: 1.0                     # Gazebo's plane kd (ODE default); summed, as ODE
  restitution: 0.0            # Gazebo's restitution_coefficient

link_defaults:                # a link without <gazebo reference> tags: ODE's surface defaults
  mu1: 1.0
  mu2: 1.0
  kp: 1.0e+12
  kd: 1.0
  restitution: 0.0
  apply_kp_kd: false          # such links keep bullet's contact solver (true was no better)

contact:
  friction_anchor: true       # bullet's friction anchor: stiction, so Gurdy standing does not creep

massless_link:                # a link without <inertial> (Gazebo lumps it; pybullet would make it 1 kg)
  mass: 1.0e-6                # kg: 0.001 % of Gurdy's 0.1 kg
  inertia: 1.0e-12            # kg m^2 (ixx = iyy = izz)
  total_mass_tolerance: 0.001 # relative: the loader checks the loaded total against the URDF's

joints:
  # Coulomb friction, as a share of the effort limit, in every joint whose URDF has no <dynamics>
  # (the servo friction the course's URDF leaves out; 0 = the faithful model): it keeps the
  # course's hop upright with every move <= 0.5 s
  default_friction_share: 0.05
  # rad (m): the effective inertia behind an implicit damper/spring (a joint with
  # <implicitSpringDamper>) is recomputed from the mass matrix once a joint of the model moved
  # this far since the last time (and after every state change; it depends on the configuration
  # only): Gurdy's leg inertias span 1.8e-5 .. 7.7e-5 kg m^2 and change by <= 6 % within 0.05 rad
  # (python3 -m my_gurdy_description.sim.joint_dynamics)
  inertia_refresh_travel: 0.05

sdf_contact:
  # SDF models (spawn_sdf_model, world files) whose collisions give no <kp>/<kd>: Gazebo's ODE
  # caps the contact correction at the surface's max_vel (SDF default 0.01 m/s), so a dropped box
  # lands and stays; pybullet has no such cap, and with the ground's kp 1e12 (ERP ~1) a 1 kg box
  # dropped from 1 m rebounds 0.17 m (1 ms steps) to 1.5 m (2 ms). These contact values scale with
  # the link's mass (bullet's ERP / CFM are then the same for every mass): no rebound at 1 or 2 ms
  # steps, 0.03 mm sink at rest. Figures: python3 -m my_gurdy_description.sim.sdf
  kp_per_kg: 1.0e+5             # N/m per kg
  kd_per_kg: 3.0e+3             # N s/m per kg

limits:
  friction_cap: 10.0          # pybullet's cap on the combined friction (btManifoldResult)
  max_joint_velocity: 1000.0  # rad/s: lifts pybullet's 100 rad/s clamp (Gazebo does not clamp);
                              # it clamps a base's speeds too: also the bound set_model_state takes
  # What the state-setting services take (beyond: success false, nothing changed); a joint
  # with limits is set only within them.
  max_position: 1.0e+5        # m per coordinate: a double still resolves 1.5e-11 m there
  max_continuous_position: 1.0e+4   # rad, a continuous joint (no limits to check against)
