// The recogniser's state per frame and hand (action_trace.hpp).
#include "werkbank/perception/actions/action_trace.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace werkbank::perception {

std::vector<std::string> trace_lines(const ActionRecogniser& recogniser, double t) {
  static constexpr const char* kStates[] = {"empty", "holding", "unknown"};
  std::vector<std::string> lines;
  for (Hand h : {Hand::left, Hand::right}) {
    if (!recogniser.has_hand(h)) continue;  // a one-handed domain (office)
    const auto& hand = recogniser.hand(h);
    const auto& filter = hand.filter();
    const auto& children = filter.models().children;
    std::vector<int> count(children.size(), 0), bound(children.size(), 0);
    std::vector<double> share(children.size(), 0.0);
    for (size_t i = 0; i < filter.samples().size(); ++i) {
      const auto c = static_cast<size_t>(filter.samples()[i].child);
      ++count[c];
      share[c] += filter.weights()[i];
      bound[c] += filter.samples()[i].psi.object != 0;
    }
    nlohmann::ordered_json j;
    j["t"] = std::round(t * 1000) / 1000;
    j["hand"] = std::string(reasoning::to_string(h));
    j["ghc"] = kStates[static_cast<int>(hand.contents().state)];
    j["direction"] = std::round(hand.direction());
    auto& list = j["children"] = nlohmann::ordered_json::array();
    for (size_t c = 0; c < children.size(); ++c)
      list.push_back({{"name", children[c].name},
                      {"n", count[c]},
                      {"bound", bound[c]},
                      {"w", std::round(share[c] * 1000) / 1000},
                      {"end", std::round(filter.child_end_probabilities()[c] * 1000) / 1000}});
    lines.push_back(j.dump());
  }
  return lines;
}

}  // namespace werkbank::perception
