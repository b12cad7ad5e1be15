#pragma once
// The 1-D closed loops of DB-IC, PB-IC and IM-IC, composed from the plant and the control laws.
//
// State X = [x_m, x_p, xdot_m, xdot_p], input V = [x_0, xdot_0, F_int]:  Xdot = A X + B V.
//
// All three control laws (Eqs. 8 and 21) share one form: they cancel the estimated plant and
// the measured force, and impose an acceleration command a_cmd through the estimated mass,
//
//   U = -K_hat x_p - B_hat xdot_p - M_hat a_cmd - F_int,
//
//   DB-IC  a_cmd = [K_m (x_0 - x_p) + B_m (xdot_0 - xdot_p) - F_int] / M_m              (Eq. 8)
//   PB-IC  a_cmd = xddot_m + D_PB (xdot_m - xdot_p) + P_PB (x_m - x_p)                  (Eq. 8)
//   IM-IC  a_cmd = xddot_im + D_IM (xdot_im - xdot_p) + P_IM (x_im - x_p)               (Eq. 21)
//
// where for IM-IC (x_im, xdot_im) is the instantaneous model (Eq. 16) started at the measured
// (x_p, xdot_p) and integrated over Delta t with x_0, xdot_0, F_int held (Eq. 17), and
// xddot_im is Eq. 16 evaluated at that predicted state (Eq. 18).
//
// compose_closed_loop() builds A and B by substituting U into the true plant (Eq. 6); the
// Appendix (Eqs. 32-37) is used only as a test oracle (it has typos: docs/paper-errata.md).

#include <Eigen/Core>

#include "impctl/analysis1d/params.hpp"
#include "impctl/method.hpp"

namespace impctl::analysis1d {

/// Indices into the stacked vector W = [X; V] (7 x 1).
enum WIndex : int { kXm = 0, kXp = 1, kVm = 2, kVp = 3, kX0 = 4, kV0 = 5, kF = 6 };

using LinearForm = Eigen::Matrix<double, 1, 7>;  ///< a scalar linear in W = [X; V]

struct ClosedLoop {
  Eigen::Matrix4d a;              ///< (4 x 4) over X = [x_m, x_p, xdot_m, xdot_p]
  Eigen::Matrix<double, 4, 3> b;  ///< (4 x 3) over V = [x_0, xdot_0, F_int]
};

/// The desired impedance's acceleration, Eq. 4, as a linear form in W.
LinearForm model_acceleration(const MassSpringDamper& impedance);

/// The acceleration command a_cmd of the method's control law, as a linear form in W.
LinearForm acceleration_command(const Params& p, Method method);

/// A and B of the closed loop with the controller's estimates off by `errors` (Eq. 28).
ClosedLoop compose_closed_loop(const Params& p, Method method, const ModelErrors& errors);

/// Same, with p.errors.
ClosedLoop compose_closed_loop(const Params& p, Method method);

}  // namespace impctl::analysis1d
