// The robust-stability proofs over a box (robust_box.hpp) against brute force, and the tuner
// (tuner.hpp): its designs are robust where it says, lose it just outside, never improve as the
// box grows, and no coarse brute-force grid beats them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "impctl/analysis1d/robust_box.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "build_kind.hpp"
#include "test_support.hpp"
#include "tolerances.hpp"

namespace impctl::analysis1d {
namespace {


UncertaintyBox box(double m_lo, double m_hi, double b_lo, double b_hi, double k_lo, double k_hi) {
  return UncertaintyBox{{m_lo, m_hi}, {b_lo, b_hi}, {k_lo, k_hi}};
}

ModelErrors inside(const UncertaintyBox& b, double u, double v, double w) {
  return {b.eps_m.lower + u * (b.eps_m.upper - b.eps_m.lower), b.eps_b.lower + v * (b.eps_b.upper - b.eps_b.lower),
          b.eps_k.lower + w * (b.eps_k.upper - b.eps_k.lower)};
}

/// every point of an n^3 grid over the box (its vertices, edges and faces included)
bool stable_on_grid(const Params& p, Method m, const UncertaintyBox& b, const StabilityRequirement& r, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        if (!stable_at(p, m, inside(b, i / (n - 1.0), j / (n - 1.0), k / (n - 1.0)), r)) return false;
  return true;
}

std::vector<StabilityRequirement> requirements() {
  std::vector<StabilityRequirement> out(5);
  out[1].min_damping = 0.5;
  for (int i : {2, 3, 4}) {
    out[static_cast<std::size_t>(i)].sampled = true;
    out[static_cast<std::size_t>(i)].sampling.period = 0.01;
  }
  out[3].sampling.delay = 1;
  out[4].max_radius = 0.98;
  out[4].sampling.period = 0.002;
  return out;
}

TEST(RobustBox, ProofsAgreeWithBruteForce) {
  // random boxes around the paper's example: a proof of stability means every point of a 9^3
  // grid is stable; a refusal comes with a witness inside the box where stability fails
  std::mt19937_64 rng(test::kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Params p = paper_example();
  int proven = 0, refused = 0;
  for (int c = 0; c < 12; ++c) {
    const double m_lo = -0.6 * u(rng), b_lo = -0.4 * u(rng), k_lo = -0.8 * u(rng);
    const UncertaintyBox b = box(m_lo, m_lo + 0.8 * u(rng), b_lo, b_lo + 0.5 * u(rng), k_lo, k_lo + 1.2 * u(rng));
    for (const StabilityRequirement& r : requirements()) {
      for (Method m : kAllMethods) {
        const BoxProof proof = prove_box_stability(p, m, b, r);
        const std::string what = std::string(method_name(m)) + " case " + std::to_string(c) +
                                 (r.sampled ? " sampled" : " continuous") + ": " + proof.reason;
        if (proof.stable) {
          ++proven;
          EXPECT_TRUE(stable_on_grid(p, m, b, r, 9)) << what;
        } else {
          ++refused;
          ASSERT_TRUE(proof.has_witness) << what;
          EXPECT_FALSE(stable_at(p, m, proof.witness, r)) << what;
          const ModelErrors& w = proof.witness;
          EXPECT_TRUE(w.eps_m >= b.eps_m.lower - 1e-12 && w.eps_m <= b.eps_m.upper + 1e-12 &&
                      w.eps_b >= b.eps_b.lower - 1e-12 && w.eps_b <= b.eps_b.upper + 1e-12 &&
                      w.eps_k >= b.eps_k.lower - 1e-12 && w.eps_k <= b.eps_k.upper + 1e-12)
              << what;
        }
      }
    }
  }
  EXPECT_GT(proven, 20);
  EXPECT_GT(refused, 20);
}

TEST(RobustBox, ValidationNamesTheField) {
  EXPECT_TRUE(validate(box(-0.5, 0.5, 0, 0, 0, 0)).empty());
  const ParamErrors e = validate(box(-1.0, 0.5, 0.3, 0.2, 0, 0), "--uncertainty ");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].field, "--uncertainty eps_B");
  EXPECT_EQ(e[1].field, "--uncertainty eps_M");
}

TuneSettings settings(const UncertaintyBox& b, const StabilityRequirement& r) {
  TuneSettings s;
  s.box = b;
  s.requirement = r;
  // the properties hold on any grid: a coarser one under the sanitizers (make test's second build)
  s.grid = test::kSanitizedBuild ? 9 : 17;
  s.refine_tolerance = 1e-3;
  return s;
}

TEST(Tuner, PbIcMeetsTheClosedFormBound) {
  // continuous, no margin: PB-IC's pair under errors is s^2 + [(1+eps_M) D - (B_p/M_p) eps_B] s
  // + [(1+eps_M) P - (K_p/M_p) eps_K]; with eps_B up to 0.3 it needs D > (B_p/M_p) 0.3 / (1 + m_lo)
  // = 56 1/s at m_lo = 0, far above the model's 2 zeta_m omega_m = 11.7 1/s: the most accurate
  // robust D is that bound (P free: eps_K <= 0)
  const Params p = paper_example();
  const UncertaintyBox b = box(0.0, 0.2, 0.0, 0.3, -0.2, 0.0);
  const Design d = tune(p, Method::kPositionBased, settings(b, {}));
  ASSERT_TRUE(d.found);
  const double bound = (p.plant.damping / p.plant.mass) * 0.3;
  EXPECT_NEAR(d.gains.d_gain / bound, 1.0, 1e-2) << d.gains.d_gain;
  EXPECT_GE(d.gains.d_gain, bound);
  EXPECT_TRUE(d.proof.stable);
  // the box is a tight fit: the design survives barely any growth
  EXPECT_LT(d.box_factor, 1.02);
}

TEST(Tuner, DesignsAreRobustOnTheBoxAndLoseItJustOutside) {
  const Params p = paper_example();
  const UncertaintyBox b = box(-0.3, 0.5, -0.1, 0.2, -0.5, 0.5);
  std::mt19937_64 rng(test::kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int outside = 0;
  for (const StabilityRequirement& r : {requirements()[0], requirements()[2], requirements()[3]}) {
    for (Method m : {Method::kPositionBased, Method::kInstantaneousModel}) {
      const Design d = tune(p, m, settings(b, r));
      const std::string what = std::string(method_name(m)) + (r.sampled ? " sampled" : " continuous");
      ASSERT_TRUE(d.found) << what;
      const Params chosen = with_design(p, m, d.gains, d.im_step);
      for (int v = 0; v < 8; ++v) EXPECT_TRUE(stable_at(chosen, m, box_vertex(b, v), r)) << what << " vertex " << v;
      for (int i = 0; i < 200; ++i) EXPECT_TRUE(stable_at(chosen, m, inside(b, u(rng), u(rng), u(rng)), r)) << what;
      ASSERT_GE(d.box_factor, 1.0) << what;
      if (d.box_factor < 16.0) {
        // just outside the proven box the proof fails, and its witness is unstable
        const BoxProof beyond = prove_box_stability(chosen, m, scaled_box(b, d.box_factor * (1.0 + 2e-4)), r);
        EXPECT_FALSE(beyond.stable) << what;
        ASSERT_TRUE(beyond.has_witness) << what;
        EXPECT_FALSE(stable_at(chosen, m, beyond.witness, r)) << what << ": " << beyond.reason;
        ++outside;
      }
    }
  }
  EXPECT_GE(outside, 4);
}

TEST(Tuner, ABiggerBoxNeverGivesAMoreAccurateDesign) {
  const Params p = paper_example();
  const UncertaintyBox b = box(-0.2, 0.2, -0.1, 0.1, -0.3, 0.3);
  for (const StabilityRequirement& r : {requirements()[0], requirements()[2]}) {
    for (Method m : {Method::kPositionBased, Method::kInstantaneousModel}) {
      double previous = -1.0;
      for (double f : {0.5, 1.0, 2.0, 3.0}) {
        // independent searches: monotone only as far as each finds the optimum. At a grid of 9
        // IM-IC's search did not (0.00088 1/s on the bigger box against 0.00138 on the smaller,
        // the sanitizer build of 9df489b), so this test keeps 17 in every build. The Pareto
        // front is monotone by construction (seeded from the bigger box: tuner.hpp)
        TuneSettings ts = settings(scaled_box(b, f), r);
        ts.grid = 17;
        const Design d = tune(p, m, ts);
        if (!d.found) break;
        EXPECT_GE(d.accuracy, previous * (1.0 - 1e-9)) << method_name(m) << " factor " << f;
        previous = d.accuracy;
      }
    }
  }
}

TEST(Tuner, ACoarseBruteForceGridFindsNothingBetter) {
  const Params p = paper_example();
  const UncertaintyBox b = box(-0.3, 0.3, -0.1, 0.15, -0.3, 0.3);
  for (const StabilityRequirement& r : {requirements()[0], requirements()[2]}) {
    for (Method m : {Method::kPositionBased, Method::kInstantaneousModel}) {
      const TuneSettings s = settings(b, r);
      const Design d = tune(p, m, s);
      ASSERT_TRUE(d.found);
      int robust = 0;
      // a grid of its own (11 x 11 x 6, offset from the tuner's by a third of a cell)
      for (int i = 0; i < 11; ++i) {
        for (int j = 0; j < 11; ++j) {
          for (int k = 0; k < (m == Method::kInstantaneousModel ? 6 : 1); ++k) {
            const double lp = std::log10(s.p_gain.lower) + (i + 0.33) / 11.0 * std::log10(s.p_gain.upper / s.p_gain.lower);
            const double ld = std::log10(s.d_gain.lower) + (j + 0.33) / 11.0 * std::log10(s.d_gain.upper / s.d_gain.lower);
            const double ls = std::log10(s.im_step.lower) + (k + 0.33) / 6.0 * std::log10(s.im_step.upper / s.im_step.lower);
            const Params q = with_design(p, m, {std::pow(10.0, lp), std::pow(10.0, ld)}, std::pow(10.0, ls));
            if (!prove_box_stability(q, m, b, r).stable) continue;
            ++robust;
            EXPECT_GE(design_accuracy(q, m, s), d.accuracy * (1.0 - 1e-9)) << method_name(m) << " P " << q.pb.p_gain;
          }
        }
      }
      EXPECT_GT(robust, 3) << method_name(m);
    }
  }
}

TEST(Tuner, InContinuousTimeImIcCanReachPbIcsBestDesign) {
  // Table 1: IM-IC's pair is omega_0^2 = omega_m^2 c, 2 zeta_0 omega_0 = 2 zeta_m omega_m c -
  // (P - omega_m^2) Delta t with c = 1 + Delta t (D - 2 zeta_m omega_m): for any Delta t, D sets
  // omega_0^2 and then P sets the damping, so any pair PB-IC reaches (its own P, D) IM-IC reaches
  // too, within the ranges. Robustness and the eigen criterion depend on the pair alone, so the
  // two methods' best designs are equally accurate
  const Params p = paper_example();
  TuneSettings s = settings(box(-0.3, 0.3, -0.1, 0.2, -0.5, 0.5), {});
  s.grid = 51;
  const Design pb = tune(p, Method::kPositionBased, s), im = tune(p, Method::kInstantaneousModel, s);
  ASSERT_TRUE(pb.found && im.found);
  EXPECT_NEAR(im.accuracy / pb.accuracy, 1.0, 1e-2) << im.accuracy << " against " << pb.accuracy;
}

TEST(Tuner, DbIcIsStableOnTheBoxOrNot) {
  const Params p = paper_example();
  // DB-IC's continuous bound on eps_B is (B_m/M_m) / (B_p/M_p) = 0.0625 (Table 2)
  EXPECT_TRUE(tune(p, Method::kDynamicsBased, settings(box(0, 0, 0, 0.06, 0, 0), {})).found);
  const Design d = tune(p, Method::kDynamicsBased, settings(box(0, 0, 0, 0.07, 0, 0), {}));
  EXPECT_FALSE(d.found);
  // scaled about the centre 0.035: the upper end 0.035 (1 + f) reaches 0.0625 at f = 0.7857
  EXPECT_NEAR(d.box_factor, (0.0625 - 0.035) / 0.035, 1e-3);
}

TEST(Tuner, ItsTimeDomainCriteriaAreTheAnalysisResponses) {
  // The tuner computes the force-step, x_0-step and offset criteria by stepping one exponential
  // of the held-input loop (tuner.cpp); the analysis computes the same responses by an
  // exponential per sample (accuracy.cpp). Each criterion, each method, the paper's design and
  // two others: the same RMS. And the offset's reference, independently of both: the desired
  // impedance's free response from x = delta in closed form.
  const Params paper = paper_example();
  const std::vector<std::pair<InnerLoopGains, double>> designs = {
      {paper.pb, paper.im_step}, {{400.0, 30.0}, 0.002}, {{2500.0, 90.0}, 0.02}};
  const std::vector<std::pair<AccuracyCriterion, ResponseKind>> criteria = {
      {AccuracyCriterion::kForceStep, ResponseKind::kForceStep},
      {AccuracyCriterion::kX0Step, ResponseKind::kX0Step},
      {AccuracyCriterion::kOffset, ResponseKind::kOffset}};
  TuneSettings s = settings(box(-0.1, 0.1, 0, 0, 0, 0), {});
  s.response.samples = 401;
  // without model errors only the offset shows an inner loop (a step is followed exactly from
  // rest); with them every criterion of every method has an error to compare
  const ModelErrors exact{}, wrong{0.2, 0.05, -0.2};
  for (const ModelErrors& errors : {exact, wrong}) {
    for (const auto& [criterion, kind] : criteria) {
      s.accuracy = criterion;
      for (Method m : kAllMethods) {
        for (const auto& [gains, step] : designs) {
          Params p = with_design(paper, m, gains, step);
          p.errors = errors;
          const double tuner = design_accuracy(p, m, s);
          const double analysis = response_error(time_response(p, m, kind, s.response)).rms;
          const std::string what = std::string(method_name(m)) + " " + std::string(accuracy_criterion_key(criterion)) +
                                   " P = " + std::to_string(gains.p_gain) + " eps_M = " + std::to_string(errors.eps_m);
          if (errors.eps_m != 0.0 || (kind == ResponseKind::kOffset && m != Method::kDynamicsBased)) {
            EXPECT_GT(analysis, 1e-6) << what;  // something to compare
          }
          EXPECT_NEAR(tuner, analysis, 1e-9 * analysis + 1e-15) << what;
        }
      }
    }
  }
  // DB-IC without model errors is the desired impedance: no error under any criterion
  for (const auto& [criterion, kind] : criteria) {
    s.accuracy = criterion;
    EXPECT_LT(design_accuracy(paper, Method::kDynamicsBased, s), 1e-12) << accuracy_criterion_key(criterion);
  }
  // the offset's reference: x_m(t) = delta e^(-zeta omega t) (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t)
  const SecondOrderForm f = to_second_order(paper.impedance);
  ASSERT_LT(f.zeta, 1.0);
  const double wd = f.omega * std::sqrt(1.0 - f.zeta * f.zeta), delta = s.response.offset;
  const TimeResponse r = time_response(paper, Method::kPositionBased, ResponseKind::kOffset, s.response);
  for (std::size_t k = 0; k < r.t.size(); k += 20) {
    const double t = r.t[k];
    const double free = delta * std::exp(-f.zeta * f.omega * t) *
                        (std::cos(wd * t) + f.zeta / std::sqrt(1.0 - f.zeta * f.zeta) * std::sin(wd * t));
    EXPECT_NEAR(r.x_ref[k], free, 1e-12) << "t = " << t;
  }
  // and the plant starts there too: the error is the inner loop's, not a step
  EXPECT_NEAR(r.x_p.front(), delta, 1e-15);
}

TEST(Tuner, EachCriterionHasItsKey) {
  for (AccuracyCriterion c : {AccuracyCriterion::kEigen, AccuracyCriterion::kForceStep, AccuracyCriterion::kX0Step,
                              AccuracyCriterion::kOffset}) {
    const auto back = accuracy_criterion_from_key(accuracy_criterion_key(c));
    ASSERT_TRUE(back.has_value()) << accuracy_criterion_key(c);
    EXPECT_EQ(*back, c) << accuracy_criterion_key(c);
  }
  EXPECT_EQ(accuracy_criterion_key(AccuracyCriterion::kOffset), "offset");
  EXPECT_FALSE(accuracy_criterion_from_key("rms").has_value());
}

}  // namespace
}  // namespace impctl::analysis1d
