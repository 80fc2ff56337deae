// Action models with symbolic context, Algorithm 1 and Eq. 6.9 (action_model.hpp).
#include "werkbank/perception/actions/action_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "domain_files.hpp"
#include "werkbank/core/enum_words.hpp"
#include "werkbank/core/json_problems.hpp"

namespace werkbank::perception {
namespace {

using nlohmann::json;

constexpr core::EnumWords<ContextImportance, 3> kImportanceWords{
    {{{ContextImportance::irrelevant, "irrelevant"},
      {ContextImportance::necessary, "necessary"},
      {ContextImportance::optional, "optional"}}}};
constexpr core::EnumWords<ContextOrientation, 2> kOrientationWords{
    {{{ContextOrientation::relative, "relative"}, {ContextOrientation::absolute, "absolute"}}}};
constexpr core::EnumWords<HoldingState, 3> kStateWords{{{{HoldingState::empty, "empty"},
                                                         {HoldingState::holding, "holding"},
                                                         {HoldingState::unknown, "unknown"}}}};
constexpr core::EnumWords<ActionEffect, 4> kEffectWords{{{{ActionEffect::none, "none"},
                                                          {ActionEffect::holding, "holding"},
                                                          {ActionEffect::empty, "empty"},
                                                          {ActionEffect::unknown, "unknown"}}}};

struct Parser {
  std::string where;
  std::string error;
  bool fail(const std::string& what) {
    if (error.empty()) error = where + ": " + what;
    return false;
  }
  bool number(const json& j, const char* key, const std::string& field, double& out) {
    if (!j.contains(key)) return true;
    if (!j.at(key).is_number()) return fail(field + "." + key + " must be a number");
    out = j.at(key).get<double>();
    return true;
  }
  bool string(const json& j, const char* key, const std::string& field, std::string& out,
              bool required) {
    if (!j.contains(key)) return required ? fail(field + "." + key + " is missing") : true;
    if (!j.at(key).is_string()) return fail(field + "." + key + " must be a string");
    out = j.at(key).get<std::string>();
    return true;
  }
  template <typename Enum, std::size_t N>
  bool word(const json& j, const char* key, const std::string& field,
            const core::EnumWords<Enum, N>& words, Enum& out) {
    std::string w;
    if (!string(j, key, field, w, false)) return false;
    if (w.empty()) return true;
    auto e = words.parse(w);
    if (!e)
      return fail(field + "." + key + " must be one of " + words.list() + ", got '" + w + "'");
    out = *e;
    return true;
  }
  bool step(const json& j, const std::string& field, ContextStep& c) {
    if (!j.is_object()) return fail(field + " must be an object");
    if (!number(j, "until", field, c.until)) return false;
    if (!word(j, "importance", field, kImportanceWords, c.importance)) return false;
    if (!word(j, "orientation", field, kOrientationWords, c.area.orientation)) return false;
    if (!number(j, "alpha", field, c.area.alpha) || !number(j, "beta", field, c.area.beta) ||
        !number(j, "radius", field, c.area.radius))
      return false;
    std::string type;
    if (!string(j, "type", field, type, c.importance != ContextImportance::irrelevant))
      return false;
    if (type == "X") {
      c.type.kind = ContextTypeKind::any_object;
    } else if (type == "other-hand") {
      c.type.kind = ContextTypeKind::other_hand;
    } else {
      c.type.kind = ContextTypeKind::object_type;
      c.type.type = type;
    }
    if (c.importance != ContextImportance::irrelevant && !(c.area.radius > 0))
      return fail(field + ".radius must be > 0 for a " +
                  std::string(kImportanceWords.word(c.importance)) + " context");
    if (c.area.beta < c.area.alpha || c.area.beta - c.area.alpha > 360)
      return fail(field + ": alpha..beta must be an interval of at most 360 degrees");
    return true;
  }
  bool child(const json& j, const std::string& field, ActionChildModel& m) {
    if (!j.is_object()) return fail(field + " must be an object");
    if (!string(j, "name", field, m.name, true) ||
        !string(j, "trajectory", field, m.trajectory, true))
      return false;
    if (!word(j, "precondition", field, kStateWords, m.precondition)) return false;
    if (!string(j, "holds", field, m.holds, false)) return false;
    if (!m.holds.empty() && m.precondition != HoldingState::holding)
      return fail(field + ".holds needs precondition holding");
    if (!word(j, "effect", field, kEffectWords, m.effect)) return false;
    if (j.contains("context") && j.contains("steps"))
      return fail(field + " has both context and steps; give one");
    if (j.contains("steps")) {
      const json& s = j.at("steps");
      if (!s.is_array() || s.empty()) return fail(field + ".steps must be a non-empty array");
      for (size_t i = 0; i < s.size(); ++i) {
        ContextStep c;
        if (!step(s[i], field + ".steps[" + std::to_string(i) + "]", c)) return false;
        c.until = static_cast<double>(i + 1) / static_cast<double>(s.size());
        m.context.push_back(c);
      }
    } else if (j.contains("context")) {
      return context(j.at("context"), field + ".context", m.context);
    }
    return true;
  }
  // A context as segments ("until" growing to 1); [] is a child without context.
  bool context(const json& s, const std::string& field, std::vector<ContextStep>& out) {
    if (!s.is_array()) return fail(field + " must be an array");
    double last = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      ContextStep c;
      const std::string f = field + "[" + std::to_string(i) + "]";
      if (!step(s[i], f, c)) return false;
      if (!(c.until > last) || c.until > 1.0)
        return fail(f + ".until must grow and lie in (0, 1], got " + std::to_string(c.until));
      last = c.until;
      out.push_back(c);
    }
    if (!out.empty() && out.back().until != 1.0) return fail(field + " must end with until 1");
    return true;
  }
  bool factors(const json& f, const std::string& field, ContextFactors& out) {
    if (!f.is_object()) return fail(field + " must be an object");
    if (!number(f, "necessary", field, out.necessary) ||
        !number(f, "optional", field, out.optional) || !number(f, "missing", field, out.missing) ||
        !number(f, "nocontext", field, out.nocontext))
      return false;
    if (auto s = out.validate(); !s) return fail(s.error().message);
    return true;
  }
};

// A context step in the domain file's form.
json step_json(const ContextStep& c) {
  json j = {{"until", c.until}, {"importance", kImportanceWords.word(c.importance)}};
  if (c.importance == ContextImportance::irrelevant) return j;
  j["orientation"] = kOrientationWords.word(c.area.orientation);
  j["alpha"] = c.area.alpha;
  j["beta"] = c.area.beta;
  j["radius"] = c.area.radius;
  j["type"] = c.type.kind == ContextTypeKind::any_object   ? std::string("X")
              : c.type.kind == ContextTypeKind::other_hand ? std::string("other-hand")
                                                           : c.type.type;
  return j;
}

}  // namespace

bool ContextArea::contains(std::array<double, 2> hand, double direction_degrees,
                           std::array<double, 2> object) const {
  const double dx = object[0] - hand[0], dy = object[1] - hand[1];
  const double d2 = dx * dx + dy * dy;
  if (d2 > radius * radius) return false;
  if (beta - alpha >= 360.0 || d2 == 0.0) return true;
  double angle = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
  if (orientation == ContextOrientation::relative) angle -= direction_degrees;
  // The angle's representative in [α, α + 360) must not exceed β.
  const double from_alpha = angle - alpha - 360.0 * std::floor((angle - alpha) / 360.0);
  return from_alpha <= beta - alpha;
}

const ContextStep& ActionChildModel::context_at(int step, int length) const {
  static const ContextStep kIrrelevant{};
  if (context.empty() || length <= 0) return kIrrelevant;
  const double f = (step + 0.5) / length;
  for (const auto& c : context)
    if (f <= c.until) return c;
  return context.back();
}

bool ActionChildModel::has_context() const {
  for (const auto& c : context)
    if (c.importance != ContextImportance::irrelevant) return true;
  return false;
}

std::string ActionChildModel::context_object_type() const {
  for (const auto& c : context)
    if (c.importance != ContextImportance::irrelevant &&
        c.type.kind == ContextTypeKind::object_type)
      return c.type.type;
  return "";
}

Status ContextFactors::validate() const {
  const std::pair<const char*, double> all[] = {{"necessary", necessary},
                                                {"optional", optional},
                                                {"missing", missing},
                                                {"nocontext", nocontext}};
  for (const auto& [name, value] : all)
    if (!(value > 0))
      return Status::failure(std::string("factors.") + name + " must be > 0, got " +
                             std::to_string(value));
  return ok_status();
}

int ActionDomain::child_index(const std::string& n) const {
  for (size_t i = 0; i < children.size(); ++i)
    if (children[i].name == n) return static_cast<int>(i);
  return -1;
}

// A minimal domain file (action_model.hpp): actions, hands, optional children, object types.
Result<ActionDomain> parse_minimal(const json& j, const std::string& where) {
  Parser p{where, ""};
  ActionDomain d;
  if (!p.string(j, "name", "domain", d.name, true)) return Error{p.error};
  for (const char* key : {"trajectories", "children", "parents", "factors", "generator"})
    if (j.contains(key))
      return Error{where + ": a minimal domain file (with \"actions\") has no \"" + key +
                   "\": it is learned from the recordings"};
  d.generator = "";
  d.learn_context_steps = true;
  d.factors = {};  // the thesis's (p. 111) until cross-validation chooses
  d.area_min_weight = 0.01;
  if (!p.number(j, "area_min_weight", "domain", d.area_min_weight)) return Error{p.error};
  d.hands = {true, true};
  if (j.contains("hands")) {
    const json& h = j.at("hands");
    if (!h.is_array() || h.empty()) return Error{where + ": hands must list \"left\" / \"right\""};
    d.hands = {false, false};
    for (const auto& w : h) {
      if (w != "left" && w != "right")
        return Error{where + ": hands must list \"left\" and/or \"right\", got " + w.dump()};
      d.hands[w == "left" ? 0 : 1] = true;
    }
  }
  if (j.contains("objects")) {
    AreaClassifier all{"all", {}};
    const json& o = j.at("objects");
    if (!o.is_array()) return Error{where + ": objects must be an array of type names"};
    for (const auto& t : o) {
      if (!t.is_string() || t.get<std::string>().empty())
        return Error{where + ": objects must hold non-empty strings, got " + t.dump()};
      all.types.push_back(t.get<std::string>());
    }
    if (!all.types.empty()) d.classifiers.push_back(std::move(all));
  }
  const json& actions = j.at("actions");
  if (!actions.is_array() || actions.empty())
    return Error{where + ": actions must be a non-empty array of {\"name\": …}"};
  for (size_t i = 0; i < actions.size(); ++i) {
    const std::string field = "actions[" + std::to_string(i) + "]";
    const json& a = actions[i];
    ActionParentModel parent;
    if (!a.is_object() || !p.string(a, "name", field, parent.name, true))
      return Error{p.error.empty() ? where + ": " + field + " must be an object" : p.error};
    parent.action = "touch";
    std::vector<std::string> children{"approach", "act", "leave"};
    if (a.contains("children")) {
      const json& c = a.at("children");
      if (!c.is_array() || c.empty() ||
          !std::all_of(c.begin(), c.end(), [](const json& w) { return w.is_string(); }))
        return Error{where + ": " + field + ".children must be a non-empty array of names"};
      children = c.get<std::vector<std::string>>();
    }
    for (const auto& c : children) {
      ActionChildModel m;
      m.name = m.trajectory = parent.name + " " + c;
      if (d.child_index(m.name) >= 0)
        return Error{where + ": " + field + ": child '" + m.name + "' is named twice"};
      m.precondition = HoldingState::empty;
      d.children.push_back(m);
      parent.children.push_back(m.name);
    }
    d.parents.push_back(std::move(parent));
  }
  return d;
}

Result<ActionDomain> ActionDomain::parse(const std::string& text, const std::string& where,
                                         const std::filesystem::path& folder) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    return Error{where + ": " + core::json_problem(text, e.what())};
  }
  if (!j.is_object()) return Error{where + ": an action domain file is one JSON object"};
  if (j.contains("actions")) return parse_minimal(j, where);
  Parser p{where, ""};
  ActionDomain d;
  std::string trajectories;
  if (!p.string(j, "name", "domain", d.name, true) ||
      !p.string(j, "trajectories", "domain", trajectories, true))
    return Error{p.error};
  d.trajectories_file = (folder / trajectories).lexically_normal();
  double samples = d.samples;
  if (!p.number(j, "samples", "domain", samples) ||
      !p.number(j, "connect_window", "domain", d.connect_window))
    return Error{p.error};
  if (samples < 10) return Error{where + ": samples must be >= 10"};
  d.samples = static_cast<int>(samples);
  if (!p.string(j, "generator", "domain", d.generator, false)) return Error{p.error};
  if (!p.number(j, "area_min_weight", "domain", d.area_min_weight)) return Error{p.error};
  if (!(d.area_min_weight >= 0 && d.area_min_weight < 1))
    return Error{where + ": area_min_weight must lie in [0, 1)"};
  if (j.contains("relative_areas_at_rest")) {
    if (!j.at("relative_areas_at_rest").is_boolean())
      return Error{where + ": relative_areas_at_rest must be true or false"};
    d.relative_areas_at_rest = j.at("relative_areas_at_rest").get<bool>();
  }
  if (d.generator != "construction" && d.generator != "office")
    return Error{where + ": domain.generator must be construction or office, got '" + d.generator +
                 "'"};
  if (j.contains("hands")) {
    const json& h = j.at("hands");
    if (!h.is_array() || h.empty())
      return Error{where + ": hands must be a non-empty array of \"left\" / \"right\""};
    d.hands = {false, false};
    for (const auto& w : h) {
      if (w == "left")
        d.hands[0] = true;
      else if (w == "right")
        d.hands[1] = true;
      else
        return Error{where + ": hands must list \"left\" and/or \"right\", got " + w.dump()};
    }
  }
  if (j.contains("factors")) {
    const json& f = j.at("factors");
    if (!f.is_object()) return Error{where + ": factors must be an object"};
    if (!p.factors(f, "factors", d.factors)) return Error{p.error};
  }
  if (j.contains("classifiers")) {
    const json& cj = j.at("classifiers");
    if (!cj.is_array()) return Error{where + ": classifiers must be an array"};
    for (size_t i = 0; i < cj.size(); ++i) {
      const std::string field = "classifiers[" + std::to_string(i) + "]";
      AreaClassifier c;
      if (!cj[i].is_object() || !p.string(cj[i], "name", field, c.name, true))
        return Error{p.error.empty() ? where + ": " + field + " must be an object" : p.error};
      const json* types = cj[i].contains("types") ? &cj[i].at("types") : nullptr;
      if (!types || !types->is_array() || types->empty())
        return Error{where + ": " + field + ".types must be a non-empty array of object types"};
      for (const auto& t : *types) {
        if (!t.is_string()) return Error{where + ": " + field + ".types must hold strings"};
        c.types.push_back(t.get<std::string>());
      }
      d.classifiers.push_back(std::move(c));
    }
  }
  if (!j.contains("children") || !j.at("children").is_array() || j.at("children").empty())
    return Error{where + ": children must be a non-empty array of action child models"};
  for (size_t i = 0; i < j.at("children").size(); ++i) {
    ActionChildModel m;
    if (!p.child(j.at("children")[i], "children[" + std::to_string(i) + "]", m))
      return Error{p.error};
    if (d.child_index(m.name) >= 0)
      return Error{where + ": children[" + std::to_string(i) + "].name '" + m.name +
                   "' is named twice"};
    d.children.push_back(std::move(m));
  }
  if (!j.contains("parents") || !j.at("parents").is_array())
    return Error{where + ": parents must be an array"};
  for (size_t i = 0; i < j.at("parents").size(); ++i) {
    const json& pj = j.at("parents")[i];
    const std::string field = "parents[" + std::to_string(i) + "]";
    ActionParentModel m;
    if (!pj.is_object()) return Error{where + ": " + field + " must be an object"};
    if (!p.string(pj, "name", field, m.name, true) ||
        !p.string(pj, "action", field, m.action, false))
      return Error{p.error};
    if (!pj.contains("children") || !pj.at("children").is_array() || pj.at("children").empty())
      return Error{where + ": " + field + ".children must be a non-empty array of names"};
    for (const auto& c : pj.at("children")) {
      if (!c.is_string() || d.child_index(c.get<std::string>()) < 0)
        return Error{where + ": " + field + ".children names '" +
                     (c.is_string() ? c.get<std::string>() : c.dump()) +
                     "', which is not a child model"};
      m.children.push_back(c.get<std::string>());
    }
    if (!m.action.empty() && m.action != "pick" && m.action != "place" && m.action != "connect" &&
        m.action != "touch")
      return Error{where + ": " + field + ".action must be pick, place, connect or touch, got '" +
                   m.action + "'"};
    if (pj.contains("transitions")) {
      const json& tj = pj.at("transitions");
      if (!tj.is_array()) return Error{where + ": " + field + ".transitions must be an array"};
      const size_t k = m.children.size();
      m.transitions.assign(k, std::vector<double>(k, 0.0));
      auto position = [&](const json& e, const char* key) -> int {
        if (!e.contains(key) || !e.at(key).is_string()) return -1;
        for (size_t c = 0; c < k; ++c)
          if (m.children[c] == e.at(key).get<std::string>()) return static_cast<int>(c);
        return -1;
      };
      for (size_t t = 0; t < tj.size(); ++t) {
        const json& e = tj[t];
        const std::string tf = field + ".transitions[" + std::to_string(t) + "]";
        if (!e.is_object()) return Error{where + ": " + tf + " must be an object"};
        const int from = position(e, "from"), to = position(e, "to");
        if (from < 0 || to < 0)
          return Error{where + ": " + tf + ": from and to must name children of this parent"};
        double a = -1;
        if (!p.number(e, "p", tf, a)) return Error{p.error};
        if (!(a > 0 && a <= 1)) return Error{where + ": " + tf + ".p must lie in (0, 1]"};
        m.transitions[static_cast<size_t>(from)][static_cast<size_t>(to)] = a;
      }
      for (size_t r = 0; r < k; ++r) {
        double total = 0;
        for (double a : m.transitions[r]) total += a;
        if (total > 1.0 + 1e-9)
          return Error{where + ": " + field + ".transitions out of '" + m.children[r] +
                       "' sum to " + std::to_string(total) + " > 1"};
      }
    }
    d.parents.push_back(std::move(m));
  }
  return d;
}

Result<ActionDomain> ActionDomain::load(const std::filesystem::path& file) {
  return internal::load_domain_file<ActionDomain>(file, "action domain");
}

Result<ActionDomain> load_action_domain(const std::string& name_or_path) {
  auto file = internal::find_domain_file(name_or_path, "actions.json", "action domain");
  if (!file) return file.error();
  return ActionDomain::load(file.value());
}

std::string context_section(const ActionDomain& domain, const std::string& learned_from) {
  json children = json::array();
  for (const auto& m : domain.children) {
    json steps = json::array();
    for (const auto& c : m.context) steps.push_back(step_json(c));
    children.push_back({{"name", m.name}, {"context", steps}});
  }
  const auto& f = domain.factors;
  json j = {{"domain", domain.name},
            {"factors",
             {{"necessary", f.necessary},
              {"optional", f.optional},
              {"missing", f.missing},
              {"nocontext", f.nocontext}}},
            {"children", children}};
  if (!learned_from.empty()) j["learned_from"] = learned_from;
  return j.dump();
}

Status apply_context_section(ActionDomain& domain, const std::string& section,
                             const std::string& where) {
  if (section.empty()) return ok_status();
  json j;
  try {
    j = json::parse(section);
  } catch (const std::exception& e) {
    return Error{where + ": context: " + core::json_problem(section, e.what())};
  }
  Parser p{where, ""};
  if (!j.is_object()) return Error{where + ": context must be an object"};
  ActionDomain taught = domain;
  if (j.contains("factors") && !p.factors(j.at("factors"), "context.factors", taught.factors))
    return Error{p.error};
  const json* children = j.contains("children") ? &j.at("children") : nullptr;
  if (!children || !children->is_array())
    return Error{where + ": context.children must be an array of {name, context}"};
  for (size_t i = 0; i < children->size(); ++i) {
    const json& c = (*children)[i];
    const std::string field = "context.children[" + std::to_string(i) + "]";
    std::string name;
    if (!c.is_object() || !p.string(c, "name", field, name, true))
      return Error{p.error.empty() ? where + ": " + field + " must be an object" : p.error};
    const int index = taught.child_index(name);
    if (index < 0)
      return Error{where + ": " + field + ".name '" + name + "' is not a child model of domain " +
                   domain.name + " (trained for another domain?)"};
    std::vector<ContextStep> steps;
    if (!c.contains("context") || !p.context(c.at("context"), field + ".context", steps))
      return Error{p.error.empty() ? where + ": " + field + ".context is missing" : p.error};
    taught.children[static_cast<size_t>(index)].context = std::move(steps);
  }
  domain = std::move(taught);
  return ok_status();
}

Result<GestureModelSet> trajectory_spec(const ActionDomain& domain) {
  if (!domain.trajectories_file.empty())
    return GestureModelSet::load_file(domain.trajectories_file);
  GestureModelSet spec;
  spec.name = domain.name + "-hands";
  spec.features = {"vx", "vy"};
  spec.parameters.samples = domain.samples;
  for (const auto& c : domain.children)
    for (const char* suffix : {" L", " R"}) {
      if (!domain.hands[suffix[1] == 'L' ? 0 : 1]) continue;
      const int index = static_cast<int>(spec.children.size());
      spec.children.push_back({c.trajectory + suffix, {}, {}, 0});
      spec.parents.push_back({c.trajectory + suffix, {index}, {{0.0}}});  // Eq. 5.5, k = 1
    }
  if (auto valid = spec.validate(); !valid) return valid.error();
  return spec;
}

Result<GestureModelSet> hand_model_set(const ActionDomain& domain,
                                       const GestureModelSet& trajectories,
                                       const std::string& suffix) {
  GestureModelSet set;
  set.name = domain.name + " " + suffix;
  set.features = trajectories.features;
  set.frame_rate = trajectories.frame_rate;
  set.parameters = trajectories.parameters;
  set.parameters.samples = domain.samples;
  set.connect = trajectories.connect;
  for (const auto& c : domain.children) {
    const std::string name = c.trajectory + " " + suffix;
    const int t = trajectories.child_index(name);
    if (t < 0)
      return Error{domain.file.string() + ": child '" + c.name + "' needs trajectory model '" +
                   name + "', which " + trajectories.name + " does not have"};
    ChildModel m = trajectories.children[static_cast<size_t>(t)];
    m.name = c.name;
    set.children.push_back(std::move(m));
  }
  for (const auto& p : domain.parents) {
    ParentModel m;
    m.name = p.name;
    for (const auto& c : p.children) m.children.push_back(domain.child_index(c));
    // The parent's a_ij, or Eq. 5.5: a_ij = 1 if j = i + 1, else 0.
    const size_t k = m.children.size();
    m.transitions = p.transitions;
    if (m.transitions.empty()) {
      m.transitions.assign(k, std::vector<double>(k, 0.0));
      for (size_t i = 0; i + 1 < k; ++i) m.transitions[i][i + 1] = 1.0;
    }
    set.parents.push_back(std::move(m));
  }
  if (auto s = set.validate(); !s) return Error{s.error().message};
  return set;
}

double context_factor(ContextImportance importance, std::span<const int> in_area, int& object_id,
                      const ContextFactors& factors, std::mt19937_64& rng) {
  // Lines 1-3: no context at this step; Ψ_t = Ψ_{t-1}.
  if (importance == ContextImportance::irrelevant) return factors.nocontext;
  // Lines 6-10: initial binding at the first context occurrence, to a random object of the
  // right type in the context area (none there: stays unbound).
  if (object_id == 0 && !in_area.empty())
    object_id = in_area[std::uniform_int_distribution<size_t>(0, in_area.size() - 1)(rng)];
  // Lines 13-21.
  if (object_id != 0 && std::find(in_area.begin(), in_area.end(), object_id) != in_area.end())
    return importance == ContextImportance::necessary ? factors.necessary : factors.optional;
  return factors.missing;
}

std::vector<ObjectProbability> object_probabilities(std::span<const Sample> samples,
                                                    std::span<const double> weights, int child,
                                                    double phi_max, double end_fraction) {
  std::map<int, double> sums;
  for (size_t i = 0; i < samples.size() && i < weights.size(); ++i) {
    const Sample& s = samples[i];
    if (s.child == child && s.phi > end_fraction * phi_max && s.psi.object != 0)
      sums[s.psi.object] += weights[i];
  }
  std::vector<ObjectProbability> out;
  for (const auto& [id, p] : sums) out.push_back({id, p});
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.probability > b.probability; });
  return out;
}

}  // namespace werkbank::perception
