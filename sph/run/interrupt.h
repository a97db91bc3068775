#pragma once
// SIGINT and SIGTERM end a run cleanly: the handler only records the signal, and the time loop
// stops at the end of the step it is in, writes that step's frame, closes its outputs with a
// note and writes the restart state, so that the run can be resumed with --restart.
namespace sph::run {

// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_interrupt_handlers();
// The signal received since the handlers were installed, 0 if none.
int pending_interrupt();
// Forgets a received signal (tests, a second run in the same process).
void clear_interrupt();

}  // namespace sph::run
