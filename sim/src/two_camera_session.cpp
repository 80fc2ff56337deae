// A construction session seen by the person and the table camera (two_camera_session.hpp).
#include "werkbank/sim/two_camera_session.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <random>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/part.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::sim {
namespace {

using assembly::StepKind;
using reasoning::ActionEvent;
using reasoning::Hand;

constexpr int kGridColumns = 5;
constexpr int kGridSlots = 10;
// Placed assemblies lie in a row near the person (table y 75 mm), the first at this x (mm).
constexpr double kPlacedRowX = -170;
constexpr double kHolePitchMm = 25;  // baufix: two bar holes apart (sim/table_camera.cpp)

// A thing on the table during frames [appears, disappears).
struct TableThing {
  TablePartPlacement placement;
  int appears = 0, disappears = -1;  // -1: to the end
  int group = -1;                    // the placed assembly it belongs to, -1 a loose part
};

// The parts of a part token or an assembly notation ("(red-round-bolt#1 wood-bar3#2 …)").
std::vector<assembly::Part> parts_of(const std::string& notation) {
  std::vector<assembly::Part> out;
  std::string token;
  auto flush = [&] {
    if (token.empty()) return;
    if (auto part = assembly::parse_part(token)) out.push_back(*part);
    token.clear();
  };
  for (char c : notation) {
    if (c == '(' || c == ')' || c == '[' || c == ']' || c == ' ' || c == ',')
      flush();
    else
      token += c;
  }
  flush();
  return out;
}

// The colours of the parts of a part token or an assembly notation.
std::vector<std::string> colours_of(const std::string& notation) {
  std::vector<std::string> out;
  for (const auto& p : parts_of(notation)) out.push_back(p.colour);
  return out;
}

std::string level_word(TableDifficulty level) { return std::string(to_string(level)); }

// Where grid slot k of a session lies (table mm): the ten places of a 5 x 2 grid, far row
// first, in an order shuffled per session, so that the order of the picks says nothing about
// the side of the table (and so about the hand) a part lies on.
struct TableGrid {
  std::array<int, kGridSlots> order{};
  explicit TableGrid(std::mt19937_64& rng) {
    for (int k = 0; k < kGridSlots; ++k) order[static_cast<size_t>(k)] = k;
    std::shuffle(order.begin(), order.end(), rng);
  }
  std::array<double, 2> at(int slot) const {
    const int place = order[static_cast<size_t>(slot)];
    return {-200.0 + 100.0 * (place % kGridColumns), 300.0 - 125.0 * (place / kGridColumns)};
  }
};

// Where the thing each pick takes lies on the table, by the layout of the table loop below:
// a part gets the next grid slot, as does a `new` part; a placed assembly lies in the row
// near the person, which starts at the table's left (kPlacedRowX).
std::vector<std::optional<double>> picked_x(const assembly::Plan& plan, const TableGrid& grid) {
  std::vector<std::optional<double>> out(plan.steps.size());
  std::vector<std::string> placed;
  int slot = 0;
  for (size_t i = 0; i < plan.steps.size() && slot < kGridSlots; ++i) {
    const auto& step = plan.steps[i];
    const bool is_placed = std::find(placed.begin(), placed.end(), step.argument) != placed.end();
    if (step.kind == StepKind::pick && is_placed)
      out[i] = kPlacedRowX;
    else if (step.kind == StepKind::pick && assembly::parse_part(step.argument))
      out[i] = grid.at(slot++)[0];
    else if (step.kind == StepKind::new_part)
      ++slot;
    else if (step.kind == StepKind::place && !step.argument.empty())
      placed.push_back(step.argument);
  }
  return out;
}

// One scripted activity per step (none for `new`); `activity_of` maps steps to activities.
std::vector<ScriptedActivity> script_of(const assembly::Plan& plan, const reasoning::PlanRun& run,
                                        std::mt19937_64& rng, std::vector<int>& activity_of) {
  std::vector<ScriptedActivity> script;
  activity_of.assign(plan.steps.size(), -1);
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    switch (plan.steps[i].kind) {
      case StepKind::pick:
      case StepKind::place:
        script.push_back({false, run.steps[i].hand == Hand::left, ""});
        break;
      case StepKind::put:
        script.push_back({true, false, "Put"});
        break;
      case StepKind::screw: {
        static const char* kinds[] = {"Screw L", "Screw R", "Screw LR"};
        script.push_back({true, false, kinds[rng() % 3]});
        break;
      }
      case StepKind::new_part:
        continue;
    }
    activity_of[i] = static_cast<int>(script.size()) - 1;
  }
  return script;
}

// The truth per frame: hand positions (in the person camera's pixels), what the hands hold
// after the events so far, and the things on the table.
void add_frame_truth(TwoCameraSession& session, const std::vector<TableThing>& things) {
  const ActivitySequence& seq = session.sequence;
  const double scale = session.options.person_width / 192.0;
  reasoning::HandStates hands;
  size_t next_event = 0;
  for (int f = 0; f < seq.frames(); ++f) {
    while (next_event < session.events.size() &&
           session.events[next_event].t <= f / seq.frame_rate + 1e-9)
      hands = session.events[next_event++].hands;
    SessionFrameTruth truth;
    truth.t = f / seq.frame_rate;
    truth.left = seq.left[static_cast<size_t>(f)];
    truth.right = seq.right[static_cast<size_t>(f)];
    for (auto* p : {&truth.left, &truth.right}) {
      (*p)[0] *= scale;
      (*p)[1] *= scale;
    }
    truth.hands = hands;
    for (const auto& th : things)
      if (f >= th.appears && (th.disappears < 0 || f < th.disappears))
        truth.table.push_back(th.placement);
    session.frames.push_back(std::move(truth));
  }
}

// Per scripted activity: its action, hand and (for a pick) the part's type and colour.
std::vector<ActionTruth> actions_of(const assembly::Plan& plan, const reasoning::PlanRun& run,
                                    const std::vector<int>& activity_of, size_t activities) {
  std::vector<ActionTruth> actions(activities);
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    if (activity_of[i] < 0) continue;
    const ActionEvent& e = run.steps[i];
    ActionTruth& a = actions[static_cast<size_t>(activity_of[i])];
    a.activity = activity_of[i];
    a.hand = e.hand;
    a.action = plan.steps[i].kind == StepKind::pick    ? "pick"
               : plan.steps[i].kind == StepKind::place ? "place"
                                                       : "connect";
    if (a.action == "connect") a.hand.reset();
    if (a.action != "pick") continue;
    if (auto part = assembly::parse_part(e.subject)) {
      a.type = part->type;
      a.colour = part->colour;
    } else {
      a.type = "assembly";
    }
  }
  return actions;
}

// A placed assembly of one bolt drawn assembled, as the table camera's 2.5D mapping expects to
// see it (perception/objects/table_assembly.hpp): the bolt stands at `centre` in the holes of
// its parts, seen as its head; under it the misc parts in their order on the bolt, the first
// one on top, each turned by about 45 degrees against the one below (a cube's corners show
// beside a bar) and a bar shifted so that one of its holes
// (drawn at random) lies under the head; the nut part at the bottom. In drawing order (the
// bottom first). Nothing for an assembly of several bolts (a nested one).
std::vector<TablePartPlacement> assembled_stack(const std::vector<assembly::Part>& parts,
                                                std::array<double, 2> centre,
                                                std::mt19937_64& rng) {
  const auto& catalogue = assembly::Catalogue::standard();
  int bolts = 0;
  for (const auto& p : parts)
    if (const auto* t = catalogue.find_type(p.type))
      bolts += t->function == assembly::PartFunction::bolt;
  if (bolts != 1 || parts.size() < 2) return {};
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  std::vector<TablePartPlacement> out;
  double angle = uniform(0, std::numbers::pi);
  for (size_t k = parts.size(); k-- > 0;) {  // the nut part first, the bolt last
    TablePartPlacement p;
    p.type = parts[k].type;
    p.colour = parts[k].colour;
    p.table_xy = centre;
    p.angle = angle;
    p.standing = k == 0;
    const auto* type = catalogue.find_type(p.type);
    if (type && p.type.rfind("bar", 0) == 0) {
      const int hole = std::uniform_int_distribution<int>(0, type->holes - 1)(rng);
      const double along = (hole - (type->holes - 1) / 2.0) * kHolePitchMm;
      // The part's x axis is (cos a, sin a) in the image, (cos a, -sin a) on the table.
      p.table_xy = {centre[0] - along * std::cos(angle), centre[1] + along * std::sin(angle)};
    }
    out.push_back(p);
    angle += std::numbers::pi / 4 + uniform(-0.15, 0.15);
  }
  return out;
}

}  // namespace

reasoning::Hand person_picking_hand(const SimPerson& person, double part_x_mm, double draw,
                                    double middle_mm) {
  Hand hand = person.left_handed ? Hand::left : Hand::right;
  if (part_x_mm < -middle_mm) hand = Hand::left;
  if (part_x_mm > middle_mm) hand = Hand::right;
  return draw < person.swap_rate ? reasoning::other(hand) : hand;
}

Result<TwoCameraSession> script_two_camera_session(const assembly::Plan& plan,
                                                   const SimPerson& person, std::uint64_t seed,
                                                   const TwoCameraSessionOptions& options) {
  // The person's choices (the grid's order, the hands) have a generator of their own, so that
  // the movements and the table's look are drawn as before they existed.
  std::mt19937_64 choice_rng(seed * 6364136223846793005ULL +
                             static_cast<std::uint64_t>(person.id) * 1442695040888963407ULL + 1);
  const TableGrid grid(choice_rng);
  const auto part_x = picked_x(plan, grid);
  auto run = reasoning::run_plan(
      plan, nullptr, [&](size_t step, const reasoning::TwoHandModel& hands) -> std::optional<Hand> {
        if (!hands.both_empty() || !part_x[step]) return std::nullopt;  // no choice to make
        const double draw = std::uniform_real_distribution<double>(0, 1)(choice_rng);
        return person_picking_hand(person, *part_x[step], draw);
      });
  if (!run.ok()) return Error{"the plan cannot be run: " + run.failure};
  std::mt19937_64 rng(seed * 2862933555777941757ULL + 3037000493ULL);
  // The placed assemblies' drawing has its own generator: the rest is drawn as before it.
  std::mt19937_64 stack_rng(seed * 0x9E3779B97F4A7C15ULL + 11);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };

  TwoCameraSession session;
  session.plan = plan;
  session.person = person;
  session.seed = seed;
  session.options = options;

  std::vector<int> activity_of;
  const auto script = script_of(plan, run, rng, activity_of);
  session.sequence = generate_scripted_sequence(person, seed, script);
  session.actions = actions_of(plan, run, activity_of, script.size());
  const ActivitySequence& seq = session.sequence;
  const int frames = seq.frames();

  // The table: every part a pick takes from the table lies on the grid, in the order picked;
  // `new` parts appear in the next free slot when their step comes.
  std::vector<TableThing> things;
  int slot = 0;
  auto grid_place = [&](const assembly::Part& part) {
    TablePartPlacement p;
    p.type = part.type;
    p.colour = part.colour;
    p.table_xy = grid.at(slot);
    p.angle = std::numbers::pi / 2 + uniform(-0.25, 0.25);
    ++slot;
    return p;
  };
  std::map<std::string, int> placed_group;  // place NAME -> group
  int groups = 0;
  int last_frame = 0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    ActionEvent e = run.steps[i];
    const auto& step = plan.steps[i];
    int frame = last_frame + 3;
    if (activity_of[i] >= 0) frame = seq.activities[static_cast<size_t>(activity_of[i])].contact;
    if (step.kind == StepKind::put || step.kind == StepKind::screw)
      frame = seq.activities[static_cast<size_t>(activity_of[i])].end - 1;
    frame = std::clamp(frame, 0, frames - 1);
    last_frame = frame;
    e.t = frame / seq.frame_rate;
    if (step.kind == StepKind::pick) {
      if (auto g = placed_group.find(step.argument); g != placed_group.end()) {
        for (auto& th : things)
          if (th.group == g->second && th.disappears < 0) th.disappears = frame;
      } else if (auto part = assembly::parse_part(e.subject)) {
        if (slot >= kGridSlots) return Error{"the plan picks more than 10 parts"};
        things.push_back({grid_place(*part), 0, frame, -1});
      }
    } else if (step.kind == StepKind::new_part) {
      if (auto part = assembly::parse_part(e.subject)) {
        if (slot >= kGridSlots) return Error{"the plan needs more than 10 parts"};
        things.push_back({grid_place(*part), frame, -1, -1});
      }
    } else if (step.kind == StepKind::place) {
      // Near the person, right of what lies there: one bolt's assembly assembled, a nested
      // one as its parts in a row 45 mm apart.
      double x = kPlacedRowX;
      for (const auto& th : things)
        if (th.group >= 0 && th.disappears < 0) x = std::max(x, th.placement.table_xy[0] + 110);
      const int group = groups++;
      if (!step.argument.empty()) placed_group[step.argument] = group;
      const auto parts = parts_of(e.subject);
      std::vector<TablePartPlacement> row;  // its angles drawn in any case: rng as before
      for (size_t k = 0; k < parts.size(); ++k) {
        TablePartPlacement p;
        p.type = parts[k].type;
        p.colour = parts[k].colour;
        p.table_xy = {x + 45.0 * static_cast<double>(k), 75};
        p.angle = std::numbers::pi / 2 + uniform(-0.15, 0.15);
        row.push_back(p);
      }
      auto drawn = options.assembled ? assembled_stack(parts, {x, 75}, stack_rng)
                                     : std::vector<TablePartPlacement>{};
      if (drawn.empty()) drawn = row;
      for (auto& p : drawn) things.push_back({p, frame, -1, group});
      session.placed.push_back(e.subject);
    }
    session.events.push_back(e);
  }

  add_frame_truth(session, things);
  return session;
}

cv::Mat render_session_person_frame(const TwoCameraSession& session, int f) {
  PersonCameraOptions o;
  o.width = session.options.person_width;
  o.height = session.options.person_height;
  o.seed = session.seed;
  o.look = PersonSceneLook::at(level_word(session.options.level), session.seed + 7);
  const auto& hands = session.frames[static_cast<size_t>(f)].hands;
  const HeldColours held{colours_of(hands[0].notation), colours_of(hands[1].notation)};
  return render_person_frame(session.sequence, f, o, held);
}

std::vector<TableArm> session_table_arms(const TwoCameraSession& session, int f) {
  const auto& o = session.options;
  if (!o.arms) return {};
  const auto& frame = session.frames[static_cast<size_t>(f)];
  const double scale = o.person_width / 192.0;
  const auto& m = o.person_to_table;
  std::vector<TableArm> out;
  for (const auto& [hand, shoulder] :
       {std::pair{frame.left, o.left_shoulder}, std::pair{frame.right, o.right_shoulder}}) {
    const double u = hand[0] / scale, v = hand[1] / scale;
    const double z = m[6] * u + m[7] * v + m[8];
    const std::array<double, 2> xy{(m[0] * u + m[1] * v + m[2]) / z,
                                   (m[3] * u + m[4] * v + m[5]) / z};
    if (xy[1] > 0) out.push_back({shoulder, xy});
  }
  return out;
}

TableScene render_session_table_scene(const TwoCameraSession& session, int f) {
  TableCameraOptions o;
  o.difficulty = session.options.level;
  o.seed = session.seed;
  return render_table_parts(o, session.frames[static_cast<size_t>(f)].table, {0, 0},
                            session_table_arms(session, f));
}

cv::Mat render_session_table_frame(const TwoCameraSession& session, int f) {
  return render_session_table_scene(session, f).image;
}

bool same_table_image(const TwoCameraSession& session, int f, int g) {
  const auto& a = session.frames[static_cast<size_t>(f)].table;
  const auto& b = session.frames[static_cast<size_t>(g)].table;
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(),
                    [](const TablePartPlacement& p, const TablePartPlacement& q) {
                      return p.type == q.type && p.colour == q.colour && p.table_xy == q.table_xy;
                    }) &&
         session_table_arms(session, f) == session_table_arms(session, g);
}

ActionScene session_action_scene(const TwoCameraSession& session, const SceneNoise& noise) {
  return generate_scripted_action_scene(session.sequence, session.actions, noise, session.seed);
}

std::string session_frame_truth_line(const SessionFrameTruth& frame, int f) {
  auto round = [](double v) { return std::round(v * 100) / 100; };
  nlohmann::json j;
  j["frame"] = f;
  j["t"] = round(frame.t);
  j["left"] = {round(frame.left[0]), round(frame.left[1])};
  j["right"] = {round(frame.right[0]), round(frame.right[1])};
  j["hands"] = {{"left", frame.hands[0].notation}, {"right", frame.hands[1].notation}};
  nlohmann::json table = nlohmann::json::array();
  for (const auto& p : frame.table)
    table.push_back({{"part", p.colour + "-" + p.type},
                     {"x", round(p.table_xy[0])},
                     {"y", round(p.table_xy[1])}});
  j["table"] = table;
  return j.dump();
}

Result<WrittenSession> write_two_camera_session(const TwoCameraSession& session,
                                                const std::filesystem::path& dir) {
  WrittenSession w;
  w.person = dir / "person";
  w.table = dir / "table";
  w.truth = dir / "truth.jsonl";
  w.events = dir / "truth-events.jsonl";
  w.objects = dir / "objects.jsonl";
  for (const auto& d : {w.person, w.table}) {
    std::error_code ec;
    std::filesystem::create_directories(d, ec);
    if (ec) return Error{"cannot create " + d.string() + ": " + ec.message()};
  }
  std::ofstream truth(w.truth), events(w.events), objects(w.objects), plan(dir / "plan.plan");
  if (!truth || !events || !objects || !plan) return Error{"cannot write into " + dir.string()};
  const ActionScene scene = session_action_scene(session);
  plan << assembly::print_plan(session.plan);
  for (const auto& e : session.events) events << reasoning::to_json_line(e) << "\n";
  std::vector<std::uint8_t> table_png;  // the table image changes only with the table and arms
  for (int f = 0; f < session.frame_count(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame%04d.png", f);
    const auto person_path = w.person / name;
    if (!cv::imwrite(person_path.string(), render_session_person_frame(session, f)))
      return Error{"cannot write " + person_path.string()};
    if (f == 0 || !same_table_image(session, f - 1, f))
      cv::imencode(".png", render_session_table_frame(session, f), table_png);
    const auto table_path = w.table / name;
    std::ofstream png(table_path, std::ios::binary);
    png.write(reinterpret_cast<const char*>(table_png.data()),
              static_cast<std::streamsize>(table_png.size()));
    if (!png) return Error{"cannot write " + table_path.string()};
    truth << session_frame_truth_line(session.frames[static_cast<size_t>(f)], f) << "\n";
    objects << reasoning::to_json_line(session.frames[static_cast<size_t>(f)].t,
                                       scene.frames[static_cast<size_t>(f)])
            << "\n";
  }
  if (!truth || !events || !objects) return Error{"cannot write into " + dir.string()};
  w.frames = session.frame_count();
  return w;
}

}  // namespace werkbank::sim
