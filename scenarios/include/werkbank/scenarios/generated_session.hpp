#pragma once
// A generated construction session as a Workbench source: the table stream of sim/'s session
// of `seed` (sim/session_generator.hpp: a random valid plan, noisy recognition results at
// 10 Hz) as observations, read like a recorded file (`werkbank run --generate SEED`).
//
//   bench.add_source(generated_session_source(7));

#include <memory>

#include "werkbank/pipeline/sources.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::scenarios {

// The source is named "generated session SEED".
std::unique_ptr<pipeline::GeneratorSource> generated_session_source(
    unsigned seed, const sim::GeneratorOptions& options = {});

}  // namespace werkbank::scenarios
