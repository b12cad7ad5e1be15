#include "impctl/analysis1d/robust_box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/polynomial_family.hpp"

namespace impctl::analysis1d {

namespace {
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

std::string errors_text(const ModelErrors& e) {
  return "[eps_M " + short_number(e.eps_m) + ", eps_B " + short_number(e.eps_b) + ", eps_K " + short_number(e.eps_k) + "]";
}

ErrorRange scaled(const ErrorRange& r, double factor) {
  const double centre = 0.5 * (r.lower + r.upper), half = 0.5 * (r.upper - r.lower);
  return {centre - factor * half, centre + factor * half};
}

// continuous: the least zeta over the box and where (closed_forms.hpp: Table 2 generalised)
struct LeastDamping {
  double zeta;
  ModelErrors at;
};
LeastDamping least_damping(const Params& p, Method method, const UncertaintyBox& box) {
  const CharPoly2 nominal = table1_poly(p, method);
  const double c_b = p.plant.damping / p.plant.mass, c_k = p.plant.stiffness / p.plant.mass;
  // a1 smallest and a0 largest: eps_B where a1 falls, eps_K where a0 falls least
  const double eps_b = c_b >= 0.0 ? box.eps_b.upper : box.eps_b.lower;
  const double eps_k = c_k >= 0.0 ? box.eps_k.lower : box.eps_k.upper;
  // along eps_M = t: a1 = alpha + beta t, a0 = gamma + delta t
  const double alpha = nominal.a1 - c_b * eps_b, beta = nominal.a1;
  const double gamma = nominal.a0 - c_k * eps_k, delta = nominal.a0;
  const auto zeta = [&](double t) { return (alpha + beta * t) / (2.0 * std::sqrt(gamma + delta * t)); };
  std::vector<double> ts{box.eps_m.lower, box.eps_m.upper};
  if (beta != 0.0 && delta != 0.0) {
    const double stationary = alpha / beta - 2.0 * gamma / delta;
    if (stationary > box.eps_m.lower && stationary < box.eps_m.upper) ts.push_back(stationary);
  }
  LeastDamping out{std::numeric_limits<double>::infinity(), {}};
  for (double t : ts) {
    const double z = zeta(t);
    if (z < out.zeta) out = {z, ModelErrors{t, eps_b, eps_k}};
  }
  return out;
}

BoxProof prove_continuous(const Params& p, Method method, const UncertaintyBox& box, const StabilityRequirement& req) {
  BoxProof proof;
  proof.argument = req.min_damping > 0.0 ? "vertices+edge" : "vertices";
  const CharPoly2 nominal = table1_poly(p, method);
  for (int i = 0; i < 8; ++i) {
    const ModelErrors v = box_vertex(box, i);
    const CharPoly2 c = table2_poly(nominal, p.plant, v);
    ++proof.vertices_checked;
    if (!(c.a1 > 0.0 && c.a0 > 0.0)) {
      proof.stable = false;
      proof.has_witness = true;
      proof.witness = v;
      proof.worst = std::numeric_limits<double>::quiet_NaN();
      proof.reason = "not Hurwitz at the vertex " + errors_text(v) + ": a1 = " + short_number(c.a1) +
                     " 1/s, a0 = " + short_number(c.a0) + " 1/s^2 (both must be > 0)";
      return proof;
    }
  }
  const LeastDamping least = least_damping(p, method, box);
  ++proof.edges_checked;
  proof.worst = least.zeta;
  proof.stable = least.zeta >= req.min_damping;
  if (!proof.stable) {
    proof.has_witness = true;
    proof.witness = least.at;
    proof.reason = "damping ratio " + short_number(least.zeta) + " < " + format_number(req.min_damping) + " at " +
                   errors_text(least.at);
  }
  return proof;
}

BoxProof prove_sampled(const Params& p, Method method, const UncertaintyBox& box, const StabilityRequirement& req) {
  BoxProof proof;
  proof.argument = "edges";
  const SampledSettings& s = req.sampling;
  // the model block does not depend on the errors
  const SampledEigenAnalysis centre = analyze_sampled(compose_sampled_loop(p, method, box_vertex(box, 0), s));
  if (!(std::max(std::abs(centre.model[0]), std::abs(centre.model[1])) < 1.0)) {
    proof.reason = "the impedance model, stepped every " + format_number(s.period) + " s, is itself unstable";
    proof.has_witness = true;
    proof.witness = box_vertex(box, 0);
    return proof;
  }
  std::array<Eigen::VectorXd, 8> poly;
  proof.worst = 0.0;
  for (int i = 0; i < 8; ++i) {
    const ModelErrors v = box_vertex(box, i);
    poly[static_cast<std::size_t>(i)] = controller_char_poly(p, method, v, s);
    const double radius = spectral_radius(poly[static_cast<std::size_t>(i)]);
    ++proof.vertices_checked;
    proof.worst = std::max(proof.worst, radius);
    if (!(radius < req.max_radius)) {
      proof.has_witness = true;
      proof.witness = v;
      proof.reason = "spectral radius " + short_number(radius) + " >= " + format_number(req.max_radius) +
                     " at the vertex " + errors_text(v);
      return proof;
    }
  }
  for (int i = 0; i < 8; ++i) {
    for (int bit = 0; bit < 3; ++bit) {
      if (i & (1 << bit)) continue;
      const int j = i | (1 << bit);
      const Eigen::VectorXd& p0 = poly[static_cast<std::size_t>(i)];
      const Eigen::VectorXd dp = poly[static_cast<std::size_t>(j)] - p0;
      ++proof.edges_checked;
      const SegmentCheck edge = segment_stays_inside(p0, poly[static_cast<std::size_t>(j)], req.max_radius);
      const ModelErrors a = box_vertex(box, i), b = box_vertex(box, j);
      const auto at = [&](double t) {
        return ModelErrors{a.eps_m + t * (b.eps_m - a.eps_m), a.eps_b + t * (b.eps_b - a.eps_b),
                           a.eps_k + t * (b.eps_k - a.eps_k)};
      };
      if (edge.degenerate) {
        proof.has_witness = true;
        proof.witness = a;
        proof.reason = "not provable: the polynomials along the edge from " + errors_text(a) + " to " + errors_text(b) +
                       " are degenerate (a root may stay on the circle)";
        return proof;
      }
      if (edge.stays_inside) continue;
      const std::vector<double>& inside = edge.crossings;
      // a witness: the worst of the stretches between the crossings, or the crossing itself
      std::vector<double> probes{inside.front()};
      for (std::size_t k = 0; k + 1 < inside.size(); ++k) probes.push_back(0.5 * (inside[k] + inside[k + 1]));
      probes.push_back(0.5 * (inside.back() + 1.0));
      probes.push_back(0.5 * inside.front());
      double worst_t = inside.front(), worst_radius = -1.0;
      for (double t : probes) {
        const double r = spectral_radius(p0 + t * dp);
        if (r > worst_radius) {
          worst_radius = r;
          worst_t = t;
        }
      }
      proof.has_witness = true;
      proof.witness = at(worst_t);
      std::ostringstream why;
      why << "a root crosses |z| = " << format_number(req.max_radius) << " at " << errors_text(at(inside.front()))
          << " on the edge from " << errors_text(a) << " to " << errors_text(b) << " (spectral radius "
          << short_number(worst_radius) << " at " << errors_text(proof.witness) << ")";
      proof.reason = why.str();
      return proof;
    }
  }
  proof.stable = true;
  return proof;
}
}  // namespace

ParamErrors validate(const UncertaintyBox& box, const std::string& prefix) {
  ParamErrors errors;
  ParamChecker check(errors);
  const std::pair<const char*, const ErrorRange*> ranges[] = {{"eps_M", &box.eps_m}, {"eps_B", &box.eps_b}, {"eps_K", &box.eps_k}};
  for (const auto& [name, r] : ranges) {
    const std::string field = prefix + name;
    if (!(std::isfinite(r->lower) && std::isfinite(r->upper) && r->lower <= r->upper)) {
      check.fail(field, format_number(r->lower) + ":" + format_number(r->upper), "must be A:B, finite, with A <= B");
    }
  }
  if (std::isfinite(box.eps_m.lower) && !(box.eps_m.lower > -1.0)) {
    check.fail(prefix + "eps_M", format_number(box.eps_m.lower) + ":" + format_number(box.eps_m.upper),
               "its lower end must be > -1 (the estimated mass stays positive)");
  }
  return errors;
}

ParamErrors validate(const StabilityRequirement& r) {
  ParamErrors errors;
  ParamChecker check(errors);
  if (r.sampled) errors = validate(r.sampling, "--");
  if (!(r.min_damping >= 0.0 && r.min_damping < 10.0)) {
    check.fail("--min-damping", format_number(r.min_damping), "must be in [0, 10)");
  }
  if (!(r.max_radius > 0.0 && r.max_radius <= 1.0)) {
    check.fail("--max-radius", format_number(r.max_radius), "must be in (0, 1]");
  }
  return errors;
}

ModelErrors box_vertex(const UncertaintyBox& box, int index) {
  return ModelErrors{(index & 1) ? box.eps_m.upper : box.eps_m.lower, (index & 2) ? box.eps_b.upper : box.eps_b.lower,
                     (index & 4) ? box.eps_k.upper : box.eps_k.lower};
}

UncertaintyBox scaled_box(const UncertaintyBox& box, double factor) {
  return UncertaintyBox{scaled(box.eps_m, factor), scaled(box.eps_b, factor), scaled(box.eps_k, factor)};
}

BoxProof prove_box_stability(const Params& p, Method method, const UncertaintyBox& box,
                             const StabilityRequirement& req) {
  return req.sampled ? prove_sampled(p, method, box, req) : prove_continuous(p, method, box, req);
}

bool stable_at(const Params& p, Method method, const ModelErrors& errors, const StabilityRequirement& req) {
  if (req.sampled) {
    const SampledEigenAnalysis e = analyze_sampled(compose_sampled_loop(p, method, errors, req.sampling));
    return std::max(std::abs(e.model[0]), std::abs(e.model[1])) < 1.0 && e.controller_radius < req.max_radius;
  }
  const EigenAnalysis e = analyze_eigenvalues(compose_closed_loop(p, method, errors));
  return e.controller.max_real < 0.0 && (req.min_damping <= 0.0 || e.controller.zeta >= req.min_damping);
}

double box_stability_factor(const Params& p, Method method, const UncertaintyBox& box,
                            const StabilityRequirement& req, double max_factor, double tolerance) {
  double hi = max_factor;
  // keep the estimated mass positive: centre - f half > -1
  const double centre = 0.5 * (box.eps_m.lower + box.eps_m.upper), half = 0.5 * (box.eps_m.upper - box.eps_m.lower);
  if (half > 0.0) hi = std::min(hi, (centre + 1.0) / half * (1.0 - 1e-9));
  const auto proven = [&](double f) { return prove_box_stability(p, method, scaled_box(box, f), req).stable; };
  if (proven(hi)) return hi;
  if (!proven(0.0)) return 0.0;
  double lo = 0.0;
  if (hi > 1.0 && proven(1.0)) lo = 1.0;  // a design on the box's own boundary reads 1, not 1 - tolerance
  while (hi - lo > tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (proven(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace impctl::analysis1d
