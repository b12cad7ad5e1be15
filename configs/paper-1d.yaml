# The 1-D example of Valency & Zacksenhouse (2003), Sec. 3.5 and 4.3 (Eqs. 11-13, 23).
# `impctl analyze --config configs/paper-1d.yaml` gives the same result as `impctl analyze`.
#
# The paper prints the plant and the impedance in second-order form (Eq. 7):
#   plant      zeta_p = 4.3205, omega_p = 21.6025 rad/s, G_p = 1/7.5 1/kg     (Eq. 11)
#   impedance  zeta_m = 0.5401, omega_m = 10.8012 rad/s, G_m = 1/30  1/kg     (Eq. 12)
# and says the task forces the plant "to act with four times lower damping and four times higher
# inertia". The physical values below are that statement made exact; they reproduce every printed
# digit of Eqs. 11-12 (`impctl paper`). Either form is accepted here (zeta/omega/gain instead of
# mass/damping/stiffness), not both in one section.

plant:                   # true plant, Eq. 6: M_p xddot_p = -B_p xdot_p - K_p x_p - F_int - U
  mass: 7.5              # kg
  damping: 1400          # N s/m
  stiffness: 3500        # N/m

impedance:               # desired impedance, Eq. 4: M_m xddot_m = K_m (x_0 - x_m) + B_m (xdot_0 - xdot_m) - F_int
  mass: 30               # kg
  damping: 350           # N s/m
  stiffness: 3500        # N/m

pb:                      # PB-IC inner loop, Eq. 13: t_s = 0.1 s, zeta_PD = 0.7, omega_PD = 4.6 / (zeta_PD t_s)
  p_gain: 4318           # 1/s^2, as printed (omega_PD^2 = 4318.37)
  d_gain: 92             # 1/s

im:                      # IM-IC, Eq. 23
  p_gain: 13             # 1/s^2
  d_gain: 87             # 1/s
  integration_step: 0.01 # s, Delta t = dt, the control period of Eq. 13 (Sec. 4.2 recommends Delta t = dt)
  predictor: euler       # euler (the Appendix, Eqs. 36-37) | semi_implicit_euler | rk4 | exact

errors:                  # estimation errors of the controller's plant model, Eq. 28: (estimate - true) / true
  eps_M: 0
  eps_B: 0
  eps_K: 0

robustness:
  range: [-5, 5]         # searched for each error's stable interval (eps_M is also kept > -1)
  tolerance: 1e-9        # of the numerical (bisection) check
  scan_points: 2001

accuracy:                # time responses of x_p against the desired impedance (docs/analysis-1d.md)
  force_step: 1          # N
  x0_step: 0.01          # m
  offset: 0.01           # m
  duration: 1            # s
  samples: 1001
