#include "fleet_mapping/fleet_run/node_load.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace fleet_mapping {
namespace fleet_run {

namespace {

// The NUL-separated strings of a /proc file (cmdline, environ); empty when it cannot be read.
std::vector<std::string> nulSeparated(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> parts;
  std::stringstream ss(all);
  for (std::string p; std::getline(ss, p, '\0');) parts.push_back(p);
  return parts;
}

std::string valueAfter(const std::vector<std::string>& parts, const std::string& prefix) {
  for (const std::string& p : parts)
    if (p.rfind(prefix, 0) == 0) return p.substr(prefix.size());
  return "";
}

// "/robot1/mapper" from the process's __name and ROS_NAMESPACE, or "" when it is no ROS node.
std::string nodeName(const std::string& dir) {
  const std::string name = valueAfter(nulSeparated(dir + "/cmdline"), "__name:=");
  if (name.empty()) return "";
  std::string ns = valueAfter(nulSeparated(dir + "/environ"), "ROS_NAMESPACE=");
  if (ns.empty() || ns.back() != '/') ns += "/";
  if (ns.front() != '/') ns = "/" + ns;
  return ns + name;
}

// utime + stime (fields 14 and 15 of /proc/<pid>/stat, after the parenthesised command) and the resident pages.
bool readUsage(const std::string& dir, ProcessReading& r) {
  std::ifstream stat(dir + "/stat"), statm(dir + "/statm");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const size_t close = line.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream fields(line.substr(close + 2));
  std::vector<std::string> f((std::istream_iterator<std::string>(fields)), std::istream_iterator<std::string>());
  long pages_total = 0, pages_resident = 0;
  if (f.size() < 13 || !(statm >> pages_total >> pages_resident)) return false;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  r.cpu_seconds = (std::atof(f[11].c_str()) + std::atof(f[12].c_str())) / tick;  // fields 14, 15 counted from 1
  r.rss_mb = pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
  return true;
}

}  // namespace

std::map<std::string, ProcessReading> readRosProcesses(const std::string& proc_dir) {
  std::map<std::string, ProcessReading> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(proc_dir, ec)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), ::isdigit)) continue;
    const std::string dir = entry.path().string(), node = nodeName(dir);
    ProcessReading r;
    if (!node.empty() && readUsage(dir, r)) out[node] = r;
  }
  return out;
}

void NodeLoadRecorder::add(double wall_time, const std::map<std::string, ProcessReading>& readings) {
  for (const auto& [node, r] : readings) {
    auto [it, fresh] = tracks_.try_emplace(node);
    Track& t = it->second;
    if (fresh) t.first_time = wall_time, t.first_cpu = r.cpu_seconds;
    t.last_time = wall_time, t.last_cpu = r.cpu_seconds, t.rss_max = std::max(t.rss_max, r.rss_mb);
  }
}

std::map<std::string, NodeLoad> NodeLoadRecorder::loads() const {
  std::map<std::string, NodeLoad> out;
  for (const auto& [node, t] : tracks_) {
    const double span = t.last_time - t.first_time;
    out[node] = {span > 0.0 ? 100.0 * (t.last_cpu - t.first_cpu) / span : 0.0, t.rss_max};
  }
  return out;
}

}  // namespace fleet_run
}  // namespace fleet_mapping
