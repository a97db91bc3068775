#pragma once
// The body force per unit mass in the frame of the container (book 6.2.1 and 6.3): gravity,
// turned by the container's tilt, less the container's own acceleration (the shaking table).
// Walls, probes and outputs stay in the container's frame, as the book's measuring points are.
// The frame turns only while a tilt is ramped; the centrifugal and Coriolis terms of that turn
// are left out: for 2.4 deg over 1 s in a 3 m box they are below 1e-3 g, against the
// g sin(theta) = 0.04 g that drives the flow.
//
//   g_box(t) = R(theta(t)) g - a_base(t) e_x
//
// theta(t): 0 before tilt_time, then rising linearly to `tilt` over tilt_ramp seconds (0: at
// once). R turns the vector about the out-of-plane axis (2D) or about y (3D) so that the floor
// descends towards +x: gravity (0, -g) becomes (g sin theta, -g cos theta). The book gives
// Hamada's tilt as 4.2 % (2.4 deg): tan theta = 0.042.
// a_base(t) = A sin(2 pi f (t - shake_start)) for shake_start <= t < shake_end (no end if
// shake_end is 0): the 1 Hz shaking of book 6.2.1 is A = amplitude, f = 1. Or a recorded
// acceleration (shake_record): linear between its rows at t - shake_start, 0 before its first
// row and after its last.
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/core/vec.h"

namespace sph::physics {

template <int D>
class BodyForceOf {
 public:
  explicit BodyForceOf(const Parameters& p);
  // The body force at time t [m/s2]; exactly the scene's gravity when nothing varies.
  Vec<D> at(double t) const;
  // An upper bound of |at(t)| over every t, for the time-step bound.
  double largest() const;
  bool varies() const { return tilt_ != 0 || amplitude_ != 0 || !record_t_.empty(); }
  // The tilt angle [rad] and the base acceleration [m/s2] at time t.
  double tilt_angle(double t) const;
  double base_acceleration(double t) const;
  // For the term list at start; empty when nothing varies.
  std::string describe() const;

 private:
  Vec<D> g_;
  double tilt_ = 0.0, tilt_time_ = 0.0, tilt_ramp_ = 0.0;   // [rad], [s], [s]
  double amplitude_ = 0.0, frequency_ = 0.0, start_ = 0.0, end_ = 0.0;
  std::vector<double> record_t_, record_a_;
  double record_peak_ = 0.0;   // largest |a| of the record
};

using BodyForce = BodyForceOf<2>;
using BodyForce3 = BodyForceOf<3>;

extern template class BodyForceOf<2>;
extern template class BodyForceOf<3>;

}  // namespace sph::physics
