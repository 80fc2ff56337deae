// The demo sections of the person camera (person_camera_demos.hpp).
#include "werkbank/eval/person_camera_demos.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/activity_recogniser.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/scenarios/person_camera.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::eval {

namespace fs = std::filesystem;
using namespace werkbank::perception;

int skin_demo(std::ostream& out, int* regions) {
  auto options = SkinOptions::load_file(data_file("skin/options.json"));
  if (!options) {
    out << "skin options: " << options.error().message << "\n";
    return 1;
  }
  auto created = SkinSegmenter::create(*options);
  if (!created) {
    out << created.error().message << "\n";
    return 1;
  }
  SkinSegmenter* seg = &created.value();
  const fs::path photo = shared_data_directory() / "images" / "messi5.jpg";
  cv::Mat image = fs::exists(photo) ? cv::imread(photo.string()) : cv::Mat();
  std::string what;
  cv::Rect face;
  if (!image.empty()) {
    auto detector = FaceDetector::create();
    if (detector) {
      const auto faces = detector->detect(image);
      if (!faces.empty()) face = faces.front();
    }
    what = photo.string();
  }
  if (image.empty() || face.area() == 0) {
    // A generated frame: a skin-coloured face ellipse and two hands on a wooden-grey table.
    image = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 110, 120));
    cv::ellipse(image, {160, 80}, {30, 40}, 0, 0, 360, cv::Scalar(120, 150, 205), -1);
    cv::circle(image, {80, 190}, 22, cv::Scalar(115, 145, 200), -1);
    cv::circle(image, {240, 185}, 22, cv::Scalar(118, 148, 204), -1);
    face = cv::Rect(130, 40, 60, 80);
    what = "a generated frame (../shared/data/images/messi5.jpg not found)";
  }
  std::string init = "initialised from the face at " + std::to_string(face.x) + "," +
                     std::to_string(face.y) + " " + std::to_string(face.width) + "x" +
                     std::to_string(face.height) + " (p. 83)";
  if (auto s = seg->initialise_face(image, face); !s) {
    // A small face's ellipse (face_ellipse_scale) may hold too few pixels: say so and use
    // the global model, as `skin eval` does.
    auto global = SkinModel::load_file(data_file("skin/global-model.json"));
    if (!global) {
      out << s.error().message << "\n" << global.error().message << "\n";
      return 1;
    }
    seg->initialise_model(*global);
    init = "the global model (" + s.error().message + ")";
  }
  const SkinFrame f = seg->process(image, 0.0);
  out << "Skin colour segmentation of " << what << " (" << image.cols << "x" << image.rows << "), "
      << init << ":\n";
  out << "model: " << to_string(seg->model().kind) << " with " << seg->model().components.size()
      << " components, S_class = " << std::setprecision(4) << seg->model().s_class << "\n";
  // The largest few regions, not every speck: a photo without hands has dozens of small
  // skin-coloured regions, which say nothing a person needs.
  constexpr std::size_t shown = 5;
  std::vector<const SkinRegion*> largest;
  for (const auto& r : f.regions) largest.push_back(&r);
  std::stable_sort(largest.begin(), largest.end(),
                   [](const SkinRegion* a, const SkinRegion* b) { return a->area > b->area; });
  const std::size_t faces = static_cast<std::size_t>(std::count_if(
      f.regions.begin(), f.regions.end(), [](const SkinRegion& r) { return r.face; }));
  out << f.regions.size() << " skin regions (area >= " << options->min_region_area << " px), "
      << faces << (faces == 1 ? " of them the face" : " of them faces");
  if (f.regions.size() - faces < 2)
    out << "; no pair of hands in this image (the tracker needs two regions besides the face)";
  out << (largest.empty() ? "\n" : "; the largest:\n");
  for (std::size_t i = 0; i < largest.size() && i < shown; ++i) {
    const auto& r = *largest[i];
    out << "  area " << r.area << " at (" << std::fixed << std::setprecision(1) << r.x << ", "
        << r.y << "), box " << r.box.width << "x" << r.box.height << ", compactness "
        << std::setprecision(2) << r.compactness << ", eccentricity " << r.eccentricity
        << (r.face ? ", face" : "") << "\n";
  }
  if (largest.size() > shown) out << "  … and " << largest.size() - shown << " smaller regions\n";
  out.unsetf(std::ios::fixed);
  if (regions) *regions = static_cast<int>(f.regions.size());
  return 0;
}

int gestures_demo(std::ostream& out) {
  auto domain = load_domain("construction");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  auto spec = GestureModelSet::load_file(domain->models_file);
  if (!spec) {
    out << spec.error().message << "\n";
    return 1;
  }
  auto models = train_construction_models(*spec, *domain, {});
  if (!models) {
    out << models.error().message << "\n";
    return 1;
  }
  out << "Child models trained from labelled segments of 5 generated persons (thesis p. 100);\n"
         "a person never seen in training performs the test sequence (pick bolt, pick bar,\n"
         "put, pick cube, screw, place). Skin regions -> Kalman tracks -> the two hands:\n\n";
  const auto person = sim::SimPerson::random(201, 9);
  const auto seq = sim::generate_construction_sequence(person, 9, "Screw R");
  const auto regions = sim::render_regions(seq, {}, 9);
  HandTracker tracker;
  ActivityRecogniser rec(*models, *domain);
  std::vector<ActivityEvent> events;
  out << "   t/s   left hand (x, y)   right hand (x, y)\n";
  for (int f = 0; f < seq.frames(); ++f) {
    const auto h = tracker.step(scenarios::tracker_regions(regions[f]));
    if (!h.left.valid || !h.right.valid) continue;
    if (f % 25 == 0)
      out << std::fixed << std::setprecision(1) << std::setw(6) << f / 25.0 << "   ("
          << std::setw(5) << h.left.x << ", " << std::setw(5) << h.left.y << ")     ("
          << std::setw(5) << h.right.x << ", " << std::setw(5) << h.right.y << ")\n";
    for (auto& e : rec.step({h.left.x, h.left.y}, {h.right.x, h.right.y}, f / 25.0))
      events.push_back(e);
  }
  out << "\nRecognised (end probability > D_rec = " << models->recognition_threshold()
      << ", Eq. 5.10/5.11):\n";
  for (const auto& e : events) {
    if (!e.recognition.is_parent) continue;
    out << "  t = " << std::fixed << std::setprecision(2) << e.recognition.t << " s  " << std::left
        << std::setw(14) << e.recognition.name << std::right << " P_end = " << std::setprecision(3)
        << e.recognition.end_probability << "  alpha = " << std::setprecision(2)
        << e.recognition.alpha << "  rho = " << e.recognition.rho;
    if (e.connect_start_frame >= 0)
      out << "  -> " << (e.connect_type.empty() ? "rejected" : e.connect_type) << " (FFT)";
    out << "\n";
  }
  out << "\nTruth: ";
  for (const auto& a : seq.activities)
    out << a.parent << (a.connect_type.empty() ? "" : " (" + a.connect_type + ")") << "; ";
  out << "\n";
  return 0;
}

}  // namespace werkbank::eval
