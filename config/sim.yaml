# Physics defaults of the pybullet stand-in for Gazebo classic (ODE). One place for the simulator's
# numbers; read by my_gurdy_description.sim.params. Values marked "Gazebo" are Gazebo's defaults;
# values marked "tuned" were changed from the faithful value after a measurement (see comments).

physics:
  time_step: 0.001            # s (Gazebo: max_step_size 0.001)
  gravity: [0.0, 0.0, -9.8]   # m/s^2 (Gazebo)
  solver_iterations: 50       # Gazebo ODE quickstep iters 50; fixed, so runs are deterministic
  # pybullet's global ERP for joints and limits (Gazebo ODE: erp 0.2)
  erp: 0.2
  contact_erp: 0.2            # used only by contacts that carry no kp/kd
  friction_erp: 0.2

ground:
  # Gazebo's ground_plane surface: ODE mu 100, mu2 50. ODE combines two surfaces' friction with
  # min(); pybullet multiplies them (and caps the product at 10). So the plane gets friction 1 and
  # every link gets min(link mu, ground mu): the product is then exactly ODE's min().
  mu: 100.0
  mu2: 50.0
  # Gazebo's plane surface has kp 1e12, kd 1 (the ODE defaults): combined with a link's kp/kd as
  # ODE does (series stiffness, summed damping), which is also what bullet does.
  kp: 1.0e+12
  kd: 1.0
  restitution: 0.0            # Gazebo: restitution_coefficient 0

link_defaults:
  # What Gazebo assumes for a link with no <gazebo reference> tags (ODE surface defaults).
  mu1: 1.0
  mu2: 1.0
  kp: 1.0e+12
  kd: 1.0
  restitution: 0.0
  # false: links without kp/kd keep bullet's own contact solver settings (contact_erp); true: they
  # get the ODE default kp 1e12 / kd 1 above, i.e. ERP ~1, CFM ~1e-9.
  apply_kp_kd: false

contact:
  friction_anchor: false      # bullet's friction anchor (no ODE equivalent)

massless_link:
  # A link without <inertial> becomes 1 kg with unit inertia in pybullet. Gazebo lumps it into its
  # fixed-joint child (no mass of its own). We give it this tiny mass and inertia instead: 1 mg is
  # 0.001 % of Gurdy's 0.1 kg (the loader checks the total within 0.1 %).
  mass: 1.0e-6                # kg
  inertia: 1.0e-12            # kg m^2 (ixx = iyy = izz)
  total_mass_tolerance: 0.001 # relative

limits:
  friction_cap: 10.0          # pybullet caps the combined friction at 10 (btManifoldResult)
  # pybullet clamps joint speeds at 100 rad/s by default; Gazebo does not clamp.
  max_joint_velocity: 1000.0  # rad/s
