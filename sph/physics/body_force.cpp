#include "sph/physics/body_force.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph::physics {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

template <int D>
BodyForceOf<D>::BodyForceOf(const Parameters& p)
    : g_(p.gravity<D>()),
      tilt_(p.tilt * kPi / 180.0),
      tilt_time_(p.tilt_time),
      tilt_ramp_(p.tilt_ramp),
      amplitude_(p.shake_amplitude),
      frequency_(p.shake_frequency),
      start_(p.shake_start),
      end_(p.shake_end),
      record_t_(p.shake_record_t),
      record_a_(p.shake_record_a) {
  for (double a : record_a_) record_peak_ = std::max(record_peak_, std::abs(a));
}

template <int D>
double BodyForceOf<D>::tilt_angle(double t) const {
  if (tilt_ == 0 || t < tilt_time_) return 0.0;
  if (tilt_ramp_ <= 0 || t >= tilt_time_ + tilt_ramp_) return tilt_;
  return tilt_ * (t - tilt_time_) / tilt_ramp_;
}

template <int D>
double BodyForceOf<D>::base_acceleration(double t) const {
  if (!record_t_.empty()) {
    const double tau = t - start_;
    if (tau < record_t_.front() || tau > record_t_.back()) return 0.0;
    const auto it = std::upper_bound(record_t_.begin(), record_t_.end(), tau);
    if (it == record_t_.end()) return record_a_.back();
    const std::size_t k = static_cast<std::size_t>(it - record_t_.begin());
    const double f = (tau - record_t_[k - 1]) / (record_t_[k] - record_t_[k - 1]);
    return record_a_[k - 1] + f * (record_a_[k] - record_a_[k - 1]);
  }
  if (amplitude_ == 0 || t < start_ || (end_ > 0 && t >= end_)) return 0.0;
  return amplitude_ * std::sin(2 * kPi * frequency_ * (t - start_));
}

template <int D>
Vec<D> BodyForceOf<D>::at(double t) const {
  if (!varies()) return g_;
  Vec<D> g = g_;
  const double th = tilt_angle(t);
  if (th != 0) {
    // Turn the (x, vertical) components by +theta: (0, -g) -> (g sin, -g cos).
    const double c = std::cos(th), s = std::sin(th);
    double& up = D == 2 ? g[1] : g[2];
    const double gx = g[0], gu = up;
    g[0] = c * gx - s * gu;
    up = s * gx + c * gu;
  }
  g[0] -= base_acceleration(t);
  return g;
}

template <int D>
double BodyForceOf<D>::largest() const {
  return norm(g_) + std::abs(amplitude_) + record_peak_;
}

template <int D>
std::string BodyForceOf<D>::describe() const {
  if (!varies()) return "";
  std::ostringstream os;
  os << "body force in the container's frame:";
  if (tilt_ != 0) {
    os << " tilt " << tilt_ * 180.0 / kPi << " deg (tan " << std::tan(tilt_) << ") from t = "
       << tilt_time_ << " s";
    if (tilt_ramp_ > 0) os << " over " << tilt_ramp_ << " s";
  }
  if (amplitude_ != 0) {
    if (tilt_ != 0) os << ";";
    os << " base shaking " << amplitude_ << " m/s2 at " << frequency_ << " Hz along x from t = "
       << start_ << " s";
    if (end_ > 0) os << " to " << end_ << " s";
  }
  if (!record_t_.empty()) {
    if (tilt_ != 0) os << ";";
    os << " recorded base acceleration along x, " << record_t_.size() << " rows over "
       << record_t_.back() - record_t_.front() << " s from t = " << start_ + record_t_.front()
       << " s, peak " << record_peak_ << " m/s2";
  }
  return os.str();
}

template class BodyForceOf<2>;
template class BodyForceOf<3>;

}  // namespace sph::physics
