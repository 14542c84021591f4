// merge_maps a.yaml b.yaml ... -o merged.yaml: merges saved maps (map_server yaml, or images with
// --image-resolution) and writes merged.{yaml,pgm}, merged_transforms.yaml (each input's pose in the merged
// frame, or why it was left out) and merged_overlay.png (each input's walls in its own colour).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/eval/merge_cases.h"
#include "fleet_mapping/merging/merging_pipeline.h"

namespace fm = fleet_mapping;

namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string output;
  double image_resolution = 0.05;
  size_t reference = 0;
  std::vector<std::optional<fm::Pose2D>> known;  // --known x,y,yaw per input, in order
  fm::merging::MergeSettings settings;
};

int usage(const char* why) {
  std::fprintf(stderr, "merge_maps: %s\nusage: merge_maps MAP MAP... -o OUT.yaml [--reference N] [--composition "
               "mean|median|max] [--confidence C] [--max-conflict F] [--estimate-scale F] [--estimation-resolution M] [--image-resolution M] [--known X,Y,YAW ...(one per map)]\n", why);
  return 2;
}

bool parse(int argc, char** argv, Args& a) {
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const bool has_value = k + 1 < argc;
    if (arg == "-o" && has_value) a.output = argv[++k];
    else if (arg == "--reference" && has_value) a.reference = std::strtoul(argv[++k], nullptr, 10);
    else if (arg == "--composition" && has_value) a.settings.composition = argv[++k];
    else if (arg == "--confidence" && has_value) {
      a.settings.confidence_threshold = std::atof(argv[++k]);
      a.settings.weak_confidence = std::min(a.settings.weak_confidence, a.settings.confidence_threshold);
    }
    else if (arg == "--estimation-resolution" && has_value) a.settings.estimation_resolution = std::atof(argv[++k]);
    else if (arg == "--max-conflict" && has_value) a.settings.max_conflict = std::atof(argv[++k]);
    else if (arg == "--estimate-scale" && has_value) a.settings.max_scale_estimate = std::atof(argv[++k]);
    else if (arg == "--image-resolution" && has_value) a.image_resolution = std::atof(argv[++k]);
    else if (arg == "--known" && has_value) {
      fm::Pose2D p;
      if (std::sscanf(argv[++k], "%lf,%lf,%lf", &p.x, &p.y, &p.yaw) != 3) return false;
      a.known.emplace_back(p);
    } else if (!arg.empty() && arg[0] == '-') return false;
    else a.inputs.push_back(arg);
  }
  return a.inputs.size() >= 2 && !a.output.empty();
}

fm::OccupancyGridData load(const std::string& path, double image_resolution) {
  const bool yaml = path.size() > 5 && path.substr(path.size() - 5) == ".yaml";
  return yaml ? fm::loadMapFile(path) : fm::eval::loadImageMap(path, image_resolution);
}

std::string transformsYaml(const Args& a, const fm::merging::MergingPipeline& p) {
  std::ostringstream ss;
  ss << "# each input map's frame in the merged map's frame: [x m, y m, yaw rad]\nresolution: " << p.resolution()
     << "\nmaps:\n";
  for (size_t k = 0; k < a.inputs.size(); ++k) {
    const auto& r = p.results()[k];
    ss << "  - file: \"" << a.inputs[k] << "\"\n    merged: " << (r.merged ? "true" : "false") << "\n";
    if (r.merged) ss << "    pose: [" << r.global_T_grid.x << ", " << r.global_T_grid.y << ", " << r.global_T_grid.yaw << "]\n";
    if (r.merged && r.scale != 1.0) ss << "    scale: " << r.scale << "  # its metres are this many merged metres\n";
    ss << "    confidence: " << r.confidence << "\n    reason: \"" << r.reason << "\"\n";
  }
  ss << "pairs:  # every pair tried (unknown poses)\n";
  for (const auto& pr : p.pairs()) {
    const auto& e = pr.estimate;
    ss << "  - {i: " << pr.i << ", j: " << pr.j << ", ok: " << (e.ok ? "true" : "false") << ", matches: " << e.matches
       << ", inliers: " << e.inliers << ", confidence: " << e.confidence << ", scale: " << e.scale
       << ", conflict: " << e.conflict << ", overlap_walls: " << e.overlap_walls << ", reason: \"" << e.reason << "\"}\n";
  }
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) return usage("bad arguments");
  if (!a.known.empty() && a.known.size() != a.inputs.size()) return usage("--known needs one pose per map");
  std::vector<fm::OccupancyGridData> grids;
  try {
    a.settings.validate();
    for (const auto& in : a.inputs) grids.push_back(load(in, a.image_resolution));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "merge_maps: %s\n", e.what());
    return 1;
  }
  fm::merging::MergingPipeline p(a.settings);
  p.feed(grids);
  const bool merged = a.known.empty() ? p.estimateTransforms(a.reference) : (p.setTransforms(a.known), p.mergedCount() >= 2);
  const std::string base = a.output.size() > 5 && a.output.substr(a.output.size() - 5) == ".yaml"
                               ? a.output.substr(0, a.output.size() - 5) : a.output;
  const fm::OccupancyGridData out = p.composeGrids();
  std::ofstream(base + "_transforms.yaml") << transformsYaml(a, p);
  for (size_t k = 0; k < a.inputs.size(); ++k)
    std::printf("%s: %s\n", a.inputs[k].c_str(), p.results()[k].reason.c_str());
  if (out.data.empty()) return std::fprintf(stderr, "merge_maps: nothing to write\n"), 3;
  fm::saveMapFile(out, base);
  cv::imwrite(base + "_overlay.png", fm::merging::drawOverlay(p.placedGrids(), out, a.settings.occupied_threshold));
  std::printf("wrote %s.yaml, %s_transforms.yaml, %s_overlay.png (%zu of %zu maps merged)\n", base.c_str(),
              base.c_str(), base.c_str(), p.mergedCount(), a.inputs.size());
  return merged ? 0 : 3;
}
