// `werkbank track`: skin regions -> Kalman tracks -> the two hands as a `hands` observation
// stream (DESIGN.md), thesis p. 97-100.
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "registry.hpp"
#include "werkbank/perception/hand_tracker.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;

void print_hands(const HandsFrame& h, double t) {
  nlohmann::json hands = nlohmann::json::array();
  if (h.left.valid) hands.push_back({{"hand", "left"}, {"x", h.left.x}, {"y", h.left.y}});
  if (h.right.valid) hands.push_back({{"hand", "right"}, {"x", h.right.x}, {"y", h.right.y}});
  std::cout << nlohmann::json{{"t", t}, {"stream", "hands"}, {"hands", hands}}.dump() << "\n";
}

// INPUT: one JSON line per frame, {"t":…,"regions":[{"cx":…,"cy":…,"area":…,
// "bbox":[x,y,w,h],"face":false,"pixels":[[x,y],…]}]} (pixels optional).
int run_track(const std::string& input, int generate, TrackerOptions options) {
  if (auto s = options.validate(); !s) {
    std::cerr << "werkbank track: " << s.error().message << "\n";
    return 2;
  }
  HandTracker tracker(options);
  if (generate > 0) {
    const auto person = sim::SimPerson::random(generate, 1);
    const auto seq = sim::generate_construction_sequence(person, 1);
    const auto frames = sim::render_regions(seq, {}, static_cast<std::uint64_t>(generate));
    for (int f = 0; f < seq.frames(); ++f) {
      std::vector<TrackerRegion> regions;
      for (const auto& r : frames[f]) {
        TrackerRegion t{r.cx,    r.cy,     static_cast<double>(r.pixels.size()), r.x,     r.y,
                        r.width, r.height, r.is_face && r.sources == 4,          r.pixels};
        regions.push_back(std::move(t));
      }
      print_hands(tracker.step(regions), f / seq.frame_rate);
    }
    return 0;
  }
  std::ifstream in(input);
  if (!in) {
    std::cerr << "werkbank track: cannot read " << input << "\n";
    return 1;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    try {
      const auto j = nlohmann::json::parse(line);
      const double t = j.at("t").get<double>();
      std::vector<TrackerRegion> regions;
      for (const auto& r : j.at("regions")) {
        TrackerRegion tr;
        tr.cx = r.at("cx").get<double>();
        tr.cy = r.at("cy").get<double>();
        tr.area = r.value("area", 0.0);
        if (r.contains("bbox")) {
          tr.x = r["bbox"].at(0).get<int>();
          tr.y = r["bbox"].at(1).get<int>();
          tr.width = r["bbox"].at(2).get<int>();
          tr.height = r["bbox"].at(3).get<int>();
        }
        tr.is_face = r.value("face", false);
        if (r.contains("pixels"))
          for (const auto& p : r["pixels"])
            tr.pixels.emplace_back(p.at(0).get<int>(), p.at(1).get<int>());
        regions.push_back(std::move(tr));
      }
      print_hands(tracker.step(regions), t);
    } catch (const std::exception& e) {
      std::cerr << input << ":" << n << ": skipped (" << e.what()
                << "); expected {\"t\":…,\"regions\":[{\"cx\":…,\"cy\":…}]}\n";
    }
  }
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("track", "Skin regions -> Kalman tracks -> a hands stream");
  auto input = std::make_shared<std::string>();
  auto generate = std::make_shared<int>(0);
  auto options = std::make_shared<TrackerOptions>();
  cmd->add_option("INPUT", *input, "Regions per frame (JSON Lines)");
  cmd->add_option("--generate", *generate, "Track the regions of generated person N instead");
  cmd->add_option("--gate", options->gate, "Association gate, pixels");
  cmd->add_option("--max-misses", options->max_misses,
                  "Frames without a region before a track ends");
  on_run(cmd, invocation, [input, generate, options] {
    if (input->empty() && *generate <= 0) {
      std::cerr << "werkbank track: give INPUT or --generate N\n";
      return 2;
    }
    return run_track(*input, *generate, *options);
  });
}

const CommandRegistration registration{70, &setup};

}  // namespace
}  // namespace werkbank::app
