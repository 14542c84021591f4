#pragma once
// Where the recognised objects are, kept steady: each candidate place (map frame) holds a belief per object
// name that rises towards 1 when that object is detected there and decays otherwise (a low-pass), so one
// odd frame does not flip a mug into a bin; a detection near a known place is that place's object again.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace recognition {

struct BeliefSettings {
  double rise = 0.35;         // share of the gap to 1 closed by one detection (scaled by its confidence)
  double decay = 0.1;         // share lost per update without a detection of that object there
  double same_place = 0.25;   // m: a detection this close to a place belongs to it
  double position_gain = 0.3; // how far a place moves towards a new detection of its object
  double forget_below = 0.02; // a place whose beliefs all fall below this is forgotten
  void validate() const;
};

struct Observation {
  std::string object;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // map frame, metres
  double confidence = 1.0;                             // 0..1
};

struct Place {
  int id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::map<std::string, double> belief;  // per object name, 0..1
  std::string best() const;              // the object with the highest belief
  double weight() const;                 // its belief
};

class BeliefFilter {
 public:
  explicit BeliefFilter(const BeliefSettings& s);
  // One frame's detections (possibly none): every place and object not detected decays.
  void update(const std::vector<Observation>& detections);
  const std::vector<Place>& places() const { return places_; }

 private:
  Place* nearest(const Eigen::Vector3d& p);
  BeliefSettings s_;
  std::vector<Place> places_;
  int next_id_ = 1;
};

}  // namespace recognition
}  // namespace fleet_mapping
