# A first scenario for models/ur5e.urdf, written by `impctl init` (docs/robots.md, "Your own arm").
# The wall-and-slide task of the paper's Fig. 4 in 6-D: the end effector approaches a wall 0.03 m in front of it,
# x_0 presses 0.01 m beyond it and slides 0.1 m along it and back. Every choice is a rule of
# include/impctl/sim/initial_scenario.hpp; edit any key (docs/parameters.md lists them all).
robot:
  model: models/ur5e.urdf
  tip: tool0
  mjcf: models/ur5e.xml        # the same arm for --plant mujoco
  mjcf_site: tool0
task:
  axes: x,y,z,rx,ry,rz
  slide_direction: [-0.792643247239, -0.609685724456, 0]   # z x n: horizontal, along the wall
  slide_length: 0.1      # m
  depth: 0.01             # x_0 beyond the wall [m]
  period: 2.0
  start_time: 0.1
  approach_time: 0.2      # s: x_0 ramps in and out; the metrics count in the hold between the ramps
impedance:                # w = 20 rad/s, zeta = 1: M from the arm's apparent mass at the start
  mass: [9.8, 9.8, 9.8, 0.17, 0.17, 0.17]   # kg, kg m^2: Lambda's largest principal value 9.75 kg (rotation 0.169 kg m^2), rounded up
  damping: [392, 392, 392, 6.8, 6.8, 6.8]   # 2 zeta M w
  stiffness: [3920, 3920, 3920, 68, 68, 68]   # M w^2
wall:
  point: [-0.4323, 0.562, 0.0181]   # 0.03 m in front of the start's p_WE [-0.414, 0.5382, 0.0181]
  normal: [-0.609685724456, 0.792643247239, 0]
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
guard:                    # the file's limits: torque and velocity (the joint reference's rate); the joints' ranges by default
  enabled: true
  max_torque: [150, 150, 150, 28, 28, 28]
  max_reference_rate: [3.1416, 3.1416, 3.1416, 3.1416, 3.1416, 3.1416]
  max_torque_rate: 1000     # N m/s (libfranka's): set your robot's
start:                    # the most manipulable pose of 2000 seeded poses near mid-range that carries the task (rank 1 by J_task's smallest singular value);
                          # J_task's singular values 0.226 to 1.11 m (rotations times 0.5 m), condition 4.92
  q: [-1.134, 0.7877, -1.5533, -0.6235, -1.4284, -0.3614]
