#pragma once
// The simulated session of `werkbank serve --sim` and `werkbank run --sim`, seen by both
// cameras:
//   - the table camera: sim/'s generated construction session of `seed`
//     (generated_session.hpp: a random valid plan, noisy recognition results at 10 Hz);
//     these are the recognition results the generator simulates, not pixels, so the page's
//     table picture is painted from the scene (simulated_table_painter);
//   - the person camera: frames rendered from a simulated person performing the thesis's
//     test sequence (sim/person_camera.hpp, 192 x 144 at 25 Hz), repeated for as long as the
//     table session lasts. The two are not synchronised: the person does the thesis's
//     sequence, the table shows the generated plan.
//
// Rendering a frame costs more than segmenting it, so a person's frames are rendered once and
// kept (SimulatedPerson): a session repeats the sequence, and `werkbank serve --sim --loop`
// shows the same person at every round, each round a new table session.
//
//   auto person = simulated_person(7);
//   Workbench bench = Workbench::create(options).value();
//   for (auto& source : simulated_session_sources(7, person)) bench.add_source(std::move(source));

#include <array>
#include <memory>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/table_painter.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::scenarios {

// sim/'s person `seed` doing the thesis's test sequence, its frames rendered on first use and
// kept. Shared by the sources made from it (one thread at a time).
struct SimulatedPerson;
std::shared_ptr<SimulatedPerson> simulated_person(unsigned seed);

// The table session of `seed` and `person`'s camera for as long as the session lasts
// (a new person of the same seed when null).
std::vector<std::unique_ptr<pipeline::Source>> simulated_session_sources(
    unsigned seed, std::shared_ptr<SimulatedPerson> person = nullptr,
    const sim::GeneratorOptions& options = {});

// What the table session of `seed` builds, to be guided along (`werkbank serve --sim
// --guided`): the generator's plan, the assembly it places last and the time its first step
// is due (the initial scene lies on the table before).
struct SimulatedPlan {
  assembly::Plan plan;
  assembly::Assembly result;
  double first_step = 0;
};
Result<SimulatedPlan> simulated_plan(unsigned seed, const sim::GeneratorOptions& options = {});

// `person`'s frames from t = 0 to `duration` seconds (image stream), the sequence repeated.
std::unique_ptr<pipeline::Source> simulated_person_camera(std::shared_ptr<SimulatedPerson> person,
                                                          double duration);

// The scene's table contents as sim/'s table camera (640 x 480) draws them: each part where
// the part memory has it, an assembly's parts in a row 30 mm apart from its position (as the
// generated session lays them out); `mm_per_pixel` and `origin` (the table position at the
// image's bottom middle) place the table in the image. For the page of `werkbank serve --sim`,
// which has no table camera image.
std::shared_ptr<const pipeline::TablePainter> simulated_table_painter(
    double mm_per_pixel = 1.5, std::array<double, 2> origin = {350.0, 60.0});

}  // namespace werkbank::scenarios
