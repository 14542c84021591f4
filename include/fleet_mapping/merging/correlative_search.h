#pragma once
// Hypotheses for a pair of grids that do not depend on keypoints (Carpin 2008's spectra, then correlation):
// the relative rotation from the circular cross-correlation of the two grids' wall-orientation histograms (each
// peak theta gives theta and theta + 180 deg), the translation for each rotation by correlating j's rotated wall
// cells with a field of i (1 on i's walls, falling to 0 two search cells away, negative in i's open space far
// from its walls), all on a coarse copy. Transforms in the cell images' pixels: q_i = R q_j + t.
#include <opencv2/core.hpp>
#include <vector>

namespace fleet_mapping {
namespace merging {

struct SearchSettings {
  double cell = 0.1;           // m: the coarse copy's cell (raised so neither side exceeds max_side cells)
  int max_side = 256;          // cells
  int rotation_peaks = 3;      // orientation-spectrum peaks tried (each twice: theta, theta + 180 deg)
  double rotation_spread_deg = 1.0;  // tried round each peak, in 1 deg steps
  int hypotheses = 4;          // kept, best score first, distinct by > 3 deg or > 3 coarse cells
  double open_penalty = 1.0;   // field value in i's open space far from its walls (as -open_penalty)
  int occupied_threshold = 50;
  void validate() const;       // throws SettingsError naming the field
};

struct SearchHypothesis {
  cv::Matx23d j_to_i = cv::Matx23d::eye();
  double score = 0.0;  // mean field value under j's wall cells (1: every wall on a wall)
};

// cells_*: cell images (0..100, kUnknownCell) of one resolution, metres_per_cell that resolution.
std::vector<SearchHypothesis> correlativeSearch(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell,
                                                const SearchSettings& s = {});

// Wall orientation histogram of a wall mask (CV_8U): 180 one-degree bins mod 180, weighted by gradient magnitude.
std::vector<double> orientationSpectrum(const cv::Mat& walls);

}  // namespace merging
}  // namespace fleet_mapping
