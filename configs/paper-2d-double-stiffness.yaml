# Sec. 5.4, Figs. 8-9: the wall is twice as stiff as the one the gains were tuned on.
# Otherwise as configs/paper-2d-nominal.yaml.
base: paper-2d-nominal.yaml
wall:
  stiffness: 2e5              # N/m, where 1e5 was expected
