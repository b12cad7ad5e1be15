# Variant of Sec. 5.3 that shows Figs. 6-7 (docs/reproduction.md, "Figs. 6 and 7").
# Two changes from configs/paper-2d-double-load.yaml, each stated:
#  1. x_0 starts 10 cm in front of the wall instead of 5 cm: the arm meets the wall faster.
#     With it DB-IC loses contact after the first impact (Fig. 7).
#  2. IM-IC integrates its instantaneous model over Delta t = 10 ms, the control period of the
#     paper's own example (Eq. 13: dt = 0.01 s), while the controller still runs at 1 kHz. With
#     Delta t = 1 ms IM-IC is DB-IC to within a fraction of a millimetre and loses contact too.
base: paper-2d-double-load.yaml
start:
  x: [0.40, 0]                # m (x_0 still goes 5 mm behind the wall: task.depth)
im:
  integration_step: 0.01      # s
