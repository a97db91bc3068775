// pointsim: drives one material point through homogeneous simple shear (v_x = gamma_dot y,
// constant volume, so undrained for Cam-Clay) with exactly the pointwise laws and the Jaumann
// step the SPH solid scheme calls (sph/physics/). It is the "FEM comparison" of book 4.5.2
// and the elastic simple-shear check of 4.4 (eq. 4.15). Data to stdout, errors to stderr.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sph/core/error.h"
#include "sph/config/parameters.h"
#include "sph/physics/drucker_prager.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/modified_cam_clay.h"

namespace {

using namespace sph::physics;

enum class Law { Elastic, DruckerPrager, CamClay };

struct Control {
  Law law = Law::Elastic;
  sph::Parameters par;        // material constants (defaults of the scene parameters)
  double sigma0 = 0.0;        // initial isotropic compressive stress, elastic / DP [Pa]
  double gamma = 1.0;         // final shear strain
  long steps = 1000;          // increments
  long every = 1;             // print every n-th increment
  RotationScheme rotation = RotationScheme::Strang;
  bool spin = true;           // false: small-strain path, no stress rotation
};

void usage(std::ostream& os) {
  os << "usage: pointsim [options] > curve.txt\n"
        "Simple shear of one material point (constant volume; undrained for cam-clay).\n"
        "  --law NAME          elastic (EP=1), drucker-prager (EP=2), cam-clay (EP=3) [elastic]\n"
        "  --gamma G           final shear strain [1]\n"
        "  --steps N           number of equal increments [1000]\n"
        "  --every N           print every N-th increment [1]\n"
        "  --rotation NAME     strang (exact half rotations, 2nd order) or explicit (book\n"
        "                      eqs. 2.99-2.101, forward Euler) [strang]\n"
        "  --no-spin           no Jaumann rotation (small-strain / FEM-like path)\n"
        "  --young E           Young's modulus [Pa] (elastic, drucker-prager) [1e5]\n"
        "  --poisson NU        Poisson's ratio [0.3]\n"
        "  --sigma0 S          initial isotropic compression [Pa] (elastic, drucker-prager) [0]\n"
        "  --phi DEG           friction angle [0]      --cohesion C  cohesion [Pa] [0]\n"
        "  --psi DEG           dilatancy angle [0]     --tension-cutoff T  largest mean\n"
        "                      stress, tension > 0 [Pa] [0]\n"
        "  --lambda L --kappa K --e0 E0 --M M --p0 P0 [Pa] --ocr R   cam-clay constants\n"
        "                      [0.2 0.05 1.0 1.2 1e5 1]\n"
        "  -h, --help          this text\n"
        "Output: '# columns: gamma tau[Pa] sxx syy szz sxy p[Pa] q[Pa] pc[Pa]'; stresses in Pa,\n"
        "tension positive; p = -(sxx+syy+szz)/3 compression positive; pc = 0 unless cam-clay.\n"
        "Book Table 4.7: pointsim --law cam-clay --lambda 0.355 --kappa 0.0577 --e0 1.55\n"
        "                         --M 1.55 --p0 1e5 --poisson 0.33 --gamma 0.5\n";
}

bool parse_real(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(out);
}

bool parse_long(const std::string& text, long& out) {
  char* end = nullptr;
  out = std::strtol(text.c_str(), &end, 10);
  return !text.empty() && end && *end == '\0';
}

// Reads every option; collects every problem and throws one UsageError naming them all.
// Returns false for -h.
bool parse(int argc, char** argv, Control& c) {
  std::vector<std::string> errors;
  sph::Parameters& p = c.par;
  const std::map<std::string, double*> reals = {
      {"--young", &p.young},        {"--poisson", &p.poisson},
      {"--phi", &p.friction_angle}, {"--cohesion", &p.cohesion},
      {"--psi", &p.dilatancy_angle}, {"--tension-cutoff", &p.tension_cutoff},
      {"--lambda", &p.mcc_lambda},  {"--kappa", &p.mcc_kappa},
      {"--e0", &p.mcc_e0},          {"--M", &p.mcc_M},
      {"--p0", &p.mcc_p0},          {"--ocr", &p.mcc_ocr},
      {"--sigma0", &c.sigma0},      {"--gamma", &c.gamma}};
  for (int i = 1; i < argc; ++i) {
    std::string key = argv[i], value;
    if (key == "-h" || key == "--help") return false;
    if (key == "--no-spin") {
      c.spin = false;
      continue;
    }
    const auto eq = key.find('=');
    const bool inline_value = key.rfind("--", 0) == 0 && eq != std::string::npos;
    if (inline_value) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    const bool known = reals.count(key) || key == "--law" || key == "--steps" ||
                       key == "--every" || key == "--rotation";
    if (!known) {
      errors.push_back("unknown option '" + key + "'");
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argc) {
        errors.push_back("option " + key + " needs a value");
        continue;
      }
      value = argv[++i];
    }
    if (auto it = reals.find(key); it != reals.end()) {
      if (!parse_real(value, *it->second))
        errors.push_back(key + ": '" + value + "' is not a finite number");
    } else if (key == "--steps" || key == "--every") {
      long n = 0;
      if (!parse_long(value, n) || n < 1)
        errors.push_back(key + ": '" + value + "' is not a positive integer");
      else
        (key == "--steps" ? c.steps : c.every) = n;
    } else if (key == "--law") {
      if (value == "elastic" || value == "1") c.law = Law::Elastic;
      else if (value == "drucker-prager" || value == "dp" || value == "2")
        c.law = Law::DruckerPrager;
      else if (value == "cam-clay" || value == "mcc" || value == "3") c.law = Law::CamClay;
      else errors.push_back("--law: unknown law '" + value + "'");
    } else if (key == "--rotation") {
      if (value == "strang") c.rotation = RotationScheme::Strang;
      else if (value == "explicit") c.rotation = RotationScheme::Explicit;
      else errors.push_back("--rotation: '" + value + "' is neither strang nor explicit");
    }
  }
  // Physical sense, reported together with the syntax problems.
  auto need = [&](bool ok, const std::string& msg) {
    if (!ok) errors.push_back(msg);
  };
  need(c.gamma > 0.0, "--gamma must be positive");
  need(p.poisson > -1.0 && p.poisson < 0.5, "--poisson must lie in (-1, 0.5)");
  if (c.law != Law::CamClay) need(p.young > 0.0, "--young must be positive");
  if (c.law == Law::DruckerPrager) {
    need(p.friction_angle >= 0.0 && p.friction_angle < 90.0, "--phi must lie in [0, 90)");
    need(p.dilatancy_angle >= 0.0 && p.dilatancy_angle <= p.friction_angle,
         "--psi must lie in [0, phi]");
    need(p.cohesion >= 0.0, "--cohesion must not be negative");
  }
  if (c.law == Law::CamClay) {
    need(p.mcc_kappa > 0.0 && p.mcc_lambda > p.mcc_kappa, "need 0 < --kappa < --lambda");
    need(p.mcc_M > 0.0, "--M must be positive");
    need(p.mcc_e0 > 0.0, "--e0 must be positive");
    need(p.mcc_p0 > 0.0, "--p0 must be positive (compression)");
    need(p.mcc_ocr >= 1.0, "--ocr must be at least 1");
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += "pointsim: " + e + "\n";
    throw sph::UsageError(all);
  }
  return true;
}

void print_row(double gamma, const Stress2& s, double pc) {
  std::printf("%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n", gamma, s.xy, s.xx, s.yy,
              s.zz, s.xy, pressure(s), von_mises_q(s), pc);
}

int run(const Control& c, const std::string& cmdline) {
  const sph::Parameters& p = c.par;
  std::printf("# pointsim (geosph %s): %s\n", GEOSPH_VERSION, cmdline.c_str());
  std::printf("# columns: gamma tau[Pa] sxx syy szz sxy p[Pa] q[Pa] pc[Pa]\n");

  const double dgamma = c.gamma / static_cast<double>(c.steps);
  // Simple shear with gamma_dot = 1 so that dt = d gamma: L = [[0, 1], [0, 0]].
  VelocityGradient L;
  L.xy = 1.0;
  if (!c.spin) L = VelocityGradient{0.0, 0.5, 0.5, 0.0};   // same D, no spin
  const double dt = dgamma;

  Stress2 s{-c.sigma0, -c.sigma0, -c.sigma0, 0.0};
  CamClayState mcc_state;
  ElasticModuli el;
  DruckerPrager dp;
  CamClay mcc;
  switch (c.law) {
    case Law::Elastic: el = elastic_moduli(p.young, p.poisson); break;
    case Law::DruckerPrager:
      dp = make_drucker_prager(p.young, p.poisson, p.friction_angle, p.cohesion,
                               p.dilatancy_angle, p.tension_cutoff);
      break;
    case Law::CamClay:
      mcc = make_cam_clay(p.mcc_lambda, p.mcc_kappa, p.mcc_M, p.poisson);
      mcc_state = cam_clay_initial_state(p.mcc_p0, p.mcc_ocr, p.mcc_e0);
      s = mcc_state.stress;
      break;
  }
  auto elastic_law = [&](const Stress2& a, const Strain2& de) {
    return linear_elastic_update(el, a, de);
  };
  auto dp_law = [&](const Stress2& a, const Strain2& de) {
    return drucker_prager_update(dp, a, de).stress;
  };
  auto mcc_law = [&](const Stress2& a, const Strain2& de) {
    CamClayState in = mcc_state;
    in.stress = a;
    mcc_state = modified_cam_clay_update(mcc, in, de).state;
    return mcc_state.stress;
  };

  print_row(0.0, s, c.law == Law::CamClay ? mcc_state.pc : 0.0);
  for (long n = 1; n <= c.steps; ++n) {
    switch (c.law) {
      case Law::Elastic: s = jaumann_step(s, L, dt, c.rotation, elastic_law); break;
      case Law::DruckerPrager: s = jaumann_step(s, L, dt, c.rotation, dp_law); break;
      case Law::CamClay: s = jaumann_step(s, L, dt, c.rotation, mcc_law); break;
    }
    if (!finite(s)) throw sph::NumericalError(n, n * dt, 1, "stress is not finite");
    if (n % c.every == 0 || n == c.steps)
      print_row(n * dgamma, s, c.law == Law::CamClay ? mcc_state.pc : 0.0);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string cmdline = "pointsim";
  for (int i = 1; i < argc; ++i) cmdline += std::string(" ") + argv[i];
  try {
    Control c;
    if (!parse(argc, argv, c)) {
      usage(std::cout);
      return 0;
    }
    return run(c, cmdline);
  } catch (const sph::UsageError& e) {
    std::cerr << e.what() << "pointsim: -h for usage\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pointsim: " << e.what() << "\n";
    return 1;
  }
}
