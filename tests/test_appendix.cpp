// The composed closed loops against the Appendix (Eqs. 32-37), typed in here with the typos
// corrected (docs/paper-errata.md), for seeded random parameters and errors.
#include <gtest/gtest.h>

#include <vector>

#include "impctl/analysis1d/closed_loop.hpp"
#include "test_support.hpp"

namespace impctl::analysis1d {
namespace {

struct Symbols {  // the Appendix's symbols
  double wm2, tzwm, Gm, wp2, tzwp, Gp, P, D, dt, eM, eB, eK;
};

Symbols symbols(const Params& p, Method m, const ModelErrors& e) {
  const InnerLoopGains& g = m == Method::kPositionBased ? p.pb : p.im;
  return {p.impedance.stiffness / p.impedance.mass, p.impedance.damping / p.impedance.mass, 1.0 / p.impedance.mass,
          p.plant.stiffness / p.plant.mass,         p.plant.damping / p.plant.mass,         1.0 / p.plant.mass,
          g.p_gain,                                 g.d_gain,                               p.im_step,
          e.eps_m,                                  e.eps_b,                                e.eps_k};
}

ClosedLoop corrected_appendix(const Params& p, Method m, const ModelErrors& e) {
  const Symbols s = symbols(p, m, e);
  const double k = 1.0 + s.eM;
  ClosedLoop c;
  c.a.setZero();
  c.b.setZero();
  c.a(0, 2) = 1.0;
  c.a(1, 3) = 1.0;
  // row 3: the impedance model, the same in Eqs. 32, 34, 36 (36 prints +2 zeta_m omega_m)
  c.a(2, 0) = -s.wm2;
  c.a(2, 2) = -s.tzwm;
  c.b.row(2) << s.wm2, s.tzwm, -s.Gm;
  switch (m) {
    case Method::kDynamicsBased:  // Eq. 32; Eq. 33 with its fourth row corrected
      c.a(3, 1) = -s.wm2 * k + s.wp2 * s.eK;
      c.a(3, 3) = -s.tzwm * k + s.tzwp * s.eB;
      c.b.row(3) << s.wm2 * k, s.tzwm * k, -k * s.Gm;
      break;
    case Method::kPositionBased:  // Eq. 34; Eq. 35 with its fourth row corrected
      c.a(3, 0) = k * (s.P - s.wm2);
      c.a(3, 1) = -k * s.P + s.wp2 * s.eK;
      c.a(3, 2) = k * (s.D - s.tzwm);
      c.a(3, 3) = -k * s.D + s.tzwp * s.eB;
      c.b.row(3) << s.wm2 * k, s.tzwm * k, -k * s.Gm;
      break;
    case Method::kInstantaneousModel: {  // Eqs. 36-37 corrected
      const double zw = s.tzwm / 2.0;
      const double dt = s.dt;
      c.a(3, 1) = -s.wm2 * k * (dt * s.D - 2.0 * zw * dt + 1.0) + s.eK * s.wp2;
      c.a(3, 3) = k * (dt * s.P - 2.0 * zw * dt * s.D + 4.0 * zw * zw * dt - 2.0 * zw - dt * s.wm2) + s.tzwp * s.eB;
      c.b(3, 0) = s.wm2 * k * (dt * s.D - 2.0 * zw * dt + 1.0);
      c.b(3, 1) = k * (2.0 * zw * dt * s.D - 4.0 * zw * zw * dt + 2.0 * zw);
      c.b(3, 2) = k * s.Gm * (2.0 * zw * dt - s.D * dt) - k * s.Gm;
      break;
    }
  }
  return c;
}

void expect_close(const ClosedLoop& got, const ClosedLoop& want, const std::string& what) {
  const double scale_a = std::max(1.0, want.a.cwiseAbs().maxCoeff());
  const double scale_b = std::max(1.0, want.b.cwiseAbs().maxCoeff());
  EXPECT_LE((got.a - want.a).cwiseAbs().maxCoeff(), test::kMatrixRelTol * scale_a) << what << "\nA =\n"
                                                                                    << got.a << "\nwant\n" << want.a;
  EXPECT_LE((got.b - want.b).cwiseAbs().maxCoeff(), test::kMatrixRelTol * scale_b) << what << "\nB =\n"
                                                                                    << got.b << "\nwant\n" << want.b;
}

TEST(Appendix, ComposedEqualsCorrectedAppendixForRandomErrors) {
  std::mt19937_64 rng(test::kSeed);
  for (int trial = 0; trial < 200; ++trial) {
    const Params p = trial == 0 ? paper_example() : test::random_params(rng);
    const ModelErrors e = trial == 0 ? ModelErrors{} : test::random_errors(rng);
    for (Method m : kAllMethods) {
      expect_close(compose_closed_loop(p, m, e), corrected_appendix(p, m, e),
                   std::string(method_name(m)) + " trial " + std::to_string(trial));
    }
  }
}

TEST(Appendix, PrintedInputMatrixIsWrongWhereTheErrataSay) {
  // Eqs. 33, 35, 37 print G_p for the F_int column of the plant row; with a perfect model DB-IC
  // must give the plant the model's response to F_int, -G_m.
  const Params p = paper_example();
  const ClosedLoop db = compose_closed_loop(p, Method::kDynamicsBased, ModelErrors{});
  EXPECT_DOUBLE_EQ(db.b(3, 2), -1.0 / p.impedance.mass);
  EXPECT_NE(db.b(3, 2), 1.0 / p.plant.mass);
  // and rows 3 and 4 of A and B coincide: x_p obeys the model exactly
  EXPECT_EQ(db.b.row(3), db.b.row(2));
  EXPECT_DOUBLE_EQ(db.a(3, 1), db.a(2, 0));
  EXPECT_DOUBLE_EQ(db.a(3, 3), db.a(2, 2));
}

TEST(Appendix, InstantaneousModelTendsToDynamicsBasedAsStepVanishes) {
  // Sec. 4.2: "when the integration step is zero, the IM-IC converges to the original DB-IC"
  Params p = paper_example();
  const ModelErrors e{0.3, -0.2, 0.1};
  const ClosedLoop db = compose_closed_loop(p, Method::kDynamicsBased, e);
  // the gap closes at first order in Delta t: ten times smaller per decade
  std::vector<double> gaps;
  for (double dt : {1e-3, 1e-4, 1e-5, 1e-6}) {
    p.im_step = dt;
    const ClosedLoop im = compose_closed_loop(p, Method::kInstantaneousModel, e);
    gaps.push_back((im.a - db.a).norm() + (im.b - db.b).norm());
  }
  for (std::size_t i = 1; i < gaps.size(); ++i) EXPECT_NEAR(gaps[i - 1] / gaps[i], 10.0, 0.5) << i;
}

}  // namespace
}  // namespace impctl::analysis1d
