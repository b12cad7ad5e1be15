# A first scenario for models/iiwa14.urdf, written by `impctl init` (docs/robots.md, "Your own arm").
# The wall-and-slide task of the paper's Fig. 4 in 6-D: the end effector approaches a wall 0.03 m in front of it,
# x_0 presses 0.01 m beyond it and slides 0.1 m along it and back. Every choice is a rule of
# include/impctl/sim/initial_scenario.hpp; edit any key (docs/parameters.md lists them all).
robot:
  model: models/iiwa14.urdf
  tip: iiwa_flange
  mjcf: models/iiwa14.xml        # the same arm for --plant mujoco
  mjcf_site: iiwa_flange
task:
  axes: x,y,z,rx,ry,rz
  slide_direction: [0.952517985451, 0.304482326896, 0]   # z x n: horizontal, along the wall
  slide_length: 0.1      # m
  depth: 0.01             # x_0 beyond the wall [m]
  period: 2.0
  start_time: 0.1
  approach_time: 0.2      # s: x_0 ramps in and out; the metrics count in the hold between the ramps
impedance:                # w = 20 rad/s, zeta = 1: M from the arm's apparent mass at the start
  mass: [15, 15, 15, 0.13, 0.13, 0.13]   # kg, kg m^2: Lambda's largest principal value 14.5 kg (rotation 0.127 kg m^2), rounded up
  damping: [600, 600, 600, 5.2, 5.2, 5.2]   # 2 zeta M w
  stiffness: [6000, 6000, 6000, 52, 52, 52]   # M w^2
wall:
  point: [0.2349, -0.7349, 0.4973]   # 0.03 m in front of the start's p_WE [0.2258, -0.7063, 0.4973]
  normal: [0.304482326896, -0.952517985451, 0]
  stiffness: 2.0e4           # N/m
simulation:
  duration: 4.0
  plant_step: 1.0e-4
  control_period: 1.0e-3
pb:                      # the inner loop: 30 rad/s per unit inertia, critically damped
  p_gain: 900
  d_gain: 60
  acceleration_feedforward: true
im:                      # the inner loop: 30 rad/s per unit inertia, critically damped
  p_gain: 900
  d_gain: 60
  acceleration_feedforward: true
null_space:               # 7 joints, 6 task coordinates: the posture held in the null space (DB-IC)
  enabled: true
  stiffness: 10            # N m/rad
  damping: 2               # N m s/rad
ik:
  posture_gain: 0.01       # PB-IC, IM-IC: 1 % of the posture error per cycle
guard:                    # the file's limits: torque and velocity (the joint reference's rate); the joints' ranges by default
  enabled: true
  max_torque: [320, 320, 176, 176, 110, 40, 40]
  max_reference_rate: [1.4835, 1.4835, 1.7453, 1.309, 2.2689, 2.3562, 2.3562]
  max_torque_rate: 1000     # N m/s (libfranka's): set your robot's
start:                    # the most manipulable pose of 2000 seeded poses near mid-range that carries the task (rank 1 by J_task's smallest singular value);
                          # J_task's singular values 0.153 to 1.18 m (rotations times 0.5 m), condition 7.72
  q: [-1.1436, 0.7264, -0.1652, -1.0425, -0.1189, 0.7722, -1.094]
