// Ctrl-C during a run: the first SIGINT asks the sources to stop feeding, so
// the pipeline drains and the report of what was simulated is still
// written (marked interrupted); a second one ends the process at once.
#pragma once

namespace edflow::sim {

void install_interrupt_handler();
bool interrupt_requested();
// For tests: behave as if Ctrl-C had been pressed (or reset).
void set_interrupt_requested(bool on);

}  // namespace edflow::sim
