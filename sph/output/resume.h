#pragma once
// Continuing an output table after a restart (dlsph --restart): the earlier run's file is
// copied up to the restart step, so that the resumed run appends to it and an interrupted and
// resumed run ends with the tables of an unbroken one.
#include <iosfwd>
#include <string>

namespace sph::output {

// Copies to `out` the lines of the table `path` (MOVE.MGF, STEP.DAT or FORCE.DAT) that
// precede step `step`: its header, the frames ('# frame K step N') or rows (first column the
// step) before that step, without the '# run stopped' notes and the blank lines at the cut.
// Throws InputError when the file's '# columns:' line is not `columns_line` (another mode or
// scene). Returns the number of frames copied.
int copy_before_step(const std::string& path, const std::string& columns_line, long step,
                     std::ostream& out);

}  // namespace sph::output
