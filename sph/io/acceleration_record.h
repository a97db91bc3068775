#pragma once
// A recorded base acceleration (an accelerogram, a shaking-table drive signal) as users have
// it: a text file of rows "t a", time [s] and acceleration along x, '#' comments; `scale`
// multiplies the values (9.81 for a record in g). Times must increase strictly. The record is
// read by discretize and carried in 2.dat (NSHAKE, physics/body_force.h reads it).
#include <string>
#include <vector>

namespace sph::io {

struct AccelerationRecord {
  std::vector<double> t;   // [s]
  std::vector<double> a;   // [m/s2]
};

AccelerationRecord read_acceleration_record(const std::string& path, double scale = 1.0);

}  // namespace sph::io
