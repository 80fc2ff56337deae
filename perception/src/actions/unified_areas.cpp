// Unified context areas (unified_areas.hpp).
#include "werkbank/perception/actions/unified_areas.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "motion_direction.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"

namespace werkbank::perception {
namespace {

using motion::kDegrees;
using motion::kDirectionFrames;
using motion::kDirectionMinimum;

std::string type_name(const ContextType& t) {
  return t.kind == ContextTypeKind::object_type ? t.type : "X";
}

bool knows(const AreaClassifier& c, const std::string& type) {
  return type == "X" || std::find(c.types.begin(), c.types.end(), type) != c.types.end();
}

// Whether a context step looks for an object in an area at this step (not irrelevant, not the
// other hand, and not a relative area of a resting hand where the domain closes those).
bool opens_area(const ContextStep& step, const HandActionRecogniser& hand) {
  return step.importance != ContextImportance::irrelevant &&
         step.type.kind != ContextTypeKind::other_hand &&
         (step.area.orientation != ContextOrientation::relative || hand.relative_areas_open());
}

// The piece of one context step at the hand's position and direction.
AreaPiece piece_of(const ContextStep& c, std::array<double, 2> hand, double direction) {
  AreaPiece p;
  p.centre = hand;
  p.radius = c.area.radius;
  const double turn = c.area.orientation == ContextOrientation::relative ? direction : 0.0;
  p.alpha = c.area.alpha + turn;
  p.beta = c.area.beta + turn;
  p.type = type_name(c.type);
  return p;
}

// Adds `weight` to the pixels of `p` in `mask` (pixel centres): per row only the circle's
// chord, and the angle test by cross products instead of atan2.
void paint(const AreaPiece& p, float weight, int width, int height, std::vector<float>& mask) {
  const double span = p.beta - p.alpha;
  const bool full = span >= 360.0;
  const double ax = std::cos(p.alpha / kDegrees), ay = std::sin(p.alpha / kDegrees);
  const double bx = std::cos(p.beta / kDegrees), by = std::sin(p.beta / kDegrees);
  const bool wide = span > 180.0;
  const double r2 = p.radius * p.radius;
  const int y0 = std::max(0, static_cast<int>(std::floor(p.centre[1] - p.radius)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(p.centre[1] + p.radius)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = y + 0.5 - p.centre[1];
    const double half = r2 - dy * dy;
    if (half < 0) continue;
    const double w = std::sqrt(half);
    const int x0 = std::max(0, static_cast<int>(std::ceil(p.centre[0] - w - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(p.centre[0] + w - 0.5)));
    float* row = mask.data() + static_cast<size_t>(y) * static_cast<size_t>(width);
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - p.centre[0];
      if (dx * dx + dy * dy > r2) continue;
      if (!full) {
        const double from_a = ax * dy - ay * dx;  // >= 0: at or past alpha
        const double to_b = dx * by - dy * bx;    // >= 0: at or before beta
        const bool in = wide ? !(from_a < 0 && to_b < 0) : (from_a >= 0 && to_b >= 0);
        if (!in && (dx != 0 || dy != 0)) continue;
      }
      row[x] += weight;
    }
  }
}

// Σ π of the samples per (child, context segment): O(N).
std::vector<std::vector<double>> piece_weights(const HandActionRecogniser& hand) {
  const ActionDomain& d = hand.domain();
  const auto& samples = hand.filter().samples();
  const auto& weights = hand.filter().weights();
  std::vector<std::vector<double>> bins(d.children.size());
  for (size_t c = 0; c < d.children.size(); ++c)
    bins[c].assign(std::max<size_t>(1, d.children[c].context.size()), 0.0);
  for (size_t i = 0; i < samples.size() && i < weights.size(); ++i) {
    const Sample& s = samples[i];
    if (d.children[static_cast<size_t>(s.child)].context.empty()) continue;
    bins[static_cast<size_t>(s.child)][static_cast<size_t>(hand.context_segment(s))] += weights[i];
  }
  return bins;
}

}  // namespace

bool AreaPiece::contains(std::array<double, 2> p) const {
  const ContextArea a{ContextOrientation::absolute, alpha, beta, radius};
  return a.contains(centre, 0.0, p);
}

std::vector<std::array<double, 2>> AreaPiece::polygon(int per_90) const {
  std::vector<std::array<double, 2>> out;
  const bool full = beta - alpha >= 360.0;
  if (!full) out.push_back(centre);
  const int n = std::max(2, static_cast<int>(std::ceil((beta - alpha) / 90.0 * per_90)) + 1);
  for (int i = 0; i < n; ++i) {
    const double a = (alpha + (beta - alpha) * i / (n - 1)) / kDegrees;
    out.push_back({centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a)});
  }
  return out;
}

bool UnifiedArea::contains(std::array<double, 2> p) const {
  return std::any_of(pieces.begin(), pieces.end(), [&](const auto& x) { return x.contains(p); });
}

double UnifiedArea::weight_at(std::array<double, 2> p) const {
  double w = 0;
  for (const auto& x : pieces)
    if (x.contains(p)) w += x.weight;
  return w;
}

bool UnifiedAreas::contains(const std::string& type, std::array<double, 2> p) const {
  for (const auto& a : objects)
    if ((a.name == type || a.name == "X") && a.contains(p)) return true;
  return false;
}

UnifiedAreas unify_context_areas(std::span<const HandActionRecogniser* const> hands,
                                 const std::vector<AreaClassifier>& classifiers_in,
                                 double min_weight) {
  UnifiedAreas out;
  std::map<std::string, UnifiedArea> by_type;
  for (const HandActionRecogniser* hand : hands) {
    const ActionDomain& d = hand->domain();
    const auto bins = piece_weights(*hand);
    for (size_t c = 0; c < d.children.size(); ++c)
      for (size_t k = 0; k < d.children[c].context.size(); ++k) {
        const ContextStep& step = d.children[c].context[k];
        if (!opens_area(step, *hand) || bins[c][k] <= 0 || bins[c][k] < min_weight) continue;
        AreaPiece p = piece_of(step, hand->position(), hand->direction());
        p.weight = bins[c][k];
        p.child = static_cast<int>(c);
        p.segment = static_cast<int>(k);
        UnifiedArea& area = by_type[p.type];
        area.name = p.type;
        area.types = {p.type};
        area.weight += p.weight;
        area.pieces.push_back(std::move(p));
      }
  }
  for (auto& [name, area] : by_type) out.objects.push_back(std::move(area));
  std::stable_sort(out.objects.begin(), out.objects.end(),
                   [](const auto& a, const auto& b) { return a.weight > b.weight; });
  // Classifier-specific: the pieces of every type the classifier knows.
  std::vector<AreaClassifier> classifiers = classifiers_in;
  if (classifiers.empty()) {
    AreaClassifier all{"all", {}};
    for (const auto& a : out.objects) all.types.push_back(a.name);
    classifiers.push_back(std::move(all));
  }
  for (const auto& c : classifiers) {
    UnifiedArea area;
    area.name = c.name;
    area.types = c.types;
    for (const auto& a : out.objects)
      if (knows(c, a.name) || c.name == "all")
        for (const auto& p : a.pieces) {
          area.pieces.push_back(p);
          area.weight += p.weight;
        }
    out.classifiers.push_back(std::move(area));
  }
  return out;
}

std::vector<float> rasterise(const UnifiedArea& area, int width, int height) {
  std::vector<float> mask(static_cast<size_t>(width) * static_cast<size_t>(height), 0.0f);
  for (const auto& p : area.pieces) paint(p, static_cast<float>(p.weight), width, height, mask);
  return mask;
}

std::vector<float> naive_unified_mask(const HandActionRecogniser& hand, const std::string& type,
                                      int width, int height, double min_weight) {
  const ActionDomain& d = hand.domain();
  const auto& samples = hand.filter().samples();
  const auto& weights = hand.filter().weights();
  // The pieces' weights decide which are left out (as unify_context_areas does).
  const auto bins = piece_weights(hand);
  std::vector<float> mask(static_cast<size_t>(width) * static_cast<size_t>(height), 0.0f);
  for (size_t i = 0; i < samples.size() && i < weights.size(); ++i) {
    const Sample& s = samples[i];
    const auto& model = d.children[static_cast<size_t>(s.child)];
    if (model.context.empty()) continue;
    const int k = hand.context_segment(s);
    const ContextStep& step = model.context[static_cast<size_t>(k)];
    if (!opens_area(step, hand) || type_name(step.type) != type) continue;
    const double bin = bins[static_cast<size_t>(s.child)][static_cast<size_t>(k)];
    if (bin <= 0 || bin < min_weight) continue;
    paint(piece_of(step, hand.position(), hand.direction()), static_cast<float>(weights[i]), width,
          height, mask);
  }
  return mask;
}

double image_share(std::span<const UnifiedArea> areas, int width, int height) {
  if (width <= 0 || height <= 0) return 0.0;
  std::vector<float> mask(static_cast<size_t>(width) * static_cast<size_t>(height), 0.0f);
  for (const auto& a : areas)
    for (const auto& p : a.pieces) paint(p, 1.0f, width, height, mask);
  const auto inside = std::count_if(mask.begin(), mask.end(), [](float v) { return v > 0; });
  return static_cast<double>(inside) / static_cast<double>(mask.size());
}

std::string to_json_line(double t, const UnifiedAreas& areas) {
  auto r3 = [](double v) { return std::round(v * 1000) / 1000; };
  auto list = [&](const std::vector<UnifiedArea>& from, const char* key) {
    auto out = nlohmann::ordered_json::array();
    for (const auto& a : from) {
      nlohmann::ordered_json j;
      j[key] = a.name;
      j["weight"] = r3(a.weight);
      auto& pieces = j["pieces"] = nlohmann::ordered_json::array();
      for (const auto& p : a.pieces)
        pieces.push_back({{"x", r3(p.centre[0])},
                          {"y", r3(p.centre[1])},
                          {"alpha", r3(p.alpha)},
                          {"beta", r3(p.beta)},
                          {"radius", p.radius},
                          {"weight", r3(p.weight)}});
      out.push_back(std::move(j));
    }
    return out;
  };
  nlohmann::ordered_json j;
  j["t"] = r3(t);
  j["stream"] = "areas";
  j["objects"] = list(areas.objects, "type");
  j["classifiers"] = list(areas.classifiers, "name");
  return j.dump();
}

std::string areas_svg(const UnifiedAreas& areas, std::span<const reasoning::SceneObject> objects,
                      std::span<const std::array<double, 2>> hands, int width, int height,
                      const std::string& title, double scale) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                         "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width * scale << "\" height=\""
    << height * scale + 20 << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"" << width * scale << "\" height=\"" << height * scale
    << "\" fill=\"#f4f1ea\" stroke=\"#888\"/>\n";
  for (size_t i = 0; i < areas.objects.size(); ++i) {
    const auto& a = areas.objects[i];
    const char* colour = kColours[i % 8];
    for (const auto& p : a.pieces) {
      o << "<polygon fill=\"" << colour << "\" fill-opacity=\"" << std::setprecision(3)
        << std::clamp(0.1 + 0.6 * p.weight, 0.1, 0.7) << std::setprecision(1) << "\" stroke=\""
        << colour << "\" points=\"";
      for (const auto& q : p.polygon()) o << q[0] * scale << "," << q[1] * scale << " ";
      o << "\"/>\n";
    }
    o << "<text x=\"" << 4 + 110 * i << "\" y=\"" << height * scale + 15 << "\" fill=\"" << colour
      << "\">" << a.name << " " << std::setprecision(2) << a.weight << std::setprecision(1)
      << "</text>\n";
  }
  for (const auto& obj : objects)
    o << "<circle cx=\"" << obj.position.x * scale << "\" cy=\"" << obj.position.y * scale
      << "\" r=\"5\" fill=\"#333\"/><text x=\"" << obj.position.x * scale + 7 << "\" y=\""
      << obj.position.y * scale + 4 << "\">" << obj.type << " " << obj.id << "</text>\n";
  for (const auto& h : hands)
    o << "<circle cx=\"" << h[0] * scale << "\" cy=\"" << h[1] * scale
      << "\" r=\"10\" fill=\"none\" stroke=\"#c58b5a\" stroke-width=\"3\"/>\n";
  o << "<text x=\"4\" y=\"14\">" << title << "</text>\n</svg>\n";
  return o.str();
}

std::vector<Detection> resolve_detections(std::vector<Detection> detections,
                                          const UnifiedAreas& areas,
                                          const std::vector<AreaClassifier>& classifiers,
                                          double same_place) {
  auto weight_of = [&](const Detection& d) {
    double w = 0;
    for (const auto& a : areas.objects)
      if (a.name == d.type || a.name == "X") w += a.weight_at(d.position);
    return w;
  };
  auto rank = [&](const Detection& d) {
    for (size_t i = 0; i < classifiers.size(); ++i)
      if (classifiers[i].name == d.classifier) return static_cast<int>(i);
    return static_cast<int>(classifiers.size());
  };
  for (size_t i = 0; i < detections.size(); ++i)
    for (size_t j = i + 1; j < detections.size(); ++j) {
      Detection& a = detections[i];
      Detection& b = detections[j];
      if (!a.dropped.empty() || !b.dropped.empty() || a.type == b.type) continue;
      if (std::hypot(a.position[0] - b.position[0], a.position[1] - b.position[1]) > same_place)
        continue;
      const double wa = weight_of(a), wb = weight_of(b);
      const bool keep_a = wa != wb ? wa > wb : rank(a) <= rank(b);
      Detection& lost = keep_a ? b : a;
      const Detection& won = keep_a ? a : b;
      lost.dropped = "contradicts " + won.classifier + "'s " + won.type +
                     (wa != wb ? ", which the unified areas weigh more here"
                               : ", whose classifier the domain lists first");
    }
  return detections;
}

}  // namespace werkbank::perception
