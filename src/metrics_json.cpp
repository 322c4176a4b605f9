// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "metrics_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace isometric_morph_tool {

void check_finite(const Frame_report& report, std::size_t k)
{
  const bool finite = std::isfinite(report.rms_error) && std::isfinite(report.max_error) &&
                      std::isfinite(report.dihedral_deviation) && !std::isinf(report.off_tree_share);
  if(!finite)
    throw Frame_error("frame " + std::to_string(k) + " (t = " + (std::ostringstream() << report.t).str() +
                      ") has a measure that is not finite: its edge lengths overflow or vanish");
}

namespace {

nlohmann::ordered_json frame_records(const std::vector<Frame_report>& frames, bool with_intersections)
{
  nlohmann::ordered_json records = nlohmann::ordered_json::array();
  for(const Frame_report& frame : frames) {
    nlohmann::ordered_json entry = {
      {"t", frame.t},
      {"rms_rel_length_error", frame.rms_error},
      {"max_rel_length_error", frame.max_error},
      {"off_tree_error_share", std::isnan(frame.off_tree_share) ? nlohmann::ordered_json() : nlohmann::ordered_json(frame.off_tree_share)},
      {"mean_dihedral_deviation_degrees", frame.dihedral_deviation}};
    if(with_intersections) entry["self_intersects"] = frame.self_intersects;
    records.push_back(std::move(entry));
  }
  return records;
}

} // namespace

std::string frame_records_json(const std::vector<Frame_report>& frames, bool with_intersections)
{
  return frame_records(frames, with_intersections).dump();
}

std::string metrics_json(const std::string& method, const Mesh_counts& counts, const std::vector<double>& key_times,
                         double setup_seconds,
                         const std::vector<Frame_report>& frames, bool with_intersections)
{
  double geometry_seconds = 0;
  for(const Frame_report& frame : frames) geometry_seconds += frame.seconds;
  nlohmann::ordered_json json = {{"method", method},
                                 {"vertices", counts.vertices},
                                 {"faces", counts.faces},
                                 {"triangulated_faces", counts.triangulated_faces},
                                 {"triangles", counts.triangles},
                                 {"keys", key_times.size()},
                                 {"key_times", key_times},
                                 {"setup_seconds", setup_seconds},
                                 {"seconds_per_frame", geometry_seconds / double(frames.size())},
                                 {"frames", nlohmann::ordered_json::array()}};
  json["frames"] = frame_records(frames, with_intersections);
  return json.dump(2) + "\n";
}

} // namespace isometric_morph_tool
