#pragma once
// Smoothing kernels of book section 2.5.3 as value types that carry their smoothing length h.
// Each gives W(r), dW/dr(r) and its support radius; all are normalised so that the integral
// of W over R^Dim is one (eq. 2.4) in 1, 2 and 3 dimensions.
//
// Corrections to the book's printed normalisations:
//  - B-spline (2.113): the 3D factor is 3/(2 pi h^3), printed as 3/(2 pi h^2).
//  - Super Gauss (2.110): the constant 5/2 normalises only in 3D; in general it is d/2 + 1.
//  - Exponential (2.111): 1/(8 pi h^3) is the 3D factor; 2D uses 1/(2 pi h^2), 1D 1/(2h).
#include <cmath>
#include <string>
#include <variant>

namespace sph::kernels {

constexpr double kPi = 3.14159265358979323846;

template <int Dim>
constexpr double power_of_h(double h) {
  return Dim == 1 ? h : (Dim == 2 ? h * h : h * h * h);
}

// B-spline of Monaghan and Lattanzio (1985), book eq. 2.113 and its derivative 2.114.
template <int Dim>
class BSpline {
 public:
  explicit BSpline(double h = 1.0) : h_(h), norm_(factor() / power_of_h<Dim>(h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const {
    const double s = r / h_;
    if (s < 1.0) return norm_ * (2.0 / 3.0 - s * s + 0.5 * s * s * s);
    if (s < 2.0) { const double t = 2.0 - s; return norm_ * t * t * t / 6.0; }
    return 0.0;
  }
  double dWdr(double r) const {
    const double s = r / h_;
    if (s < 1.0) return norm_ * (-2.0 * s + 1.5 * s * s) / h_;
    if (s < 2.0) { const double t = 2.0 - s; return -norm_ * 0.5 * t * t / h_; }
    return 0.0;
  }
  // W(r) and g = dW/dr(r) / r in one evaluation, with one branch (the pair-list build needs
  // both); the arithmetic is that of W and dWdr, so the values are the same to the bit. g is
  // meaningless at r = 0, where the gradient vanishes.
  void W_gradient(double r, double& w, double& g) const {
    const double s = r / h_;
    if (s < 1.0) {
      w = norm_ * (2.0 / 3.0 - s * s + 0.5 * s * s * s);
      g = norm_ * (-2.0 * s + 1.5 * s * s) / h_ / r;
    } else if (s < 2.0) {
      const double t = 2.0 - s;
      w = norm_ * t * t * t / 6.0;
      g = -norm_ * 0.5 * t * t / h_ / r;
    } else {
      w = 0.0;
      g = 0.0;
    }
  }
  static constexpr const char* name() { return "bspline"; }

 private:
  static constexpr double factor() {
    return Dim == 1 ? 1.0 : (Dim == 2 ? 15.0 / (7.0 * kPi) : 3.0 / (2.0 * kPi));
  }
  double h_;
  double norm_;
};

// Cubic spline, book eq. 2.112 (C = 2/3, 10/(7 pi), 1/pi).
template <int Dim>
class CubicSpline {
 public:
  explicit CubicSpline(double h = 1.0) : h_(h), norm_(factor() / power_of_h<Dim>(h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const {
    const double s = r / h_;
    if (s < 1.0) return norm_ * (1.0 - 1.5 * s * s + 0.75 * s * s * s);
    if (s < 2.0) { const double t = 2.0 - s; return norm_ * 0.25 * t * t * t; }
    return 0.0;
  }
  double dWdr(double r) const {
    const double s = r / h_;
    if (s < 1.0) return norm_ * (-3.0 * s + 2.25 * s * s) / h_;
    if (s < 2.0) { const double t = 2.0 - s; return -norm_ * 0.75 * t * t / h_; }
    return 0.0;
  }
  // W(r) and dW/dr(r) / r together (see BSpline).
  void W_gradient(double r, double& w, double& g) const {
    w = W(r);
    g = dWdr(r) / r;
  }
  static constexpr const char* name() { return "cubic"; }

 private:
  static constexpr double factor() {
    return Dim == 1 ? 2.0 / 3.0 : (Dim == 2 ? 10.0 / (7.0 * kPi) : 1.0 / kPi);
  }
  double h_;
  double norm_;
};

// Wendland C2 (Wendland 1995), support 2h, q = r/h: W = a (1 - q/2)^4 (2q + 1) with
// a = 7/(4 pi h^2) in 2D and 21/(16 pi h^3) in 3D; in 1D the C2 function of that dimension,
// 5/(8h) (1 - q/2)^3 (1.5 q + 1). Not in the book: its Fourier transform is positive, so a
// particle lattice under compression does not pair up (Dehnen and Aly 2012), which the
// B-spline's does in 3D (docs/validation-3d.md, the tank at rest).
template <int Dim>
class Wendland {
 public:
  explicit Wendland(double h = 1.0) : h_(h), norm_(factor() / power_of_h<Dim>(h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (Dim == 1) return norm_ * t * t * t * (1.5 * q + 1.0);
    else return norm_ * t * t * t * t * (2.0 * q + 1.0);
  }
  double dWdr(double r) const {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    if constexpr (Dim == 1) return norm_ * (-3.0 * q * t * t) / h_;
    else return norm_ * (-5.0 * q * t * t * t) / h_;
  }
  // W(r) and dW/dr(r) / r together; g has no 1/r singularity: -5 a (1 - q/2)^3 / h^2.
  void W_gradient(double r, double& w, double& g) const {
    const double q = r / h_;
    if (q >= 2.0) {
      w = g = 0.0;
      return;
    }
    const double t = 1.0 - 0.5 * q;
    if constexpr (Dim == 1) {
      w = norm_ * t * t * t * (1.5 * q + 1.0);
      g = norm_ * (-3.0 * t * t) / (h_ * h_);
    } else {
      w = norm_ * t * t * t * t * (2.0 * q + 1.0);
      g = norm_ * (-5.0 * t * t * t) / (h_ * h_);
    }
  }
  static constexpr const char* name() { return "wendland"; }

 private:
  static constexpr double factor() {
    return Dim == 1 ? 5.0 / 8.0 : (Dim == 2 ? 7.0 / (4.0 * kPi) : 21.0 / (16.0 * kPi));
  }
  double h_;
  double norm_;
};

// Gauss kernel, book eq. 2.109, truncated at 3h (the tail beyond holds ~1e-4 of the mass).
template <int Dim>
class Gauss {
 public:
  explicit Gauss(double h = 1.0) : h_(h), norm_(std::pow(1.0 / (std::sqrt(kPi) * h), Dim)) {}
  double h() const { return h_; }
  double support() const { return 3.0 * h_; }
  double W(double r) const {
    const double s = r / h_;
    return s < 3.0 ? norm_ * std::exp(-s * s) : 0.0;
  }
  double dWdr(double r) const {
    const double s = r / h_;
    return s < 3.0 ? -2.0 * s / h_ * norm_ * std::exp(-s * s) : 0.0;
  }
  void W_gradient(double r, double& w, double& g) const {
    w = W(r);
    g = dWdr(r) / r;
  }
  static constexpr const char* name() { return "gauss"; }

 private:
  double h_;
  double norm_;
};

// Super Gauss kernel, book eq. 2.110 with the dimension-correct constant d/2 + 1.
template <int Dim>
class SuperGauss {
 public:
  explicit SuperGauss(double h = 1.0) : h_(h), norm_(std::pow(1.0 / (std::sqrt(kPi) * h), Dim)) {}
  double h() const { return h_; }
  double support() const { return 3.0 * h_; }
  double W(double r) const {
    const double s = r / h_;
    return s < 3.0 ? norm_ * (0.5 * Dim + 1.0 - s * s) * std::exp(-s * s) : 0.0;
  }
  double dWdr(double r) const {
    const double s = r / h_;
    if (s >= 3.0) return 0.0;
    const double e = std::exp(-s * s);
    return norm_ * e * (-2.0 * s - 2.0 * s * (0.5 * Dim + 1.0 - s * s)) / h_;
  }
  void W_gradient(double r, double& w, double& g) const {
    w = W(r);
    g = dWdr(r) / r;
  }
  static constexpr const char* name() { return "supergauss"; }

 private:
  double h_;
  double norm_;
};

// Exponential kernel, book eq. 2.111 with dimension-correct normalisation; truncated at 12h.
template <int Dim>
class Exponential {
 public:
  explicit Exponential(double h = 1.0) : h_(h), norm_(factor() / power_of_h<Dim>(h)) {}
  double h() const { return h_; }
  double support() const { return 12.0 * h_; }
  double W(double r) const { return r < support() ? norm_ * std::exp(-r / h_) : 0.0; }
  double dWdr(double r) const { return r < support() ? -norm_ * std::exp(-r / h_) / h_ : 0.0; }
  void W_gradient(double r, double& w, double& g) const {
    w = W(r);
    g = dWdr(r) / r;
  }
  static constexpr const char* name() { return "exponential"; }

 private:
  static constexpr double factor() {
    return Dim == 1 ? 0.5 : (Dim == 2 ? 1.0 / (2.0 * kPi) : 1.0 / (8.0 * kPi));
  }
  double h_;
  double norm_;
};

// The kernel chosen for a run of dimension D; dispatch happens once per pair-list build, never
// per pair.
template <int D>
using Kernel =
    std::variant<BSpline<D>, CubicSpline<D>, Gauss<D>, SuperGauss<D>, Exponential<D>, Wendland<D>>;
using Kernel2 = Kernel<2>;
using Kernel3 = Kernel<3>;

// Makes a kernel from its name (bspline, cubic, gauss, supergauss, exponential);
// returns false for an unknown name.
bool make_kernel(const std::string& name, double h, Kernel2& out);
bool make_kernel(const std::string& name, double h, Kernel3& out);
const char* kernel_names();  // "bspline, cubic, gauss, supergauss, exponential"

inline double support_of(const Kernel2& k) {
  return std::visit([](const auto& kk) { return kk.support(); }, k);
}
inline double support_of(const Kernel3& k) {
  return std::visit([](const auto& kk) { return kk.support(); }, k);
}
inline double h_of(const Kernel2& k) {
  return std::visit([](const auto& kk) { return kk.h(); }, k);
}
inline double h_of(const Kernel3& k) {
  return std::visit([](const auto& kk) { return kk.h(); }, k);
}

}  // namespace sph::kernels
