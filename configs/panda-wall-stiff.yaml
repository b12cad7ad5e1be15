# panda-wall.yaml against a wall twice as stiff (Sec. 5.4): K_e = 4e4 N/m.
#
# The task of Fig. 4 on a 7-joint arm in 6-D: the Franka Emika Panda (models/panda.urdf, KDL)
# approaches a vertical wall 3.1 cm in front of its flange, presses 1 cm beyond it, slides
# 15 cm along it and back, with the end effector's orientation held (impedance on SE(3)). The
# nominal variant: the controllers' belief is the plant, a 1 kg tool on the flange.
# Variants: panda-wall-heavy-tool.yaml (the tool twice as heavy as believed),
# panda-wall-stiff.yaml (the wall twice as stiff). docs/robots.md explains the choices.
robot:
  model: models/panda.urdf
  tip: panda_link8
  mjcf: models/panda.xml   # the same arm for --plant mujoco (MuJoCo 2.2.2)
  mjcf_site: panda_link8
tool:
  mass: 1.0               # kg: a gripper (Franka Hand: 0.73 kg)
  com: [0.0, 0.0, 0.05]   # m, in E (the flange)
  inertia: 0.002          # kg m^2, about its centre of mass
task:
  axes: x,y,z,rx,ry,rz
  slide_direction: [0, 1, 0]
  slide_length: 0.15      # m
  depth: 0.01             # x_0 beyond the wall [m]
  period: 2.0
  start_time: 0.1
  approach_time: 0.2      # s: x_0 ramps 4.1 cm in and out (3.1 cm to the wall and 1 cm beyond it), not
                          # Fig. 4's step (the Panda's 1000 N m/s torque rate); the metrics count in the hold
                          # between the ramps (docs/simulation.md)
impedance:                # translation: 20 rad/s free; rotation: 32 rad/s, zeta 0.63
  mass: [5, 5, 5, 0.05, 0.05, 0.05]              # kg, kg m^2
  damping: [300, 300, 300, 2, 2, 2]               # N s/m, N m s/rad
  stiffness: [2000, 2000, 2000, 50, 50, 50]       # N/m, N m/rad
wall:
  point: [0.338, 0.0, 0.0]   # 3.1 cm in front of the start (the ready pose's flange: p_WE x = 0.3070 m)
  normal: [1, 0, 0]
  stiffness: 4.0e4           # N/m: twice the nominal
simulation:
  duration: 4.0
  plant_step: 1.0e-4
  control_period: 1.0e-3
pb:                          # 30 rad/s per unit inertia, critically damped; 2500 (50 rad/s) meets
  p_gain: 900                # the guard's torque-rate limit at the impact and goes unstable
  d_gain: 60
  acceleration_feedforward: true
im:
  p_gain: 900
  d_gain: 60
  acceleration_feedforward: true
null_space:                  # the elbow held in the task's one-dimensional null space (DB-IC)
  enabled: true
  stiffness: 10              # N m/rad
  damping: 2                 # N m s/rad
guard:                       # as on the real arm: the URDF's torque limits (87 N m, 12 N m) and
  enabled: true              # libfranka's 1000 N m/s torque rate; --set guard.enabled=false: the method alone
start:
  q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]   # franka_ros's ready pose [rad]
ik:
  posture_gain: 0.01         # PB-IC, IM-IC: 1 % of the posture error per cycle (tau = 0.1 s)
