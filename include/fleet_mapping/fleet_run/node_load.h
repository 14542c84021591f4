#pragma once
// Per-node CPU and memory of a run on this machine, from /proc: every process roslaunch started carries
// "__name:=<node>" on its command line and its namespace in ROS_NAMESPACE. ROS-free (Linux only).
#include <map>
#include <string>

namespace fleet_mapping {
namespace fleet_run {

struct ProcessReading {
  double cpu_seconds = 0.0;  // user + system since the process started
  double rss_mb = 0.0;
};

// The ROS nodes running now, by their full name ("/robot1/mapper"); processes that vanish meanwhile are skipped.
std::map<std::string, ProcessReading> readRosProcesses(const std::string& proc_dir = "/proc");

struct NodeLoad {
  double cpu_percent = 0.0;  // of one core, over the time it was watched
  double rss_max_mb = 0.0;
};

// Readings taken over a run, summed up per node.
class NodeLoadRecorder {
 public:
  void add(double wall_time, const std::map<std::string, ProcessReading>& readings);
  std::map<std::string, NodeLoad> loads() const;

 private:
  struct Track {
    double first_time = 0.0, last_time = 0.0, first_cpu = 0.0, last_cpu = 0.0, rss_max = 0.0;
  };
  std::map<std::string, Track> tracks_;
};

}  // namespace fleet_run
}  // namespace fleet_mapping
