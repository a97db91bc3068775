#pragma once
// Paths as written into the generated scripts: the script lives in the output folder and
// names its data file relative to that folder, so the folder can be rerun with
// 'cd OUTDIR && gnuplot plotmove.gp' and moved together with the data.
#include <string>

namespace sph::plot {

// `target` as seen from folder `dir`: relative when both are on one tree, else absolute.
std::string path_from(const std::string& dir, const std::string& target);
// `folder` next to `file` ('frames' for 'run/MOVE.MGF' gives 'run/frames').
std::string sibling_folder(const std::string& file, const std::string& folder);

// Throws UsageError unless `path` is a regular file: gnuplot reads a table again for every
// picture, which a pipe or a terminal (cat MOVE.MGF | plotmove /dev/stdin) cannot give; the
// pictures would come out empty while the tool reported success.
void require_regular_file(const std::string& path);

}  // namespace sph::plot
