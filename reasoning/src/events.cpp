// Names, JSON lines and text of the symbolic layer's value types (events.hpp).
#include "werkbank/reasoning/events.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "json_util.hpp"
#include "werkbank/core/enum_words.hpp"

namespace werkbank::reasoning {

std::string TableObject::label() const {
  if (is_assembly()) return assembly;
  return colour + "-" + type;
}

std::string_view to_string(Hand hand) { return hand == Hand::left ? "left" : "right"; }

std::optional<Hand> hand_from_string(std::string_view word) {
  if (word == "left" || word == "1" || word == "hand1") return Hand::left;
  if (word == "right" || word == "2" || word == "hand2") return Hand::right;
  return std::nullopt;
}

namespace {
constexpr core::EnumWords<HandKind, 5> kHandKindWords{{{
    {HandKind::empty, "empty"},
    {HandKind::part, "part"},
    {HandKind::partial_assembly, "partial"},
    {HandKind::complete_assembly, "complete"},
    {HandKind::unknown, "unknown"},
}}};
constexpr core::EnumWords<SceneChangeKind, 3> kChangeWords{{{
    {SceneChangeKind::appeared, "new"},
    {SceneChangeKind::disappeared, "disappeared"},
    {SceneChangeKind::cluster_appeared, "cluster"},
}}};
constexpr core::EnumWords<ActionKind, 9> kActionWords{{{
    {ActionKind::new_part, "new"},
    {ActionKind::pick, "pick"},
    {ActionKind::put, "put"},
    {ActionKind::screw, "screw"},
    {ActionKind::connect, "connect"},
    {ActionKind::place, "place"},
    {ActionKind::unscrew, "unscrew"},
    {ActionKind::fusion, "fusion"},
    {ActionKind::error, "error"},
}}};

std::optional<HandKind> hand_kind_from_string(std::string_view word) {
  return kHandKindWords.parse(word);
}
}  // namespace

std::string_view to_string(HandKind kind) { return kHandKindWords.word(kind); }

std::string_view to_string(SceneChangeKind kind) { return kChangeWords.word(kind); }

std::string_view to_string(ActionKind kind) { return kActionWords.word(kind); }

std::optional<ActionKind> action_kind_from_string(std::string_view word) {
  return kActionWords.parse(word);
}

namespace detail {

nlohmann::json hand_json(const HandContent& content) {
  if (content.empty()) return nullptr;
  nlohmann::json j{{"kind", std::string(to_string(content.kind))}, {"id", content.id}};
  if (content.kind == HandKind::unknown)
    j["unknown"] = true;
  else if (content.kind == HandKind::part)
    j["part"] = content.notation;
  else
    j["assembly"] = content.notation;
  return j;
}

nlohmann::json hands_json(const HandStates& hands) {
  return nlohmann::json{{"left", hand_json(hands[0])}, {"right", hand_json(hands[1])}};
}

nlohmann::json event_json(const ActionEvent& e) {
  nlohmann::json j;
  j["t"] = e.t;
  j["event"] = std::string(to_string(e.kind));
  if (e.hand) j["hand"] = std::string(to_string(*e.hand));
  if (!e.id.empty()) j["id"] = e.id;
  if (!e.subject.empty()) {
    const bool assembly = e.subject.front() == '(' || e.subject.front() == '[';
    j[assembly ? "assembly" : "part"] = e.subject;
  }
  if (!e.object.empty()) j["object"] = e.object;
  if (!e.result.empty()) j["result"] = e.result;
  if (!e.reason.empty()) j["reason"] = e.reason;
  j["hands"] = hands_json(e.hands);
  return j;
}

}  // namespace detail

std::string to_json_line(const ActionEvent& event) { return detail::event_json(event).dump(); }

Result<ActionEvent> parse_action_event(std::string_view line) {
  auto parsed = nlohmann::json::parse(line, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object())
    return Result<ActionEvent>::failure("event line is not a JSON object");
  ActionEvent e;
  if (!parsed.contains("t") || !parsed["t"].is_number())
    return Result<ActionEvent>::failure("event line has no numeric \"t\"");
  e.t = parsed["t"].get<double>();
  auto kind = detail::string_field(parsed, "event");
  auto k = action_kind_from_string(kind);
  if (!k)
    return Result<ActionEvent>::failure("unknown event \"" + kind +
                                        "\" (expected new, pick, put, screw, connect, place, "
                                        "unscrew, fusion or error)");
  e.kind = *k;
  if (auto h = detail::string_field(parsed, "hand"); !h.empty()) {
    e.hand = hand_from_string(h);
    if (!e.hand)
      return Result<ActionEvent>::failure("unknown hand \"" + h + "\" (expected left or right)");
  }
  e.id = detail::string_field(parsed, "id");
  e.subject = detail::string_field(parsed, "part");
  if (e.subject.empty()) e.subject = detail::string_field(parsed, "assembly");
  e.object = detail::string_field(parsed, "object");
  e.result = detail::string_field(parsed, "result");
  e.reason = detail::string_field(parsed, "reason");
  if (parsed.contains("hands") && parsed["hands"].is_object()) {
    for (Hand h : {Hand::left, Hand::right}) {
      const auto& hj = parsed["hands"].value(std::string(to_string(h)), nlohmann::json());
      if (!hj.is_object()) continue;
      HandContent c;
      auto kind_word = detail::string_field(hj, "kind");
      c.id = detail::string_field(hj, "id");
      c.notation = detail::string_field(hj, "part");
      if (c.notation.empty()) c.notation = detail::string_field(hj, "assembly");
      if (auto hk = hand_kind_from_string(kind_word))
        c.kind = *hk;
      else
        c.kind = c.notation.empty() ? HandKind::unknown : HandKind::part;
      e.hands[static_cast<int>(h)] = c;
    }
  }
  return e;
}

std::string describe(const HandStates& hands) {
  auto one = [](const HandContent& c) -> std::string {
    if (c.empty()) return "empty";
    if (c.kind == HandKind::unknown) return "unknown";
    return c.notation;
  };
  return "left: " + one(hands[0]) + " | right: " + one(hands[1]);
}

std::string describe(const ActionEvent& e) {
  std::ostringstream out;
  std::string name(to_string(e.kind));
  name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  out << name << "(" << e.subject;
  if (!e.object.empty()) out << ", " << e.object;
  out << ")";
  if (e.hand) out << " by " << to_string(*e.hand);
  if (!e.result.empty()) out << " -> " << e.result;
  if (!e.reason.empty()) out << ": " << e.reason;
  return out.str();
}

}  // namespace werkbank::reasoning
