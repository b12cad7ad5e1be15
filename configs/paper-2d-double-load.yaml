# Sec. 5.3, Figs. 6-7: the true end load is 8 kg; every controller believes 4 kg.
# Otherwise as configs/paper-2d-nominal.yaml (every key left out takes that scenario's value).
base: paper-2d-nominal.yaml
robot:
  end_mass: 8                 # kg, the true load
controller_model:
  end_mass: 4                 # kg, the estimate
