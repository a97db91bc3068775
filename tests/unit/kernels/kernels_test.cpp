// Kernels of book 2.5.3: normalisation in 1, 2 and 3 dimensions by quadrature, derivative
// against a finite difference of W, sign, support, and the lattice sum of a square lattice.
#include "sph/kernels/kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace k = sph::kernels;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Integral of f(r) * (measure of the sphere of radius r in Dim dimensions) over [a, b] by
// composite Simpson with n (even) intervals. The piecewise kernels have their joints at
// multiples of h; with h = 1 and n a multiple of the interval length these are nodes.
template <int Dim, class F>
double radial_integral(F f, double a, double b, int n) {
  auto shell = [](double r) {
    return Dim == 1 ? 2.0 : (Dim == 2 ? 2.0 * kPi * r : 4.0 * kPi * r * r);
  };
  const double dr = (b - a) / n;
  double s = f(a) * shell(a) + f(b) * shell(b);
  for (int i = 1; i < n; ++i) {
    const double r = a + i * dr;
    s += (i % 2 ? 4.0 : 2.0) * f(r) * shell(r);
  }
  return s * dr / 3.0;
}

template <class K>
double integral_of(const K& kernel) {
  const double R = kernel.support();
  constexpr int Dim = K::kDim;
  // The truncated kernels jump to 0 at r = R: take the limit from inside at the end node.
  const double last = R * (1.0 - 1e-14);
  return radial_integral<Dim>([&](double r) { return kernel.W(std::min(r, last)); }, 0.0, R,
                              24000);
}

// Adds the dimension as a constant so that the helpers above can be generic.
template <template <int> class K, int D>
struct WithDim : K<D> {
  static constexpr int kDim = D;
  using K<D>::K;
};

// The mass beyond the truncation radius, integrated from the untruncated closed forms of the
// book (eqs. 2.109-2.111, h = 1) up to where it is below 1e-16.
template <int Dim>
double gauss_tail() {
  return radial_integral<Dim>([](double s) { return std::exp(-s * s) / std::pow(kPi, 0.5 * Dim); },
                              3.0, 9.0, 24000);
}
template <int Dim>
double supergauss_tail() {
  return radial_integral<Dim>(
      [](double s) { return (0.5 * Dim + 1.0 - s * s) * std::exp(-s * s) / std::pow(kPi, 0.5 * Dim); },
      3.0, 9.0, 24000);
}
template <int Dim>
double exponential_tail() {
  const double c = Dim == 1 ? 0.5 : (Dim == 2 ? 1.0 / (2.0 * kPi) : 1.0 / (8.0 * kPi));
  return radial_integral<Dim>([&](double s) { return c * std::exp(-s); }, 12.0, 60.0, 48000);
}

template <class K>
void check_normalised(double tail, const char* what) {
  const K kernel(1.0);
  const double I = integral_of(kernel);
  // The truncated kernel plus the tail of the untruncated formula is the full integral, 1.
  EXPECT_NEAR(I + tail, 1.0, 1e-9) << what << " Dim " << K::kDim;
  // The truncation itself costs little: Gauss at 3h at most 4.4e-4 (3D), exponential at 12h
  // 5.2e-4 (3D), super Gauss at 3h at most 3.3e-3 (3D; its tail is negative).
  EXPECT_LT(std::abs(I - 1.0), 3.5e-3) << what << " Dim " << K::kDim;
}

}  // namespace

TEST(Kernels, CompactKernelsIntegrateToOneIn1D2D3D) {
  check_normalised<WithDim<k::BSpline, 1>>(0.0, "bspline");
  check_normalised<WithDim<k::BSpline, 2>>(0.0, "bspline");
  check_normalised<WithDim<k::BSpline, 3>>(0.0, "bspline");
  check_normalised<WithDim<k::CubicSpline, 1>>(0.0, "cubic");
  check_normalised<WithDim<k::CubicSpline, 2>>(0.0, "cubic");
  check_normalised<WithDim<k::CubicSpline, 3>>(0.0, "cubic");
  check_normalised<WithDim<k::Wendland, 1>>(0.0, "wendland");
  check_normalised<WithDim<k::Wendland, 2>>(0.0, "wendland");
  check_normalised<WithDim<k::Wendland, 3>>(0.0, "wendland");
  // Compactly supported: exactly one, to quadrature accuracy.
  EXPECT_NEAR(integral_of(WithDim<k::BSpline, 2>(1.0)), 1.0, 1e-10);
  EXPECT_NEAR(integral_of(WithDim<k::CubicSpline, 3>(1.0)), 1.0, 1e-10);
}

TEST(Kernels, TruncatedKernelsIntegrateToOneMinusTheirTail) {
  check_normalised<WithDim<k::Gauss, 1>>(gauss_tail<1>(), "gauss");
  check_normalised<WithDim<k::Gauss, 2>>(gauss_tail<2>(), "gauss");
  check_normalised<WithDim<k::Gauss, 3>>(gauss_tail<3>(), "gauss");
  check_normalised<WithDim<k::SuperGauss, 1>>(supergauss_tail<1>(), "supergauss");
  check_normalised<WithDim<k::SuperGauss, 2>>(supergauss_tail<2>(), "supergauss");
  check_normalised<WithDim<k::SuperGauss, 3>>(supergauss_tail<3>(), "supergauss");
  check_normalised<WithDim<k::Exponential, 1>>(exponential_tail<1>(), "exponential");
  check_normalised<WithDim<k::Exponential, 2>>(exponential_tail<2>(), "exponential");
  check_normalised<WithDim<k::Exponential, 3>>(exponential_tail<3>(), "exponential");
  // Closed forms of the tails: Gauss 1D erfc(3), 2D exp(-9), 3D erfc(3) + 6 exp(-9)/sqrt(pi);
  // super Gauss 2D -8 exp(-9); exponential 2D 13 exp(-12).
  EXPECT_NEAR(1.0 - integral_of(WithDim<k::Gauss, 1>(1.0)), std::erfc(3.0), 1e-9);
  EXPECT_NEAR(1.0 - integral_of(WithDim<k::Gauss, 2>(1.0)), std::exp(-9.0), 1e-9);
  EXPECT_NEAR(1.0 - integral_of(WithDim<k::Gauss, 3>(1.0)),
              std::erfc(3.0) + 6.0 * std::exp(-9.0) / std::sqrt(kPi), 1e-9);
  EXPECT_NEAR(1.0 - integral_of(WithDim<k::SuperGauss, 2>(1.0)), -8.0 * std::exp(-9.0), 1e-9);
  EXPECT_NEAR(1.0 - integral_of(WithDim<k::Exponential, 2>(1.0)), 13.0 * std::exp(-12.0), 1e-9);
}

TEST(Kernels, NormalisationScalesWithSmoothingLength) {
  // W(r, h) = W(r / h, 1) / h^Dim.
  const double h = 0.0123;
  EXPECT_NEAR(k::BSpline<2>(h).W(0.7 * h) * h * h, k::BSpline<2>(1.0).W(0.7), 1e-12);
  EXPECT_NEAR(k::Gauss<3>(h).W(1.3 * h) * h * h * h, k::Gauss<3>(1.0).W(1.3), 1e-12);
  EXPECT_NEAR(k::Exponential<1>(h).W(2.0 * h) * h, k::Exponential<1>(1.0).W(2.0), 1e-12);
  // The book's 2D B-spline constant 15 / (7 pi) at r = 0 times 2/3: 10 / (7 pi).
  EXPECT_NEAR(k::BSpline<2>(1.0).W(0.0), 10.0 / (7.0 * kPi), 1e-15);
}

namespace {
template <class K>
void check_derivative(const K& kernel, const char* what) {
  const double h = kernel.h();
  const double R = kernel.support();
  double scale = 0.0;
  for (int i = 1; i < 400; ++i) scale = std::max(scale, std::abs(kernel.dWdr(R * i / 400.0)));
  const double eps = 1e-6 * h;
  for (int i = 1; i < 400; ++i) {
    const double r = R * (i + 0.37) / 400.0;  // off the joints at h and 2h
    if (r + eps >= R) continue;
    const double fd = (kernel.W(r + eps) - kernel.W(r - eps)) / (2 * eps);
    ASSERT_NEAR(kernel.dWdr(r), fd, 1e-6 * scale) << what << " at r/h = " << r / h;
  }
}
}  // namespace

TEST(Kernels, DerivativeMatchesFiniteDifference) {
  const double h = 0.02;
  check_derivative(k::BSpline<1>(h), "bspline 1D");
  check_derivative(k::BSpline<2>(h), "bspline 2D");
  check_derivative(k::BSpline<3>(h), "bspline 3D");
  check_derivative(k::CubicSpline<2>(h), "cubic 2D");
  check_derivative(k::CubicSpline<3>(h), "cubic 3D");
  check_derivative(k::Gauss<2>(h), "gauss 2D");
  check_derivative(k::SuperGauss<1>(h), "supergauss 1D");
  check_derivative(k::SuperGauss<2>(h), "supergauss 2D");
  check_derivative(k::SuperGauss<3>(h), "supergauss 3D");
  check_derivative(k::Exponential<2>(h), "exponential 2D");
  check_derivative(k::Wendland<1>(h), "wendland 1D");
  check_derivative(k::Wendland<2>(h), "wendland 2D");
  check_derivative(k::Wendland<3>(h), "wendland 3D");
  // W_gradient gives W and dW/dr / r to round-off.
  const k::Wendland<3> w(h);
  double wv, g;
  w.W_gradient(0.7 * h, wv, g);
  EXPECT_NEAR(wv, w.W(0.7 * h), 1e-12 * w.W(0.0));
  EXPECT_NEAR(g, w.dWdr(0.7 * h) / (0.7 * h), 1e-9 * std::abs(g));
}

TEST(Kernels, SignAndSupport) {
  const double h = 0.01;
  auto nonnegative = [&](const auto& kernel, const char* what) {
    const double R = kernel.support();
    for (int i = 0; i <= 1000; ++i) {
      const double r = 1.2 * R * i / 1000.0;
      EXPECT_GE(kernel.W(r), 0.0) << what << " r/h " << r / h;
      EXPECT_LE(kernel.dWdr(r), 0.0) << what << " r/h " << r / h;  // monotone
    }
  };
  nonnegative(k::BSpline<2>(h), "bspline");
  nonnegative(k::CubicSpline<2>(h), "cubic");
  nonnegative(k::Gauss<2>(h), "gauss");
  nonnegative(k::Exponential<2>(h), "exponential");
  nonnegative(k::Wendland<3>(h), "wendland");
  // The super Gauss kernel changes sign at s^2 = d/2 + 1 (a higher-order kernel).
  EXPECT_GT(k::SuperGauss<2>(h).W(1.41 * h), 0.0);
  EXPECT_LT(k::SuperGauss<2>(h).W(1.42 * h), 0.0);
  EXPECT_LT(k::SuperGauss<3>(h).W(1.59 * h), 0.0);
  EXPECT_GT(k::SuperGauss<3>(h).W(1.58 * h), 0.0);

  auto support = [&](const auto& kernel, double expect, const char* what) {
    EXPECT_DOUBLE_EQ(kernel.support(), expect * h) << what;
    EXPECT_NE(kernel.W(kernel.support() * (1 - 1e-6)), 0.0) << what;
    EXPECT_EQ(kernel.W(kernel.support()), 0.0) << what;
    EXPECT_EQ(kernel.W(kernel.support() * 1.5), 0.0) << what;
    EXPECT_EQ(kernel.dWdr(kernel.support() * 1.5), 0.0) << what;
  };
  support(k::BSpline<2>(h), 2.0, "bspline");
  support(k::CubicSpline<2>(h), 2.0, "cubic");
  support(k::Gauss<2>(h), 3.0, "gauss");
  support(k::SuperGauss<2>(h), 3.0, "supergauss");
  support(k::Exponential<2>(h), 12.0, "exponential");
  // B-spline: continuous value and slope at the joint r = h.
  const k::BSpline<2> b(h);
  EXPECT_NEAR(b.W(h * (1 - 1e-12)), b.W(h * (1 + 1e-12)), 1e-6 * b.W(h));
  EXPECT_NEAR(b.dWdr(h * (1 - 1e-12)), b.dWdr(h * (1 + 1e-12)), 1e-6 * std::abs(b.dWdr(h)));
}

TEST(Kernels, MakeKernelByName) {
  const std::string names = k::kernel_names();
  for (const char* name : {"bspline", "cubic", "gauss", "supergauss", "exponential", "wendland"}) {
    k::Kernel2 kernel;
    EXPECT_TRUE(k::make_kernel(name, 0.03, kernel)) << name;
    EXPECT_DOUBLE_EQ(k::h_of(kernel), 0.03) << name;
    EXPECT_STREQ(std::visit([](const auto& kk) { return kk.name(); }, kernel), name);
    EXPECT_NE(names.find(name), std::string::npos) << name;
  }
  k::Kernel2 kernel;
  EXPECT_DOUBLE_EQ(k::support_of(k::Kernel2(k::Gauss<2>(0.5))), 1.5);
  for (const char* bad : {"", "Bspline", "quintic", "gauss ", "spline"})
    EXPECT_FALSE(k::make_kernel(bad, 0.03, kernel)) << "'" << bad << "'";
}

TEST(Kernels, LatticeSumOfSquareLatticeIsNumberDensity) {
  // sum_j W(|x_i - x_j|) over a square lattice of spacing dx approximates 1 / dx^2 (the
  // integral of W is 1 and each lattice point stands for dx^2); with h = 1.2 dx the sum is
  // within a few percent.
  const double dx = 0.005, h = 1.2 * dx;
  for (const char* name : {"bspline", "cubic", "gauss", "supergauss", "exponential"}) {
    k::Kernel2 kernel;
    ASSERT_TRUE(k::make_kernel(name, h, kernel));
    double sum = 0.0;
    std::visit(
        [&](const auto& kk) {
          for (int a = -40; a <= 40; ++a)
            for (int b = -40; b <= 40; ++b) sum += kk.W(dx * std::sqrt(double(a * a + b * b)));
        },
        kernel);
    EXPECT_NEAR(sum * dx * dx, 1.0, 0.03) << name;
  }
}
