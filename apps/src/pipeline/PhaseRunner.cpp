#include "pipeline/PhaseRunner.hpp"

#include <iostream>

namespace landslide::app {

void runPhases(const std::vector<std::unique_ptr<Phase>>& phases, RunContext& c, std::string resume_at,
               const std::string& tell) {
  for (const auto& phase : phases) {
    if (c.finished || !c.ok) break;
    if (!resume_at.empty() && phase->name() != resume_at) continue;  // ran before the checkpoint
    resume_at.clear();
    if (!c.setup.quiet) std::cerr << tell << "phase " << phase->name() << "\n";
    c.phases.push_back(phase->run(c));
  }
}

}  // namespace landslide::app
