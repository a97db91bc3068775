// The 3D laws (Stress3 / Strain3): each reduces to its plane-strain 2D form for a plane
// increment, keeps its yield surface for full 3D increments, and the 3D Jaumann rotation keeps
// the invariants; Hooke's law in 3D by hand; the 3D artificial stress in the principal frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "sph/physics/artificial_stress_monaghan2000.h"
#include "sph/physics/drucker_prager.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/modified_cam_clay.h"
#include "sph/physics/stress3.h"

using namespace sph::physics;

namespace {

struct Lcg {
  std::uint64_t s = 987654321;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  }
};

// The 2D plane-strain state embedded in 3D: the 2D plane is x-y, zz out of plane.
Stress3 embed(const Stress2& s) { return {s.xx, s.yy, s.zz, s.xy, 0.0, 0.0}; }
Strain3 embed(const Strain2& e) { return {e.xx, e.yy, 0.0, e.xy, 0.0, 0.0}; }

void expect_same(const Stress3& a, const Stress2& b, double tol) {
  EXPECT_NEAR(a.xx, b.xx, tol);
  EXPECT_NEAR(a.yy, b.yy, tol);
  EXPECT_NEAR(a.zz, b.zz, tol);
  EXPECT_NEAR(a.xy, b.xy, tol);
  EXPECT_NEAR(a.xz, 0.0, tol);
  EXPECT_NEAR(a.yz, 0.0, tol);
}

}  // namespace

TEST(Stress3Laws, HookeByHand) {
  const ElasticModuli m = elastic_moduli(1.0e6, 0.25);   // lambda = G = 4e5 Pa
  ASSERT_NEAR(m.lambda, 4.0e5, 1e-6);
  ASSERT_NEAR(m.G, 4.0e5, 1e-6);
  // Uniaxial strain along z: szz = (lambda + 2G) e, sxx = syy = lambda e.
  const Stress3 s = hooke_increment(m, Strain3{0, 0, 1e-3, 0, 0, 0});
  EXPECT_NEAR(s.zz, 1.2e3, 1e-9);
  EXPECT_NEAR(s.xx, 4.0e2, 1e-9);
  EXPECT_NEAR(s.yy, 4.0e2, 1e-9);
  // Shear: sxz = 2 G exz, syz = 2 G eyz.
  const Stress3 t = hooke_increment(m, Strain3{0, 0, 0, 0, 1e-3, -2e-3});
  EXPECT_NEAR(t.xz, 8.0e2, 1e-9);
  EXPECT_NEAR(t.yz, -1.6e3, 1e-9);
  EXPECT_EQ(t.xx, 0.0);
}

TEST(Stress3Laws, PlaneIncrementsGiveThePlaneStrainLaw) {
  Lcg rng;
  const DruckerPrager dp = make_drucker_prager(1.0e7, 0.3, 30.0, 5.0e3, 10.0, 1.0e3);
  const CamClay cc = make_cam_clay(0.2, 0.05, 1.2, 0.3);
  const ElasticModuli el = elastic_moduli(1.0e7, 0.3);
  int plastic_dp = 0, plastic_cc = 0;
  for (int k = 0; k < 200; ++k) {
    const Stress2 s2{-5e4 + 2e4 * rng.next(), -5e4 + 2e4 * rng.next(), -5e4 + 2e4 * rng.next(),
                     1e4 * rng.next()};
    const Strain2 e2{2e-3 * rng.next(), 2e-3 * rng.next(), 2e-3 * rng.next()};
    expect_same(linear_elastic_update(el, embed(s2), embed(e2)),
                linear_elastic_update(el, s2, e2), 1e-9);
    const DPResult r2 = drucker_prager_update(dp, s2, e2);
    const DPResultOf<Stress3> r3 = drucker_prager_update(dp, embed(s2), embed(e2));
    expect_same(r3.stress, r2.stress, 1e-6);
    EXPECT_EQ(r3.kind, r2.kind);
    plastic_dp += r2.kind != DPReturn::Elastic;
    CamClayState c2 = cam_clay_initial_state(1e5, 1.5, 0.8);
    c2.stress = c2.stress + Stress2{0, 0, 0, 2e4 * rng.next()};
    CamClayStateOf<Stress3> c3{embed(c2.stress), c2.pc, c2.e};
    const CamClayResult q2 = modified_cam_clay_update(cc, c2, e2 * 5.0);
    const CamClayResultOf<Stress3> q3 = modified_cam_clay_update(cc, c3, embed(e2) * 5.0);
    expect_same(q3.state.stress, q2.state.stress, 1e-6);
    EXPECT_NEAR(q3.state.pc, q2.state.pc, 1e-6);
    EXPECT_NEAR(q3.state.e, q2.state.e, 1e-12);
    plastic_cc += q2.plastic;
  }
  EXPECT_GT(plastic_dp, 10);   // the comparison covers the return mapping
  EXPECT_GT(plastic_cc, 20);
}

TEST(Stress3Laws, FullIncrementsEndOnOrInsideTheSurfaces) {
  Lcg rng;
  const DruckerPrager dp = make_drucker_prager(1.0e7, 0.3, 35.0, 2.0e3, 0.0, 0.0);
  const CamClay cc = make_cam_clay(0.2, 0.05, 1.0, 0.3);
  int plastic = 0;
  for (int k = 0; k < 300; ++k) {
    const Stress3 s{-3e4, -3e4, -3e4, 0, 0, 0};
    const Strain3 e{3e-3 * rng.next(), 3e-3 * rng.next(), 3e-3 * rng.next(),
                    3e-3 * rng.next(), 3e-3 * rng.next(), 3e-3 * rng.next()};
    const DPResultOf<Stress3> r = drucker_prager_update(dp, s, e);
    EXPECT_LE(dp_yield(dp, r.stress), 1e-9 * dp_yield_scale(dp, r.stress));
    if (r.kind == DPReturn::Cone) {
      EXPECT_NEAR(dp_yield(dp, r.stress), 0.0, 1e-9 * dp_yield_scale(dp, r.stress));
      ++plastic;
    }
    EXPECT_LE(mean_stress(r.stress), dp.tension_cutoff + 1e-9);
    CamClayStateOf<Stress3> c{{-1e5, -1e5, -1e5, 0, 0, 0}, 1.2e5, 0.9};
    const CamClayResultOf<Stress3> q = modified_cam_clay_update(cc, c, e * 3.0);
    if (q.plastic) {
      EXPECT_NEAR(cam_clay_yield(cc, q.state.stress, q.state.pc) /
                      std::pow(cc.M * q.state.pc, 2), 0.0, 1e-8);
    }
  }
  EXPECT_GT(plastic, 50);
}

TEST(Stress3Laws, RotationKeepsInvariantsAndMatches2D) {
  Lcg rng;
  for (int k = 0; k < 100; ++k) {
    const Stress3 s{1e3 * rng.next(), 1e3 * rng.next(), 1e3 * rng.next(),
                    1e3 * rng.next(), 1e3 * rng.next(), 1e3 * rng.next()};
    VelocityGradient3 L;
    for (auto& row : L.a)
      for (double& v : row) v = 2.0 * rng.next();
    const double dt = 0.3;
    const Stress3 r = rotate_exact(s, L, dt);
    EXPECT_NEAR(trace(r), trace(s), 1e-9);
    EXPECT_NEAR(contract(r), contract(s), 1e-6);
    // det is kept too (all three invariants).
    auto det = [](const Stress3& t) {
      return t.xx * (t.yy * t.zz - t.yz * t.yz) - t.xy * (t.xy * t.zz - t.yz * t.xz) +
             t.xz * (t.xy * t.yz - t.yy * t.xz);
    };
    EXPECT_NEAR(det(r), det(s), 1e-9 * std::fabs(det(s)) + 1e-3);
    // For small steps the exact rotation agrees with the explicit rate to second order.
    const double small = 1e-5;
    const Stress3 a = rotate_exact(s, L, small), b = rotate_explicit(s, L, small);
    EXPECT_NEAR(a.xz, b.xz, 1e-6);
    EXPECT_NEAR(a.xx, b.xx, 1e-6);
  }
  // A spin about z acts on the x-y components as the 2D rotation does; szz is untouched.
  VelocityGradient3 L;
  L.a[0][1] = 0.7;
  L.a[1][0] = -0.2;
  VelocityGradient L2{0.0, 0.7, -0.2, 0.0};
  const Stress2 s2{100.0, -50.0, 20.0, 30.0};
  expect_same(rotate_exact(embed(s2), L, 0.9), rotate_exact(s2, spin(L2), 0.9), 1e-9);
  expect_same(jaumann_rotation_rate(embed(s2), L), jaumann_rotation_rate(s2, spin(L2)), 1e-9);
}

TEST(Stress3Laws, ArtificialStressInThePrincipalFrame) {
  // A plane stress state in x-y: the 3D term equals the 2D one, with nothing along z.
  const double rho = 1000.0, eps = 0.3;
  const StressTerm2 r2 = artificial_stress_tensor(eps, 2e3, -1e3, 1.5e3, rho);
  const Stress3 r3 = artificial_stress_tensor(eps, Stress3{2e3, -1e3, 0.0, 1.5e3, 0, 0}, rho);
  EXPECT_NEAR(r3.xx, r2.xx, 1e-12);
  EXPECT_NEAR(r3.yy, r2.yy, 1e-12);
  EXPECT_NEAR(r3.xy, r2.xy, 1e-12);
  EXPECT_NEAR(r3.zz, 0.0, 1e-12);
  // Uniaxial tension along z: R_zz = -eps szz / rho^2, the rest zero; compression: no term.
  const Stress3 t = artificial_stress_tensor(eps, Stress3{0, 0, 4e3, 0, 0, 0}, rho);
  EXPECT_NEAR(t.zz, -eps * 4e3 / (rho * rho), 1e-15);
  EXPECT_NEAR(t.xx, 0.0, 1e-15);
  const Stress3 c = artificial_stress_tensor(eps, Stress3{-1e3, -2e3, -3e3, 100, 50, 20}, rho);
  EXPECT_EQ(c.xx, 0.0);
  EXPECT_EQ(c.xz, 0.0);
}
