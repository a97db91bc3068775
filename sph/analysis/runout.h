#pragma once
// What a hazard analyst reads off a landslide or flow-slide run (book ch. 5, 7; Figs. 7.15-7.16):
// the front and rear of the moving mass against time, the runout and the Fahrboeschung angle,
// and, along the section, the largest flow depth, speed and impact pressure, the arrival time
// and the deposit. Measured on the frames of MOVE.MGF, so every maximum is over the frames
// (docs/formats.md, "RUNOUT.DAT and SECTION.DAT").
#include <limits>
#include <string>
#include <vector>

#include "sph/analysis/post_failure.h"
#include "sph/geometry/raster.h"
#include "sph/io/column_table.h"

namespace sph::analysis {

struct RunoutFrame {
  double time = 0.0;
  double front_x = 0.0, front_z = 0.0, front_travel = 0.0, front_speed = 0.0;
  double rear_x = 0.0, rear_z = 0.0, rear_travel = 0.0, rear_speed = 0.0;
  double mean_speed = 0.0, max_speed = 0.0;
  double com_x = 0.0, com_z = 0.0;  // centre of mass (particles of equal mass)
  double front_y = 0.0, rear_y = 0.0, com_y = 0.0;  // 3D
  // The front of the mass: the particle with kMassFraction of the material behind it along the
  // direction of motion (the few particles that spray ahead are left out).
  double mass_front_x = 0.0, mass_front_y = 0.0, mass_front_travel = 0.0;
};
constexpr double kMassFraction = 0.99;

struct SectionBin {
  double x = 0.0;                   // bin centre [m]
  double bed = 0.0, surface0 = 0.0;  // from TERRAIN.DAT (NaN without one)
  double depth0 = 0.0;              // flow depth in the first frame [m]
  double max_depth = 0.0, max_speed = 0.0, max_pressure = 0.0;  // [m], [m/s], rho v^2 [Pa]
  double arrival = -1.0;            // first frame time with material, -1: never reached
  double final_depth = 0.0;         // in the last frame [m]
  bool holds_deposit = false;       // a particle in the bin in the last frame
  double post_surface = std::numeric_limits<double>::quiet_NaN();  // surveyed (runout --post)
};

struct Runout {
  bool three = false;               // a 3D run: horizontal positions are (x, y)
  int direction = 1;                // 2D: +1 when the mass moves to increasing x
  double dir_x = 1.0, dir_y = 0.0;  // 3D: the horizontal direction of the mean displacement
  std::vector<RunoutFrame> frames;
  std::vector<SectionBin> section;  // empty without TERRAIN.DAT
  double runout = 0.0;              // horizontal travel of the front [m]
  double mass_runout = 0.0;         // the same for the front of the mass (99 % behind it) [m]
  double crown_x = 0.0, crown_y = 0.0, crown_z = 0.0;  // highest point of the mass at the start
  double drop = 0.0, reach = 0.0;   // H and L of the Fahrboeschung: crown to final front tip
  double fahrboeschung_deg = 0.0;   // atan(H / L)
  double com_drop = 0.0, com_travel = 0.0;  // centre of mass: vertical drop, horizontal travel
  double peak_front_speed = 0.0, peak_front_time = 0.0;
  double peak_rear_speed = 0.0, peak_rear_time = 0.0;
  double peak_speed = 0.0, peak_speed_time = 0.0;  // of any particle
  double duration = 0.0;            // first time after the peak with mean speed < 2 % of its peak
  double deposit_max_depth = 0.0, deposit_mean_depth = 0.0;  // over bins holding a particle
  double deposit_area = -1.0, deposit_volume = -1.0;  // 3D maps: [m2], [m3]; -1: not measured
  // The toe of the deposit (deposit_toe): the farthest bin or map cell along the direction of
  // motion holding more than toe_depth of deposit, and its horizontal travel from the first
  // frame's front; toe_depth < 0: not measured.
  double toe_depth = -1.0, toe_x = 0.0, toe_y = 0.0, toe_travel = 0.0;
  // The deposit against a surveyed post-failure ground (runout --post), when one is given.
  bool has_post = false;
  double post_min_depth = 0.0;
  PostFailureFit post;
};

// How a cell's flow depth is measured (runout --depth).
//  - Volume (the default): the particles' volume over the cell, each particle's volume (its
//    lattice cell, spacing^D) shared between the cells around it by the cloud-in-cell weights
//    (linear in 2D, bilinear in 3D). Summed over the map it is the volume of the material on
//    it, and it reads the vertical thickness of a layer on any slope.
//  - Surface: from the bed to the top of the highest particle in the cell (its centre plus
//    half a spacing). On a slope steeper than about 20 deg a cell can hold only the upper
//    particles of a thin layer, and the surface reads up to twice the layer's thickness.
struct DepthMeasure {
  enum class Kind { Volume, Surface };
  Kind kind = Kind::Volume;
  double particle_volume = 0.0;   // spacing^D [m^D] (Volume)
};

// 2D: the surveyed profile (station, elevation) into section[].post_surface and the fit of the
// final deposit against it (thickness above the bin's bed; bins outside the profile are left
// out).
void fit_section_to_profile(Runout& r, const std::vector<Vec2>& profile, double min_depth);

// `move`: MOVE.MGF (2D: x y vx vy; 3D: the x-z section of x y z vx vy vz); `terrain`:
// TERRAIN.DAT or nullptr; `bin` the station bin width (the particle spacing) [m]; `density` the
// material density for rho v^2 when MOVE.MGF has no rho column; `depth` the flow depth's
// measure along the section.
Runout analyse_runout(const io::ColumnTable& move, const io::ColumnTable* terrain, double bin,
                      double density, const DepthMeasure& depth);

// Hazard maps of a 3D run on the grid of BED.tif (written by discretize for a 3D terrain):
// per cell the largest flow depth (by `depth`, above), speed and rho v^2 over the frames, the
// first arrival time (the first frame with a depth; NaN: never reached) and the depth in the
// last frame (the deposit); deposit_cells is 1 where a particle lies in the last
// frame, 0 elsewhere (the deposit's footprint: the volume measure also spreads a particle's
// volume into the cells next to it).
struct HazardMaps {
  geometry::Raster bed, max_depth, max_speed, max_pressure, arrival, deposit, deposit_cells;
};
HazardMaps hazard_maps(const io::ColumnTable& move, const geometry::Raster& bed, double density,
                       const DepthMeasure& depth);
// 3D: a surveyed post-failure ground raster, sampled (bilinear) at the centres of the maps'
// cells; returns the map of deposit minus surveyed thickness (NaN where the survey holds no
// data) and puts the fit into r.
geometry::Raster fit_maps_to_raster(Runout& r, const HazardMaps& h, const geometry::Raster& post,
                                    double min_depth);
// The toe of the deposit into r (2D: over r.section; 3D: over the deposit map of h): the runout
// of the deposit rather than of the farthest particle. A sheet one particle thick reads at
// most one spacing deep by either measure, so a depth of 1.5 spacings leaves out the particles
// that spray ahead of the mass (Wangjiayan's level floor).
void deposit_toe(Runout& r, const HazardMaps* h, double depth);

// 3D: the section line from `from` to `to` (map coordinates) through the maps, sampled every
// `every` metres (bilinear), into r.section as a 2D run's SECTION.DAT has it: station, bed,
// pre-failure surface (surface0, e.g. SURFACE.tif; null: the bed), its release thickness, the
// largest depth, speed and rho v^2, the arrival (-1: never) and the deposit; post (null: none)
// the surveyed post-failure ground. Throws InputError when the line leaves the maps.
void section_from_maps(Runout& r, const HazardMaps& h, const geometry::Raster* surface0,
                       const geometry::Raster* post, Vec2 from, Vec2 to, double every);
// HAZARD.DAT: x y [map m] bed shade max_depth max_speed max_pressure arrival deposit, one line
// per cell (blank line between rows, for gnuplot's image plots); shade is a hillshade in [0, 1]
// (light from the north-west, 45 deg up).
void write_hazard_table(const std::string& path, const HazardMaps& h, const std::string& provenance);

void write_runout_table(const std::string& path, const Runout& r, const std::string& provenance);
void write_section_table(const std::string& path, const Runout& r, const std::string& provenance);
// Key-value lines: runout, Fahrboeschung, peaks, duration, deposit.
std::string runout_summary(const Runout& r);

}  // namespace sph::analysis
