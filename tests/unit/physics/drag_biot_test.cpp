// The Biot drag (book eqs. 6.6-6.7) by backward Euler: momentum kept to round-off, the
// two-body step exact, a steady seepage at its Darcy value, and no step too large.
#include "sph/physics/drag_biot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ph = sph::physics;
using sph::Vec2;

namespace {
// Particles 0..n-1 soil, n..2n-1 water, every soil particle paired with every water one.
sph::neighbors::PairList all_pairs(int n, double w) {
  sph::neighbors::PairList p;
  p.offset.assign(2 * n + 1, 0);
  for (int i = 0; i < 2 * n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      if ((i < n) == (j < n)) continue;
      p.j.push_back(j);
      p.W.push_back(w);
      p.r.push_back(0.0);
      p.rij.push_back({});
      p.gradW.push_back({});
    }
    p.offset[i + 1] = static_cast<int>(p.j.size());
  }
  return p;
}
}  // namespace

TEST(BiotDrag, TwoParticlesTakeTheBackwardEulerStep) {
  const auto pairs = all_pairs(1, 2.0);
  std::vector<char> soil{1, 0};
  std::vector<double> m{1.0 / 3.0, 1.0}, vol{0.5, 0.25};   // inverse masses: m = 3 and 1
  std::vector<Vec2> v{{0.0, 0.0}, {1.0, -2.0}};
  const double C = 4.0, dt = 0.3;
  ph::BiotDragWork<Vec2> work;
  ph::apply_biot_drag(pairs, soil, m, vol, C, dt, v, work);
  const double c = C * 0.5 * 0.25 * 2.0;
  const double decay = 1.0 / (1.0 + c * (1.0 / 3.0 + 1.0) * dt);
  EXPECT_NEAR(v[1].x - v[0].x, 1.0 * decay, 1e-15);
  EXPECT_NEAR(v[1].y - v[0].y, -2.0 * decay, 1e-15);
  EXPECT_NEAR(3.0 * v[0].x + v[1].x, 1.0, 1e-15);   // momentum
  EXPECT_NEAR(3.0 * v[0].y + v[1].y, -2.0, 1e-15);
}

TEST(BiotDrag, KeepsMomentumToRoundOffAndStaysBoundedAtAnyStiffness) {
  const int n = 20;
  const auto pairs = all_pairs(n, 1.3);
  std::vector<char> soil(2 * n, 0);
  for (int i = 0; i < n; ++i) soil[i] = 1;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> m(2 * n), im(2 * n), vol(2 * n, 1e-4);
  for (int i = 0; i < 2 * n; ++i) m[i] = 0.05 + 0.1 * (u(rng) + 1.0), im[i] = 1.0 / m[i];
  for (double C : {1.0, 1e4, 1e9, 1e15}) {   // k from 1e-1 to 1e-13 m/s, roughly
    std::vector<Vec2> v(2 * n);
    for (auto& x : v) x = {u(rng), u(rng)};
    Vec2 p0;
    double vmax0 = 0.0;
    for (int i = 0; i < 2 * n; ++i) p0 += v[i] * m[i], vmax0 = std::max(vmax0, norm(v[i]));
    ph::BiotDragWork<Vec2> work;
    const ph::DragSolve solve = ph::apply_biot_drag(pairs, soil, im, vol, C, 1e-3, v, work);
    EXPECT_LE(solve.residual, 1e-10) << "C " << C;
    Vec2 p1;
    double vmax1 = 0.0;
    for (int i = 0; i < 2 * n; ++i) p1 += v[i] * m[i], vmax1 = std::max(vmax1, norm(v[i]));
    EXPECT_NEAR(p1.x, p0.x, 1e-14) << "C " << C;
    EXPECT_NEAR(p1.y, p0.y, 1e-14) << "C " << C;
    EXPECT_LE(vmax1, vmax0 * (1 + 1e-12)) << "C " << C;   // a relaxation never overshoots
  }
}

TEST(BiotDrag, AFixedSoilParticleTakesNoImpulse) {
  const auto pairs = all_pairs(1, 2.0);
  std::vector<char> soil{1, 0};
  std::vector<double> im{0.0, 1.0}, vol{0.5, 0.25};
  std::vector<Vec2> v{{0.0, 0.0}, {1.0, 0.0}};
  ph::BiotDragWork<Vec2> work;
  ph::apply_biot_drag(pairs, soil, im, vol, 4.0, 0.3, v, work);
  EXPECT_EQ(v[0].x, 0.0);
  EXPECT_NEAR(v[1].x, 1.0 / (1.0 + 4.0 * 0.5 * 0.25 * 2.0 * 0.3), 1e-15);
}

TEST(BiotDrag, AKickThenTheDragHoldsASteadySeepageAtItsDarcyValue) {
  // Water particles driven by a uniform acceleration a through soil held by a large mass:
  // kick a dt, then the drag, step after step, must settle at v = a / lambda, lambda the sum
  // of c_ij / m_i over the particle's pairs, at any lambda dt (the pair-by-pair exponential
  // gave (a dt / 2) coth(lambda dt / 2) for half steps, 1.56 times too fast at lambda dt 2.75).
  const int n = 6;
  const auto pairs = all_pairs(n, 1.0);
  std::vector<char> soil(2 * n, 0);
  for (int i = 0; i < n; ++i) soil[i] = 1;
  std::vector<double> im(2 * n), vol(2 * n, 0.1);
  for (int i = 0; i < 2 * n; ++i) im[i] = i < n ? 1e-12 : 1.0 / 0.02;
  const double C = 50.0, a = 0.7;
  const double lambda = C * 0.1 * 0.1 * 1.0 * n * im[n];   // per water particle
  for (double dt : {1e-3, 0.05, 2.0}) {
    std::vector<Vec2> v(2 * n);
    ph::BiotDragWork<Vec2> work;
    for (int step = 0; step < 400; ++step) {
      for (int i = n; i < 2 * n; ++i) v[i].x += a * dt;
      ph::apply_biot_drag(pairs, soil, im, vol, C, dt, v, work);
    }
    for (int i = n; i < 2 * n; ++i)
      EXPECT_NEAR(v[i].x / (a / lambda), 1.0, 2e-6) << "lambda dt " << lambda * dt;
  }
}
