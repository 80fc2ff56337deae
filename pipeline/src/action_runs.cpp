// Action recognition alone on hands and objects streams: `werkbank actions recognize` and
// `werkbank actions areas`.
#include "werkbank/pipeline/action_runs.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

using perception::GestureModelSet;

Result<std::vector<reasoning::Observation>> read_hands_and_objects(
    const std::vector<std::string>& inputs, const LineSink& problem) {
  std::vector<reasoning::Observation> observations;
  for (const auto& input : inputs) {
    auto in = core::Input::open(input);
    if (!in) return in.error();
    auto stream = reasoning::read_observations(in.value().stream(), in.value().name());
    for (const auto& p : stream.problems) problem(p.message);
    for (auto& o : stream.observations)
      if (o.stream == reasoning::StreamKind::hands || o.stream == reasoning::StreamKind::objects)
        observations.push_back(std::move(o));
  }
  std::stable_sort(observations.begin(), observations.end(), [](const auto& x, const auto& y) {
    if (x.t != y.t) return x.t < y.t;
    return x.stream == reasoning::StreamKind::objects && y.stream != x.stream;
  });
  return observations;
}

namespace {

// The Workbench with action recognition only on the trained `models` of `domain`.
Result<Workbench> action_workbench(const std::string& domain, GestureModelSet models,
                                   double area_min_weight = -1) {
  WorkbenchOptions options;
  options.stages = {std::nullopt, std::nullopt, false, false};
  options.actions.domain = domain;
  options.actions.trained = std::make_shared<const GestureModelSet>(std::move(models));
  options.actions.area_min_weight = area_min_weight;
  return Workbench::create(options);
}

// Runs `bench` on the observations in their order.
Status run_on(Workbench& bench, std::vector<reasoning::Observation> observations) {
  bench.add_source(GeneratorSource::of("hands and objects", StreamType::observations,
                                       {observations.begin(), observations.end()}));
  return bench.run();
}

}  // namespace

Result<RecognisedActions> recognise_actions(const ActionRunOptions& a, GestureModelSet models,
                                            const LineSink& problem) {
  auto bench = action_workbench(a.domain, std::move(models));
  if (!bench) return bench.error();
  auto read = read_hands_and_objects(a.inputs, problem);
  if (!read) return read.error();
  auto out = core::Output::open(a.out);
  if (!out) return out.error();
  std::ofstream trace;
  if (!a.trace.empty()) {
    trace.open(a.trace);
    if (!trace) return Error("cannot write " + a.trace);
  }
  RecognisedActions counts;
  std::ostream& o = out.value().stream();
  bench.value().on_action_frame([&](const ActionStage& stage, double) {
    for (const auto& line : stage.last_lines()) o << line << "\n";
    counts.actions += static_cast<int>(stage.last_lines().size());
    if (trace.is_open())
      for (const auto& line : stage.trace_lines()) trace << line << "\n";
  });
  counts.lines = read->size();
  if (auto ran = run_on(bench.value(), std::move(read).value()); !ran) return ran.error();
  o.flush();
  return counts;
}

Result<DrawnAreas> draw_action_areas(const AreaRunOptions& a, GestureModelSet models,
                                     const LineSink& problem) {
  auto domain = perception::load_action_domain(a.domain);
  if (!domain) return domain.error();
  auto bench = action_workbench(a.domain, std::move(models), a.min_weight);
  if (!bench) return bench.error();
  auto read = read_hands_and_objects(a.inputs, problem);
  if (!read) return read.error();
  auto out = core::Output::open(a.out);
  if (!out) return out.error();
  const double min_weight = a.min_weight >= 0 ? a.min_weight : domain->area_min_weight;
  struct Picture {
    double t = -1, weight = -1;
    perception::UnifiedAreas areas;
    std::vector<reasoning::SceneObject> objects;
    std::vector<std::array<double, 2>> hands;
  } picture;
  DrawnAreas drawn;
  bench.value().on_action_frame([&](const ActionStage& stage, double t) {
    const auto& areas = stage.last_areas()->areas;
    out.value().stream() << perception::to_json_line(t, areas) << "\n";
    ++drawn.frames;
    double weight = 0;
    for (const auto& u : areas.objects) weight += u.weight;
    const bool take = a.at >= 0 ? picture.t < 0 && t >= a.at - 1e-9 : weight > picture.weight;
    if (take) picture = {t, weight, areas, stage.scene(), stage.hand_positions()};
  });
  if (auto ran = run_on(bench.value(), std::move(read).value()); !ran) return ran.error();
  out.value().stream().flush();
  drawn.picture_t = picture.t;
  if (!a.svg.empty() && picture.t >= 0) {
    std::ostringstream title;
    title << domain->name << ", t = " << std::fixed << std::setprecision(2) << picture.t
          << " s: unified context areas (min weight " << min_weight << ")";
    std::ofstream file(a.svg);
    if (!file || !(file << perception::areas_svg(picture.areas, picture.objects, picture.hands, 192,
                                                 144, title.str())))
      return Error("cannot write " + a.svg);
  }
  return drawn;
}

}  // namespace werkbank::pipeline
