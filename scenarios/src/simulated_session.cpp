// The sources of a simulated session (simulated_session.hpp).
#include "werkbank/scenarios/simulated_session.hpp"

#include <random>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"
#include "werkbank/scenarios/generated_session.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::scenarios {

struct SimulatedPerson {
  sim::ActivitySequence sequence;
  sim::PersonCameraOptions camera;
  std::vector<cv::Mat> frames;  // rendered on first use

  const cv::Mat& frame(int f) {
    if (frames.empty()) frames.resize(static_cast<std::size_t>(sequence.frames()));
    auto& frame = frames[static_cast<std::size_t>(f)];
    if (frame.empty()) frame = sim::render_person_frame(sequence, f, camera);
    return frame;
  }
};

std::shared_ptr<SimulatedPerson> simulated_person(unsigned seed) {
  auto person = std::make_shared<SimulatedPerson>();
  person->sequence =
      sim::generate_construction_sequence(sim::SimPerson::random(static_cast<int>(seed), 1), seed);
  person->camera.seed = seed;
  return person;
}

std::unique_ptr<pipeline::Source> simulated_person_camera(std::shared_ptr<SimulatedPerson> person,
                                                          double duration) {
  auto next = std::make_shared<int>(0);
  const std::string name = "simulated person " + std::to_string(person->camera.seed);
  return std::make_unique<pipeline::GeneratorSource>(
      name, pipeline::StreamType::image,
      [person, next, duration]() -> std::optional<pipeline::Packet> {
        const int frames = person->sequence.frames();
        if (frames == 0) return std::nullopt;
        const double t = *next / person->sequence.frame_rate;
        if (t > duration) return std::nullopt;
        // The Workbench's stages only read the frame; sharing the kept pixels is safe.
        pipeline::Image image{t, person->frame(*next % frames)};
        ++*next;
        return pipeline::Packet(std::move(image));
      });
}

std::vector<std::unique_ptr<pipeline::Source>> simulated_session_sources(
    unsigned seed, std::shared_ptr<SimulatedPerson> person, const sim::GeneratorOptions& options) {
  // The table session's length, for the person camera (the same generator and seed as
  // generated_session_source).
  std::mt19937 rng(seed);
  const auto session = sim::generate_session(rng, options);
  const double duration = session.frames.empty() ? 0.0 : session.frames.back().t;
  std::vector<std::unique_ptr<pipeline::Source>> sources;
  sources.push_back(generated_session_source(seed, options));
  sources.push_back(simulated_person_camera(person ? person : simulated_person(seed), duration));
  return sources;
}

Result<SimulatedPlan> simulated_plan(unsigned seed, const sim::GeneratorOptions& options) {
  std::mt19937 rng(seed);
  auto session = sim::generate_session(rng, options);
  auto run = reasoning::run_plan(session.plan);
  if (!run.ok() || !run.result)
    return Result<SimulatedPlan>::failure("the plan of the simulated session " +
                                          std::to_string(seed) + " does not build an assembly" +
                                          (run.ok() ? "" : ": " + run.failure));
  return SimulatedPlan{std::move(session.plan), *run.result, session.start};
}

namespace {

class SimulatedTablePainter : public pipeline::TablePainter {
 public:
  SimulatedTablePainter(double mm_per_pixel, std::array<double, 2> origin) : origin_(origin) {
    camera_.mm_per_pixel = mm_per_pixel;
  }

  pipeline::TablePicture paint(const std::vector<reasoning::TableItem>& table) const override {
    std::vector<sim::TablePartPlacement> placements;
    std::vector<pipeline::TablePicture::Part> owners;  // scene id, label per placement
    for (const auto& item : table) {
      std::vector<assembly::Part> parts;
      if (item.is_assembly) {
        if (auto a = assembly::parse_assembly(item.notation)) parts = a->parts();
      } else if (auto p = assembly::parse_part(item.notation)) {
        parts.push_back(*p);
      }
      double x = item.position.x;
      for (const auto& p : parts) {
        if (!assembly::Catalogue::standard().find_type(p.type)) continue;
        placements.push_back({p.type, p.colour, {x, item.position.y}, 0.0});
        owners.push_back({item.id, p.kind(), {}});
        x += 30;
      }
    }
    auto drawn = sim::render_table_parts(camera_, placements, origin_);
    pipeline::TablePicture picture;
    picture.image = std::move(drawn.image);
    for (std::size_t i = 0; i < drawn.parts.size() && i < owners.size(); ++i) {
      owners[i].box = drawn.parts[i].box;
      picture.parts.push_back(std::move(owners[i]));
    }
    return picture;
  }

  std::array<double, 2> pixel(const reasoning::TablePosition& position) const override {
    const double s = camera_.mm_per_pixel;
    return {(position.x - origin_[0]) / s + camera_.width / 2.0,
            camera_.height - (position.y - origin_[1]) / s};
  }

 private:
  sim::TableCameraOptions camera_;
  std::array<double, 2> origin_;
};

}  // namespace

std::shared_ptr<const pipeline::TablePainter> simulated_table_painter(
    double mm_per_pixel, std::array<double, 2> origin) {
  return std::make_shared<SimulatedTablePainter>(mm_per_pixel, origin);
}

}  // namespace werkbank::scenarios
