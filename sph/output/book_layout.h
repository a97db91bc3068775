#pragma once
// The book's layouts of MOVE.MGF and STEP.DAT (dlsph --legacy-output), for post-processors
// written for the original program. The book (ch. 3.2.2) names what the files hold but does not
// print their layout; its Visual Basic windows read them line by line and split each line into
// numbers ("Line Input" and "Split"), so these are bare numbers with no comment lines:
//   book/MOVE.MGF: per snapshot one line with the step number (the Move window's step label),
//                  then one line "x y" [m] per particle, in 1.dat's order;
//   book/STEP.DAT: per output step one line per tracked particle, "step time id velocity
//                  displacement pressure" [-, s, -, m/s, m, Pa]: the speed, the distance moved
//                  from the start and the pressure the Plot window draws against time.
// They are made from the run's own MOVE.MGF and STEP.DAT, which stay as they are (restarts,
// checkpoints and the plotting tools go on using them).
#include <string>

namespace sph::output {

// Reads `folder`/MOVE.MGF and STEP.DAT and writes `folder`/book/MOVE.MGF and book/STEP.DAT
// (each to a temporary file renamed into place). Returns the number of snapshots written.
int write_book_layouts(const std::string& folder);

}  // namespace sph::output
