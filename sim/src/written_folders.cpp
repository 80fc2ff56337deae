#include "werkbank/sim/written_folders.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"

namespace werkbank::sim {
namespace {

// "truth:" and " PARENT [(TYPE)] START-END s;" per activity, seconds at the sequence's rate.
std::string activity_truth_line(const ActivitySequence& seq) {
  std::ostringstream out;
  out << "truth:";
  for (const auto& act : seq.activities)
    out << " " << act.parent << (act.connect_type.empty() ? "" : " (" + act.connect_type + ")")
        << " " << act.start / seq.frame_rate << "-" << act.end / seq.frame_rate << " s;";
  out << "\n";
  return out.str();
}

std::string written_session_summary(const SessionFolder& a, const TwoCameraSession& session,
                                    const WrittenSession& w) {
  const auto& options = session.options;
  std::ostringstream out;
  out << "wrote " << w.frames << " frames of each camera ("
      << w.frames / session.sequence.frame_rate << " s at 25 Hz, level " << a.level
      << ", generated person " << a.person << ", seed " << a.seed << ") of " << a.plan << ":\n"
      << "  " << w.person.string() << "/frameNNNN.png  person camera (" << options.person_width
      << "x" << options.person_height << ")\n"
      << "  " << w.table.string() << "/frameNNNN.png  table camera (640x480)\n"
      << "  " << w.truth.string() << "  per frame: hand positions, hand contents, table contents\n"
      << "  " << w.events.string() << "  the " << session.events.size()
      << " true events (the format of `werkbank run --record`'s events.jsonl)\n";
  if (!session.placed.empty()) out << "the last assembly placed: " << session.placed.back() << "\n";
  const std::string dir = std::filesystem::path(a.out).string();
  out << "\nrun the pipeline on it (the activity models are trained once on generated "
         "persons 1-5):\n"
      << "  werkbank gestures train --generated --out models.json\n"
      << "  werkbank run --person " << dir << "/person --table " << dir
      << "/table --models models.json --record " << dir << "/run --db " << dir << "/session.db\n";
  return out.str();
}

}  // namespace

Result<std::string> write_person_folder(const PersonFolder& a) {
  if (a.world != 1 && a.world != 2) return Error{"--world must be 1 or 2"};
  auto person = SimPerson::random(a.person, a.seed);
  PersonCameraOptions options;
  options.seed = a.seed;
  if (a.world == 2) {
    person.motion = SimPerson::Motion::via_points;
    auto tones = load_skin_tones();
    if (!tones) return tones.error();
    options = PersonCameraOptions::of_person(*tones, a.person, a.seed);
  }
  const auto seq = generate_construction_sequence(person, a.seed, a.screw);
  auto written = write_person_frames(seq, options, a.out);
  if (!written) return written.error();
  // The measured hand positions per frame, for scoring a tracker on the frames.
  const auto positions = std::filesystem::path(a.out) / "hands-truth.jsonl";
  std::ofstream truth(positions);
  for (int f = 0; f < seq.frames(); ++f) {
    const auto& l = seq.left[static_cast<size_t>(f)];
    const auto& r = seq.right[static_cast<size_t>(f)];
    truth << "{\"frame\":" << f << ",\"left\":[" << l[0] << "," << l[1] << "],\"right\":[" << r[0]
          << "," << r[1] << "]}\n";
  }
  if (!truth) return Error{"cannot write " + positions.string()};
  std::ostringstream out;
  out << "wrote " << *written << " frames (" << options.width << "x" << options.height
      << ", 25 Hz) of generated person " << a.person << " to " << a.out << "\n"
      << activity_truth_line(seq);
  return out.str();
}

Result<std::string> write_table_folder(const TableCameraOptions& options, int first, int count,
                                       const std::string& out, const std::string& level) {
  auto written = write_table_scenes(options, first, count, out);
  if (!written) return written.error();
  std::ostringstream text;
  text << "wrote " << count << " table images (" << options.width << "x" << options.height
       << ", level " << level << ", seed " << options.seed << ", " << *written << " parts) to "
       << out << ": NNNN.png, NNNN.xml (Pascal VOC), NNNN.json (truth, calibration)\n";
  return text.str();
}

Result<std::string> write_session_folder(const SessionFolder& a,
                                         const TwoCameraSessionOptions& options) {
  std::ifstream file(a.plan, std::ios::binary);
  if (!file) return Error{"cannot read plan " + a.plan};
  const std::string text(std::istreambuf_iterator<char>(file), {});
  auto plan = assembly::parse_plan(text, a.plan);
  if (!plan) return plan.error();
  auto session =
      script_two_camera_session(*plan, SimPerson::random(a.person, a.seed), a.seed, options);
  if (!session) return Error{a.plan + ": " + session.error().message};
  auto written = write_two_camera_session(*session, a.out);
  if (!written) return written.error();
  return written_session_summary(a, *session, *written);
}

}  // namespace werkbank::sim
