#pragma once
// What decides the verdict of a contact run (Figs. 5-9): the impedance error, contact losses,
// time out of contact, peak and steady force; and what the guards did.
//
// Every metric is a function of the samples alone, taken at the control instants t_k = k dt:
// what happens between two samples is not seen (a bounce shorter than a period that starts and
// ends between samples is no loss).
//
// The contact phases come from x_0 alone (its depth d_0,k beyond the wall, x0_depth), known before
// the run: an "inside phase" is a maximal run of samples with d_0 > 0, and its "hold" the samples
// from the first to the last at the phase's full depth (d_0 within kHoldTolerance of the phase's
// deepest). For a step of x_0 into the wall (the paper's task) the hold is the whole phase; for a
// ramp it leaves out the ramp in and the ramp out, where x_0 is still on its way and a departure
// is planned (the damping on the ramp's velocity pulls the robot off the wall before x_0 crosses
// it). A hold is completed when a sample follows it (one not at full depth).
//
//   rms_impedance_error   sqrt(mean_k |x_k - x_ideal,k|^2), over every sample; on a task with
//                         orientation, of the translational part of x_k (-) x_ideal,k [m]
//   peak_impedance_error  max_k |x_k - x_ideal,k|, the same way
//   *_orientation_error   the same for |log(R_k R_model,k^T)|, the rotational part [rad]
//   contact_losses        samples k in a hold with in_contact[k-1] and !in_contact[k], after the
//                         phase's first contact (made in the ramp in or the hold); a departure in
//                         the sample after the hold (x_0 pulls the robot out) or in the ramp out is
//                         no loss
//   max_phase_contact_losses  the most contact_losses in one hold: 2 or more is a hold that made
//                         and broke contact repeatedly (contact instability)
//   first_contact_loss_at the time of the first of contact_losses [s] (none: 0)
//   min_force_after_impact  the least |F_int| in a hold after its phase's impact peak (from the
//                         first sample, after the phase's first contact, at which |F_int| falls),
//                         the least over the phases: how near the robot came to losing contact
//                         (0 if it did; no hold with contact: 0) [N]
//   time_out_of_contact   dt times the samples in a hold, after the phase's first contact, out of
//                         contact (contact never made in a phase: 0)
//   ideal_contact_time    dt times the samples with the ideal impedance in contact
//   time_out_of_ideal_contact  dt times the samples in a hold, after the robot's first contact in
//                         its phase, with the ideal impedance in contact and the robot not: "in
//                         contact where the ideal model is" fails for this long (a first touch
//                         later than the model's is not counted: that is the impedance error)
//   peak_force            max_k |F_int,k|
//   steady_force          mean |F_int| over the last floor(n/4) samples of each completed hold of
//                         n samples (an unfinished hold, as when a run diverges midway, does not
//                         count; none completed: 0)
//   model_*               the same for the ideal impedance (ideal_in_contact, force_ideal)

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "impctl/sim/simulation_sample.hpp"

namespace impctl {

struct RunMetrics {
  double rms_impedance_error = 0.0;   ///< RMS over samples of |x - x_ideal| [m]
  double peak_impedance_error = 0.0;  ///< [m]
  double rms_orientation_error = 0.0;   ///< a task with orientation: RMS of |log(R R_model^T)| [rad]
  double peak_orientation_error = 0.0;  ///< [rad]
  int contact_losses = 0;             ///< contact -> free transitions while x_0 holds its full depth
  int max_phase_contact_losses = 0;   ///< the most of them in one hold
  double first_contact_loss_at = 0.0; ///< [s], the first of them (none: 0)
  double min_force_after_impact = 0.0; ///< [N], the least |F_int| after an impact's peak
  double time_out_of_contact = 0.0;   ///< in the holds, after the phase's first contact [s]
  double peak_force = 0.0;            ///< max |F_int| [N]
  double steady_force = 0.0;          ///< mean |F_int| over the last quarter of the holds [N]
  double ideal_peak_force = 0.0;      ///< the same for the ideal impedance [N]
  double ideal_steady_force = 0.0;    ///< [N]
  int ideal_contact_losses = 0;
  double ideal_contact_time = 0.0;         ///< the ideal impedance in contact [s]
  double time_out_of_ideal_contact = 0.0;  ///< after the robot's first contact: the model in contact, it not [s]
  bool diverged = false;
  double diverged_at = 0.0;           ///< [s], if diverged
  std::string status = "ok";          ///< "ok" or why the run stopped early
  // the guards (all zero for an unguarded controller)
  std::string fault = "none";         ///< the first fault a guard latched (fault_name)
  double fault_at = 0.0;              ///< [s], the sample at which it latched, if any
  int held_cycles = 0;                ///< samples whose torque was the guard's hold
  int torque_limited_cycles = 0;      ///< samples where a torque limit acted on some joint
  int rate_limited_cycles = 0;        ///< samples where the torque-rate limit acted
  double peak_torque = 0.0;           ///< max |tau_i| applied [N m]
  double peak_torque_rate = 0.0;      ///< max |tau_i(k) - tau_i(k-1)| / dt applied [N m/s]
  int near_singular_cycles = 0;       ///< samples whose J^-1 was damped (damped_inverse.hpp)
  double min_jacobian_sigma = 0.0;    ///< smallest sigma_min of the inverted Jacobian [m]
  double mean_ik_iterations = 0.0;    ///< PB-IC, IM-IC: DLS iterations of Eq. 19 per sample
  int max_ik_iterations = 0;
  int ik_failed_cycles = 0;           ///< samples whose IK status was not ok
};

/// A run's status once its metrics are known: "ok" only when the run went to its end (not
/// stopped, not diverged: those statuses stay), no guard latched a fault, and the end effector
/// kept within `max_error` [m] (and `max_orientation_error` [rad]) of the ideal impedance;
/// otherwise "fault: <fault> at <t> s" or "far from the model: peak error <e> m above <max> m"
/// (or the orientation's, in rad). The fault comes first: the guard's hold explains the error.
void settle_status(RunMetrics& m, double max_error, double max_orientation_error);

/// true when a run with this status went to its end (ok, a latched fault, far from the model):
/// its metrics are whole; false when it was stopped, diverged or never ran
bool ran_to_the_end(const std::string& status);

/// An inside phase of x_0: samples [begin, end) with x_0 beyond the wall, `end` the first sample
/// after (or the run's length, if x_0 is still inside at its end), and its hold [hold_begin,
/// hold_end): from the first to the last sample at the phase's full depth.
struct InsidePhase {
  long begin = 0, end = 0;
  long hold_begin = 0, hold_end = 0;
};

/// x_0 at its phase's full depth: d_0 within this of the phase's deepest [m]. A ramp's last step
/// is far larger (the Panda's: 0.2 mm a period); the rounding of a step's depth far smaller.
constexpr double kHoldTolerance = 1e-9;

/// The inside phases and their holds of x_0's depth d_0(k) beyond the wall at the samples
/// k = 0 ... samples - 1 (d_0 > 0: inside). In constant memory beside the phases: `depth` is
/// called twice a sample (the phases and their deepest, then each hold's ends).
std::vector<InsidePhase> inside_phases(long samples, const std::function<double(long)>& depth);

/// The metrics computed sample by sample, in constant memory (a run's observer): add() each
/// sample in order, then finish(). The inside phases and their holds must be known beforehand (the
/// simulation samples x_0 ahead of the run: x_0 depends on time alone): every count is over the
/// holds, and the steady force over the last quarter of each; a hold's window counts once the
/// sample at its `hold_end` has been added. The numbers are those of run_metrics() on the same
/// samples, bit for bit (the same sums in the same order).
class RunMetricsAccumulator {
 public:
  RunMetricsAccumulator(double control_period, const TaskAxes* axes, std::vector<InsidePhase> phases);
  void add(const SimulationSample& s);
  long samples() const noexcept { return count_; }
  /// whether the phases put sample k inside the wall (a caller's loop can check its own x_0)
  bool inside_at(long k) const noexcept;
  /// `m` carries what the run knows (diverged, diverged_at, status)
  RunMetrics finish(RunMetrics m) const;

 private:
  double dt_;
  const TaskAxes* axes_;
  std::vector<InsidePhase> phases_;
  std::size_t phase_ = 0;   // the first phase whose end is after the last sample added
  std::size_t window_ = 0;  // the first phase whose hold_end is not yet reached
  RunMetrics m_;
  long count_ = 0;
  double sum_sq_ = 0.0, sum_sq_rotation_ = 0.0, ik_sum_ = 0.0;
  bool robot_touched_ = false, model_touched_ = false, prev_robot_ = false, prev_model_ = false;
  bool sigma_seen_ = false;
  int phase_losses_ = 0;  // contact_losses in the current phase's hold
  bool impact_peaked_ = false, after_impact_seen_ = false;  // this phase's impact peak passed; any phase's
  double prev_force_ = 0.0;
  JointVector prev_tau_;
  // the steady force: committed sums, and the current phase's window being summed
  double force_sum_ = 0.0, model_sum_ = 0.0;
  long force_count_ = 0;
  double pending_force_ = 0.0, pending_model_ = 0.0;
  long pending_count_ = 0;
  bool pending_ = false;
};

/// The inside phases of stored samples, from their x0_depth. A run cut short inside a phase
/// (diverged, stopped) has only its first samples: that phase's hold is from its deepest of them,
/// where the simulation, knowing x_0 ahead, has the whole phase's.
std::vector<InsidePhase> inside_phases(const std::vector<SimulationSample>& samples);

/// The metrics of `samples`, taken every `control_period` [s]. `m` carries what the run itself
/// knows (diverged, diverged_at, status); the rest is computed here. `axes`: the task, whose
/// rotational coordinates are errors on SO(3); nullptr: Euclidean coordinates.
RunMetrics run_metrics(const std::vector<SimulationSample>& samples, double control_period, RunMetrics m = {},
                       const TaskAxes* axes = nullptr);

}  // namespace impctl
