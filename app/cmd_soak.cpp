// `werkbank soak [--minutes M] [--window S] [--json]`: a generated session of M minutes of
// stream time through every stage of the Workbench (eval/soak.hpp), one line per window of
// S seconds with the resident memory and the time per person-camera frame. Exit 1 when the
// memory at the end is more than 5 % above that after the first window (the README's
// target), 2 on an error.
#include <cstdio>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/soak.hpp"

namespace werkbank::app {
namespace {

struct SoakFlags {
  eval::SoakOptions options;
  double minutes = 60;
  bool json = false;
};

std::string window_line(const eval::SoakWindow& w, bool json) {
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

int run_soak(SoakFlags flags) {
  flags.options.seconds = flags.minutes * 60;
  if (!flags.json)
    std::cout << "soak: " << flags.minutes << " min of stream time through every stage, windows of "
              << flags.options.window << " s\n"
              << "  stream time   frames      time/frame (wall, CPU)   resident memory   per "
                 "window\n";
  auto report = eval::run_soak(flags.options, [&flags](const eval::SoakWindow& w) {
    std::cout << (flags.json ? "" : "  ") << window_line(w, flags.json) << std::endl;
  });
  if (!report) {
    std::cerr << "werkbank soak: " << report.error().message << "\n";
    return 2;
  }
  const double memory = report->memory_growth();
  const double time = report->time_growth();
  const bool flat = memory <= 0.05;
  if (flags.json) {
    std::printf(
        "{\"memory_growth\":%.4f,\"time_growth\":%.4f,\"training_s\":%.1f,"
        "\"problems\":%ld,\"memory_within_5_percent\":%s}\n",
        memory, time, report->training_seconds, report->problem_count, flat ? "true" : "false");
  } else {
    std::printf(
        "memory: %+.1f %% from the first window to the end (target: within 5 %%): %s\n"
        "CPU time per frame: %+.1f %% from the first window to the last\n"
        "model training before the run: %.1f s; Workbench problems: %ld\n",
        100 * memory, flat ? "met" : "MISSED", 100 * time, report->training_seconds,
        report->problem_count);
    for (const auto& p : report->problems) std::cout << "  " << p << "\n";
  }
  return flat ? 0 : 1;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "soak", "A long generated session through every stage: memory and time per frame");
  auto flags = std::make_shared<SoakFlags>();
  cmd->add_option("--minutes", flags->minutes, "Stream time, minutes (default 60)");
  cmd->add_option("--window", flags->options.window,
                  "Stream time per reported window, seconds (default 60)");
  cmd->add_option("--seed", flags->options.seed, "Seed of persons, sessions, noise (default 1)");
  cmd->add_option("--db", flags->options.database,
                  "Database to fuse and log into (default: a temporary one)");
  cmd->add_option("--models", flags->options.models,
                  "Trained gesture models (default: trained first on 3 generated persons)");
  cmd->add_option("--history-limit", flags->options.history_limit,
                  "Action events and activities the scene keeps (default 2000; a small one "
                  "reaches the cap in a short run)");
  cmd->add_flag("--json", flags->json, "One JSON line per window, then a summary line");
  on_run(cmd, invocation, [flags] { return run_soak(*flags); });
}

const CommandRegistration registration{95, &setup};

}  // namespace
}  // namespace werkbank::app
