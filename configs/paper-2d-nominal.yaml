# The planar contact task of Valency & Zacksenhouse (2003), Sec. 5, nominal case (Fig. 5).
# `impctl simulate configs/paper-2d-nominal.yaml`. The variants (paper-2d-*.yaml,
# guarded-nominal.yaml) name this file as their `base:` and give what they change. Choices the
# paper does not make are marked CHOICE and explained in docs/reproduction.md. In C++ this
# scenario is RobotScenario::paper_nominal().

robot:                        # the true arm, Eq. 25
  model: paper-two-link       # the closed forms; models/two_link.urdf and .xml are the same arm
  link1_length: 0.4           # m
  link2_length: 0.3           # m
  link1_mass: 8               # kg
  link2_mass: 5               # kg
  end_mass: 4                 # kg, the load, a point mass at the tip
  link1_com_ratio: 0.5        # CHOICE: uniform slender links
  link2_com_ratio: 0.5
  link1_gyration_ratio: 0.28867513459481287   # 1/sqrt(12): a slender rod
  link2_gyration_ratio: 0.28867513459481287
  gravity: [0, 0]             # CHOICE: a horizontal plane

# controller_model: the arm the controllers believe in; each key defaults to robot's value

impedance:                    # Eq. 26 (diagonal)
  mass: [100, 100]            # kg
  damping: [3500, 3500]       # N s/m
  stiffness: [62500, 62500]   # N/m

task:                         # Fig. 4. CHOICE: geometry and timing (the paper gives neither)
  axes: x,y                   # the end effector's position in the plane
  slide_direction: [0, 1]     # up along the wall
  slide_length: 0.2           # m
  depth: 0.005                # m: x_0 5 mm behind the wall surface, a 192 N contact force
  period: 2                   # s: 1 s inside moving up, 1 s outside moving down (0.2 m/s)
  start_time: 0.1             # s at rest before the first cycle

wall:                         # Sec. 5.1
  point: [0.5, 0]             # CHOICE: the wall x = 0.5 m
  normal: [1, 0]
  stiffness: 1e5              # N/m, K_e
  damping: 0

sensor:                       # ideal force measurement
  noise_std: 0
  cutoff_hz: 0
  delay_samples: 0
  seed: 1

simulation:
  duration: 4                 # s, two cycles
  plant_step: 1e-4            # s, RK4
  control_period: 1e-3        # s, CHOICE: 1 kHz (the paper's 1-D example uses 10 ms)
  computation_delay: 0
  divergence_speed: 100

pb:                           # Eq. 27
  p_gain: [150, 170]          # 1/s^2, joint space
  d_gain: [18, 10]            # 1/s
  acceleration_feedforward: true   # Eq. 5 as printed
  model_integration: exact

im:                           # Eq. 27
  p_gain: [0.5, 0.5]
  d_gain: [0.1, 0.1]
  acceleration_feedforward: true   # Eq. 20 as printed
  integration_step: 0         # s; 0: Delta t = control_period (Sec. 4.2)
  predictor: exact

start:
  x: [0.45, 0]                # m: x_0(0), 5 cm in front of the wall; the arm starts at rest there
  elbow: up
