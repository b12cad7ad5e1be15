#pragma once
// Robust stability over a box of model errors, proven rather than sampled.
//
//   box:  eps_M in [m_lo, m_hi], eps_B in [b_lo, b_hi], eps_K in [k_lo, k_hi]   (Eq. 28)
//
// Continuous time (closed_forms.hpp, Table 2 generalised). The controller pair is
//   s^2 + a1 s + a0,  a1 = (1 + eps_M) a1_0 - (B_p/M_p) eps_B,  a0 = (1 + eps_M) a0_0 - (K_p/M_p) eps_K,
// Hurwitz iff a1 > 0 and a0 > 0 (Routh). Both are affine in eps, so their minimum over the box
// is at a vertex: the 8 vertices decide, exactly. A damping margin zeta >= zeta_min: with a0 > 0,
// zeta = a1 / (2 sqrt(a0)) falls as eps_B rises and as eps_K falls, so for each eps_M its
// minimum is at eps_B = b_hi, eps_K = k_lo; along that edge zeta(eps_M) = (alpha + beta t) /
// (2 sqrt(gamma + delta t)) has one stationary point, t = alpha / beta - 2 gamma / delta: the
// minimum over the box is the least of the edge's ends and that point, exactly.
//
// Sampled data (sampled_loop.hpp). The controller block's characteristic polynomial is affine in
// eps, so the box maps onto a polytope of polynomials. By the Edge Theorem (Bartlett, Hollot &
// Huang, Math. Control Signals Systems 1, 1988), a polytope of polynomials of constant degree has
// all its roots in a simply connected region (here the disc |z| < rho) iff every exposed edge
// does; the exposed edges are images of the box's 12 edges (an affine map sends faces to faces).
// Along an edge the family is p0 + t dp, t in [0, 1], and a root can leave the disc only by
// crossing its circle: every such t is found exactly (circle_crossings). The box is stable iff a
// vertex is and no edge has a crossing. The model block (PB-IC's model) does not depend on eps
// and is checked once.

#include <array>
#include <string>

#include "impctl/analysis1d/params.hpp"
#include "impctl/analysis1d/sampled_loop.hpp"
#include "impctl/method.hpp"

namespace impctl::analysis1d {

struct ErrorRange {
  double lower = 0.0;
  double upper = 0.0;
};

struct UncertaintyBox {
  ErrorRange eps_m, eps_b, eps_k;
};

/// Each range lower <= upper, finite; eps_M's lower > -1. Fields prefix + "eps_M" etc.
ParamErrors validate(const UncertaintyBox& box, const std::string& prefix = "uncertainty.");

/// Vertex i (0..7): bit 0 picks eps_M's upper end, bit 1 eps_B's, bit 2 eps_K's.
ModelErrors box_vertex(const UncertaintyBox& box, int index);

/// The box scaled by `factor` about its centre (eps_M's lower end kept above -1 by the caller).
UncertaintyBox scaled_box(const UncertaintyBox& box, double factor);

/// What "stable" means: continuous or sampled, and the margin demanded.
struct StabilityRequirement {
  bool sampled = false;
  SampledSettings sampling;   ///< when sampled
  double min_damping = 0.0;   ///< continuous: every zeta >= this (0: Hurwitz only)
  double max_radius = 1.0;    ///< sampled: every |z| < this (1: Schur only)
};

ParamErrors validate(const StabilityRequirement& r);

struct BoxProof {
  bool stable = false;
  /// how it was decided: "vertices" (continuous), "vertices+edge" (continuous with a damping
  /// margin), "edges" (sampled, Edge Theorem)
  std::string argument;
  int vertices_checked = 0;
  int edges_checked = 0;
  /// continuous: the least zeta over the box (NaN when not Hurwitz); sampled: the largest |z| of
  /// the controller block at the vertices
  double worst = 0.0;
  /// when not stable: an error in the box where the requirement fails, and why
  bool has_witness = false;
  ModelErrors witness;
  std::string reason;
};

/// Precondition: validate(box), validate(req) and validate(p) are empty.
BoxProof prove_box_stability(const Params& p, Method method, const UncertaintyBox& box,
                             const StabilityRequirement& req);

/// Whether the requirement holds at one error (the brute-force check: eigenvalues of the
/// composed loop, continuous or sampled).
bool stable_at(const Params& p, Method method, const ModelErrors& errors, const StabilityRequirement& req);

/// The largest factor f in (0, max_factor] for which scaled_box(box, f) is proven stable, by
/// bisection to `tolerance` (relative); 0 when even the centre fails. Where f < max_factor,
/// scaled_box(box, f (1 + tolerance)) is not stable.
double box_stability_factor(const Params& p, Method method, const UncertaintyBox& box,
                            const StabilityRequirement& req, double max_factor = 16.0, double tolerance = 1e-4);

}  // namespace impctl::analysis1d
