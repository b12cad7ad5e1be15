#pragma once
// Parameters of the paper's linear one-dimensional analysis (Sec. 3 and 4.3).
//
// Sign convention (docs/notation.md): F_int is the force the end effector exerts ON the
// environment, positive along +x. The plant (Eq. 6, rest position x_0,p = 0) is
//
//   M_p xddot_p = -B_p xdot_p - K_p x_p - F_int - U                                (Eq. 6)
//
// so U is the controller force counted like F_int (the actuator pushes the mass with -U),
// and the desired impedance (Eq. 4) yields under F_int:
//
//   M_m xddot_m = K_m (x_0 - x_m) + B_m (xdot_0 - xdot_m) - F_int                  (Eq. 4)

#include "impctl/numeric/discretize.hpp"
#include "impctl/param_error.hpp"

namespace impctl::analysis1d {

/// Physical form of a 1-D mass-spring-damper (Eq. 6): mass [kg], damping [N s/m], stiffness [N/m].
struct MassSpringDamper {
  double mass = 1.0;
  double damping = 0.0;
  double stiffness = 0.0;
};

/// Second-order form (Eq. 7): zeta = B / (2 sqrt(K M)), omega = sqrt(K / M) [rad/s], gain G = 1 / M [1/kg].
/// With K = 0, omega = 0 and zeta = +inf (the form is then degenerate; the physical form is not).
struct SecondOrderForm {
  double zeta = 0.0;
  double omega = 0.0;
  double gain = 1.0;
};

SecondOrderForm to_second_order(const MassSpringDamper& msd);
MassSpringDamper from_second_order(const SecondOrderForm& form);

/// Gains of a PD inner loop with dynamic compensation (Eqs. 5 and 20), per unit mass:
/// commanded acceleration = xddot_d + D (xdot_d - xdot) + P (x_d - x).
struct InnerLoopGains {
  double p_gain = 0.0;  ///< P [1/s^2]
  double d_gain = 0.0;  ///< D [1/s]
};

/// Ogata's design rule used in Eq. 13: omega = 4.6 / (zeta t_s), P = omega^2, D = 2 zeta omega.
InnerLoopGains pd_gains_from_settling_time(double settling_time_s, double zeta);

/// Relative errors of the controller's estimates of the plant (Eq. 28): eps = (estimate - true) / true.
struct ModelErrors {
  double eps_m = 0.0;  ///< mass error, > -1 (the estimated mass stays positive)
  double eps_b = 0.0;  ///< damping error
  double eps_k = 0.0;  ///< stiffness error
};

/// The plant the controller believes in: M_hat = M_p (1 + eps_M), and likewise B, K (Eq. 28).
MassSpringDamper estimated_plant(const MassSpringDamper& plant, const ModelErrors& errors);

/// Everything that determines the closed loops of Eqs. 8 and 21.
struct Params {
  MassSpringDamper plant;      ///< the true plant (Eq. 6)
  MassSpringDamper impedance;  ///< the desired impedance (Eq. 4): M_m, B_m, K_m
  InnerLoopGains pb;           ///< PB-IC inner loop P_PB, D_PB (Eq. 8)
  InnerLoopGains im;           ///< IM-IC inner loop P_IM, D_IM (Eq. 21)
  double im_step = 0.01;       ///< IM-IC integration step Delta t [s] (Eq. 17)
  /// How IM-IC integrates its instantaneous model over Delta t. The Appendix (Eqs. 36-37)
  /// corresponds to explicit Euler, the default.
  IntegrationScheme im_predictor = IntegrationScheme::kEuler;
  ModelErrors errors;  ///< estimation errors of the controller's plant model
};

/// The example of Sec. 3.5 (Eqs. 11-13, 23), in physical form: plant M_p = 7.5 kg,
/// B_p = 1400 N s/m, K_p = 3500 N/m; impedance M_m = 30 kg, B_m = 350 N s/m, K_m = 3500 N/m
/// (four times the mass and a quarter of the damping: the paper's words). These reproduce the
/// printed zeta, omega, G of Eqs. 11-12 to every printed digit (tests/test_paper_example.cpp).
Params paper_example();

/// Every problem with p, each naming its config key (plant.mass, im.integration_step, ...).
ParamErrors validate(const Params& p);

}  // namespace impctl::analysis1d
