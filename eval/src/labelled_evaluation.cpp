// Action models on labelled recordings and the F factors by cross-validation
// (labelled_evaluation.hpp).
#include "werkbank/eval/labelled_evaluation.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/learned_context.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

namespace {

// The parent's symbolic action ("" when the domain does not name the parent).
std::string action_of(const ActionDomain& domain, const std::string& parent) {
  for (const auto& p : domain.parents)
    if (p.name == parent) return p.action;
  return "";
}

// One recording's events matched against its parent labels, added to `score`.
void score_stream(ActionRecogniser& recogniser, const ActionDomain& domain,
                  const LabelledStream& stream, double late, LabelledScore& score) {
  recogniser.reset();
  std::vector<RecognisedAction> events;
  for (size_t f = 0; f < stream.t.size(); ++f)
    for (auto& a : recogniser.step(stream.left[f], stream.right[f], stream.objects[f], stream.t[f]))
      events.push_back(std::move(a));
  std::vector<bool> used(events.size(), false);
  for (const auto& label : stream.parents) {
    ++score.actions;
    score.with_object += !label.object.empty();
    const std::string action = action_of(domain, label.parent);
    const double from = (label.start + label.end) / 2, to = label.end + late;
    for (size_t i = 0; i < events.size(); ++i) {
      const auto& e = events[i];
      const bool hand = label.hand == "both" ||
                        (e.hand && (*e.hand == reasoning::Hand::left) == (label.hand == "left"));
      if (used[i] || e.t < from || e.t > to || e.action != action || !hand) continue;
      used[i] = true;
      ++score.recognised;
      score.object_right += !label.object.empty() && e.object == label.object;
      break;
    }
  }
  score.extra += static_cast<int>(std::count(used.begin(), used.end(), false));
}

void add(LabelledScore& to, const LabelledScore& s) {
  to.actions += s.actions;
  to.recognised += s.recognised;
  to.with_object += s.with_object;
  to.object_right += s.object_right;
  to.extra += s.extra;
}

}  // namespace

double LabelledScore::score() const {
  const int total = actions + with_object;
  return total ? static_cast<double>(recognised + object_right - extra) / total : 0.0;
}

Result<LabelledScore> score_on_labelled(const ActionDomain& domain_in,
                                        const GestureModelSet& models,
                                        const std::vector<LabelledStream>& streams,
                                        const LabelledScoreOptions& options) {
  ActionDomain domain = domain_in;
  if (options.samples > 0) domain.samples = options.samples;
  auto created = ActionRecogniser::create(domain, models);
  if (!created) return created.error();
  ActionRecogniser recogniser = std::move(created).value();
  LabelledScore score;
  for (const auto& s : streams) score_stream(recogniser, domain, s, options.late, score);
  return score;
}

std::vector<ContextFactors> default_factor_grid() {
  std::vector<ContextFactors> grid;
  for (const auto& [necessary, missing] :
       {std::pair{1.05, 0.95}, std::pair{1.3, 0.7}, std::pair{2.0, 0.5}, std::pair{4.0, 0.25}}) {
    ContextFactors f;
    f.necessary = necessary;
    f.missing = missing;
    f.optional = f.nocontext = 1.0;
    grid.push_back(f);
  }
  return grid;
}

Result<FactorChoice> choose_factors(const ActionDomain& domain, const GestureModelSet& spec,
                                    const std::vector<LabelledStream>& streams,
                                    const std::vector<ContextFactors>& grid,
                                    LabelledScoreOptions options,
                                    const std::function<void(const std::string&)>& progress) {
  if (streams.size() < 3)
    return Error{
        "choosing the F factors by leave-one-recording-out needs at least 3 labelled "
        "recordings, got " +
        std::to_string(streams.size())};
  if (grid.empty()) return Error{"the F factor grid is empty"};
  if (options.samples <= 0) options.samples = 1000;
  FactorChoice choice;
  for (const auto& f : grid) choice.grid.push_back({f, {}});
  for (size_t held = 0; held < streams.size(); ++held) {
    std::vector<LabelledStream> others;
    for (size_t i = 0; i < streams.size(); ++i)
      if (i != held) others.push_back(streams[i]);
    auto models = train_from_labelled(spec, domain, others);
    if (!models) return models.error();
    auto learned = learn_context_areas(domain, others, {});
    if (!learned) return learned.error();
    for (auto& row : choice.grid) {
      ActionDomain fold = learned->domain;
      fold.factors = row.factors;
      auto s = score_on_labelled(fold, *models, {streams[held]}, options);
      if (!s) return s.error();
      add(row.held_out, *s);
    }
  }
  const auto best = std::max_element(choice.grid.begin(), choice.grid.end(), [](auto& a, auto& b) {
    return a.held_out.score() < b.held_out.score();
  });
  choice.chosen = best->factors;
  for (const auto& row : choice.grid) progress("cross-validation " + describe(row));
  return choice;
}

std::string describe(const FactorScore& row) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "F " << row.factors.necessary << "/"
    << row.factors.missing << ": " << row.held_out.recognised << " of " << row.held_out.actions
    << " actions, " << row.held_out.object_right << " of " << row.held_out.with_object
    << " objects, " << row.held_out.extra << " extra (score " << row.held_out.score() << ")";
  return s.str();
}

}  // namespace werkbank::eval
