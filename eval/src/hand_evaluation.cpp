#include "werkbank/eval/hand_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/json_problems.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"

namespace werkbank::eval {

namespace fs = std::filesystem;
using nlohmann::json;

int HandClip::annotated() const {
  return static_cast<int>(
      std::count_if(hand.begin(), hand.end(), [](const auto& b) { return b.has_value(); }));
}

// --- loading ----------------------------------------------------------------------------

namespace {

Result<double> coordinate(const json& box, const char* key, const std::string& where) {
  if (!box.contains(key) || !box[key].is_number())
    return Result<double>::failure(where + ": box2d has no number " + key);
  return box[key].get<double>();
}

Result<HandBox> parse_box(const json& label, const std::string& where) {
  if (!label.contains("box2d") || !label["box2d"].is_object())
    return Result<HandBox>::failure(where + ": the hand label has no box2d object");
  const json& b = label["box2d"];
  HandBox box;
  double* fields[] = {&box.x1, &box.y1, &box.x2, &box.y2};
  const char* keys[] = {"x1", "y1", "x2", "y2"};
  for (int i = 0; i < 4; ++i) {
    auto v = coordinate(b, keys[i], where);
    if (!v) return v.error();
    *fields[i] = *v;
  }
  if (box.x2 < box.x1 || box.y2 < box.y1)
    return Result<HandBox>::failure(where + ": box2d has x2 < x1 or y2 < y1");
  return box;
}

}  // namespace

Result<std::vector<HandClip>> parse_something_else(const std::string& text,
                                                   const std::string& where,
                                                   const fs::path& videos) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    return Result<std::vector<HandClip>>::failure(where + ": " +
                                                  core::json_problem(text, e.what()));
  }
  if (!root.is_object())
    return Result<std::vector<HandClip>>::failure(where + ": expected an object of clips by name");
  std::vector<HandClip> clips;
  for (const auto& [name, frames] : root.items()) {
    const std::string at = where + ": clip " + name;
    if (!frames.is_array())
      return Result<std::vector<HandClip>>::failure(at + ": expected an array of frames");
    // The annotated frames by image name ("clip/0001.jpg").
    std::map<std::string, HandBox> boxes;
    std::map<std::string, std::vector<ClipObject>> objects;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const json& f = frames[i];
      const std::string fat = at + ", frame " + std::to_string(i + 1);
      if (!f.is_object() || !f.contains("name") || !f["name"].is_string())
        return Result<std::vector<HandClip>>::failure(fat + ": no \"name\"");
      if (!f.contains("labels") || !f["labels"].is_array())
        return Result<std::vector<HandClip>>::failure(fat + ": no \"labels\" array");
      for (const auto& label : f["labels"]) {
        if (!label.is_object()) continue;
        const auto text = [&](const char* key, const std::string& otherwise) {
          const auto it = label.find(key);
          return it != label.end() && it->is_string() ? it->get<std::string>() : otherwise;
        };
        const auto category = text("category", "");
        if (category != "hand") {
          if (category.empty()) continue;
          auto box = parse_box(label, fat);
          if (!box) return box.error();
          const auto id = text("gt_annotation", category);
          objects[f["name"].get<std::string>()].push_back({id, category, *box});
          continue;
        }
        auto box = parse_box(label, fat);
        if (!box) return box.error();
        boxes.emplace(f["name"].get<std::string>(), *box);  // the first hand of a frame
      }
    }
    HandClip clip;
    clip.name = name;
    const fs::path dir = videos / name;
    if (!fs::is_directory(dir))
      return Result<std::vector<HandClip>>::failure(at + ": no frame folder " + dir.string());
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".jpg") clip.frames.push_back(e.path());
    std::sort(clip.frames.begin(), clip.frames.end());
    for (const auto& frame : clip.frames) {
      auto it = boxes.find(name + "/" + frame.filename().string());
      clip.hand.push_back(it == boxes.end() ? std::nullopt : std::optional<HandBox>(it->second));
      if (it != boxes.end()) boxes.erase(it);
      const auto o = objects.find(name + "/" + frame.filename().string());
      clip.objects.push_back(o == objects.end() ? std::vector<ClipObject>{} : o->second);
    }
    if (!boxes.empty())
      return Result<std::vector<HandClip>>::failure(at + ": frame " + boxes.begin()->first +
                                                    " is annotated but has no image in " +
                                                    dir.string());
    clips.push_back(std::move(clip));
  }
  std::sort(clips.begin(), clips.end(),
            [](const HandClip& a, const HandClip& b) { return a.name < b.name; });
  return clips;
}

Result<std::vector<HandClip>> load_something_else(const fs::path& dir) {
  const fs::path file = dir / "annotations.json";
  std::ifstream in(file);
  if (!in)
    return Result<std::vector<HandClip>>::failure(file.string() +
                                                  ": cannot read the Something-Else annotations");
  std::stringstream text;
  text << in.rdbuf();
  return parse_something_else(text.str(), file.string(), dir / "videos");
}

Result<ClipSet> parse_clip_set(const std::string& word) {
  if (word == "validation") return ClipSet::validation;
  if (word == "test") return ClipSet::test;
  if (word == "all") return ClipSet::all;
  return Result<ClipSet>::failure("clip set " + word + " is not one of validation, test, all");
}

std::string to_string(ClipSet set) {
  switch (set) {
    case ClipSet::validation:
      return "validation";
    case ClipSet::test:
      return "test";
    case ClipSet::all:
      return "all";
  }
  return "?";
}

std::vector<HandClip> select_clips(const std::vector<HandClip>& clips, ClipSet set) {
  constexpr std::size_t kValidation = 5;
  std::vector<HandClip> sorted = clips;
  std::sort(sorted.begin(), sorted.end(),
            [](const HandClip& a, const HandClip& b) { return a.name < b.name; });
  if (set == ClipSet::all) return sorted;
  const auto cut = sorted.begin() + static_cast<long>(std::min(kValidation, sorted.size()));
  return set == ClipSet::validation ? std::vector<HandClip>(sorted.begin(), cut)
                                    : std::vector<HandClip>(cut, sorted.end());
}

// --- scoring ----------------------------------------------------------------------------

void HitScore::add(const HandBox& truth, const std::optional<std::array<double, 2>>& centre) {
  ++frames;
  if (!centre) return;
  ++selected;
  const auto [x, y] = *centre;
  if (truth.contains(x, y)) ++hits;
  errors.push_back(std::hypot(x - truth.cx(), y - truth.cy()));
}

void HitScore::add(const HitScore& other) {
  frames += other.frames;
  hits += other.hits;
  selected += other.selected;
  errors.insert(errors.end(), other.errors.begin(), other.errors.end());
}

double HitScore::hit_rate() const { return frames == 0 ? 0.0 : double(hits) / frames; }

double HitScore::median_error() const {
  if (errors.empty()) return -1.0;
  std::vector<double> e = errors;
  std::sort(e.begin(), e.end());
  const std::size_t n = e.size();
  return n % 2 == 1 ? e[n / 2] : (e[n / 2 - 1] + e[n / 2]) / 2;
}

double HitScore::mean_error() const {
  if (errors.empty()) return -1.0;
  return std::accumulate(errors.begin(), errors.end(), 0.0) / static_cast<double>(errors.size());
}

// --- the chains -------------------------------------------------------------------------

Status HandChainOptions::set_from_words(const std::string& motion_mode,
                                        const std::string& adapt_word,
                                        const std::vector<double>& rejection_numbers) {
  auto mode = perception::parse_motion_mode(motion_mode);
  if (!mode) return mode.error();
  if (adapt_word != "on" && adapt_word != "off") return Error{"--adapt must be on or off"};
  motion.mode = *mode;
  adapt = adapt_word == "on";
  if (rejection_numbers.size() == 3)
    rejection = {rejection_numbers[0], rejection_numbers[1], static_cast<int>(rejection_numbers[2]),
                 rejection.gate};
  return validate();
}

Status HandChainOptions::validate() const {
  if (init != "global" && init != "moving")
    return Error{"skin initialisation " + init + " is not one of global, moving"};
  if (gate <= 0) return Error{"the tracker gate must be > 0 pixels"};
  if (max_misses < 0) return Error{"the tracker's max misses must be >= 0"};
  if (hold < 0) return Error{"hold must be >= 0 frames"};
  if (selection != "travel" && selection != "area")
    return Error{"hand selection " + selection + " is not one of travel, area"};
  if (auto r = rejection.validate(); !r) return r;
  return motion.validate();
}

Status RegionRejection::validate() const {
  if (!(min_area_share >= 0 && min_area_share < 1))
    return Error{"rejection.min_area_share must be in [0, 1)"};
  if (!(min_compactness >= 0 && min_compactness <= 1))
    return Error{"rejection.min_compactness must be in [0, 1]"};
  if (min_frames < 1) return Error{"rejection.min_frames must be >= 1"};
  if (!(gate > 0)) return Error{"rejection.gate must be > 0 pixels"};
  return ok_status();
}

namespace {

using Centre = std::optional<std::array<double, 2>>;

Centre largest(const std::vector<perception::SkinRegion>& regions) {
  if (regions.empty()) return std::nullopt;
  const auto& r = *std::max_element(regions.begin(), regions.end(),
                                    [](const auto& a, const auto& b) { return a.area < b.area; });
  return std::array<double, 2>{r.x, r.y};
}

// The one hand of a single-hand clip: the tracker's best track this frame (best_track(), the
// p. 100 score); with `hold`, the last one for up to that many frames without a track.
const perception::Track* largest_track(const perception::HandTracker& tracker) {
  const perception::Track* best = nullptr;
  for (const auto& t : tracker.tracks())
    if (!t.face && t.misses == 0 && !t.merged && (best == nullptr || t.area > best->area))
      best = &t;
  return best;
}

struct Selection {
  bool by_area = false;
  int hold = 0;
  Centre last;
  int since = 0;
  Centre step(const perception::HandTracker& tracker) {
    if (const auto* t = by_area ? largest_track(tracker) : tracker.best_track()) {
      last = std::array<double, 2>{t->x, t->y};
      since = 0;
      return last;
    }
    if (last && ++since <= hold) return last;
    return std::nullopt;
  }
};

std::vector<perception::TrackerRegion> tracker_regions(
    double t, const std::vector<perception::SkinRegion>& regions) {
  perception::SkinFrame frame;
  frame.t = t;
  frame.regions = regions;
  return perception::regions_frame(frame).regions;
}

// The regions within `gate` pixels of `centre` (none without a centre).
std::vector<perception::SkinRegion> near(std::vector<perception::SkinRegion> regions,
                                         const Centre& centre, double gate) {
  if (!centre) return {};
  std::erase_if(regions, [&](const perception::SkinRegion& r) {
    return std::hypot(r.x - (*centre)[0], r.y - (*centre)[1]) > gate;
  });
  return regions;
}

// RegionRejection over a clip: each region's run of frames (a region of the previous frame
// within the gate continues it).
class Rejection {
 public:
  explicit Rejection(RegionRejection o) : o_(o) {}
  std::vector<perception::SkinRegion> kept(const std::vector<perception::SkinRegion>& regions,
                                           const cv::Size& image) {
    std::vector<int> runs;
    std::vector<perception::SkinRegion> out;
    for (const auto& r : regions) {
      int run = 1;
      for (std::size_t j = 0; j < previous_.size(); ++j)
        if (std::hypot(previous_[j][0] - r.x, previous_[j][1] - r.y) <= o_.gate)
          run = std::max(run, previous_runs_[j] + 1);
      runs.push_back(run);
      const double share = double(r.area) / std::max(1, image.area());
      if (share >= o_.min_area_share && r.compactness >= o_.min_compactness && run >= o_.min_frames)
        out.push_back(r);
    }
    previous_.clear();
    for (const auto& r : regions) previous_.push_back({r.x, r.y});
    previous_runs_ = std::move(runs);
    return out;
  }

 private:
  RegionRejection o_;
  std::vector<std::array<double, 2>> previous_;
  std::vector<int> previous_runs_;
};

// Every method of kHandMethods on one clip, frame by frame.
struct Chains {
  perception::SkinSegmenter global, chain;
  perception::MovingSkin motion, motion_alone, combined_motion;
  perception::HandTracker global_tracker, chain_tracker, combined_tracker;
  bool waiting_for_motion = false;
  Selection global_selection, chain_selection, combined_selection;
  Rejection rejection, combined_moving_rejection, combined_still_rejection;
  double combined_gate = 30.0;  // a still region continues the hand within this (the tracker's)
  cv::Mat global_mask;          // of the last frame (pictures)
  // The chain's skin model from the first moving skin region (init "moving").
  void initialise_from_motion(const cv::Mat& bgr,
                              const std::vector<perception::SkinRegion>& moving) {
    if (!waiting_for_motion || moving.empty()) return;
    const auto& first = *std::max_element(
        moving.begin(), moving.end(), [](const auto& a, const auto& b) { return a.area < b.area; });
    cv::Mat region = cv::Mat::zeros(bgr.size(), CV_8U);
    cv::fillPoly(region, std::vector<std::vector<cv::Point>>{first.polygon}, 255);
    cv::bitwise_and(region, motion.moving_skin(), region);
    if (chain.initialise_mask(bgr, region, "the first moving skin region"))
      waiting_for_motion = false;
  }
  std::array<Centre, kHandMethodCount> step(const cv::Mat& bgr, double t) {
    std::array<Centre, kHandMethodCount> c;
    // The baselines: the global model's regions as `werkbank run` segments them.
    const perception::SkinFrame g = global.process(bgr, t);
    global_mask = g.mask;
    c[0] = largest(g.regions);
    global_tracker.step(perception::regions_frame(g).regions);
    c[1] = global_selection.step(global_tracker);
    // The chain: moving skin of its own segmenter, then the tracker.
    const perception::SkinFrame s = chain.process(bgr, t);
    const auto moving = motion.regions(bgr, s.mask);
    initialise_from_motion(bgr, moving);
    c[2] = largest(moving);
    chain_tracker.step(tracker_regions(t, moving));
    c[3] = chain_selection.step(chain_tracker);
    // Motion alone: the frame difference's regions over the whole image.
    c[4] = largest(motion_alone.regions(bgr, cv::Mat(bgr.size(), CV_8U, cv::Scalar(255))));
    c[5] = largest(rejection.kept(g.regions, bgr.size()));
    // Combined: kept moving skin of the chain's model, else its kept still skin near the hand.
    auto regions = combined_moving_rejection.kept(combined_motion.regions(bgr, s.mask), bgr.size());
    auto still = combined_still_rejection.kept(s.regions, bgr.size());
    if (regions.empty()) regions = near(still, combined_selection.last, combined_gate);
    combined_tracker.step(tracker_regions(t, regions));
    c[6] = combined_selection.step(combined_tracker);
    return c;
  }
};

perception::TrackerOptions tracker_options(const HandChainOptions& o) {
  perception::TrackerOptions t;
  t.gate = o.gate;
  t.max_misses = o.max_misses;
  return t;
}

Status dump_frame(const fs::path& file, const cv::Mat& bgr, const cv::Mat& skin,
                  const cv::Mat& moving, const HandBox& box, const Centre& baseline,
                  const Centre& chain) {
  cv::Mat picture(bgr.rows, bgr.cols * 2, CV_8UC3, cv::Scalar::all(0));
  bgr.copyTo(picture(cv::Rect(0, 0, bgr.cols, bgr.rows)));
  cv::Mat masks(bgr.size(), CV_8U, cv::Scalar(0));
  masks.setTo(110, skin);
  if (!moving.empty()) masks.setTo(255, moving);
  cv::cvtColor(masks, picture(cv::Rect(bgr.cols, 0, bgr.cols, bgr.rows)), cv::COLOR_GRAY2BGR);
  for (int side = 0; side < 2; ++side) {
    const cv::Point o(side * bgr.cols, 0);
    cv::rectangle(picture, cv::Point(int(box.x1), int(box.y1)) + o,
                  cv::Point(int(box.x2), int(box.y2)) + o, {0, 200, 0}, 2);
    if (baseline)
      cv::circle(picture, cv::Point(int((*baseline)[0]), int((*baseline)[1])) + o, 5, {0, 0, 255},
                 -1);
    if (chain)
      cv::circle(picture, cv::Point(int((*chain)[0]), int((*chain)[1])) + o, 5, {255, 80, 0}, -1);
  }
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (!cv::imwrite(file.string(), picture))
    return Error{file.string() + ": cannot write the picture"};
  return ok_status();
}

}  // namespace

Result<HandReport> evaluate_hands(const std::vector<HandClip>& clips,
                                  const HandEvaluationOptions& options) {
  if (auto v = options.chain.validate(); !v) return v.error();
  const auto start = std::chrono::steady_clock::now();
  auto skin = perception::SkinOptions::load_file(
      options.skin_options.empty() ? data_file("skin/options.json") : options.skin_options);
  if (!skin) return skin.error();
  auto model = perception::SkinModel::load_file(
      options.skin_model.empty() ? data_file("skin/global-model.json") : options.skin_model);
  if (!model) return model.error();
  perception::SkinOptions chain_skin = *skin;
  chain_skin.adapt = options.chain.adapt;

  HandReport report;
  report.chain = options.chain;
  int done = 0;
  for (const auto& clip : clips) {
    auto global = perception::SkinSegmenter::create(*skin);
    if (!global) return global.error();
    auto chain_seg = perception::SkinSegmenter::create(chain_skin);
    if (!chain_seg) return chain_seg.error();
    const bool by_area = options.chain.selection == "area";
    const int hold = options.chain.hold;
    perception::MotionOptions alone = options.chain.motion;
    alone.mode = perception::MotionMode::restrict;
    Chains c{std::move(global).value(),
             std::move(chain_seg).value(),
             perception::MovingSkin(options.chain.motion),
             perception::MovingSkin(alone),
             perception::MovingSkin(alone),
             perception::HandTracker(),
             perception::HandTracker(tracker_options(options.chain)),
             perception::HandTracker(tracker_options(options.chain)),
             options.chain.init == "moving",
             Selection{by_area, 0, {}, 0},
             Selection{by_area, hold, {}, 0},
             Selection{by_area, hold, {}, 0},
             Rejection(options.chain.rejection),
             Rejection(options.chain.rejection),
             Rejection(options.chain.rejection),
             options.chain.gate,
             {}};
    c.global.initialise_model(*model);
    c.chain.initialise_model(*model);

    HandClipRow row;
    row.clip = clip.name;
    const std::size_t n = options.max_frames > 0
                              ? std::min(clip.frames.size(), std::size_t(options.max_frames))
                              : clip.frames.size();
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Mat bgr = cv::imread(clip.frames[i].string(), cv::IMREAD_COLOR);
      if (bgr.empty())
        return Result<HandReport>::failure(clip.frames[i].string() + ": cannot read the image");
      const auto centres = c.step(bgr, static_cast<double>(i) / options.fps);
      ++row.frames;
      if (!clip.hand[i]) continue;
      if (!options.dump.empty()) {
        auto written = dump_frame(
            options.dump / (clip.name + "-" + clip.frames[i].stem().string() + ".png"), bgr,
            c.global_mask, c.motion.moving_skin(), *clip.hand[i], centres[0], centres[3]);
        if (!written) return written.error();
      }
      for (int m = 0; m < kHandMethodCount; ++m) row.score[m].add(*clip.hand[i], centres[m]);
    }
    for (int m = 0; m < kHandMethodCount; ++m) report.total[m].add(row.score[m]);
    ++done;
    if (options.progress) {
      char line[200];
      std::snprintf(line, sizeof line, "clip %d/%zu %s: %d frames, chain hit %.2f, baseline %.2f",
                    done, clips.size(), clip.name.c_str(), row.frames, row.score[3].hit_rate(),
                    row.score[0].hit_rate());
      options.progress(line);
    }
    report.clips.push_back(std::move(row));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

// --- output -----------------------------------------------------------------------------

namespace {

std::string cell(const HitScore& s) {
  char buf[64];
  if (s.frames == 0) return "-";
  if (s.errors.empty()) {
    std::snprintf(buf, sizeof buf, "%.2f (none)", s.hit_rate());
  } else {
    std::snprintf(buf, sizeof buf, "%.2f %5.1f %5.1f", s.hit_rate(), s.median_error(),
                  s.mean_error());
  }
  return buf;
}

json score_json(const HitScore& s) {
  return {{"frames", s.frames},
          {"hits", s.hits},
          {"hit_rate", s.hit_rate()},
          {"selected", s.selected},
          {"median_error", s.median_error()},
          {"mean_error", s.mean_error()}};
}

std::string describe(const HandChainOptions& o) {
  std::ostringstream out;
  out << "init " << o.init << ", adapt " << (o.adapt ? "on" : "off") << ", motion "
      << perception::to_string(o.motion.mode) << " (difference " << o.motion.difference
      << ", dilate " << o.motion.dilate << ", min area " << o.motion.min_area;
  if (o.motion.mode == perception::MotionMode::filter)
    out << ", moving share " << o.motion.min_moving_share;
  if (o.motion.max_frame_share < 1.0) out << ", camera motion above " << o.motion.max_frame_share;
  out << "), gate " << o.gate << " px, max misses " << o.max_misses << ", hold " << o.hold
      << ", selection " << o.selection
      << "; rejection: area share >= " << o.rejection.min_area_share
      << ", compactness >= " << o.rejection.min_compactness
      << ", frames >= " << o.rejection.min_frames;
  return out.str();
}

}  // namespace

std::string format_hand_report(const HandReport& report) {
  std::ostringstream out;
  int frames = 0;
  for (const auto& c : report.clips) frames += c.frames;
  out << "Hands on real frames (Something-Else), clips: " << report.set << " ("
      << report.clips.size() << " clips, " << frames << " frames, " << report.total[0].frames
      << " with a hand box)\n"
      << "chain: " << describe(report.chain) << "\n"
      << "per method: hit rate (selected centre in the hand box), median and mean centre error "
         "(px)\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-8s %6s %5s | %-17s | %-17s | %-17s | %-17s | %-17s\n", "clip",
                "frames", "hands", "largest region", "tracker (global)", "largest moving",
                "chain: tracker", "combined");
  out << line;
  const auto row = [&](const std::string& name, int f, const HitScore* s) {
    std::snprintf(line, sizeof line, "%-8s %6d %5d | %-17s | %-17s | %-17s | %-17s | %-17s\n",
                  name.c_str(), f, s[0].frames, cell(s[0]).c_str(), cell(s[1]).c_str(),
                  cell(s[2]).c_str(), cell(s[3]).c_str(), cell(s[6]).c_str());
    out << line;
  };
  for (const auto& c : report.clips) row(c.clip, c.frames, c.score);
  row("total", frames, report.total);
  out << "\n";
  for (int m = 0; m < kHandMethodCount; ++m) {
    std::snprintf(line, sizeof line, "%-42s hit %.3f (%d/%d), median %.1f px, mean %.1f px\n",
                  kHandMethods[m], report.total[m].hit_rate(), report.total[m].hits,
                  report.total[m].frames, report.total[m].median_error(),
                  report.total[m].mean_error());
    out << line;
  }
  std::snprintf(line, sizeof line, "(%.1f s)\n", report.seconds);
  out << line;
  return out.str();
}

std::string hand_report_json(const HandReport& report) {
  const auto& o = report.chain;
  json methods = json::array();
  for (int m = 0; m < kHandMethodCount; ++m) {
    json per_clip = json::object();
    for (const auto& c : report.clips) per_clip[c.clip] = score_json(c.score[m]);
    methods.push_back(
        {{"method", kHandMethods[m]}, {"total", score_json(report.total[m])}, {"clips", per_clip}});
  }
  json clips = json::array();
  for (const auto& c : report.clips)
    clips.push_back({{"clip", c.clip}, {"frames", c.frames}, {"hand_frames", c.score[0].frames}});
  return json{{"set", report.set},
              {"chain",
               {{"init", o.init},
                {"adapt", o.adapt},
                {"motion", perception::to_string(o.motion.mode)},
                {"motion_difference", o.motion.difference},
                {"motion_dilate", o.motion.dilate},
                {"motion_min_area", o.motion.min_area},
                {"motion_min_moving_share", o.motion.min_moving_share},
                {"motion_max_frame_share", o.motion.max_frame_share},
                {"hold", o.hold},
                {"selection", o.selection},
                {"gate", o.gate},
                {"max_misses", o.max_misses},
                {"rejection",
                 {{"min_area_share", o.rejection.min_area_share},
                  {"min_compactness", o.rejection.min_compactness},
                  {"min_frames", o.rejection.min_frames}}}}},
              {"clips", clips},
              {"methods", methods},
              {"seconds", report.seconds}}
      .dump();
}

}  // namespace werkbank::eval
