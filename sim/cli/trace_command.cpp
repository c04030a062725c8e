// `blursim trace info FILE [--json]` and `blursim trace validate FILE`: inspect and check a draw
// trace (traces/FORMAT.md). This file creates the parent `trace` subcommand; other files add
// their own subcommands to it (e.g. `trace build`) through app.get_subcommand("trace").
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "sim/cli/command_registry.hpp"
#include "traces/format/reader.hpp"
#include "traces/format/trace_summary.hpp"

namespace {

using blursim::traces::FrameSummary;
using blursim::traces::Trace;
using blursim::traces::TraceFileInfo;

std::string version_text(const TraceFileInfo& info) {
  return std::to_string(info.version_major) + "." + std::to_string(info.version_minor);
}

std::string plural(std::uint64_t n, const std::string& word) {
  if (n == 1) return "1 " + word;
  return std::to_string(n) + " " + (word == "vertex" ? std::string("vertices") : word + "s");
}

std::string fixed(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

std::string quantiles_text(const blursim::traces::Quantiles& q) {
  return fixed(q.p10) + " / " + fixed(q.p50) + " / " + fixed(q.p90) + " / " + fixed(q.max);
}

nlohmann::json quantiles_json(const blursim::traces::Quantiles& q) {
  return {{"p10", q.p10}, {"p50", q.p50}, {"p90", q.p90}, {"max", q.max}};
}

nlohmann::json regime_json(const blursim::traces::BlurRegime& r) {
  return {{"triangles", r.triangles},
          {"motion_px", quantiles_json(r.motion_px)},
          {"coc_px", quantiles_json(r.coc_px)},
          {"area_px2", quantiles_json(r.area_px2)},
          {"motion_px_area_median", r.motion_px_area_median},
          {"coc_px_area_median", r.coc_px_area_median}};
}

nlohmann::json frame_json(const blursim::traces::Frame& frame, std::size_t index) {
  const FrameSummary s = blursim::traces::summarize(frame);
  nlohmann::json motion = {{"vertices", s.motion.vertices}, {"max", nullptr}, {"mean", nullptr}};
  if (s.motion.vertices > 0) {
    motion["max"] = s.motion.max_px;
    motion["mean"] = s.motion.mean_px;
  }
  nlohmann::json coc = {{"positions", s.coc.positions}, {"min", nullptr}, {"max", nullptr}};
  if (s.coc.positions > 0) {
    coc["min"] = s.coc.min_px;
    coc["max"] = s.coc.max_px;
  }
  return {
      {"index", index},
      {"viewport", {{"width", frame.width}, {"height", frame.height}}},
      {"spp", frame.spp},
      {"draws", s.draws},
      {"triangles", s.triangles},
      {"vertices", s.vertices},
      {"materials", frame.materials.size()},
      {"textures", frame.textures.size()},
      {"effects", {{"motion", frame.effects.motion}, {"defocus", frame.effects.defocus}}},
      {"motion_px", motion},
      {"coc_px", coc},
      {"blur_regime", regime_json(blursim::traces::blur_regime(frame, frame.width, frame.height))}};
}

void print_info_json(const std::string& file, const Trace& trace, const TraceFileInfo& info) {
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t f = 0; f < trace.frames.size(); ++f)
    frames.push_back(frame_json(trace.frames[f], f));
  const nlohmann::json out = {{"file", file},
                              {"file_size", info.file_size},
                              {"format_version", version_text(info)},
                              {"compressed", info.compressed()},
                              {"chunks", info.chunk_count},
                              {"compressed_chunks", info.compressed_chunks},
                              {"skipped_chunks", info.skipped_chunks},
                              {"stored_bytes", info.stored_bytes},
                              {"payload_bytes", info.payload_bytes},
                              {"source", trace.source},
                              {"frame_count", trace.frames.size()},
                              {"frames", frames}};
  std::cout << out.dump(2) << '\n';
}

void print_info_text(const std::string& file, const Trace& trace, const TraceFileInfo& info) {
  std::cout << file << ": " << plural(trace.frames.size(), "frame") << ", format "
            << version_text(info) << ", " << info.file_size << " bytes, "
            << (info.compressed() ? "zstd-compressed (" + std::to_string(info.compressed_chunks) +
                                        " of " + plural(info.chunk_count, "chunk") + ")"
                                  : "uncompressed (" + plural(info.chunk_count, "chunk") + ")")
            << '\n';
  if (!trace.source.empty()) std::cout << "  source: " << trace.source << '\n';
  for (std::size_t f = 0; f < trace.frames.size(); ++f) {
    const auto& frame = trace.frames[f];
    const FrameSummary s = blursim::traces::summarize(frame);
    std::cout << "  frame " << f << ": " << frame.width << "x" << frame.height << ", " << frame.spp
              << " spp, " << plural(s.draws, "draw") << ", " << plural(s.triangles, "triangle")
              << ", " << plural(s.vertices, "vertex") << ", "
              << plural(frame.materials.size(), "material") << ", "
              << plural(frame.textures.size(), "texture") << '\n';
    std::cout << "    effects: motion " << (frame.effects.motion ? "on" : "off") << ", defocus "
              << (frame.effects.defocus ? "on" : "off") << '\n';
    if (s.motion.vertices > 0) {
      std::cout << "    motion: max " << fixed(s.motion.max_px) << " px, mean "
                << fixed(s.motion.mean_px) << " px over " << plural(s.motion.vertices, "vertex")
                << " beyond the near plane\n";
    } else {
      std::cout << "    motion: no vertex beyond the near plane at both shutter times\n";
    }
    if (s.coc.positions > 0) {
      std::cout << "    circle of confusion: " << fixed(s.coc.min_px) << " to "
                << fixed(s.coc.max_px) << " px radius\n";
    }
    const blursim::traces::BlurRegime r =
        blursim::traces::blur_regime(frame, frame.width, frame.height);
    if (r.triangles > 0) {
      std::cout << "    blur regime over " << plural(r.triangles, "triangle")
                << " (p10 / median / p90 / max): motion " << quantiles_text(r.motion_px)
                << " px, CoC radius " << quantiles_text(r.coc_px) << " px, area "
                << quantiles_text(r.area_px2) << " px^2; area-weighted median motion "
                << fixed(r.motion_px_area_median) << " px, CoC " << fixed(r.coc_px_area_median)
                << " px\n";
    }
  }
}

void run_info(const std::string& file, bool json) {
  TraceFileInfo info;
  const Trace trace = blursim::traces::read_trace(file, &info);
  if (json) {
    print_info_json(file, trace, info);
  } else {
    print_info_text(file, trace, info);
  }
}

void run_validate(const std::string& file) {
  TraceFileInfo info;
  const Trace trace = blursim::traces::read_trace(file, &info);
  std::uint64_t draws = 0, triangles = 0, vertices = 0;
  for (const auto& frame : trace.frames) {
    const FrameSummary s = blursim::traces::summarize(frame);
    draws += s.draws;
    triangles += s.triangles;
    vertices += s.vertices;
  }
  std::cout << "ok: " << file << ": " << plural(trace.frames.size(), "frame") << ", "
            << plural(draws, "draw") << ", " << plural(triangles, "triangle") << ", "
            << plural(vertices, "vertex") << ", format " << version_text(info) << ", "
            << info.file_size << " bytes" << (info.compressed() ? ", compressed" : "") << '\n';
}

void install(CLI::App& app) {
  auto* trace = app.add_subcommand("trace", "Inspect, validate and build draw traces");
  trace->require_subcommand(1);

  // A missing file is bad input (exit 3, from the reader), not a usage error: no ExistingFile.
  auto* info =
      trace->add_subcommand("info", "Summarise a trace: frames, draws, motion and defocus");
  auto info_file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  info->add_option("FILE", *info_file, "Trace file (.btrace)")->required();
  info->add_flag("--json", *json, "Print JSON for machines instead of text");
  info->callback([info_file, json] { run_info(*info_file, *json); });

  auto* validate = trace->add_subcommand(
      "validate",
      "Read and check a trace; print \"ok\" and a summary, or exit 3 naming the damage");
  auto validate_file = std::make_shared<std::string>();
  validate->add_option("FILE", *validate_file, "Trace file (.btrace)")->required();
  validate->callback([validate_file] { run_validate(*validate_file); });
}

}  // namespace

BLURSIM_REGISTER_COMMAND("trace", 30, install);
