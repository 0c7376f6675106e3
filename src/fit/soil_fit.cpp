#include "terraforce/fit/soil_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <sstream>
#include <utility>

#include "terraforce/core/error.hpp"
#include "terraforce/core/validation.hpp"
#include "terraforce/model/prescribed_motion.hpp"

namespace terraforce::fit {
namespace {

constexpr int kN = SoilFitParams::kCount;

std::string sample_where(const PressInData& data, std::size_t i) {
  std::string where = data.source.empty() ? std::string("data") : data.source;
  if (i < data.lines.size()) return where + ":" + std::to_string(data.lines[i]);
  return where + ": sample " + std::to_string(i + 1);
}

/// Force residual F_model(t_i) - F_i of every sample, the parameters as x = ln(c).
class ForceResidual {
 public:
  explicit ForceResidual(const SoilFitProblem& problem, double max_step)
      : problem_(problem), max_step_(max_step) {}

  template <typename T>
  bool operator()(const T* const x, T* residuals) const {
    using std::exp;
    model::BasicWheelSoilParams<T> p;
    const model::WheelSoilParams& fixed = problem_.plant();
    p.wheel = fixed.wheel;
    p.motion = fixed.motion;
    p.soil.c1 = exp(x[0]);
    p.soil.c20 = exp(x[1]);
    p.soil.c2p = exp(x[2]);
    p.soil.d = exp(x[3]);
    p.soil.sigma_damp = T(fixed.soil.sigma_damp);
    p.soil.z_g0 = fixed.soil.z_g0;
    const std::vector<double>& f = problem_.data().F;
    try {  // only T = double validates (and may throw); Ceres must not see an exception
      const model::BasicWheelSoil<T> plant(p);
      const auto status = model::run_prescribed(
          plant, problem_.motion(), max_step_,
          [&](std::size_t i, const auto& out, const auto&) { residuals[i] = out.force - f[i]; });
      return status == model::PlantStatus::kOk;
    } catch (const ConfigError&) {
      return false;
    }
  }

 private:
  const SoilFitProblem& problem_;
  double max_step_;
};

std::string fmt_g(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

/// Median of `v` (modified in place); NaN when empty.
double median(std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

const std::array<const char*, SoilFitParams::kCount>& SoilFitParams::names() {
  static const std::array<const char*, kCount> n{"c1", "c20", "c2p", "d"};
  return n;
}

bool SoilFitOptions::IsValid(std::string* error) const {
  Validator v("fit");
  v.integer_range("max_num_iterations", max_num_iterations, 1, 1000000)
      .positive("function_tolerance", function_tolerance)
      .positive("gradient_tolerance", gradient_tolerance)
      .positive("parameter_tolerance", parameter_tolerance)
      .integer_range("num_starts", num_starts, 1, 100)
      .positive("max_step", max_step)
      .non_negative("hold_min_duration", hold_min_duration)
      .positive("max_relative_std_error", max_relative_std_error);
  const auto lo = lower_bound.to_array();
  const auto hi = upper_bound.to_array();
  for (int k = 0; k < kN; ++k) {
    const std::string name = SoilFitParams::names()[static_cast<std::size_t>(k)];
    v.positive("lower_bound." + name, lo[static_cast<std::size_t>(k)])
        .positive("upper_bound." + name, hi[static_cast<std::size_t>(k)])
        .less("lower_bound." + name, lo[static_cast<std::size_t>(k)], "upper_bound." + name,
              hi[static_cast<std::size_t>(k)]);
  }
  if (initial_guess) {
    const auto g = initial_guess->to_array();
    for (int k = 0; k < kN; ++k)
      v.positive(
          std::string("initial_guess.") + SoilFitParams::names()[static_cast<std::size_t>(k)],
          g[static_cast<std::size_t>(k)]);
  }
  return v.is_valid(error);
}

SoilFitProblem::SoilFitProblem(PressInData data, const model::WheelSoilParams& plant)
    : data_(std::move(data)), plant_(plant) {
  const std::string src = data_.source.empty() ? std::string("data") : data_.source;
  const std::size_t n = data_.t.size();
  if (data_.z.size() != n || data_.F.size() != n)
    throw ConfigError(src + ": columns t, z, F differ in length (" + std::to_string(n) + ", " +
                      std::to_string(data_.z.size()) + ", " + std::to_string(data_.F.size()) + ")");
  if (n <= static_cast<std::size_t>(kN))
    throw ConfigError(src + ": " + std::to_string(n) + " samples, need more than the " +
                      std::to_string(kN) + " fitted parameters");
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [name, col] :
         {std::pair{"t", &data_.t}, std::pair{"z", &data_.z}, std::pair{"F", &data_.F}}) {
      if (!std::isfinite((*col)[i]))
        throw ConfigError(sample_where(data_, i) + ": column '" + name + "' is not finite");
    }
    if (i > 0 && !(data_.t[i] > data_.t[i - 1]))
      throw ConfigError(sample_where(data_, i) + ": column 't' must increase strictly (" +
                        fmt_g(data_.t[i], 10) + " after " + fmt_g(data_.t[i - 1], 10) + ")");
  }
  // The model's own check of the fixed parts (wheel, motion, sigma_damp, z_g0).
  if (auto v = model::check(with(SoilFitParams{1.0, 1.0, 1.0, 1.0})))
    throw ConfigError(v->key, v->message);
  motion_.t = data_.t;
  motion_.z.resize(n);
  std::size_t in_contact = 0;
  for (std::size_t i = 0; i < n; ++i) {
    motion_.z[i] = data_.z[i] - plant_.soil.z_g0;
    max_depth_ = std::max(max_depth_, motion_.z[i]);
    if (motion_.z[i] > 0.0) ++in_contact;
  }
  if (in_contact == 0)
    throw ConfigError(src + ": the wheel never touches the soil (depth z - z_g0 <= 0 everywhere, " +
                      "z_g0 = " + fmt_g(plant_.soil.z_g0) + " m)");
  if (in_contact <= static_cast<std::size_t>(kN))
    throw ConfigError(src + ": only " + std::to_string(in_contact) +
                      " samples in contact with the soil, need more than " + std::to_string(kN));
}

model::WheelSoilParams SoilFitProblem::with(const SoilFitParams& p) const {
  model::WheelSoilParams out = plant_;
  out.soil.c1 = p.c1;
  out.soil.c20 = p.c20;
  out.soil.c2p = p.c2p;
  out.soil.d = p.d;
  return out;
}

double SoilFitProblem::depth_tolerance() const { return std::max(1.0e-6, 0.005 * max_depth_); }

bool SoilFitProblem::has_unloading() const {
  // Elastic unloading: the depth goes back (by more than depth noise, 1 um or 0.1 % of the
  // deepest depth) and the measured force drops with it by > 10 % of the force at the deepest
  // point so far. A force drop at constant depth is creep, not unloading.
  const double tol = std::max(1.0e-6, 1.0e-3 * max_depth_);
  double deepest = 0.0;
  double force_deepest = 0.0;
  for (std::size_t i = 0; i < motion_.z.size(); ++i) {
    const double depth = motion_.z[i];
    if (depth > deepest) {
      deepest = depth;
      force_deepest = data_.F[i];
    }
    if (depth > 0.0 && depth < deepest - tol && force_deepest > 0.0 &&
        data_.F[i] < 0.9 * force_deepest)
      return true;
  }
  return false;
}

bool SoilFitProblem::has_hold(double min_duration) const {
  // Longest window of in-contact samples whose depth range stays within the tolerance
  // (sliding window with monotone deques for its max and min).
  const double tol = depth_tolerance();
  const std::vector<double>& z = motion_.z;
  std::deque<std::size_t> hi, lo;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] <= 0.0) {
      hi.clear();
      lo.clear();
      begin = i + 1;
      continue;
    }
    while (!hi.empty() && z[hi.back()] <= z[i]) hi.pop_back();
    while (!lo.empty() && z[lo.back()] >= z[i]) lo.pop_back();
    hi.push_back(i);
    lo.push_back(i);
    while (z[hi.front()] - z[lo.front()] > tol) {
      ++begin;
      while (hi.front() < begin) hi.pop_front();
      while (lo.front() < begin) lo.pop_front();
    }
    if (i > begin && motion_.t[i] - motion_.t[begin] >= min_duration) return true;
  }
  return false;
}

SoilFitParams SoilFitProblem::initial_guess() const {
  const std::vector<double>& z = motion_.z;
  const std::vector<double>& f = data_.F;
  const model::WheelParams& w = plant_.wheel;
  auto sigma = [&](std::size_t i) {
    const auto g = model::contact_geometry(z[i], w.radius, w.width);
    return f[i] / (0.5 * g.area);
  };
  // Loading envelope: sigma ~ c20 D + c2p D^2 on samples at the deepest depth so far (c1 >> c2,
  // so d_tot ~ D there). Normal equations of the 2-parameter linear least squares.
  const double tol = depth_tolerance();
  double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0;
  double deepest = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] <= 0.0 || f[i] <= 0.0) continue;
    deepest = std::max(deepest, z[i]);
    if (z[i] < deepest - tol) continue;
    const double d1 = z[i], d2 = z[i] * z[i], s = sigma(i);
    s11 += d1 * d1;
    s12 += d1 * d2;
    s22 += d2 * d2;
    b1 += d1 * s;
    b2 += d2 * s;
  }
  SoilFitParams g;
  const double det = s11 * s22 - s12 * s12;
  g.c20 = det > 0.0 ? (b1 * s22 - b2 * s12) / det : 0.0;
  g.c2p = det > 0.0 ? (s11 * b2 - s12 * b1) / det : 0.0;
  if (!(g.c2p > 0.0)) {  // one-parameter fits when the two-parameter one leaves the box
    g.c2p = 0.0;
    g.c20 = s11 > 0.0 ? b1 / s11 : 0.0;
  } else if (!(g.c20 > 0.0)) {
    g.c20 = 0.0;
    g.c2p = s22 > 0.0 ? b2 / s22 : 0.0;
  }
  // Floors in Pa/m (resp. Pa/m^2) so that the log-parameters start finite.
  const double loading_stiffness = std::max(g.c20 + g.c2p * max_depth_, 1.0e3);
  g.c20 = std::max(g.c20, 1.0e-3 * loading_stiffness);
  g.c2p = std::max(g.c2p, 1.0e-3 * loading_stiffness / std::max(max_depth_, 1e-6));
  // Unloading: slopes dsigma/dD of consecutive samples going back up in contact.
  std::vector<double> slopes;
  for (std::size_t i = 1; i < z.size(); ++i) {
    const double dz = z[i] - z[i - 1];
    if (z[i] > 0.0 && f[i] > 0.0 && f[i - 1] > f[i] && dz < -0.1 * tol)
      slopes.push_back((sigma(i) - sigma(i - 1)) / dz);
  }
  const double c1 = median(slopes);
  g.c1 = std::isfinite(c1) && c1 > loading_stiffness ? c1 : 20.0 * loading_stiffness;
  g.d = g.c1 * 1.0;  // creep time constant d/c1 = 1 s
  return g;
}

std::vector<double> SoilFitProblem::predict(const SoilFitParams& p, double max_step) const {
  const model::WheelSoil plant(with(p));
  std::vector<double> force(size());
  const auto status = model::run_prescribed(plant, motion_, max_step,
                                            [&](std::size_t i, const model::WheelSoilOutput& out,
                                                const model::SoilState&) { force[i] = out.force; });
  if (status != model::PlantStatus::kOk)
    throw NumericalError("fit: the model produced a non-finite force");
  return force;
}

std::string SoilFitSummary::BriefReport() const {
  std::ostringstream s;
  s << "Soil fit: " << termination << ", " << iterations << " iterations (start " << best_start + 1
    << " of " << num_starts << ", " << total_iterations << " in all), " << num_samples
    << " samples, " << fmt_g(total_time_s, 3) << " s\n";
  const auto p = params.to_array();
  const auto e = std_error.to_array();
  for (int k = 0; k < kN; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    s << "  " << SoilFitParams::names()[uk] << " = " << fmt_g(p[uk]) << " +- "
      << (std::isfinite(e[uk]) ? fmt_g(e[uk], 2) : std::string("?")) << "\n";
  }
  s << "  RMS residual " << fmt_g(rms_residual_N) << " N (start " << fmt_g(initial_rms_residual_N)
    << " N), max " << fmt_g(max_abs_residual_N) << " N";
  for (const auto& w : warnings) s << "\n  warning: " << w;
  return s.str();
}

void Solve(const SoilFitOptions& options, const SoilFitProblem& problem, SoilFitSummary* summary) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  if (!options.IsValid(&error)) throw ConfigError(error);
  if (const auto steps = model::count_substeps(problem.motion(), options.max_step);
      steps.total > model::kMaxPrescribedSubsteps)
    throw ConfigError(sample_where(problem.data(), steps.widest) + ": the data need " +
                      fmt_g(steps.total) + " model steps of " + fmt_g(options.max_step) +
                      " s per evaluation (limit 1e8; the longest interval ends here)");
  *summary = SoilFitSummary{};
  SoilFitSummary& out = *summary;
  out.num_samples = static_cast<int>(problem.size());
  out.has_unloading = problem.has_unloading();
  out.has_hold = problem.has_hold(options.hold_min_duration);

  const auto lo = options.lower_bound.to_array();
  const auto hi = options.upper_bound.to_array();
  auto clamp_log = [&](const std::array<double, kN>& c) {
    std::array<double, kN> x{};
    for (std::size_t k = 0; k < kN; ++k)
      x[k] = std::log(std::clamp(c[k], lo[k] * 1.0001, hi[k] / 1.0001));
    return x;
  };
  const SoilFitParams guess = options.initial_guess.value_or(problem.initial_guess());

  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_num_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.minimizer_progress_to_stdout = options.minimizer_progress_to_stdout;
  solver.logging_type =
      options.minimizer_progress_to_stdout ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;

  auto make_problem = [&](std::array<double, kN>& x, ceres::Problem& p) {
    auto* cost = new ceres::AutoDiffCostFunction<ForceResidual, ceres::DYNAMIC, kN>(
        new ForceResidual(problem, options.max_step), static_cast<int>(problem.size()));
    p.AddResidualBlock(cost, nullptr, x.data());
    for (int k = 0; k < kN; ++k) {
      p.SetParameterLowerBound(x.data(), k, std::log(lo[static_cast<std::size_t>(k)]));
      p.SetParameterUpperBound(x.data(), k, std::log(hi[static_cast<std::size_t>(k)]));
    }
  };

  std::array<double, kN> best_x{};
  double best_cost = std::numeric_limits<double>::infinity();
  ceres::Solver::Summary best_summary;
  out.num_starts = options.num_starts;
  for (int s = 0; s < options.num_starts; ++s) {
    // Creep time constant d/c1 spread log-uniformly over [1e-2, 1e2] s around the guess.
    SoilFitParams start = guess;
    if (options.num_starts > 1) {
      const double tau = std::pow(10.0, -2.0 + 4.0 * s / (options.num_starts - 1));
      start.d = guess.c1 * tau;
    }
    std::array<double, kN> x = clamp_log(start.to_array());
    ceres::Problem p;
    make_problem(x, p);
    ceres::Solver::Summary sum;
    ceres::Solve(solver, &p, &sum);
    out.total_iterations += static_cast<int>(sum.iterations.size());
    const bool usable =
        sum.termination_type == ceres::CONVERGENCE || sum.termination_type == ceres::NO_CONVERGENCE;
    if (usable && sum.final_cost < best_cost) {
      best_cost = sum.final_cost;
      best_x = x;
      best_summary = sum;
      out.best_start = s;
      std::array<double, kN> c{};
      const auto xs = clamp_log(start.to_array());
      for (std::size_t k = 0; k < kN; ++k) c[k] = std::exp(xs[k]);
      out.initial = SoilFitParams::from_array(c);
    }
  }
  if (out.best_start < 0) {
    out.termination = "FAILURE";
    out.message = "no start gave a usable solution";
    out.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return;
  }
  out.success = true;
  out.termination = ceres::TerminationTypeToString(best_summary.termination_type);
  out.message = best_summary.message;
  out.iterations = static_cast<int>(best_summary.iterations.size());
  std::array<double, kN> c{};
  for (std::size_t k = 0; k < kN; ++k) c[k] = std::exp(best_x[k]);
  out.params = SoilFitParams::from_array(c);
  out.fitted_force = problem.predict(out.params, options.max_step);
  out.rms_residual_N = rms(out.fitted_force, problem.data().F);
  out.initial_rms_residual_N =
      rms(problem.predict(out.initial, options.max_step), problem.data().F);
  for (std::size_t i = 0; i < problem.size(); ++i)
    out.max_abs_residual_N =
        std::max(out.max_abs_residual_N, std::abs(out.fitted_force[i] - problem.data().F[i]));

  // Covariance of x = ln(c) at the optimum, (J^T J)^-1 scaled by the residual variance
  // s^2 = 2 cost / (n - 4); then sigma_c = c sigma_x (delta method).
  std::array<double, kN> se{};
  se.fill(std::numeric_limits<double>::quiet_NaN());
  {
    // Own inverse of J^T J rather than ceres::Covariance: that one logs to stderr when the
    // Jacobian is rank deficient, which is a warning of ours here, not an error.
    ceres::Problem p;
    make_problem(best_x, p);
    ceres::CRSMatrix jac;
    double cost = 0.0;
    Eigen::Matrix<double, kN, kN> jtj = Eigen::Matrix<double, kN, kN>::Zero();
    if (p.Evaluate(ceres::Problem::EvaluateOptions{}, &cost, nullptr, nullptr, &jac)) {
      for (int r = 0; r < jac.num_rows; ++r) {
        Eigen::Matrix<double, kN, 1> row = Eigen::Matrix<double, kN, 1>::Zero();
        for (int i = jac.rows[static_cast<std::size_t>(r)];
             i < jac.rows[static_cast<std::size_t>(r) + 1]; ++i)
          row(jac.cols[static_cast<std::size_t>(i)]) = jac.values[static_cast<std::size_t>(i)];
        jtj.noalias() += row * row.transpose();
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kN, kN>> eig(jtj);
      const auto& ev = eig.eigenvalues();  // ascending
      if (eig.info() == Eigen::Success && ev(0) > 1e-14 * ev(kN - 1) && ev(0) > 0.0) {
        const Eigen::Matrix<double, kN, kN> inv =
            eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
        const double n = static_cast<double>(problem.size());
        const double s2 = 2.0 * best_cost / std::max(n - kN, 1.0);
        out.covariance_ok = true;
        for (std::size_t k = 0; k < kN; ++k) {
          const auto ik = static_cast<Eigen::Index>(k);
          se[k] = c[k] * std::sqrt(std::max(inv(ik, ik), 0.0) * s2);
        }
      }
    }
  }
  out.std_error = SoilFitParams::from_array(se);

  // Identifiability: from the shape of the experiment, then from the standard errors.
  if (!out.has_unloading)
    out.warnings.push_back(
        "c1 is not identifiable from this data: no unloading in contact (the elastic stiffness "
        "only shows when the depth goes back while the wheel stays in the soil)");
  if (!out.has_hold)
    out.warnings.push_back(
        "d is not identifiable from this data: no hold (depth constant in contact for >= " +
        fmt_g(options.hold_min_duration) + " s), creep does not show");
  if (!out.covariance_ok)
    out.warnings.push_back(
        "the covariance is rank deficient: some parameter combination is not determined by the "
        "data; standard errors unavailable");
  for (std::size_t k = 0; k < kN; ++k) {
    const char* name = SoilFitParams::names()[k];
    const double x = best_x[k];
    if (x <= std::log(lo[k]) + 1e-6 || x >= std::log(hi[k]) - 1e-6)
      out.warnings.push_back(std::string(name) + " = " + fmt_g(c[k]) +
                             " is at its bound: the data do not pin it down within the box");
    else if (out.covariance_ok && se[k] > options.max_relative_std_error * c[k])
      out.warnings.push_back(std::string(name) + " is poorly identifiable from this data: " +
                             "standard error " + fmt_g(se[k], 2) + " vs value " + fmt_g(c[k]));
  }
  out.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace terraforce::fit
