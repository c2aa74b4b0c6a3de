#include "blast/calib/CurveTarget.h"

#include "blast/core/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace blast::calib {
namespace {
std::string show(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
} // namespace

CurveTarget::CurveTarget(std::string name, SeriesKey key, std::vector<double> times,
                         std::vector<double> values, double weight, double windowStart, double windowEnd,
                         double scale, std::string units)
    : name_(std::move(name)), key_(std::move(key)), weight_(weight), scale_(scale), units_(std::move(units)) {
  if (times.size() != values.size()) {
    throw Error("curve target '" + name_ + "': times and values differ in length");
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw Error("curve target '" + name_ + "': reference times must increase (data row " +
                  std::to_string(i + 1) + ", the header not counted)");
    }
    if (times[i] >= windowStart && times[i] <= windowEnd) {
      times_.push_back(times[i]);
      values_.push_back(values[i]);
    }
  }
  if (times_.empty()) {
    throw Error("curve target '" + name_ + "': no reference point lies in the window [" + show(windowStart) +
                ", " + show(windowEnd) + "] s");
  }
  if (scale_ <= 0.0) {
    for (const double value : values_) {
      scale_ = std::max(scale_, std::fabs(value));
    }
  }
  if (!(scale_ > 0.0)) {
    throw Error("curve target '" + name_ + "': the reference is zero everywhere; give a positive scale");
  }
}

std::vector<double> CurveTarget::modelAtReference(const RunOutput &run) const {
  const Series &series = run.at(key_);
  const std::vector<double> &t = run.time;
  if (series.values.size() != t.size() || t.empty()) {
    throw Error("the model series " + key_.text() + " is empty or does not match the time axis");
  }
  if (!units_.empty() && !series.units.empty() && units_ != series.units) {
    throw InputError("curve target '" + name_ + "': the reference is in [" + units_ + "] but the model's " +
                     key_.text() + " is in [" + series.units + "]");
  }
  // Round-off in the last written record must not make an endpoint "uncovered".
  const double slack = 1e-9 * std::max(std::fabs(t.back() - t.front()), 1e-300);
  std::vector<double> out;
  out.reserve(times_.size());
  for (const double time : times_) {
    if (time < t.front() - slack || time > t.back() + slack) {
      throw Error("curve target '" + name_ + "': the model output covers [" + show(t.front()) + ", " +
                  show(t.back()) + "] s but the reference has a point at " + show(time) + " s");
    }
    const auto upper = std::upper_bound(t.begin(), t.end(), time);
    double value = 0.0;
    if (upper == t.begin()) {
      value = series.values.front();
    } else if (upper == t.end()) {
      value = series.values.back();
    } else {
      const auto j = static_cast<std::size_t>(upper - t.begin());
      const double t0 = t[j - 1];
      const double t1 = t[j];
      const double s = t1 > t0 ? (time - t0) / (t1 - t0) : 1.0;
      value = (1.0 - s) * series.values[j - 1] + s * series.values[j];
    }
    if (!std::isfinite(value)) {
      throw Error("non-finite model value in " + key_.text() + " at t = " + show(time) + " s");
    }
    out.push_back(value);
  }
  return out;
}

void CurveTarget::appendResiduals(const RunOutput &run, std::vector<double> &residuals) const {
  const std::vector<double> model = modelAtReference(run);
  const double factor = std::sqrt(weight_ / static_cast<double>(times_.size())) / scale_;
  for (std::size_t i = 0; i < model.size(); ++i) {
    residuals.push_back(factor * (model[i] - values_[i]));
  }
}

} // namespace blast::calib
