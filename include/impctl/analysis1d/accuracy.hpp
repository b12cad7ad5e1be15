#pragma once
// Accuracy: how far a closed loop is from the desired impedance.
//
// In the eigenvalue plane: the controller pair against the model's pair (relative errors of
// omega_0 and zeta_0, and the distance between the pairs). In the time domain: the plant's
// response x_p(t) against the desired one, computed exactly with the matrix exponential of the
// closed loop under a held input:
//   force step   X(0) = 0, V = [0, 0, F]:         x_p(t) against x_m(t)
//   x_0 step     X(0) = 0, V = [x_0, 0, 0]:       x_p(t) against x_m(t)
//   offset       X(0) = [0, delta, 0, 0], V = 0:  x_p(t) against the impedance's free response
//                from x = delta (the robot displaced from the model by an unmeasured disturbance:
//                the case where PB-IC's inner loop shows, Sec. 2.2.3)

#include <vector>

#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"

namespace impctl::analysis1d {

struct AccuracySettings {
  double force_step = 1.0;  ///< F_int of the force step [N]
  double x0_step = 0.01;    ///< x_0 of the virtual-position step [m]
  double offset = 0.01;     ///< initial displacement of the plant from the model [m]
  double duration = 1.0;    ///< response horizon [s]
  int samples = 1001;       ///< samples over [0, duration], both ends included
};

ParamErrors validate(const AccuracySettings& s);

/// Distance between two root pairs: the smaller, over the two matchings, of the larger distance.
double pair_distance(const EigenPair& a, const EigenPair& b);

/// Exact response of the closed loop: X(t_k) = exp(A t_k) X0 + int_0^t_k exp(A s) ds B V, for
/// t_k = k duration / (samples - 1). Columns are samples (4 x samples).
Eigen::Matrix<double, 4, Eigen::Dynamic> exact_response(const ClosedLoop& loop, const Eigen::Vector4d& x0,
                                                        const Eigen::Vector3d& v, double duration, int samples);

/// One step h of the closed loop under a held input, as an autonomous system over [X; 1]:
/// exp([A  B v; 0  0] h) (5 x 5). Stepping it is exact_response's sampling, without an
/// exponential per sample.
Eigen::Matrix<double, 5, 5> held_input_step(const ClosedLoop& loop, const Eigen::Vector3d& v, double h);

struct ResponseError {
  double rms = 0.0;             ///< RMS over the samples of x_p - x_ref [m]
  double peak = 0.0;            ///< max |x_p - x_ref| [m]
  double reference_peak = 0.0;  ///< max |x_ref| [m], to read the two above relative to it
};

struct TimeResponse {
  std::vector<double> t;      ///< [s]
  std::vector<double> x_p;    ///< plant [m]
  std::vector<double> x_ref;  ///< desired [m]
};

enum class ResponseKind { kForceStep, kX0Step, kOffset };

TimeResponse time_response(const Params& p, Method method, ResponseKind kind, const AccuracySettings& s);
ResponseError response_error(const TimeResponse& r);

struct Accuracy {
  double omega0_rel_error = 0.0;    ///< (omega_0 - omega_m) / omega_m
  double zeta0_rel_error = 0.0;     ///< (zeta_0 - zeta_m) / zeta_m
  double eigen_distance = 0.0;      ///< pair_distance(controller, model) [1/s]
  double eigen_distance_rel = 0.0;  ///< eigen_distance / omega_m
  ResponseError force_step;
  ResponseError x0_step;
  ResponseError offset;
};

/// Accuracy of the method at p.errors.
Accuracy accuracy(const Params& p, Method method, const AccuracySettings& s);

}  // namespace impctl::analysis1d
