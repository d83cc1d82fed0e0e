// Private helpers shared by the fits: quiet glog, robust losses, solver options, covariance from
// the Jacobian at the solution, option checks and number formatting.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "estimation/ceres_includes.h"
#include "estimation/curvature_fit.h"

namespace haptex::estimation::detail {

// Called at the start of every fit. The first call (once per process) initialises glog if the
// application has not, sends nothing to stderr below FATAL and writes no log files, and installs
// a sink so that CeresLogCapture can collect what Ceres says.
void ensure_quiet_logging();

// While alive, collects the glog messages of severity WARNING and above emitted on this thread
// (by Ceres during a solve), so that they can go into FitSummary::message instead of stderr.
class CeresLogCapture {
 public:
  CeresLogCapture();
  ~CeresLogCapture();
  CeresLogCapture(const CeresLogCapture&) = delete;
  CeresLogCapture& operator=(const CeresLogCapture&) = delete;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string* previous_ = nullptr;
};

// nullptr for LossKind::none. The caller's Problem takes ownership.
ceres::LossFunction* make_loss(const RobustLoss& loss);

// Solver settings used by every fit: LM, silent, one thread, tight tolerances; DENSE_QR unless
// told otherwise (the profile fit, with ~100+ parameters, uses DENSE_NORMAL_CHOLESKY).
ceres::Solver::Options solver_options(int max_iterations,
                                      ceres::LinearSolverType linear_solver = ceres::DENSE_QR);

// Levenberg–Marquardt iterations actually taken.
int iteration_count(const ceres::Solver::Summary& summary);

// Covariance of the parameters at the current values: (J̃ᵀJ̃)⁻¹ with J̃ the Jacobian of the
// whitened, loss-corrected residuals (Gauss–Newton), times s² = Σr̃²/(m − p) when `scale` (and
// m > p). Columns are Jacobi-scaled before the rank check, so units do not matter.
struct Covariance {
  bool ok = false;
  std::string message;     // why not ok: which parameter is undetermined
  Eigen::MatrixXd matrix;  // p × p in the order of `blocks`
  double scale = 1.0;      // the factor s (uncertainty_scale)
  int num_residuals = 0;
  int num_parameters = 0;
};
Covariance covariance_at_solution(ceres::Problem& problem, const std::vector<double*>& blocks,
                                  bool scale, const std::vector<std::string>& parameter_names);

// "Struct::field = value; violated constraint field > 0" style checks. Each returns true when
// the constraint holds and otherwise appends one line to `problems`.
bool check_positive(double value, const char* name, std::vector<std::string>& problems);
bool check_at_least(int value, int minimum, const char* name, std::vector<std::string>& problems);
bool check_loss(const RobustLoss& loss, const char* name, std::vector<std::string>& problems);

// Compact number formatting for messages ("%.4g").
std::string num(double value, int significant_digits = 4);
std::string join_lines(const std::vector<std::string>& lines);

inline bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace haptex::estimation::detail
