#include "sph/run/run.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

#include "sph/core/error.h"
#include "sph/model/build_scheme.h"
#include "sph/output/force_file.h"
#include "sph/output/move_file.h"
#include "sph/output/step_file.h"
#include "sph/output/vtk_file.h"
#include "sph/run/energy_speed.h"
#include "sph/run/health_check.h"
#include "sph/run/interrupt.h"
#include "sph/run/status.h"

namespace sph::run {

namespace {

std::string join(const std::string& dir, const std::string& name) {
  return dir.empty() || dir == "." ? name : dir + "/" + name;
}

std::string duration(double s) {
  char b[32];
  if (s < 100) std::snprintf(b, sizeof b, "%.1fs", s);
  else if (s < 6000) std::snprintf(b, sizeof b, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else std::snprintf(b, sizeof b, "%.1fh", s / 3600);
  return b;
}

// Throws NumericalError naming the first particle whose state is not finite.
template <int D>
void check_finite(const ParticleSetOf<D>& s, long step, double time) {
  const int n = s.size();
  int bad = -1;
  const char* what = "";
  for (int i = 0; i < n && bad < 0; ++i) {
    if (!finite(s.x[i])) { bad = i; what = "position"; }
    else if (!finite(s.v[i])) { bad = i; what = "velocity"; }
    else if (!std::isfinite(s.rho[i]) || s.rho[i] < 0) { bad = i; what = "density"; }
    else if (s.has_pressure() && !std::isfinite(s.p[i])) { bad = i; what = "pressure"; }
    else if (s.has_stress() &&
             !(std::isfinite(s.stress.sxx[i]) && std::isfinite(s.stress.syy[i]) &&
               std::isfinite(s.stress.szz[i]) && std::isfinite(s.stress.sxy[i]) &&
               (D == 2 || (std::isfinite(s.stress.sxz[i]) && std::isfinite(s.stress.syz[i]))))) {
      bad = i;
      what = "stress";
    }
  }
  if (bad >= 0)
    throw NumericalError(step, time, s.id[bad],
                         std::string("non-finite ") + what +
                             "; the step is unstable for this scene (reduce DT or set SUBSTEP 1)");
}

// Peak resident memory of the process [MiB].
double peak_memory_mib() {
  struct rusage u;
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return u.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

template <int D>
struct Box {
  using V = Vec<D>;
  V lo, hi;
  Box() {
    for (int c = 0; c < D; ++c) lo[c] = 1e300, hi[c] = -1e300;
  }
  void add(const V& p) {
    for (int c = 0; c < D; ++c) {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  bool contains(const V& p) const {
    for (int c = 0; c < D; ++c)
      if (!(p[c] >= lo[c] && p[c] <= hi[c])) return false;
    return true;
  }
  double largest_side() const {
    double l = 0.0;
    for (int c = 0; c < D; ++c) l = std::max(l, hi[c] - lo[c]);
    return l;
  }
  void grow(double d) {
    for (int c = 0; c < D; ++c) lo[c] -= d, hi[c] += d;
  }
};

template <int D>
std::string point_text(const Vec<D>& x) {
  std::ostringstream os;
  os << "(";
  for (int c = 0; c < D; ++c) os << (c ? ", " : "") << x[c];
  os << ")";
  return os.str();
}

template <int D>
double material_mass(const ParticleSetOf<D>& s) {
  double m = 0.0;
  for (int i = 0; i < s.size(); ++i)
    if (!s.is_boundary(i)) m += s.m[i];
  return m;
}

// The index of the particle with this id, -1 when it is not in the set.
template <int D>
int index_of(const ParticleSetOf<D>& s, int id) {
  for (int i = 0; i < s.size(); ++i)
    if (s.id[i] == id) return i;
  return -1;
}

// Outflow: removes the particles marked in `gone`, restarts the scheme's neighbour state on
// the smaller set and points the STEP.DAT tracks (track_index) at their particles' new indices.
template <int D>
void remove_outflow(ParticleSetOf<D>& s, const std::vector<char>& gone, schemes::SchemeOf<D>& scheme,
                    output::StepFile& stepf, const std::vector<Track>& tracks,
                    std::vector<int>& track_index, std::ostream* log, const std::string& caller,
                    long step, double time) {
  const int k = s.remove(gone);
  scheme.prepare(s, time);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (track_index[t] < 0) continue;
    track_index[t] = index_of(s, tracks[t].id);
    if (track_index[t] < 0 && log)
      *log << caller << ": step " << step << ": tracked particle " << tracks[t].id << " ("
           << tracks[t].label << ") left the domain; its STEP.DAT rows end\n";
  }
  stepf.reindex(track_index);
  if (log)
    *log << caller << ": step " << step << " (t = " << time << " s): " << k
         << " particles left the domain (outflow), " << s.material_count() << " material left\n";
}

// The number of equal sub-steps that keep `interval` within the stable bound b (1 when it
// fits), after `taken` sub-steps of the same DT; throws when a DT would need more than 1e5.
long substeps_for(double interval, const schemes::StepBound& b, long taken, double dt, long step,
                  double time) {
  if (interval <= b.dt) return 1;
  const long n = static_cast<long>(std::ceil(interval / b.dt));
  if (taken + n > 100000) {
    std::ostringstream os;
    os << "the stable step " << b.dt << " s (" << b.limit << ") needs " << taken + n
       << " sub-steps of DT = " << dt << " s; the state is running away";
    throw NumericalError(step, time, -1, os.str());
  }
  return n;
}

// Counts and prints a warning (on opt.warn); with STOPWARN 1 the warning stops the run.
void warn(const Parameters& p, const RunOptions& opt, long step, double time, RunSummary& sum,
          const std::string& what) {
  ++sum.warnings;
  if (p.stop_on_warning) throw NumericalError(step, time, -1, what + " [STOPWARN 1]");
  char buf[80];
  std::snprintf(buf, sizeof buf, "warning: step %ld (t = %.4g s): ", step, time);
  if (opt.warn) *opt.warn << opt.caller << ": " << buf << what << "\n" << std::flush;
}

// Warns when the particle pairing of a solid run first exceeds the bound and each time it
// doubles.
void health_check(const ParticleSet& s, const Parameters& p, const RunOptions& opt, long step,
                  double time, RunSummary& sum, double& last_warned) {
  const Pairing pr = particle_pairing(s, p.spacing);
  const double f = pr.fraction();
  if (f <= kPairingWarnFraction || f < 2.0 * last_warned) return;
  last_warned = f;
  char what[400];
  std::snprintf(what, sizeof what,
                "%.1f %% of the material particles (%d) have a neighbour closer than dx/2, "
                "around (%.4g, %.4g) m: particle pairing, the tensile instability; its stresses "
                "are not to be trusted (raise artificial_stress, 0.3-1.0, Monaghan 2000, or set "
                "gradient_correction 1)",
                100.0 * f, pr.paired, pr.centre.x, pr.centre.y);
  warn(p, opt, step, time, sum, what);
}

// Warns when the scheme's own health level first exceeds 1 and each time it doubles.
template <int D>
void scheme_health_check(const schemes::SchemeOf<D>& scheme, const ParticleSetOf<D>& s,
                         const Parameters& p, const RunOptions& opt, long step, double time,
                         RunSummary& sum, double& last_level) {
  const schemes::Health h = scheme.health(s);
  if (h.level <= 1.0 || h.level < 2.0 * last_level) return;
  last_level = h.level;
  warn(p, opt, step, time, sum, h.what);
}

template <int D>
RunSummary run_loop(const Parameters& p, ParticleSetOf<D>& s, const io::StateHeader& start,
                    const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  using V = Vec<D>;
  std::ostream* log = opt.log;
  std::unique_ptr<schemes::SchemeOf<D>> scheme = model::build_scheme<D>(p);
  scheme->prepare(s, start.time);
  int n = s.size();
  RunSummary sum;
  sum.particles = n;
  sum.particle_bytes = s.bytes();

  if (log) {
    *log << opt.caller << ": " << mode_family(p.mode) << "=" << mode_value(p.mode) << " ("
         << mode_name(p.mode) << "), " << D << "D, " << n << " particles (" << s.material_count()
         << " material), " << p.steps << " steps of " << p.dt << " s, scheme: " << scheme->name()
         << "\n  terms:";
    for (const std::string& t : scheme->terms()) *log << "\n    " << t;
    *log << "\n  particle memory " << s.bytes() / 1024 << " KiB\n";
  }

  // The domain: the initial bounding box of every particle, grown by its own size and by the
  // kernel support. A particle beyond it has left every wall behind.
  Box<D> box;
  for (int i = 0; i < n; ++i) box.add(s.x[i]);
  const Box<D> extent = box;
  box.grow(0.5 * box.largest_side() + 10.0 * p.smoothing_length);
  // A 3D run with an open domain (OUTFLOW 1, e.g. a terrain): material that passes the plan
  // extent of the walls has left the ground it could flow on, and leaves at once instead of
  // falling past the edge.
  if constexpr (D == 3) {
    if (p.outflow) {
      Box<D> walls;
      for (int i = 0; i < n; ++i)
        if (s.is_boundary(i)) walls.add(s.x[i]);
      if (walls.lo[0] < walls.hi[0])
        for (int c = 0; c < 2; ++c) {
          box.lo[c] = walls.lo[c] - 0.5 * p.spacing;
          box.hi[c] = walls.hi[c] + 0.5 * p.spacing;
        }
    }
  }

  // The speed the scene's energy allows (run/energy_speed.h): within the walls' extent, or
  // with OUTFLOW within the whole domain the material may leave by.
  const physics::BodyForceOf<D> body(p);
  const EnergySpeed energy = p.outflow ? energy_speed<D>(s, box.lo, box.hi, body, start.time)
                                       : energy_speed<D>(s, extent.lo, extent.hi, body, start.time);
  // A scene with no gravity, no initial speed and no moving wall has no scale to judge by
  // (its motion comes from initial stresses): the check is left out.
  const double warn_speed =
      energy.speed() > 0 ? kEnergySpeedWarnFactor * energy.speed() : std::numeric_limits<double>::infinity();
  sum.energy_speed = energy.speed();
  if (log) {
    *log << opt.caller << ": the energy allows " << energy.speed() << " m/s (start " << energy.initial
         << " m/s, a fall of " << energy.fall << " m, walls " << energy.walls << " m/s); ";
    if (energy.speed() > 0)
      *log << "a material particle above " << warn_speed << " m/s is warned of\n";
    else
      *log << "no speed check\n";
  }
  // The fastest material particle above warn_speed since the last frame.
  struct Fast {
    double speed = 0.0, time = 0.0;
    int id = 0;
    V x;
  } fast;
  double last_fast = 0.0;   // its speed at the last warning
  double max_v2 = 0.0;      // the fastest material particle's speed squared, over the run

  std::vector<int> track_index;
  for (const Track& t : p.tracks) {
    const int found = index_of(s, t.id);
    if (found < 0 && !p.outflow)
      throw InputError({"2.dat", 0, "TRACK"}, "no particle with id " + std::to_string(t.id));
    if (found < 0 && log)
      *log << opt.caller << ": tracked particle " << t.id << " (" << t.label
           << ") has left the domain before this run; STEP.DAT has no rows for it\n";
    track_index.push_back(found);
  }

  // Appending after a restart: the earlier tables are kept up to the restart step.
  const long resume = opt.append ? start.step : -1;
  output::MoveFile move(join(opt.dir, "MOVE.MGF"), p.mode, opt.provenance, resume, D);
  // ParaView frames beside MOVE.MGF (VTK 1): MOVE.pvd and MOVE_NNNNN.vtu; a restart that
  // appends starts its own series, MOVE_from<step>.pvd, so that the earlier frames stay.
  std::optional<output::VtkSeries> vtk;
  if (p.vtk)
    vtk.emplace(opt.dir, resume >= 0 ? "MOVE_from" + std::to_string(resume) : std::string("MOVE"),
                p.mode);
  output::StepFile stepf(join(opt.dir, "STEP.DAT"), p.mode, p.tracks, track_index, opt.provenance,
                         resume, D);
  std::optional<output::ForceFile> force;
  if (!p.gauges.empty())
    force.emplace(join(opt.dir, "FORCE.DAT"), p.gauges, opt.provenance, resume, D);
  // FORCE.DAT holds the mean gauge force over each output interval, as a load cell reads it:
  // the force of a single step carries the projection's step-to-step pressure noise (one
  // sample in 20 steps put a resting tank's side-wall force 4 % off its mean).
  std::vector<V> force_sum(p.gauges.size());
  double force_time = 0.0;

  long step = start.step;
  double time = start.time;
  // The at-rest stop (KESTOP): the peak of the material's kinetic energy so far.
  double kinetic_peak = start.kinetic_peak;
  bool at_rest = false;
  // One output of the present state: MOVE.MGF (and the ParaView frame), STEP.DAT.
  auto write_output = [&] {
    scheme->prepare_output(s);
    move.write_frame(s, step, time);
    if (vtk) {
      vtk->write_frame(s, step, time);
      vtk->commit();
    }
    stepf.write(s, step, time);
  };
  // The frame of the start; an appended run has it only when its step is an output step (the
  // frames follow the absolute step count, so that a resumed run writes those of an unbroken one).
  if (!opt.append || step % p.output_every == 0) write_output();

  const auto t0 = clock::now();
  RunStatus status(opt.write_status ? join(opt.dir, "STATUS") : std::string());
  status.running(step, start.step + p.steps, time);
  // Checkpoints (at output steps, so that a resumed run appends exactly the frames of an
  // unbroken one): the tables so far are put in place first, then the state, so that a kill
  // between the two leaves tables that reach at least the checkpoint's step.
  auto last_checkpoint = t0;
  long last_checkpoint_step = step;
  auto checkpoint = [&] {
    const double minutes = std::chrono::duration<double>(clock::now() - last_checkpoint).count() / 60.0;
    const bool by_time = p.checkpoint_minutes > 0 && minutes >= p.checkpoint_minutes;
    const bool by_steps = p.checkpoint_every > 0 && step - last_checkpoint_step >= p.checkpoint_every;
    if (!opt.checkpoints || !(by_time || by_steps)) return;
    move.publish();
    stepf.publish();
    if (force) force->publish();
    // The one before becomes CHECKPOINT.1.DAT through a hard link renamed into place, and the
    // new one replaces CHECKPOINT.DAT by a rename: at no moment is there no CHECKPOINT.DAT.
    const std::string ck = join(opt.dir, "CHECKPOINT.DAT");
    const std::string ck1 = join(opt.dir, "CHECKPOINT.1.DAT");
    const std::string link_tmp = ck1 + ".link";
    std::remove(link_tmp.c_str());
    if (::link(ck.c_str(), link_tmp.c_str()) == 0) std::rename(link_tmp.c_str(), ck1.c_str());
    io::write_state<D>(ck, s, p.mode, {step, time, kinetic_peak, start.sources}, opt.provenance);
    last_checkpoint = clock::now();
    last_checkpoint_step = step;
    ++sum.checkpoints;
  };
  long solver_its = 0, solver_calls = 0, last_nsub = 1, viscous_its = 0;
  double solver_time = 0.0;
  double particle_steps = 0.0;
  std::vector<char> gone;
  std::string stop_note;
  double last_warned = 0.0;  // pairing fraction of the last warning
  double last_level = 0.0;   // the scheme's health level at its last warning
  try {
    for (long k = 1; k <= p.steps; ++k) {
      const schemes::StepBound bound = scheme->stable_step(s);
      if (p.dt > bound.dt && !p.substep) {
        std::ostringstream os;
        os << "DT = " << p.dt << " s exceeds the stable step " << bound.dt << " s (" << bound.limit
           << ", eq. 2.108); reduce DT or set SUBSTEP 1 to sub-step";
        throw NumericalError(step, time, -1, os.str());
      }
      long nsub = substeps_for(p.dt, bound, 0, p.dt, step, time);
      if (log && nsub != last_nsub) {
        if (nsub > 1)
          *log << opt.caller << ": step " << step + 1 << ": DT " << p.dt << " s exceeds the stable step "
               << bound.dt << " s (" << bound.limit << "): " << nsub << " sub-steps\n";
        else
          *log << opt.caller << ": step " << step + 1 << ": back to single steps\n";
      }
      last_nsub = nsub;
      // The bound must hold on every sub-step, not only at the start of the step: a flow that
      // speeds up within a large DT (a dam break at DT = 0.1 s) tightens it. When a sub-step
      // finds the bound below its own size, the rest of the step is split again.
      double h = p.dt / static_cast<double>(nsub);
      double bound_dt = bound.dt;  // the bound at the start of the coming sub-step
      double done = 0.0;
      long taken = 0;
      schemes::StepReport rep;
      for (long q = 0; q < nsub; ++q) {
        rep = schemes::StepReport{};
        sum.worst_step_ratio = std::max(sum.worst_step_ratio, h / bound_dt);
        scheme->advance(s, h, step + 1, time + done, rep);
        done += h;
        ++taken;
        check_finite(s, step + 1, time + done);
        if (force) {
          const std::vector<V>& gf = scheme->gauge_forces();
          for (std::size_t g = 0; g < force_sum.size(); ++g) force_sum[g] += gf[g] * h;
          force_time += h;
        }
        solver_its += rep.solver_iterations;
        solver_time += rep.solver_seconds;
        ++solver_calls;
        sum.wall_corrections += rep.wall_corrections;
        sum.implicit_steps += rep.implicit_iterations > 0;
        viscous_its += rep.implicit_iterations;
        sum.amg_setups += rep.amg_setups;
        // (nsub > 1 implies SUBSTEP 1: a single step was checked against the bound above.)
        if (nsub > 1 && q + 1 < nsub) {
          const schemes::StepBound now = scheme->stable_step(s);
          bound_dt = now.dt;
          if (h > now.dt) {
            const double left = p.dt - done;
            const long more = substeps_for(left, now, taken, p.dt, step + 1, time + done);
            h = left / static_cast<double>(more);
            nsub = q + 1 + more;
          }
        }
      }
      nsub = taken;
      sum.substeps += nsub;
      ++step;
      time = start.time + (step - start.step) * p.dt;
      ++sum.steps;
      particle_steps += double(n) * nsub;
      int leaving = 0;
      double kinetic = 0.0;
      for (int i = 0; i < n; ++i) {
        if (s.is_boundary(i)) continue;
        const double v2 = norm2(s.v[i]);
        max_v2 = std::max(max_v2, v2);
        kinetic += 0.5 * s.m[i] * v2;
        if (v2 > warn_speed * warn_speed && v2 > fast.speed * fast.speed)
          fast = {std::sqrt(v2), time, s.id[i], s.x[i]};
        if (box.contains(s.x[i])) continue;
        if (!p.outflow) {
          std::ostringstream os;
          const double speed = std::sqrt(v2);
          os << "particle left the domain at " << point_text<D>(s.x[i]) << " at " << speed << " m/s";
          if (speed > warn_speed)
            // Faster than the health check lets any particle be (the energy bound, with room
            // for the energy a flow's pressure passes to its front): the scheme made the energy
            // that threw it out.
            os << ", " << speed / energy.speed() << " times the " << energy.speed()
               << " m/s the scene's energy allows: the scheme made energy (a pressure spike on a "
                  "free surface or at a wall, or a step too large for the forces: reduce DT), "
                  "not the walls";
          else if (dot(s.v[i], body.at(time)) < 0.0)
            // Leaving upwards: thrown out by a pressure (a splash, or the surface row of a
            // resting tank at twice its step), unless the walls are open above.
            os << "; moving against gravity: a pressure threw it out of the walls (a splash over "
                  "them, or a spike on a free surface at a step too large for it: reduce DT; "
                  "scene key 'outflow 1' lets it leave)";
          else
            os << "; the walls do not contain the material (scene key 'outflow 1' lets it leave)";
          throw NumericalError(step, time, s.id[i], os.str());
        }
        if (gone.empty()) gone.assign(n, 0);
        gone[i] = 1;
        ++leaving;
        sum.outflow_mass += s.m[i];
      }
      if (leaving) {
        remove_outflow(s, gone, *scheme, stepf, p.tracks, track_index, log, opt.caller, step, time);
        gone.clear();
        n = s.size();
        sum.outflow_particles += leaving;
        if (s.material_count() == 0)
          throw NumericalError(step, time, -1, "every material particle has left the domain");
      }
      kinetic_peak = std::max(kinetic_peak, kinetic);
      if (p.stop_at_rest > 0 && kinetic < p.stop_at_rest * kinetic_peak) {
        at_rest = true;
        std::ostringstream os;
        os << "at rest at step " << step << " (t = " << time << " s): kinetic energy " << kinetic
           << " J" << (D == 2 ? "/m" : "") << " below " << p.stop_at_rest << " of its peak "
           << kinetic_peak << " J" << (D == 2 ? "/m" : "") << " (KESTOP)";
        stop_note = "run ended: " + os.str();
        if (log) *log << opt.caller << ": " << stop_note << "\n";
      }
      const bool output_step = step % p.output_every == 0 || k == p.steps || at_rest;
      // STEP.DAT between frames (NHIST): the state as it stands, without the scheme's output
      // preparation (it sets only fields STEP.DAT does not carry).
      if (!output_step && p.history_every > 0 && step % p.history_every == 0)
        stepf.write(s, step, time);
      if (output_step) {
        if constexpr (D == 2)
          if (is_elastoplastic(p.mode)) health_check(s, p, opt, step, time, sum, last_warned);
        write_output();
        scheme_health_check(*scheme, s, p, opt, step, time, sum, last_level);
        if (fast.speed > 0 && fast.speed >= 2.0 * last_fast) {
          last_fast = fast.speed;
          std::ostringstream os;
          os << "a material particle reached " << fast.speed << " m/s, "
             << fast.speed / energy.speed() << " times the " << energy.speed()
             << " m/s the scene's energy allows (particle " << fast.id << " at t = " << fast.time
             << " s, x = " << point_text<D>(fast.x)
             << "): the scheme made energy there, and the material near it is not to be trusted ("
             << (is_elastoplastic(p.mode)
                     ? "in a solid: the tensile instability, raise artificial_stress (0.3-1.0) or set "
                       "gradient_correction 1; or a step too large for the stiffness, reduce DT"
                     : "in a flow: a pressure spike on a particle alone at a wall or a free surface, "
                       "or a step too large for the forces; reduce DT, check the free surface there")
             << ")";
          warn(p, opt, step, time, sum, os.str());
        }
        fast = Fast{};
        if (force && force_time > 0) {
          for (V& f : force_sum) f = f / force_time;
          force->write(step, time, force_sum);
          std::fill(force_sum.begin(), force_sum.end(), V{});
          force_time = 0.0;
        }
        checkpoint();
        status.running(step, start.step + p.steps, time);
      }
      if (at_rest) break;
      if (const int sig = pending_interrupt()) {
        if (!output_step) write_output();
        sum.interrupted_by = sig;
        std::ostringstream os;
        os << "interrupted by " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << " at step " << step
           << " (t = " << time << " s); resume with --restart RESTART.DAT";
        stop_note = "run stopped: " + os.str();
        if (log) *log << opt.caller << ": " << stop_note << "\n";
        status.stopped(os.str());
        break;
      }
      if (log && (k % p.screen_every == 0 || k == p.steps)) {
        const double wall = std::chrono::duration<double>(clock::now() - t0).count();
        const double rate = wall > 0 ? particle_steps / wall : 0.0;
        const double eta = k > 0 ? wall / k * (p.steps - k) : 0.0;
        char line[256];
        std::snprintf(line, sizeof line,
                      "step %ld/%ld  t %.4g s  dt %.3g s%s  solver %d it (residual %.1e)  "
                      "%.3g particle-steps/s  ETA %s\n",
                      k, p.steps, time, h, nsub > 1 ? " (sub)" : "", rep.solver_iterations,
                      rep.solver_residual, rate,
                      duration(eta).c_str());
        *log << line << std::flush;
      }
    }
  } catch (const NumericalError& e) {
    stop_note = std::string("run stopped: ") + e.what();
    move.commit(stop_note);
    stepf.commit(stop_note);
    if (force) force->commit(stop_note);
    status.stopped(std::string("stopped: ") + e.what());
    throw;
  }
  sum.wall = std::chrono::duration<double>(clock::now() - t0).count();
  sum.max_velocity = std::sqrt(max_v2);
  sum.simulated = time - start.time;
  sum.particle_steps_per_second = sum.wall > 0 ? particle_steps / sum.wall : 0.0;
  sum.mean_solver_iterations = solver_calls ? double(solver_its) / solver_calls : 0.0;
  sum.mean_viscous_iterations = sum.implicit_steps ? double(viscous_its) / sum.implicit_steps : 0.0;
  sum.mean_solver_seconds = solver_calls ? solver_time / solver_calls : 0.0;
  sum.front = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) sum.front = std::max(sum.front, s.x[i].x);
  if (!std::isfinite(sum.front)) sum.front = 0.0;
  sum.frames = move.frames();
  move.commit(stop_note);
  stepf.commit(stop_note);
  if (force) force->commit(stop_note);
  if (opt.write_restart)
    io::write_state<D>(join(opt.dir, "RESTART.DAT"), s, p.mode, {step, time, kinetic_peak, start.sources},
                       opt.provenance);
  if (!sum.interrupted_by) status.finished(step, time, sum.wall);
  if (log) {
    char line[768];
    std::snprintf(line, sizeof line,
                  "summary: steps %ld  sub-steps %ld  simulated %.4g s  wall %.3f s  "
                  "particle-steps/s %.4g  max velocity %.4g m/s  front x %.5g m  "
                  "solver iterations/step %.1f  pressure solve ms/step %.3g  AMG setups %ld  implicit viscous steps %ld  viscous iterations/step %.1f  wall corrections %ld  "
                  "frames %d  peak memory %.1f MiB  step/bound %.3f  speed/energy bound %.3f  warnings %d  checkpoints %d\n",
                  sum.steps, sum.substeps, sum.simulated, sum.wall, sum.particle_steps_per_second,
                  sum.max_velocity, sum.front, sum.mean_solver_iterations,
                  1e3 * sum.mean_solver_seconds, sum.amg_setups, sum.implicit_steps,
                  sum.mean_viscous_iterations, sum.wall_corrections, sum.frames, peak_memory_mib(), sum.worst_step_ratio,
                  sum.energy_speed > 0 ? sum.max_velocity / sum.energy_speed : 0.0, sum.warnings, sum.checkpoints);
    *log << line;
    if (p.outflow)
      *log << "outflow: " << sum.outflow_particles << " particles left the domain, "
           << sum.outflow_mass << (D == 2 ? " kg/m of " : " kg of ")
           << sum.outflow_mass + material_mass(s) << (D == 2 ? " kg/m\n" : " kg\n");
  }
  return sum;
}

}  // namespace

RunSummary run_simulation(const Parameters& p, ParticleSet& s, const io::StateHeader& start,
                          const RunOptions& options) {
  return run_loop<2>(p, s, start, options);
}

RunSummary run_simulation(const Parameters& p, ParticleSet3& s, const io::StateHeader& start,
                          const RunOptions& options) {
  return run_loop<3>(p, s, start, options);
}

}  // namespace sph::run
