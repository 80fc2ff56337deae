// Loading and checking a recognition domain (domain.hpp).
#include "werkbank/perception/actions/domain.hpp"

#include <nlohmann/json.hpp>

#include "domain_files.hpp"
#include "werkbank/core/json_problems.hpp"

namespace werkbank::perception {
namespace {

using nlohmann::json;

// The string field `key` of `j` (required or optional), or an error naming `field`.
Result<std::string> string_field(const json& j, const char* key, const std::string& field,
                                 bool required) {
  if (!j.contains(key)) {
    if (required) return Error{field + " is missing"};
    return std::string();
  }
  if (!j.at(key).is_string()) return Error{field + " must be a string"};
  return j.at(key).get<std::string>();
}

}  // namespace

const DomainActivity* Domain::activity(const std::string& parent) const {
  for (const auto& a : activities)
    if (a.parent == parent) return &a;
  return nullptr;
}

std::string Domain::put_screw_parent() const {
  for (const auto& a : activities)
    if (a.post_processor == "put_screw") return a.parent;
  return "";
}

Status Domain::check(const GestureModelSet& models) const {
  const std::string where = file.empty() ? name : file.string();
  for (size_t i = 0; i < activities.size(); ++i)
    if (models.parent_index(activities[i].parent) < 0)
      return Status::failure(where + ": activities[" + std::to_string(i) + "].parent '" +
                             activities[i].parent + "' is not a parent model of " + models.name);
  if (put_screw) {
    for (const auto* child : {&put_screw->start_child, &put_screw->end_child})
      if (models.child_index(*child) < 0)
        return Status::failure(where + ": post_processors.put_screw names child '" + *child +
                               "', which is not a child model of " + models.name);
  }
  return ok_status();
}

Result<Domain> Domain::parse(const std::string& text, const std::string& where,
                             const std::filesystem::path& folder) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    return Error{where + ": " + core::json_problem(text, e.what())};
  }
  if (!j.is_object()) return Error{where + ": a domain file is one JSON object"};
  Domain d;
  auto fail = [&](const std::string& what) { return Result<Domain>::failure(where + ": " + what); };
  auto name = string_field(j, "name", "name", true);
  if (!name) return fail(name.error().message);
  d.name = *name;
  auto about = string_field(j, "about", "about", false);
  if (!about) return fail(about.error().message);
  d.about = *about;
  auto models = string_field(j, "models", "models", true);
  if (!models) return fail(models.error().message);
  d.models_file = (folder / *models).lexically_normal();
  if (!std::filesystem::exists(d.models_file))
    return fail("models names " + d.models_file.string() + ", which does not exist");
  auto catalogue = string_field(j, "catalogue", "catalogue", false);
  if (!catalogue) return fail(catalogue.error().message);
  if (!catalogue->empty()) {
    d.catalogue_file = (folder / *catalogue).lexically_normal();
    if (!std::filesystem::exists(d.catalogue_file))
      return fail("catalogue names " + d.catalogue_file.string() + ", which does not exist");
  }
  if (j.contains("post_processors")) {
    const json& pp = j.at("post_processors");
    if (!pp.is_object()) return fail("post_processors must be an object of name -> parameters");
    for (const auto& [key, value] : pp.items()) {
      if (key != "put_screw")
        return fail("post_processors." + key + " is unknown (known: put_screw)");
      if (!value.is_object()) return fail("post_processors.put_screw must be an object");
      PutScrewParameters p;
      auto start =
          string_field(value, "start_child", "post_processors.put_screw.start_child", false);
      auto end = string_field(value, "end_child", "post_processors.put_screw.end_child", false);
      if (!start) return fail(start.error().message);
      if (!end) return fail(end.error().message);
      if (!start->empty()) p.start_child = *start;
      if (!end->empty()) p.end_child = *end;
      if (value.contains("reject_factor")) {
        if (!value.at("reject_factor").is_number() ||
            !(value.at("reject_factor").get<double>() > 0))
          return fail("post_processors.put_screw.reject_factor must be a number > 0");
        p.reject_factor = value.at("reject_factor").get<double>();
      }
      d.put_screw = p;
    }
  }
  if (!j.contains("activities") || !j.at("activities").is_array())
    return fail("activities must be an array of {\"parent\",\"hand\",\"action\"}");
  const json& acts = j.at("activities");
  for (size_t i = 0; i < acts.size(); ++i) {
    const std::string field = "activities[" + std::to_string(i) + "]";
    const json& a = acts[i];
    if (!a.is_object()) return fail(field + " must be an object");
    DomainActivity act;
    auto parent = string_field(a, "parent", field + ".parent", true);
    if (!parent) return fail(parent.error().message);
    act.parent = *parent;
    if (d.activity(act.parent) != nullptr)
      return fail(field + ".parent '" + act.parent + "' is named twice");
    auto hand = string_field(a, "hand", field + ".hand", false);
    if (!hand) return fail(hand.error().message);
    if (*hand == "left" || *hand == "right") {
      act.hand = reasoning::hand_from_string(*hand);
    } else if (*hand == "both") {
      act.both_hands = true;
    } else if (!hand->empty() && *hand != "none") {
      return fail(field + ".hand must be left, right, both or none, got '" + *hand + "'");
    }
    auto action = string_field(a, "action", field + ".action", false);
    if (!action) return fail(action.error().message);
    act.action = *action;
    auto post = string_field(a, "post_processor", field + ".post_processor", false);
    if (!post) return fail(post.error().message);
    if (!post->empty() && *post != "put_screw")
      return fail(field + ".post_processor must be put_screw or absent, got '" + *post + "'");
    if (!post->empty() && !d.put_screw)
      return fail(field + ".post_processor names put_screw, but post_processors has none");
    act.post_processor = *post;
    d.activities.push_back(std::move(act));
  }
  int triggers = 0;
  for (const auto& a : d.activities) triggers += a.post_processor == "put_screw" ? 1 : 0;
  if (triggers > 1) return fail("only one activity may name post_processor put_screw");
  return d;
}

Result<Domain> Domain::load(const std::filesystem::path& file) {
  return internal::load_domain_file<Domain>(file, "domain");
}

Result<Domain> load_domain(const std::string& name_or_path) {
  auto file = internal::find_domain_file(name_or_path, "domain.json", "domain");
  if (!file) return file.error();
  return Domain::load(file.value());
}

}  // namespace werkbank::perception
