// The Biot drag (book eqs. 6.6-6.7) between the two phases' Shepard averages, by backward
// Euler: the two-body step exact, momentum kept to round-off, no drag between phases that move
// together, a steady seepage at its Darcy value, and no step too large.
#include "sph/physics/drag_biot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/kernels/kernels.h"
#include "sph/neighbors/cell_search.h"

namespace ph = sph::physics;
using sph::Vec2;
using sph::neighbors::PairList;

namespace {
// The drag's three pair lists from the pairs of `all`: soil-water (`cross`), water-water and
// soil-soil, by phase (1 water, 2 soil).
void split(const PairList& all, const std::vector<char>& phase, PairList& cross, PairList& water,
           PairList& soil) {
  const int n = all.size();
  for (PairList* l : {&cross, &water, &soil}) {
    *l = PairList{};
    l->offset.assign(n + 1, 0);
    l->W0 = all.W0;
  }
  for (int i = 0; i < n; ++i) {
    for (int k = all.offset[i]; k < all.offset[i + 1]; ++k) {
      const int j = all.j[k];
      PairList& l = phase[i] != phase[j] ? cross : (phase[i] == 2 ? soil : water);
      l.j.push_back(j);
      l.W.push_back(all.W[k]);
      l.r.push_back(all.r[k]);
      l.rij.push_back(all.rij[k]);
      l.gradW.push_back(all.gradW[k]);
    }
    for (PairList* l : {&cross, &water, &soil}) l->offset[i + 1] = static_cast<int>(l->j.size());
  }
}

// Particles 0..n-1 soil, n..2n-1 water; every pair of particles with the kernel value w (and
// W(0) = w).
void all_pairs(int n, double w, std::vector<char>& phase, PairList& cross, PairList& water,
               PairList& soil) {
  PairList all;
  all.offset.assign(2 * n + 1, 0);
  all.W0 = w;
  phase.assign(2 * n, 1);
  for (int i = 0; i < n; ++i) phase[i] = 2;
  for (int i = 0; i < 2 * n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      if (j == i) continue;
      all.j.push_back(j);
      all.W.push_back(w);
      all.r.push_back(0.0);
      all.rij.push_back({});
      all.gradW.push_back({});
    }
    all.offset[i + 1] = static_cast<int>(all.j.size());
  }
  split(all, phase, cross, water, soil);
}
}  // namespace

TEST(BiotDrag, TwoParticlesTakeTheBackwardEulerStep) {
  PairList cross, water, soil;
  std::vector<char> phase;
  all_pairs(1, 2.0, phase, cross, water, soil);
  const std::vector<double> im{1.0 / 3.0, 1.0}, vol{0.5, 0.25};   // m = 3 and 1
  std::vector<Vec2> v{{0.0, 0.0}, {1.0, -2.0}};
  const double C = 4.0, dt = 0.3;
  ph::BiotDragWork<Vec2> work;
  ph::apply_biot_drag(cross, water, soil, phase, im, vol, C, 100.0, dt, v, work);
  // Each point has one particle of each phase: delta = +-(v_w - v_s) whatever theta. The
  // soil point weighs V_s min(1, 0.25 / 0.5) / 2, the water point V_w min(1, 0.5 / 0.25) / 2.
  const double c = C * (0.5 * 0.25 + 0.25 * 0.5);
  const double decay = 1.0 / (1.0 + c * (1.0 / 3.0 + 1.0) * dt);
  EXPECT_NEAR(v[1].x - v[0].x, 1.0 * decay, 1e-12);
  EXPECT_NEAR(v[1].y - v[0].y, -2.0 * decay, 1e-12);
  EXPECT_NEAR(3.0 * v[0].x + v[1].x, 1.0, 1e-15);   // momentum
  EXPECT_NEAR(3.0 * v[0].y + v[1].y, -2.0, 1e-15);
}

TEST(BiotDrag, KeepsMomentumToRoundOffAndStaysBoundedAtAnyStiffness) {
  const int n = 20;
  PairList cross, water, soil;
  std::vector<char> phase;
  all_pairs(n, 1.3, phase, cross, water, soil);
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
    const ph::DragSolve solve =
        ph::apply_biot_drag(cross, water, soil, phase, im, vol, C, C * 1e-3, 1e-3, v, work);
    EXPECT_LE(solve.residual, 1e-8) << "C " << C;
    Vec2 p1;
    double vmax1 = 0.0;
    for (int i = 0; i < 2 * n; ++i) p1 += v[i] * m[i], vmax1 = std::max(vmax1, norm(v[i]));
    EXPECT_NEAR(p1.x, p0.x, 1e-13) << "C " << C;
    EXPECT_NEAR(p1.y, p0.y, 1e-13) << "C " << C;
    EXPECT_LE(vmax1, vmax0 * (1 + 1e-6)) << "C " << C;   // a relaxation never overshoots
  }
}

TEST(BiotDrag, PhasesMovingTogetherAreNotBrakedByTheKernelSmoothing) {
  // Water and soil on the same lattice with one curved velocity field (a shear flow with
  // curvature): the pair form C V_i V_j W_ij (v_j - v_i) would brake it as a viscosity
  // C kappa h^2 / 2; the Shepard averages of both phases agree, and nothing changes.
  const double dx = 0.01;
  std::vector<Vec2> x;
  for (int phase = 0; phase < 2; ++phase)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) x.push_back({(i + 0.5) * dx, (j + 0.5) * dx});
  const int n = static_cast<int>(x.size()), half = n / 2;
  sph::kernels::Kernel2 kernel;
  sph::kernels::make_kernel("cubic", 1.2 * dx, kernel);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(x, sph::kernels::support_of(kernel), rows);
  PairList all, cross, water, soil;
  sph::neighbors::build_pairs(x, rows, kernel, all);
  std::vector<char> phase(n, 1);
  for (int i = 0; i < half; ++i) phase[i] = 2;
  split(all, phase, cross, water, soil);
  const std::vector<double> im(n, 1.0 / (1000 * dx * dx)), vol(n, dx * dx);
  std::vector<Vec2> v(n);
  for (int i = 0; i < n; ++i) v[i] = {40.0 * x[i].y * x[i].y, 3.0 * x[i].x * x[i].y};
  const std::vector<Vec2> v0 = v;
  // The kernel's smoothing error of the field, |v_i - v~own(x_i)|: what the old pair form's
  // drag took away from such a field at a stiff step (its spurious viscosity).
  double smoothing = 0.0;
  for (int i = 0; i < n; ++i) {
    double sw = all.W0 * vol[i];
    Vec2 sv = v0[i] * (all.W0 * vol[i]);
    const PairList& own = phase[i] == 2 ? soil : water;
    for (int k = own.offset[i]; k < own.offset[i + 1]; ++k) {
      sw += vol[own.j[k]] * own.W[k];
      sv += v0[own.j[k]] * (vol[own.j[k]] * own.W[k]);
    }
    smoothing = std::max(smoothing, norm(v0[i] - sv / sw));
  }
  ASSERT_GT(smoothing, 1e-4);
  for (double C : {1e6, 1e10}) {   // k = 1e-3 and 1e-7 m/s
    v = v0;
    ph::BiotDragWork<Vec2> work;
    const double lambda_dt = C * 1e-3 * 2.0 / 1000.0;
    ph::apply_biot_drag(cross, water, soil, phase, im, vol, C, lambda_dt, 1e-3, v, work);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, norm(v[i] - v0[i]));
    // Only the own values' share, (1 - theta)^2 lambda dt = 0.2, of the smoothing error.
    EXPECT_LT(worst, 0.15 * smoothing) << "C " << C;
  }
  // A relative velocity, by contrast, is taken away.
  v = v0;
  for (int i = half; i < n; ++i) v[i].x += 0.01;
  ph::BiotDragWork<Vec2> work;
  ph::apply_biot_drag(cross, water, soil, phase, im, vol, 1e10, 2e4, 1e-3, v, work);
  for (int i = half; i < n; ++i) EXPECT_NEAR(v[i].x - v[i - half].x, 0.0, 1e-5);   // 1e-3 of it
}

TEST(BiotDrag, AKickThenTheDragHoldsASteadySeepageAtItsDarcyValue) {
  // Water particles driven by a uniform acceleration a through soil held by a large mass:
  // kick a dt, then the drag, step after step, must settle at v = a m_w / (C V phi), at any
  // lambda dt (the pair-by-pair exponential gave (a dt / 2) coth(lambda dt / 2) for half steps,
  // 1.56 times too fast at lambda dt 2.75).
  const int n = 6;
  PairList cross, water, soil;
  std::vector<char> phase;
  all_pairs(n, 1.0, phase, cross, water, soil);
  std::vector<double> im(2 * n), vol(2 * n, 0.1);
  const double mw = 0.02;
  for (int i = 0; i < 2 * n; ++i) im[i] = i < n ? 1e-12 : 1.0 / mw;
  const double C = 50.0, a = 0.7;
  const double lambda = C * 0.1 / mw;   // phi = 1/2 at each phase's points: W0 = W
  for (double dt : {1e-3, 0.05, 2.0}) {
    std::vector<Vec2> v(2 * n);
    ph::BiotDragWork<Vec2> work;
    for (int step = 0; step < 400; ++step) {
      for (int i = n; i < 2 * n; ++i) v[i].x += a * dt;
      ph::apply_biot_drag(cross, water, soil, phase, im, vol, C, lambda * dt, dt, v, work);
    }
    for (int i = n; i < 2 * n; ++i)
      EXPECT_NEAR(v[i].x / (a / lambda), 1.0, 2e-6) << "lambda dt " << lambda * dt;
  }
}
