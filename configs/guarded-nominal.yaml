# The paper's nominal task (configs/paper-2d-nominal.yaml) with every controller wrapped in
# GuardedController, its limits sized for this arm and task. Inject a measurement fault with
#   impctl simulate configs/guarded-nominal.yaml --set fault.kind=nan_force --set fault.time=1
# (docs/reliability.md lists the faults and what the guard does with each).
base: paper-2d-nominal.yaml
guard:
  enabled: true
  # CHOICE: the paper's controllers ask for up to 105 N m and, at contact, about 6.3e4 N m/s
  # (impctl simulate configs/paper-2d-nominal.yaml --json: metrics.guard.peak_torque*).
  # libfranka's 1000 N m/s would reshape the contact (contact losses appear), so the limits
  # here bound this task with margin instead; a fault-free run is bit-identical to the unguarded one.
  max_torque: 250             # N m
  max_torque_rate: 1.0e5      # N m/s
  max_reference_rate: 2.5     # rad/s, on q_d (the task needs < 1)
  force_range: 1.0e4          # N (the contact force peaks near 200 N)
  max_measurement_age: 0.005  # s, five control periods
  stuck_force_samples: 100    # identical non-zero readings: 0.1 s
  hold_damping: 10            # N m s/rad
  # CHOICE: the paper's arm has no joint stops; a measured angle beyond +-3.2 rad (a little past
  # +-pi) is taken as a sensor or unwrapping fault, not a pose.
  joint_min: -3.2             # rad, both joints
  joint_max: 3.2
