#include "fleet_mapping/fleet_run/run_log.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fleet_mapping {
namespace fleet_run {

namespace {

// A CSV file of one header line and rows of fields; the fields hold no commas (they are replaced on writing).
class CsvReader {
 public:
  CsvReader(const std::string& path, const std::string& header) : path_(path), in_(path) {
    std::string first;
    if (!in_ || !std::getline(in_, first)) throw std::runtime_error(path + ": cannot read it");
    if (first != header) throw std::runtime_error(path + ": the header is '" + first + "', expected '" + header + "'");
  }
  // The next row's fields, false at the end; a row with another field count is an error.
  bool next(std::vector<std::string>& fields, size_t count) {
    std::string line;
    if (!std::getline(in_, line)) return false;
    ++line_;
    fields.clear();
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (fields.size() != count) fail("has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(count));
    return true;
  }
  double number(const std::string& s) const {
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    fail("'" + s + "' is not a number");
    return 0.0;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + " line " + std::to_string(line_ + 1) + ": " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
  size_t line_ = 0;
};

std::string field(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write it");
  return out;
}

const char* kCoverageHeader = "t,known_free_m2,coverage";
const char* kPosesHeader = "t,robot,x,y,yaw";
const char* kPlacementsHeader = "t,robot,placed,confidence";
const char* kRobotsHeader = "robot,state,collisions,objects,bytes_sent,bytes_received,placed,placed_x,placed_y,placed_yaw";
const char* kNodesHeader = "node,cpu_percent,rss_max_mb";
const char* kStagesHeader = "node,stage,count,median_ms,max_ms";
const char* kRunHeader = "duration,wall_minutes,end_reason";

}  // namespace

void writeRunLog(const RunLog& log, const std::string& dir) {
  std::ofstream c = openForWriting(dir + "/coverage.csv");
  c << kCoverageHeader << "\n";
  for (const CoverageSample& s : log.coverage) c << s.t << "," << s.known_free_m2 << "," << s.coverage << "\n";
  std::ofstream p = openForWriting(dir + "/trajectories.csv");
  p << kPosesHeader << "\n";
  for (const PoseSample& s : log.poses) p << s.t << "," << field(s.robot) << "," << s.x << "," << s.y << "," << s.yaw << "\n";
  std::ofstream m = openForWriting(dir + "/placements.csv");
  m << kPlacementsHeader << "\n";
  for (const PlacementEvent& e : log.placements) m << e.t << "," << field(e.robot) << "," << e.placed << "," << e.confidence << "\n";
  std::ofstream r = openForWriting(dir + "/robots.csv");
  r << kRobotsHeader << "\n";
  for (const auto& [name, rr] : log.robots)
    r << field(name) << "," << field(rr.state) << "," << rr.collisions << "," << rr.objects << "," << rr.bytes_sent << "," << rr.bytes_received << ","
      << rr.placed << "," << rr.placed_x << "," << rr.placed_y << "," << rr.placed_yaw << "\n";
  std::ofstream n = openForWriting(dir + "/nodes.csv");
  n << kNodesHeader << "\n";
  for (const auto& [node, l] : log.node_loads) n << field(node) << "," << l.cpu_percent << "," << l.rss_max_mb << "\n";
  std::ofstream st = openForWriting(dir + "/stages.csv");
  st << kStagesHeader << "\n";
  for (const auto& [key, t] : log.stages)
    st << field(key.first) << "," << field(key.second) << "," << t.count << "," << t.median_ms << "," << t.max_ms << "\n";
  std::ofstream run = openForWriting(dir + "/run.csv");
  run << kRunHeader << "\n" << log.duration << "," << log.wall_minutes << "," << field(log.end_reason) << "\n";
}

RunLog readRunLog(const std::string& dir) {
  RunLog log;
  std::vector<std::string> f;
  CsvReader c(dir + "/coverage.csv", kCoverageHeader);
  while (c.next(f, 3)) log.coverage.push_back({c.number(f[0]), c.number(f[1]), c.number(f[2])});
  CsvReader p(dir + "/trajectories.csv", kPosesHeader);
  while (p.next(f, 5)) log.poses.push_back({p.number(f[0]), f[1], p.number(f[2]), p.number(f[3]), p.number(f[4])});
  CsvReader m(dir + "/placements.csv", kPlacementsHeader);
  while (m.next(f, 4)) log.placements.push_back({m.number(f[0]), f[1], m.number(f[2]) != 0.0, m.number(f[3])});
  CsvReader r(dir + "/robots.csv", kRobotsHeader);
  while (r.next(f, 10))
    log.robots[f[0]] = {f[1], static_cast<unsigned>(r.number(f[2])), static_cast<unsigned>(r.number(f[3])), r.number(f[4]),
                        r.number(f[5]), r.number(f[6]) != 0.0, r.number(f[7]), r.number(f[8]), r.number(f[9])};
  CsvReader n(dir + "/nodes.csv", kNodesHeader);
  while (n.next(f, 3)) log.node_loads[f[0]] = {n.number(f[1]), n.number(f[2])};
  if (std::ifstream(dir + "/stages.csv")) {
    CsvReader st(dir + "/stages.csv", kStagesHeader);
    while (st.next(f, 5))
      log.stages[{f[0], f[1]}] = {static_cast<size_t>(st.number(f[2])), st.number(f[3]), st.number(f[4])};
  }
  CsvReader run(dir + "/run.csv", kRunHeader);
  if (!run.next(f, 3)) run.fail("no row");
  log.duration = run.number(f[0]), log.wall_minutes = run.number(f[1]), log.end_reason = f[2];
  return log;
}

bool placedAtEnd(const RunLog& log, const std::string& robot) {
  for (auto it = log.placements.rbegin(); it != log.placements.rend(); ++it)
    if (it->robot == robot) return it->placed;
  return false;
}

std::string progressLine(const RunLog& log, double t) {
  char head[96];
  const double coverage = log.coverage.empty() ? 0.0 : log.coverage.back().coverage;
  size_t placed = 0;
  unsigned collisions = 0, objects = 0;
  std::string states;
  for (const auto& [name, r] : log.robots) {
    placed += placedAtEnd(log, name);
    collisions += r.collisions, objects += r.objects;
    states += (states.empty() ? "" : ", ") + name + " " + (r.state.empty() ? "-" : r.state);
  }
  std::snprintf(head, sizeof head, "t %4.0f s  coverage %3.0f %%  placed %zu/%zu  objects %u  ", t, 100.0 * coverage,
                placed, log.robots.size(), objects);
  return head + states + "  collisions " + std::to_string(collisions);
}

}  // namespace fleet_run
}  // namespace fleet_mapping
