// validate_ep: the validation measures of the elasto-plastic scenes (docs/validation-ep.md).
//   validate_ep shear-elastic DIR  tau(gamma) at the tracked point against Hooke (eq. 4.15) and
//                                  the exact Jaumann solution sxy = G sin g, sxx = G (1 - cos g)
//   validate_ep shear-mcc DIR      tau-gamma and p-q against the same law at one material point
//                                  and the closed-form undrained critical state
//   validate_ep plate DIR          period of the tip against thin-plate theory (3D: beam theory)
//   validate_ep bar DIR            period of the tip's axial motion against the clamped-free
//                                  bar (Rayleigh-Love; 2D: a plane-strain strip)
//   validate_ep column DIR         final runout and height against Lube et al. (2005); with
//                                  --axisymmetric, a revolved 3D column against Lube (2004)
// DIR holds 2.dat, STEP.DAT and MOVE.MGF of a run. Measures go to stdout ('name value' rows);
// --series FILE writes the compared curves; --max-error E makes the exit status 3 when the
// main error (the last row) exceeds E.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sph/analysis/curve_error.h"
#include "sph/analysis/ep_measures.h"
#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/atomic_file.h"
#include "sph/io/column_table.h"
#include "sph/io/parameters_file.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/modified_cam_clay.h"

namespace {

namespace an = sph::analysis;

int verdict(double error, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", 0.0);
  cli.finish();
  if (bound > 0 && !(error <= bound)) {
    std::fprintf(stderr, "validate_ep: error %g above the bound %g\n", error, bound);
    return 3;
  }
  return 0;
}

int shear_elastic(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double G = sph::physics::elastic_moduli(par.young, par.poisson).G;
  const an::StressPath sp = an::read_stress_path(dir + "/STEP.DAT");
  const double small = cli.get_double("--small", 0.1);
  double hooke = 0.0, exact_xy = 0.0, exact_xx = 0.0, gmax = 0.0;
  int nh = 0;
  for (std::size_t k = 0; k < sp.gamma.size(); ++k) {
    const double g = sp.gamma[k];
    gmax = std::max(gmax, g);
    if (g > 0.005 && g <= small) {
      hooke += std::fabs(sp.sxy[k] - G * g) / (G * g);
      ++nh;
    }
    exact_xy = std::max(exact_xy, std::fabs(sp.sxy[k] - G * std::sin(g)) / G);
    exact_xx = std::max(exact_xx, std::max(std::fabs(sp.sxx[k] - G * (1 - std::cos(g))),
                                           std::fabs(sp.syy[k] + G * (1 - std::cos(g)))) / G);
  }
  hooke = nh ? hooke / nh : 0.0;
  if (cli.has("--series")) {
    sph::io::AtomicFile f(cli.get("--series"));
    f.stream() << "# validate_ep shear-elastic " << dir
               << "\n# columns: gamma[-] sxy[Pa] sxx[Pa] syy[Pa] hooke[Pa] exact_sxy[Pa] "
                  "exact_sxx[Pa]\n";
    for (std::size_t k = 0; k < sp.gamma.size(); ++k) {
      const double g = sp.gamma[k];
      f.stream() << g << " " << sp.sxy[k] << " " << sp.sxx[k] << " " << sp.syy[k] << " "
                 << G * g << " " << G * std::sin(g) << " " << G * (1 - std::cos(g)) << "\n";
    }
    f.commit();
  }
  const double rate = cli.get_double("--rate", 0.1);
  const double gamma_frame = rate * sp.time.back();
  std::printf("# elastic simple shear, G = %.6g Pa; gamma = 2 exy at the tracked point\n", G);
  std::printf("# columns: measure value\n");
  std::printf("G_Pa %.6g\n", G);
  std::printf("gamma_final %.5f\n", gmax);
  std::printf("gamma_frame %.5f\n", gamma_frame);
  std::printf("strain_error_vs_frame %.5f\n", gamma_frame > 0 ? std::fabs(gmax - gamma_frame) / gamma_frame : 0.0);
  std::printf("exact_sxx_max_error_over_G %.5f\n", exact_xx);
  std::printf("exact_sxy_max_error_over_G %.5f\n", exact_xy);
  std::printf("hooke_mean_rel_error %.5f\n", hooke);
  return verdict(std::max(hooke, exact_xy), cli);
}

int shear_mcc(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const an::StressPath sp = an::read_stress_path(dir + "/STEP.DAT");
  const double gmax = *std::max_element(sp.gamma.begin(), sp.gamma.end());
  const an::StressPath pt = an::simple_shear_cam_clay(par, gmax, 4000);
  const sph::physics::CamClay m =
      sph::physics::make_cam_clay(par.mcc_lambda, par.mcc_kappa, par.mcc_M, par.poisson);
  const double pf = sph::physics::cam_clay_undrained_critical_p(m, par.mcc_p0, par.mcc_ocr * par.mcc_p0);
  const double qf = par.mcc_M * pf;
  // tau-gamma and p-q against the point: RMS difference over the SPH samples, relative to
  // the critical-state tau and p0.
  double tau_rms = 0.0, p_rms = 0.0, q_rms = 0.0, tau_ref = 0.0;
  for (double t : pt.sxy) tau_ref = std::max(tau_ref, std::fabs(t));
  for (std::size_t k = 0; k < sp.gamma.size(); ++k) {
    const double g = sp.gamma[k];
    tau_rms += std::pow(sp.sxy[k] - an::interpolate(pt.gamma, pt.sxy, g), 2);
    p_rms += std::pow(sp.p[k] - an::interpolate(pt.gamma, pt.p, g), 2);
    q_rms += std::pow(sp.q[k] - an::interpolate(pt.gamma, pt.q, g), 2);
  }
  const double n = static_cast<double>(sp.gamma.size());
  tau_rms = std::sqrt(tau_rms / n) / tau_ref;
  p_rms = std::sqrt(p_rms / n) / par.mcc_p0;
  q_rms = std::sqrt(q_rms / n) / qf;
  const double p_end = sp.p.back(), q_end = sp.q.back();
  if (cli.has("--series")) {
    sph::io::AtomicFile f(cli.get("--series"));
    f.stream() << "# validate_ep shear-mcc " << dir
               << "\n# columns: gamma[-] tau_sph[Pa] p_sph[Pa] q_sph[Pa] tau_point[Pa] "
                  "p_point[Pa] q_point[Pa]\n";
    for (std::size_t k = 0; k < sp.gamma.size(); ++k) {
      const double g = sp.gamma[k];
      f.stream() << g << " " << sp.sxy[k] << " " << sp.p[k] << " " << sp.q[k] << " "
                 << an::interpolate(pt.gamma, pt.sxy, g) << " "
                 << an::interpolate(pt.gamma, pt.p, g) << " "
                 << an::interpolate(pt.gamma, pt.q, g) << "\n";
    }
    f.stream() << "# critical state p_f " << pf << " q_f " << qf << "\n";
    f.commit();
  }
  const double ep = std::fabs(p_end - pf) / pf, eq = std::fabs(q_end - qf) / qf;
  std::printf("# undrained simple shear, Modified Cam-Clay, OCR %g\n", par.mcc_ocr);
  std::printf("# columns: measure value\n");
  std::printf("gamma_final %.5f\n", gmax);
  std::printf("p_final_Pa %.6g\n", p_end);
  std::printf("q_final_Pa %.6g\n", q_end);
  std::printf("p_critical_closed_form_Pa %.6g\n", pf);
  std::printf("q_critical_closed_form_Pa %.6g\n", qf);
  std::printf("p_point_final_Pa %.6g\n", pt.p.back());
  std::printf("q_point_final_Pa %.6g\n", pt.q.back());
  std::printf("tau_rms_vs_point_over_tau_max %.5f\n", tau_rms);
  std::printf("p_rms_vs_point_over_p0 %.5f\n", p_rms);
  std::printf("q_rms_vs_point_over_qf %.5f\n", q_rms);
  std::printf("p_critical_rel_error %.5f\n", ep);
  std::printf("q_critical_rel_error %.5f\n", eq);
  const double main_error = std::max({tau_rms, p_rms, q_rms, ep, eq});
  std::printf("max_error %.5f\n", main_error);
  return verdict(main_error, cli);
}

// The time history of one STEP.DAT column for the first tracked particle.
void first_track_series(const std::string& dir, const char* column, std::vector<double>& time,
                        std::vector<double>& value) {
  sph::io::ColumnTable t(dir + "/STEP.DAT");
  const int ct = t.require("time"), cv = t.require(column), cid = t.require("id");
  int id = 0;
  for (const auto& b : t.blocks())
    for (const auto& r : b.rows) {
      if (id == 0) id = static_cast<int>(r[cid]);
      if (static_cast<int>(r[cid]) != id) continue;
      time.push_back(r[ct]);
      value.push_back(r[cv]);
    }
}

// With --series FILE: the time history as two columns, time and `column`.
void write_series(sph::cli::Parser& cli, const std::string& what, const char* column,
                  const std::vector<double>& time, const std::vector<double>& value) {
  if (!cli.has("--series")) return;
  sph::io::AtomicFile f(cli.get("--series"));
  f.stream() << "# validate_ep " << what << "\n# columns: time[s] " << column << "\n";
  for (std::size_t k = 0; k < time.size(); ++k) f.stream() << time[k] << " " << value[k] << "\n";
  f.commit();
}

// The rows of an oscillation's period against theory, the main error (the relative period
// error) last, and the verdict on it.
int period_report(sph::cli::Parser& cli, std::size_t crossings, double amplitude,
                  double period_theory, double period) {
  const double signed_error = period > 0 ? (period - period_theory) / period_theory : 1.0;
  const double err = std::fabs(signed_error);
  std::printf("crossings %zu\n", crossings);
  std::printf("tip_amplitude_m %.5g\n", amplitude);
  std::printf("period_theory_s %.5g\n", period_theory);
  std::printf("period_sph_s %.5g\n", period);
  std::printf("period_signed_error %.5f\n", signed_error);
  std::printf("period_rel_error %.5f\n", err);
  return verdict(err, cli);
}

int plate(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double L = cli.get_double("--length", 0.2), H = cli.get_double("--thickness", 0.02);
  // 3D: the plate extruded across y is a beam of width W with free sides, bending in z.
  const bool beam = par.dimension == 3;
  std::vector<double> time, uy;
  first_track_series(dir, beam ? "uz" : "uy", time, uy);
  const auto c = an::mean_crossings(time, uy);
  const double T = an::period_from_crossings(c);
  const double omega = beam ? an::beam_omega(par.young, par.density, L, H)
                            : an::plate_omega(par.young, par.poisson, par.density, L, H);
  const double Tth = 2.0 * 3.14159265358979323846 / omega;
  const double amp = uy.empty() ? 0.0 : *std::max_element(uy.begin(), uy.end());
  write_series(cli, "plate " + dir, beam ? "uz_tip[m]" : "uy_tip[m]", time, uy);
  if (beam)
    std::printf("# oscillating beam (3D) L = %g m, H = %g m; theory omega^2 = E H^2 k^4/(12 rho)\n", L, H);
  else
    std::printf("# oscillating plate L = %g m, H = %g m; theory omega^2 = E H^2 k^4/(12 rho (1-nu^2))\n", L, H);
  std::printf("# columns: measure value\n");
  return period_report(cli, c.size(), amp, Tth, T);
}

// The first longitudinal mode of a clamped-free bar (data/elastic-bar-3d): the period of the
// tracked tip's u_x against an::bar_omega.
int bar(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double L = cli.get_double("--length", 0.2), H = cli.get_double("--thickness", 0.02);
  const double W = cli.get_double("--width", H);
  const bool plane_strain = par.dimension != 3;
  std::vector<double> time, ux;
  first_track_series(dir, "ux", time, ux);
  const auto c = an::mean_crossings(time, ux);
  const double T = an::period_from_crossings(c);
  const double pi = 3.14159265358979323846;
  const double omega =
      an::bar_omega(par.young, par.poisson, par.density, L, H, W, plane_strain);
  const double Tth = 2.0 * pi / omega;
  const double stiffening = plane_strain ? 1.0 - par.poisson * par.poisson : 1.0;
  const double T1d = 4.0 * L / std::sqrt(par.young / (par.density * stiffening));
  double amp = 0.0;
  for (double u : ux) amp = std::max(amp, std::fabs(u));
  write_series(cli, "bar " + dir, "ux_tip[m]", time, ux);
  std::printf("# bar in its first axial mode (%s) L = %g m, section %g x %g m; theory "
              "omega^2 = c^2 k^2 / (1 + nu^2 k^2 r^2), k = pi/(2L)\n",
              plane_strain ? "2D, plane strain" : "3D", L, W, H);
  std::printf("# columns: measure value\n");
  std::printf("period_one_dimensional_s %.5g\n", T1d);
  return period_report(cli, c.size(), amp, Tth, T);
}

int column(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double L0 = cli.get_double("--length", 0.2), H0 = cli.get_double("--height", 0.1);
  // --axisymmetric: a 3D column turned about x = y = 0 (data/column-axisymmetric); L0 is its
  // radius and the deposit is measured in rings.
  const bool axi = cli.has("--axisymmetric");
  if (axi && par.dimension != 3)
    throw sph::InputError({dir + "/2.dat", 0, "NDIM"}, "--axisymmetric needs a 3D run");
  const an::Deposit d = axi ? an::final_deposit_radial(dir + "/MOVE.MGF", par.spacing, 2)
                            : an::final_deposit(dir + "/MOVE.MGF", par.spacing, 0.0, 2);
  // Lube et al. (2005) / Lajeunesse et al. (2005), 2D columns of aspect a < 2.3 (planar
  // runout): (L_inf - L0) / L0 = 1.2 a; the summit is not lowered for a below ~0.7.
  // Lube et al. (2004), axisymmetric columns of a < 1.7: (r_inf - r0) / r0 = 1.24 a.
  const double a = H0 / L0;
  const double Lref = L0 * (1.0 + (axi ? 1.24 : 1.2) * a);
  sph::io::ColumnTable t(dir + "/MOVE.MGF");
  const int cpm = t.require("pmat"), cvx = t.require("vx"), cvy = t.require("vy");
  const int cvz = axi ? t.require("vz") : -1;
  double vmax = 0.0;
  for (const auto& r : t.blocks().back().rows)
    if (r[cpm] != 0)
      vmax = std::max(vmax, std::sqrt(r[cvx] * r[cvx] + r[cvy] * r[cvy] +
                                      (axi ? r[cvz] * r[cvz] : 0.0)));
  if (cli.has("--series")) {
    sph::io::AtomicFile f(cli.get("--series"));
    f.stream() << "# validate_ep column " << dir << "\n# columns: x[m] height[m]\n";
    for (std::size_t k = 0; k < d.x.size(); ++k) f.stream() << d.x[k] << " " << d.height[k] << "\n";
    f.commit();
  }
  // A toe that does not depend on the spacing: the largest x where the deposit is at least a
  // tenth of the initial height thick (the layered toe above is a thinner layer at finer dx).
  double toe_fixed = 0.0;
  for (std::size_t k = 0; k < d.x.size(); ++k)
    if (d.height[k] >= 0.1 * H0) toe_fixed = d.x[k] + 0.5 * par.spacing;
  // The main measure: the 2D toe two layers deep (as the book's figures read it); the
  // axisymmetric toe a tenth of H0 thick, since a revolved column at 1 cm is five layers high
  // and two layers there are 40 % of H0 (both are printed).
  const double err = std::fabs((axi ? toe_fixed : d.toe) - Lref) / Lref;
  if (axi)
    std::printf("# axisymmetric column collapse r0 = %g m, H0 = %g m, a = %g; reference r_inf = r0 (1 + 1.24 a)\n", L0, H0, a);
  else
    std::printf("# column collapse L0 = %g m, H0 = %g m, a = %g; reference L_inf = L0 (1 + 1.2 a)\n", L0, H0, a);
  std::printf("# columns: measure value\n");
  std::printf("final_max_velocity_m_s %.4g\n", vmax);
  std::printf("front_particle_m %.5g\n", d.front);
  std::printf("height_at_wall_m %.5g\n", d.height_at_wall);
  std::printf("height_at_wall_rel_error %.5f\n", std::fabs(d.height_at_wall - H0) / H0);
  std::printf("runout_reference_m %.5g\n", Lref);
  std::printf("runout_toe_m %.5g\n", d.toe);
  std::printf("runout_toe_tenth_height_m %.5g\n", toe_fixed);
  if (axi) {
    std::printf("runout_toe_two_layers_rel_error %.5f\n", std::fabs(d.toe - Lref) / Lref);
    std::printf("runout_front_particle_rel_error %.5f\n", std::fabs(d.front - Lref) / Lref);
  }
  std::printf("runout_rel_error %.5f\n", err);
  return verdict(err, cli);
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "validate_ep", "shear-elastic|shear-mcc|plate|bar|column DIR [options]",
      "Validation measures of an elasto-plastic run in DIR (2.dat, STEP.DAT, MOVE.MGF).",
      {{"--series", "", "FILE", "write the compared curves to FILE"},
       {"--max-error", "", "E", "exit status 3 when the main error exceeds E"},
       {"--small", "", "G", "shear-elastic: largest gamma of the small-strain (Hooke) check (0.1)"},
       {"--rate", "", "R", "shear-elastic: frame shear rate [1/s] (0.1)"},
       {"--length", "", "L", "plate, bar / column: its length, or the column length L0 [m] (0.2)"},
       {"--thickness", "", "H", "plate, bar: thickness [m] (0.02)"},
       {"--width", "", "W", "bar (3D): width across y [m] (the thickness)"},
       {"--height", "", "H0", "column: initial height [m] (0.1)"},
       {"--axisymmetric", "", "", "column: a 3D column turned about x = y = 0; --length is its radius"}},
      2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) {
    cli.problem("expected a case (shear-elastic, shear-mcc, plate, bar, column) and a run folder");
    cli.finish();
  }
  const std::string what = cli.positional()[0], dir = cli.positional()[1];
  if (what == "shear-elastic") return shear_elastic(dir, cli);
  if (what == "shear-mcc") return shear_mcc(dir, cli);
  if (what == "plate") return plate(dir, cli);
  if (what == "bar") return bar(dir, cli);
  if (what == "column") return column(dir, cli);
  cli.problem("unknown case '" + what + "' (shear-elastic, shear-mcc, plate, bar, column)");
  cli.finish();
  return 2;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("validate_ep", body, argc, argv); }
