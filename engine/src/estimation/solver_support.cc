#include "estimation/solver_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

namespace haptex::estimation {

const char* fit_status_name(FitStatus status) {
  switch (status) {
    case FitStatus::ok: return "ok";
    case FitStatus::invalid_input: return "invalid_input";
    case FitStatus::too_few_points: return "too_few_points";
    case FitStatus::arc_too_short: return "arc_too_short";
    case FitStatus::not_converged: return "not_converged";
    case FitStatus::degenerate: return "degenerate";
  }
  return "unknown";
}

namespace detail {
namespace {

// The capture buffer of the current thread, if a CeresLogCapture is alive on it.
thread_local std::string* t_capture = nullptr;

// Forwards WARNING+ messages to the capturing thread's buffer; glog calls send() on the thread
// that logged, which is the fitting thread (Ceres runs with one thread here).
class CaptureSink : public google::LogSink {
 public:
  using google::LogSink::send;
  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line, const google::LogMessageTime& /*time*/,
            const char* message, size_t message_len) override {
    if (!t_capture || severity < google::GLOG_WARNING) return;
    if (!t_capture->empty()) *t_capture += "; ";
    *t_capture += "ceres (" + std::string(base_filename) + ":" + std::to_string(line) + "): ";
    t_capture->append(message, message_len);
  }
};

}  // namespace

void ensure_quiet_logging() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) {
      // we own glog: no files for any severity, nothing on stderr below FATAL
      google::InitGoogleLogging("haptex_estimation");
      for (int severity = google::GLOG_INFO; severity < google::NUM_SEVERITIES; ++severity) {
        google::SetLogDestination(severity, "");
      }
      FLAGS_logtostderr = false;
      FLAGS_alsologtostderr = false;
      FLAGS_stderrthreshold = google::GLOG_FATAL;
    }
    static CaptureSink sink;  // lives until exit; never removed
    google::AddLogSink(&sink);
  });
}

CeresLogCapture::CeresLogCapture() : previous_(t_capture) { t_capture = &text_; }
CeresLogCapture::~CeresLogCapture() { t_capture = previous_; }

ceres::LossFunction* make_loss(const RobustLoss& loss) {
  switch (loss.kind) {
    case LossKind::none: return nullptr;
    case LossKind::huber: return new ceres::HuberLoss(loss.scale);
    case LossKind::cauchy: return new ceres::CauchyLoss(loss.scale);
  }
  return nullptr;
}

ceres::Solver::Options solver_options(int max_iterations, ceres::LinearSolverType linear_solver) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = linear_solver;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.num_threads = 1;
  o.max_num_iterations = max_iterations;
  // Stop on the step size: a cost-change test is weak (the cost is quadratic in the parameter
  // error), so it is set far below round-off; the parameter test is relative to |x|, which the
  // fits keep O(1) by scaling their parameters. The certified data sets are asserted to 1e-8.
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-10;
  return o;
}

int iteration_count(const ceres::Solver::Summary& summary) {
  return summary.num_successful_steps + summary.num_unsuccessful_steps;
}

Covariance covariance_at_solution(ceres::Problem& problem, const std::vector<double*>& blocks,
                                  bool scale, const std::vector<std::string>& parameter_names) {
  Covariance out;
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = blocks;
  eval.apply_loss_function = true;
  eval.num_threads = 1;
  double cost = 0.0;
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(eval, &cost, &residuals, nullptr, &crs)) {
    out.message = "the residuals could not be evaluated at the solution";
    return out;
  }
  const int m = crs.num_rows;
  const int p = crs.num_cols;
  out.num_residuals = m;
  out.num_parameters = p;
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, p);
  for (int r = 0; r < m; ++r) {
    for (int k = crs.rows[static_cast<size_t>(r)]; k < crs.rows[static_cast<size_t>(r) + 1]; ++k) {
      jac(r, crs.cols[static_cast<size_t>(k)]) = crs.values[static_cast<size_t>(k)];
    }
  }
  // Jacobi scaling: unit columns, so the rank test compares like with like
  Eigen::VectorXd col_norm = jac.colwise().norm().transpose();
  for (int c = 0; c < p; ++c) {
    if (!(col_norm(c) > 0.0)) {
      const std::string name = c < static_cast<int>(parameter_names.size())
                                   ? parameter_names[static_cast<size_t>(c)]
                                   : "parameter " + std::to_string(c);
      out.message = "degenerate geometry: the data do not constrain " + name;
      return out;
    }
  }
  const Eigen::MatrixXd scaled = jac * col_norm.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd normal = scaled.transpose() * scaled;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(normal);
  if (eig.info() != Eigen::Success) {
    out.message = "the normal matrix JᵀJ could not be decomposed";
    return out;
  }
  const Eigen::VectorXd& values = eig.eigenvalues();  // ascending
  const double largest = values(p - 1);
  if (!(values(0) > 1e-13 * largest)) {
    // name the parameter that dominates the null direction
    Eigen::Index worst = 0;
    eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
    const std::string name = worst < static_cast<Eigen::Index>(parameter_names.size())
                                 ? parameter_names[static_cast<size_t>(worst)]
                                 : "parameter " + std::to_string(worst);
    out.message = "degenerate geometry: JᵀJ is singular (condition " +
                  num(largest / std::max(values(0), 1e-300), 3) + "), mostly in " + name;
    return out;
  }
  const Eigen::MatrixXd inv_scaled =
      eig.eigenvectors() * values.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::VectorXd inv_norm = col_norm.cwiseInverse();
  out.matrix = inv_norm.asDiagonal() * inv_scaled * inv_norm.asDiagonal();

  double sum_sq = 0.0;
  for (double r : residuals) sum_sq += r * r;
  if (scale && m > p) {
    out.scale = std::sqrt(sum_sq / static_cast<double>(m - p));
    out.matrix *= out.scale * out.scale;
  } else {
    out.scale = 1.0;
  }
  out.ok = true;
  return out;
}

bool check_positive(double value, const char* name, std::vector<std::string>& problems) {
  if (value > 0.0 && !std::isnan(value)) return true;
  problems.push_back(std::string(name) + " = " + num(value) + "; violated constraint " +
                     name + " > 0");
  return false;
}

bool check_at_least(int value, int minimum, const char* name,
                    std::vector<std::string>& problems) {
  if (value >= minimum) return true;
  problems.push_back(std::string(name) + " = " + std::to_string(value) +
                     "; violated constraint " + name + " >= " + std::to_string(minimum));
  return false;
}

bool check_loss(const RobustLoss& loss, const char* name, std::vector<std::string>& problems) {
  if (loss.kind == LossKind::none) return true;
  if (loss.scale > 0.0 && std::isfinite(loss.scale)) return true;
  problems.push_back(std::string(name) + ".scale = " + num(loss.scale) + "; violated constraint " +
                     "0 < " + name + ".scale < inf");
  return false;
}

std::string num(double value, int significant_digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, value);
  return buf;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) out += (i ? "; " : "") + lines[i];
  return out;
}

}  // namespace detail
}  // namespace haptex::estimation
