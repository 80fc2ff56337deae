// The table camera's stage (table_camera.hpp).
#include "werkbank/pipeline/table_camera.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/perception/objects/table_assembly.hpp"

namespace werkbank::pipeline {
namespace {

// The table-image pixel of a person-camera pixel: person_to_table, then the inverse of the
// table camera's calibration (perception::table_frame).
cv::Point2d table_pixel(const TableCameraOptions& o, std::array<double, 2> p, int w, int h) {
  const auto at = person_to_table_position(o, p[0], p[1]);
  return {at.x / o.mm_per_pixel + w / 2.0, h - at.y / o.mm_per_pixel};
}

}  // namespace

reasoning::TablePosition person_to_table_position(const TableCameraOptions& o, double u, double v) {
  const auto& m = o.person_to_table;
  const double z = m[6] * u + m[7] * v + m[8];
  return {(m[0] * u + m[1] * v + m[2]) / z, (m[3] * u + m[4] * v + m[5]) / z};
}

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Whether `inner` lies wholly inside `outer`.
bool inside(const cv::Rect& inner, const cv::Rect& outer) { return (inner & outer) == inner; }

// Whether `box` touches an edge of `area` that is not an edge of the image.
bool cut_by(const cv::Rect& box, const cv::Rect& area, cv::Size image) {
  return (box.x <= area.x && area.x > 0) || (box.y <= area.y && area.y > 0) ||
         (box.br().x >= area.br().x && area.br().x < image.width) ||
         (box.br().y >= area.br().y && area.br().y < image.height);
}

// Overlapping boxes become their union, until none overlap.
void merge_overlapping(std::vector<cv::Rect>& boxes) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < boxes.size() && !merged; ++i)
      for (size_t j = i + 1; j < boxes.size() && !merged; ++j)
        if ((boxes[i] & boxes[j]).area() > 0) {
          boxes[i] |= boxes[j];
          boxes.erase(boxes.begin() + static_cast<long>(j));
          merged = true;
        }
  }
}

constexpr int kChangeScale = 4;  // the change test's images are this many times smaller

}  // namespace

std::string_view to_string(TableRecognition recognition) {
  switch (recognition) {
    case TableRecognition::whole:
      return "whole";
    case TableRecognition::task_based:
      return "task-based";
    case TableRecognition::interval:
      return "interval";
    case TableRecognition::changed:
      return "changed";
  }
  return "whole";
}

std::optional<TableRecognition> table_recognition_from_string(std::string_view word) {
  if (word == "whole") return TableRecognition::whole;
  if (word == "task-based") return TableRecognition::task_based;
  if (word == "interval") return TableRecognition::interval;
  if (word == "changed") return TableRecognition::changed;
  return std::nullopt;
}

Status TableCameraOptions::validate() const {
  if (!(mm_per_pixel > 0))
    return Status::failure("table_camera.mm_per_pixel must be > 0, got " +
                           std::to_string(mm_per_pixel));
  if (whole_image_every < 0)
    return Status::failure("table_camera.whole_image_every must be >= 0, got " +
                           std::to_string(whole_image_every));
  if (area_margin < 0)
    return Status::failure("table_camera.area_margin must be >= 0, got " +
                           std::to_string(area_margin));
  if (change_threshold < 1 || change_threshold > 255)
    return Status::failure("table_camera.change_threshold must be in [1, 255], got " +
                           std::to_string(change_threshold));
  return ok_status();
}

struct TableObjectStage::Impl {
  perception::ObjectRecogniser recogniser;
  TableCameraOptions options;
  std::vector<perception::Expectation> expected;
  std::vector<perception::Expectation> held;  // what the hands hold (expect_from_hands)
  std::size_t previous = 0;                   // objects recognised in the previous image
  int used_hands = 0;
  std::optional<perception::UnifiedAreas> areas;   // look_in's, for the next image
  std::vector<perception::ObjectHypothesis> last;  // the previous image's objects
  int since_whole = -1;                            // images since the last whole one
  Looked looked;

  cv::Mat reference;  // changed: the 4x smaller image the objects in `last` were seen in

  // §6.7: recognise inside the areas' boxes, keep the previous objects elsewhere (header).
  std::vector<perception::ObjectHypothesis> task_based(const cv::Mat& bgr) {
    std::vector<cv::Rect> boxes;
    for (const auto& b : boxes_of(*areas, options, bgr.cols, bgr.rows))
      boxes.emplace_back(b[0], b[1], b[2], b[3]);
    std::vector<perception::ObjectHypothesis> out;
    for (const auto& h : last)
      if (std::none_of(boxes.begin(), boxes.end(),
                       [&](const cv::Rect& b) { return inside(h.box, b); }))
        out.push_back(h);
    double pixels = 0;
    for (const auto& b : boxes) {
      pixels += b.area();
      for (auto& h : recogniser.recognise_in(bgr, b))
        if (!cut_by(h.box, b, bgr.size())) out.push_back(std::move(h));
    }
    looked.pixel_share += pixels / std::max(1, bgr.cols * bgr.rows);
    return out;
  }

  // Changed: whether `small` differs from the reference anywhere (header): a pixel whose
  // largest channel difference exceeds change_threshold. No reference yet, or another size: a
  // change.
  bool changed_since_reference(const cv::Mat& small) const {
    if (reference.empty() || reference.size() != small.size()) return true;
    cv::Mat diff, channels[3], changed;
    cv::absdiff(small, reference, diff);
    cv::split(diff, channels);
    cv::max(channels[0], channels[1], changed);
    cv::max(changed, channels[2], changed);
    double largest = 0;
    cv::minMaxLoc(changed, nullptr, &largest);
    return largest > options.change_threshold;
  }
};

TableObjectStage::TableObjectStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TableObjectStage::TableObjectStage(TableObjectStage&&) noexcept = default;
TableObjectStage& TableObjectStage::operator=(TableObjectStage&&) noexcept = default;
TableObjectStage::~TableObjectStage() = default;

Result<TableObjectStage> TableObjectStage::create(const TableCameraOptions& options) {
  auto recogniser = perception::ObjectRecogniser::load(
      options.model.empty() ? data_file("objects/baufix/model.yml.gz") : options.model);
  if (!recogniser) return recogniser.error();
  if (auto s = options.validate(); !s) return s.error();
  auto impl = std::make_unique<Impl>(
      Impl{std::move(recogniser.value()), options, {}, {}, 0, 0, std::nullopt, {}, -1, {}, {}});
  return TableObjectStage(std::move(impl));
}

StageContract TableObjectStage::declared() {
  return {"table object recognition", StreamType::image, StreamType::observations};
}

std::vector<reasoning::Observation> TableObjectStage::process(const Image& image, double t) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::table;
  Impl& m = *impl_;
  const double cpu_start = thread_cpu_seconds();
  ++m.looked.images;
  const bool changed_mode = m.options.recognition == TableRecognition::changed;
  cv::Mat small;
  if (changed_mode)
    cv::resize(image.bgr, small, cv::Size(), 1.0 / kChangeScale, 1.0 / kChangeScale,
               cv::INTER_AREA);
  const bool whole =
      changed_mode ? m.since_whole < 0 || !m.expected.empty() || m.changed_since_reference(small)
                   : m.options.recognition == TableRecognition::whole || !m.areas ||
                         m.since_whole < 0 || !m.expected.empty() ||
                         (m.options.whole_image_every > 0 &&
                          m.since_whole + 1 >= m.options.whole_image_every);
  std::vector<perception::ObjectHypothesis> found;
  if (whole) {
    found = m.recogniser.recognise(image.bgr, m.expected);
    m.since_whole = 0;
    ++m.looked.whole_images;
    m.looked.pixel_share += 1;
    if (changed_mode) m.reference = small;
  } else if (changed_mode) {
    found = m.last;  // nothing changed: the objects seen in the reference image
    ++m.since_whole;
  } else {
    found = m.task_based(image.bgr);
    ++m.since_whole;
  }
  // §7.3: several new objects at once (an assembly was put down) while the hands hold parts:
  // those parts are expectations in the voting of this image.
  if (whole && m.expected.empty() && !m.held.empty() && found.size() >= m.previous + 2) {
    found = m.recogniser.recognise(image.bgr, m.held);
    ++m.used_hands;
  }
  m.previous = found.size();
  if (m.options.assemblies) {
    perception::TableAssemblyOptions mapping;
    mapping.mm_per_pixel = m.options.mm_per_pixel;
    o.table = perception::table_frame_with_assemblies(found, t, image.bgr.size(), mapping);
  } else {
    o.table = perception::table_frame(found, t, image.bgr.size(), m.options.mm_per_pixel);
  }
  m.expected.clear();
  m.last = std::move(found);
  m.looked.cpu_seconds += thread_cpu_seconds() - cpu_start;
  return {o};
}

void TableObjectStage::expect_from_hands(const reasoning::HandStates& hands) {
  impl_->held.clear();
  for (const auto& hand : hands) {
    if (hand.empty() || hand.notation.empty()) continue;
    // A notation the recogniser's parser refuses (an unknown hand content) gives nothing.
    if (auto parts = perception::expectations_from_assembly(hand.notation))
      impl_->held.insert(impl_->held.end(), parts->begin(), parts->end());
  }
}

int TableObjectStage::images_with_hand_expectations() const { return impl_->used_hands; }

void TableObjectStage::look_in(const std::optional<UnifiedAreasFrame>& areas) {
  if (impl_->options.recognition == TableRecognition::interval)
    impl_->areas = perception::UnifiedAreas{};  // never a piece: only the interval's images
  else if (areas)
    impl_->areas = areas->areas;
  else
    impl_->areas.reset();
}

const TableObjectStage::Looked& TableObjectStage::looked() const { return impl_->looked; }

std::vector<std::array<int, 4>> TableObjectStage::boxes_of(const perception::UnifiedAreas& areas,
                                                           const TableCameraOptions& options,
                                                           int width, int height) {
  const cv::Rect image(0, 0, width, height);
  std::vector<cv::Rect> boxes;
  for (const auto& area : areas.classifiers)
    for (const auto& piece : area.pieces) {
      std::vector<cv::Point2f> points;
      for (const auto& p : piece.polygon())
        points.push_back(table_pixel(options, p, width, height));
      cv::Rect box = cv::boundingRect(points);
      box -= cv::Point(options.area_margin, options.area_margin);
      box += cv::Size(2 * options.area_margin, 2 * options.area_margin);
      box &= image;
      if (box.area() > 0) boxes.push_back(box);
    }
  merge_overlapping(boxes);
  std::vector<std::array<int, 4>> out;
  for (const auto& b : boxes) out.push_back({b.x, b.y, b.width, b.height});
  return out;
}

Status TableObjectStage::expect_assembly(const std::string& notation) {
  auto parts = perception::expectations_from_assembly(notation);
  if (!parts) return parts.error();
  impl_->expected = std::move(parts.value());
  return ok_status();
}

}  // namespace werkbank::pipeline
