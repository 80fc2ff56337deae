// Trajectory files, importers of the shared sets, and feature frames (Eq. 5.2).
#include "werkbank/perception/activities/trajectory_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "werkbank/core/json_problems.hpp"
#include "werkbank/perception/activities/dollar_recogniser.hpp"

namespace werkbank::perception {
namespace fs = std::filesystem;
using nlohmann::json;

std::string to_json_line(const TrajectoryExample& e) {
  json j;
  j["label"] = e.label;
  j["subject"] = e.subject;
  for (const auto& [k, v] : e.extra) j[k] = v;
  j["t"] = e.t;
  json hands;
  hands["right"] = e.right;
  if (!e.left.empty()) hands["left"] = e.left;
  j["hands"] = hands;
  return j.dump();
}

Result<TrajectoryExample> parse_example_line(const std::string& line, const std::string& where) {
  TrajectoryExample e;
  try {
    const json j = json::parse(line);
    if (!j.is_object()) return Result<TrajectoryExample>::failure(where + ": not a JSON object");
    e.label = j.at("label").get<std::string>();
    e.subject = j.value("subject", std::string());
    for (const auto& [k, v] : j.items())
      if (k != "label" && k != "subject" && k != "t" && k != "hands" && v.is_string())
        e.extra[k] = v.get<std::string>();
    e.t = j.at("t").get<std::vector<double>>();
    const json& h = j.at("hands");
    if (h.contains("right")) e.right = h.at("right").get<std::vector<std::array<double, 2>>>();
    if (h.contains("left")) e.left = h.at("left").get<std::vector<std::array<double, 2>>>();
  } catch (const std::exception& ex) {
    return Result<TrajectoryExample>::failure(where + ": not a trajectory example (" +
                                              core::json_library_words(ex.what()) +
                                              "); expected {\"label\":…,\"t\":[…],\"hands\":"
                                              "{\"right\":[[x,y],…]}}");
  }
  if (e.right.size() != e.t.size() || (!e.left.empty() && e.left.size() != e.t.size()))
    return Result<TrajectoryExample>::failure(where + ": " + std::to_string(e.t.size()) +
                                              " times but " + std::to_string(e.right.size()) +
                                              " right-hand points");
  for (const auto& p : e.right)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      return Result<TrajectoryExample>::failure(where + ": a point is not finite");
  return e;
}

Result<std::vector<TrajectoryExample>> read_examples(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return Result<std::vector<TrajectoryExample>>::failure("cannot read " + path.string());
  std::vector<TrajectoryExample> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto e = parse_example_line(line, path.string() + ":" + std::to_string(n));
    if (!e) return Result<std::vector<TrajectoryExample>>::failure(e.error().message);
    out.push_back(std::move(e).value());
  }
  return out;
}

Status write_examples(const fs::path& path, const std::vector<TrajectoryExample>& examples) {
  std::ofstream out(path);
  if (!out) return Status::failure("cannot write " + path.string());
  for (const auto& e : examples) out << to_json_line(e) << "\n";
  return out ? ok_status() : Status::failure("error writing " + path.string());
}

Result<std::vector<TrajectoryExample>> import_dollar1(const fs::path& dir) {
  using R = Result<std::vector<TrajectoryExample>>;
  if (!fs::is_directory(dir))
    return R::failure(dir.string() +
                      " is not a directory (expected the $1 logs: "
                      "DIR/s02/fast/circle01.xml …)");
  std::vector<fs::path> files;
  for (const auto& f : fs::recursive_directory_iterator(dir))
    if (f.is_regular_file() && f.path().extension() == ".xml") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  const std::regex point(R"re(<Point\s+X="(-?[0-9.]+)"\s+Y="(-?[0-9.]+)"\s+T="(-?[0-9.]+)")re");
  const std::regex name(R"re(^(.*?)([0-9]+)$)re");
  std::vector<TrajectoryExample> out;
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    TrajectoryExample e;
    std::smatch m;
    const std::string stem = f.stem().string();
    e.label = std::regex_match(stem, m, name) ? m[1].str() : stem;
    e.extra["speed"] = f.parent_path().filename().string();
    e.subject = f.parent_path().parent_path().filename().string();
    double t0 = -1;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), point);
         it != std::sregex_iterator(); ++it) {
      const double x = std::stod((*it)[1].str()), y = std::stod((*it)[2].str());
      const double t = std::stod((*it)[3].str());
      if (t0 < 0) t0 = t;
      e.t.push_back((t - t0) / 1000.0);
      e.right.push_back({x, y});
    }
    if (e.t.size() < 2) return R::failure(f.string() + ": fewer than 2 <Point X= Y= T=> elements");
    out.push_back(std::move(e));
  }
  if (out.empty()) return R::failure(dir.string() + ": no .xml gesture logs found");
  return out;
}

Result<std::vector<TrajectoryExample>> import_midair(const fs::path& dir) {
  using R = Result<std::vector<TrajectoryExample>>;
  if (!fs::is_directory(dir))
    return R::failure(dir.string() + " is not a directory (expected DIR/<subject>/<gesture>.csv)");
  auto read_list = [&](const char* file) {
    std::set<std::string> s;
    std::ifstream in(dir / file);
    std::string line;
    while (std::getline(in, line)) {
      line.erase(std::remove_if(line.begin(), line.end(), ::isspace), line.end());
      if (!line.empty()) s.insert(line);
    }
    return s;
  };
  const auto train = read_list("train_gestures.txt");
  const auto test = read_list("test_gestures.txt");
  std::vector<fs::path> files;
  for (const auto& f : fs::recursive_directory_iterator(dir))
    if (f.is_regular_file() && f.path().extension() == ".csv") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  std::vector<TrajectoryExample> out;
  for (const auto& f : files) {
    TrajectoryExample e;
    e.label = f.stem().string();
    e.subject = f.parent_path().filename().string();
    e.extra["split"] = train.count(e.subject) ? "train" : (test.count(e.subject) ? "test" : "none");
    std::ifstream in(f);
    std::string line;
    double t0 = -1;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::istringstream ls(line);
      double x, y, z, t;
      if (!(ls >> x >> y >> z >> t)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        return R::failure(f.string() + ":" + std::to_string(n) + ": expected 'x y z t_ms'");
      }
      if (t0 < 0) t0 = t;
      e.t.push_back((t - t0) / 1000.0);
      e.right.push_back({x, -y});
    }
    if (e.t.size() >= 2) out.push_back(std::move(e));
  }
  if (out.empty()) return R::failure(dir.string() + ": no gesture .csv files found");
  return out;
}

std::vector<std::vector<double>> one_hand_features(const std::vector<std::array<double, 2>>& p,
                                                   int resample) {
  std::vector<std::array<double, 2>> q = p;
  if (resample > 1 && p.size() >= 2) {
    q = DollarRecogniser::resample(p, resample);
    const auto [w, h] = DollarRecogniser::extent(q);
    const double s = 100.0 / std::max(w, h);
    for (auto& a : q) a = {a[0] * s, a[1] * s};
  }
  std::vector<std::vector<double>> out;
  for (size_t i = 1; i < q.size(); ++i)
    out.push_back({q[i][0] - q[i - 1][0], q[i][1] - q[i - 1][1]});
  return out;
}

std::vector<std::vector<double>> two_hand_features(
    const std::vector<std::array<double, 2>>& left,
    const std::vector<std::array<double, 2>>& right) {
  std::vector<std::vector<double>> out;
  const size_t n = std::min(left.size(), right.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t k = i == 0 ? 0 : i - 1;
    out.push_back({left[i][0] - left[k][0], left[i][1] - left[k][1], right[i][0] - right[k][0],
                   right[i][1] - right[k][1],
                   std::hypot(right[i][0] - left[i][0], right[i][1] - left[i][1])});
  }
  return out;
}

}  // namespace werkbank::perception
