#pragma once
// The recorded objects: one folder per object under the library root, one text file per recorded view
// (308 numbers). Files are written to a temporary name and renamed, so a crash never leaves a half file;
// a corrupt file is reported and skipped, never rewritten. Matching is nearest neighbour over all views
// (chi-square) among the views of a similar size (VFH is blind to scale: a table leg and a bin are both
// cylinders), with a distance threshold below which a cluster is "unknown".
#include <string>
#include <vector>

#include "fleet_mapping/recognition/vfh_descriptor.h"

namespace fleet_mapping {
namespace recognition {

struct View {
  std::string object, file;
  Signature vfh{};
  double size = 0.0;  // the cluster's box diagonal, m (0: not recorded, as in older files)
};

struct Match {
  bool known = false;           // nearest view within the threshold
  std::string object;           // the nearest view's object (also when unknown)
  double distance = 1e9;        // chi-square to it
  double threshold = 0.0;       // the threshold it was held to
  double confidence = 0.0;      // 1 at distance 0, 0 at the threshold and beyond
};

class SignatureLibrary {
 public:
  // Loads every view under root (created when missing). problems() lists the files that were skipped.
  explicit SignatureLibrary(std::string root);
  // Adds a view of object (a plain name: letters, digits, '_', '-', '.'); false with why on a bad name or
  // an unwritable library (the library in memory is then unchanged).
  // size: the view's box diagonal (m), 0 when not known.
  bool add(const std::string& object, const Signature& vfh, double size, std::string& why);
  bool remove(const std::string& object, std::string& why);  // the object's folder and views

  Match match(const Signature& vfh, double size = 0.0) const;
  // The distance under which a view counts as known: 1.5 times the median distance from each recorded view
  // to the nearest other view of its object (how far apart one object's views lie), within [min, max]. A view
  // between two recorded ones lies within about half that spacing of one; the rest is margin.
  double threshold() const { return threshold_; }

  const std::vector<View>& views() const { return views_; }
  std::vector<std::string> objects() const;
  const std::vector<std::string>& problems() const { return problems_; }

  static constexpr double kMinThreshold = 0.1, kMaxThreshold = 0.3, kDefaultThreshold = 0.2;
  // A view is compared only with clusters whose box diagonal is within this factor of its own: a box's
  // diagonal changes with the side seen (the sim crate's 0.56-0.70 m over 80 deg), a bin's (0.6 m) is twice a
  // table leg's or a mug's.
  static constexpr double kMaxSizeRatio = 1.5;

 private:
  void updateThreshold();
  std::string root_;
  std::vector<View> views_;
  std::vector<std::string> problems_;
  double threshold_ = kDefaultThreshold;
};

// The threshold rule and the nearest-view match on any set of views (the library's, or the evaluation's).
double spacingThreshold(const std::vector<View>& views);
Match matchViews(const std::vector<View>& views, const Signature& vfh, double threshold, double size = 0.0);
bool similarSize(double a, double b);  // within kMaxSizeRatio, or either unknown (0)

}  // namespace recognition
}  // namespace fleet_mapping
