// What `werkbank soak` prints (soak_lines.hpp).
#include "werkbank/eval/soak_lines.hpp"

#include <cstdio>
#include <ostream>

namespace werkbank::eval {

std::string soak_window_line(const SoakWindow& w, bool json) {
  char text[320];
  if (json)
    std::snprintf(text, sizeof text,
                  "{\"t\":%.0f,\"frames\":%ld,\"ms_per_frame\":%.3f,\"cpu_ms_per_frame\":%.3f,"
                  "\"rss_mb\":%.1f,"
                  "\"rss_anon_mb\":%.1f,\"rss_file_mb\":%.1f,\"heap_mb\":%.2f,"
                  "\"activities\":%ld,\"actions\":%ld,\"stored\":%ld,\"replies\":%ld}",
                  w.t_end, w.frames, w.ms_per_frame, w.cpu_ms_per_frame, w.rss_mb, w.rss_anon_mb,
                  w.rss_file_mb, w.heap_mb, w.activities, w.actions, w.stored, w.replies);
  else
    std::snprintf(
        text, sizeof text,
        "%7.0f s  %6ld frames  %6.2f, %5.2f ms/frame  RSS %7.1f MB (anon %5.1f, files %5.1f)  "
        "heap %6.2f MB  activities %4ld  actions %4ld  stored %3ld  replies %3ld",
        w.t_end, w.frames, w.ms_per_frame, w.cpu_ms_per_frame, w.rss_mb, w.rss_anon_mb,
        w.rss_file_mb, w.heap_mb, w.activities, w.actions, w.stored, w.replies);
  return text;
}

std::string soak_summary(const SoakReport& report, bool json) {
  const double memory = report.memory_growth();
  const double time = report.time_growth();
  const bool flat = soak_memory_flat(report);
  char text[512];
  if (json) {
    std::snprintf(text, sizeof text,
                  "{\"memory_growth\":%.4f,\"time_growth\":%.4f,\"training_s\":%.1f,"
                  "\"problems\":%ld,\"memory_within_5_percent\":%s}\n",
                  memory, time, report.training_seconds, report.problem_count,
                  flat ? "true" : "false");
    return text;
  }
  std::snprintf(text, sizeof text,
                "memory: %+.1f %% from the first window to the end (target: within 5 %%): %s\n"
                "CPU time per frame: %+.1f %% from the first window to the last\n"
                "model training before the run: %.1f s; Workbench problems: %ld\n",
                100 * memory, flat ? "met" : "MISSED", 100 * time, report.training_seconds,
                report.problem_count);
  std::string out = text;
  for (const auto& p : report.problems) out += "  " + p + "\n";
  return out;
}

int print_soak(const SoakOptions& options, bool json, std::ostream& out, std::ostream& err) {
  if (!json)
    out << "soak: " << options.seconds / 60
        << " min of stream time through every stage, windows of " << options.window << " s\n"
        << "  stream time   frames      time/frame (wall, CPU)   resident memory   per "
           "window\n";
  auto report = run_soak(options, [json, &out](const SoakWindow& w) {
    out << (json ? "" : "  ") << soak_window_line(w, json) << std::endl;
  });
  if (!report) {
    err << "werkbank soak: " << report.error().message << "\n";
    return 1;
  }
  out << soak_summary(*report, json);
  return soak_memory_flat(*report) ? 0 : 1;
}

}  // namespace werkbank::eval
