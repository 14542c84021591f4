// report.html: the summary first (pass/fail against the demo's bounds), then the pictures and the tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fleet_mapping/fleet_run/report.h"
#include "fixed_text.h"
#include "report_pictures.h"

namespace fleet_mapping {
namespace fleet_run {

namespace {

std::string escaped(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string css(const cv::Scalar& bgr) {
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(bgr[2]), static_cast<int>(bgr[1]), static_cast<int>(bgr[0]));
  return b;
}

void summaryTable(std::ostream& o, const std::vector<Check>& checks, const RunFigures& f) {
  bool all = true;
  for (const Check& c : checks) all = all && c.pass;
  o << "<h2>Summary: " << (all ? "<span class=pass>PASS</span>" : "<span class=fail>FAIL</span>") << "</h2>\n<table>"
    << "<tr><th>check</th><th>value</th><th>bound</th><th></th></tr>\n";
  for (const Check& c : checks)
    o << "<tr><td>" << escaped(c.name) << "</td><td>" << escaped(c.value) << "</td><td>" << escaped(c.bound) << "</td><td class="
      << (c.pass ? "pass>pass" : "fail>FAIL") << "</td></tr>\n";
  const Alignment& a = f.merged_alignment;
  o << "</table>\n<p>Walls are scored where the merged map fits the world best within " << fixedText(a.window_m, 2) << " m and "
    << fixedText(a.window_deg, 1) << " deg of robot1's spawn frame (a map's frame is arbitrary: its first odometry error "
    << "moves all of it): moved " << fixedText(std::hypot(a.offset.x, a.offset.y), 3) << " m, " << fixedText(a.offset.yaw * 180.0 / M_PI, 2) << " deg; precision where it was given " << fixedText(a.precision_as_given, 3) << ".</p>\n";
}

void placementTable(std::ostream& o, const RunLog& log) {
  o << "<h2>Merge timeline</h2>\n<table><tr><th>sim time (s)</th><th>robot</th><th>event</th><th>confidence</th></tr>\n";
  for (const PlacementEvent& e : log.placements)
    o << "<tr><td>" << fixedText(e.t, 0) << "</td><td>" << escaped(e.robot) << "</td><td>" << (e.placed ? "placed" : "dropped")
      << "</td><td>" << (e.confidence > 0.0 ? fixedText(e.confidence, 2) : "-") << "</td></tr>\n";
  if (log.placements.empty()) o << "<tr><td colspan=4>no robot was ever placed in the merged map</td></tr>\n";
  o << "</table>\n";
}

void objectTable(std::ostream& o, const RunFigures& f) {
  o << "<h2>Objects found</h2>\n<table><tr><th>robot</th><th>object</th><th>x (m)</th><th>y (m)</th><th>error (m)</th></tr>\n";
  for (const ObjectFound& b : f.objects)
    o << "<tr><td>" << escaped(b.robot) << "</td><td>" << escaped(b.name) << "</td><td>" << fixedText(b.x, 2) << "</td><td>"
      << fixedText(b.y, 2) << "</td><td>" << (b.error < 0.0 ? "not in the world" : fixedText(b.error, 3)) << "</td></tr>\n";
  if (f.objects.empty()) o << "<tr><td colspan=5>none</td></tr>\n";
  o << "</table>\n";
}

void robotTable(std::ostream& o, const RunLog& log, const RunFigures& f) {
  o << "<h2>Robots</h2>\n<p>Own map: the robot's map laid at its true spawn pose, its walls against the world's (what its "
    << "odometry and mapper got wrong), where it fits best within the same window as the merged map; placement: where the merger put its map "
    << "against the spawn poses.</p>\n<table><tr>"
    << "<th>robot</th><th>last state</th><th>own map precision</th><th>own map recall</th><th>placement error</th>"
    << "<th>collisions</th><th>objects</th><th>sent (B/s)</th><th>received (B/s)</th></tr>\n";
  size_t index = 0;
  for (const RobotFigures& rf : f.robot_figures) {
    const auto r = log.robots.find(rf.robot);
    if (r == log.robots.end()) continue;
    o << "<tr><td style='color:" << css(robotColour(index++)) << "'><b>" << escaped(rf.robot) << "</b></td><td>"
      << escaped(r->second.state) << "</td><td>" << fixedText(rf.own_precision, 3) << "</td><td>" << fixedText(rf.own_recall, 3)
      << "</td><td>" << (rf.placed ? fixedText(rf.placement_error_m, 3) + " m, " + fixedText(rf.placement_error_deg, 2) + " deg" : "not placed")
      << "</td><td>" << r->second.collisions << "</td><td>" << r->second.objects << "</td><td>" << fixedText(r->second.bytes_sent, 0)
      << "</td><td>" << fixedText(r->second.bytes_received, 0) << "</td></tr>\n";
  }
  o << "</table>\n";
}

void loadTable(std::ostream& o, const RunLog& log) {
  std::vector<std::pair<std::string, NodeLoad>> rows(log.node_loads.begin(), log.node_loads.end());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second.cpu_percent > b.second.cpu_percent; });
  o << "<h2>Per-node CPU and memory</h2>\n<p>From /proc every 5 s of wall time, on the machine that ran the monitor; CPU in % "
    << "of one core over the run.</p>\n<table><tr><th>node</th><th>CPU (%)</th><th>resident memory, max (MB)</th></tr>\n";
  for (const auto& [node, l] : rows)
    o << "<tr><td>" << escaped(node) << "</td><td>" << fixedText(l.cpu_percent, 1) << "</td><td>" << fixedText(l.rss_max_mb, 1) << "</td></tr>\n";
  if (rows.empty()) o << "<tr><td colspan=3>no readings</td></tr>\n";
  o << "</table>\n";
}

void stageTable(std::ostream& o, const RunLog& log) {
  o << "<h2>Per-stage timings</h2>\n<p>What each node publishes on its <code>~stage_timings</code> (median and largest "
    << "over the run, in ms of wall time).</p>\n<table><tr><th>node</th><th>stage</th><th>samples</th><th>median (ms)</th>"
    << "<th>max (ms)</th></tr>\n";
  for (const auto& [key, t] : log.stages)
    o << "<tr><td>" << escaped(key.first) << "</td><td>" << escaped(key.second) << "</td><td>" << t.count << "</td><td>"
      << fixedText(t.median_ms, 2) << "</td><td>" << fixedText(t.max_ms, 1) << "</td></tr>\n";
  if (log.stages.empty()) o << "<tr><td colspan=5>no stage timings were recorded</td></tr>\n";
  o << "</table>\n";
}

// The pictures, written beside the page; returns their HTML.
std::string pictures(const ReportInputs& in, const std::string& dir) {
  std::ostringstream o;
  const OccupancyGridData& merged = in.run->merged;
  if (!merged.data.empty()) {
    writePicture(dir + "/report_merged.png", mergedWithPaths(merged, in.run->world_T_merged, *in.run->log, shrinkFactor(merged, 1000)));
    o << "<h2>Merged map and the robots' paths</h2>\n<img src='report_merged.png'>\n";
  } else {
    o << "<h2>Merged map</h2>\n<p class=fail>no merged map was saved</p>\n";
  }
  writeCoverage(*in.run->log, dir + "/report_coverage.png");
  o << "<h2>Coverage over time</h2>\n<img src='report_coverage.png'>\n<h2>Each robot's map</h2>\n<div>";
  for (const auto& [robot, map] : in.run->robot_maps) {
    writePicture(dir + "/report_" + robot + ".png", mapImage(map, shrinkFactor(map, 450)));
    o << "<figure><img src='report_" << robot << ".png'><figcaption>" << escaped(robot) << "</figcaption></figure>";
  }
  o << "</div>\n";
  return o.str();
}

}  // namespace

void writeReport(const ReportInputs& in, const std::string& dir) {
  if (!in.run || !in.figures || !in.run->log) throw std::runtime_error("writeReport: the run and its figures are required");
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>fleet_mapping run report</title><style>"
    << "body{font-family:sans-serif;margin:2em;max-width:1100px} table{border-collapse:collapse;margin-bottom:1em}"
    << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left} .pass{color:#080} .fail{color:#c00;font-weight:bold}"
    << "figure{display:inline-block;margin:4px} img{max-width:100%}</style></head><body>\n"
    << "<h1>fleet_mapping: the fleet's run</h1>\n";
  for (const std::string& n : in.notes) o << "<p>" << escaped(n) << "</p>\n";
  const RunLog& log = *in.run->log;
  o << "<p>Ended: " << escaped(log.end_reason) << " after " << fixedText(log.duration, 0) << " s of sim time ("
    << fixedText(log.wall_minutes, 1) << " min wall).</p>\n";
  summaryTable(o, in.checks, *in.figures);
  o << pictures(in, dir);
  placementTable(o, log);
  robotTable(o, log, *in.figures);
  objectTable(o, *in.figures);
  loadTable(o, log);
  stageTable(o, log);
  o << "</body></html>\n";
  std::ofstream out(dir + "/report.html");
  if (!(out << o.str())) throw std::runtime_error(dir + "/report.html: cannot write it");
}

}  // namespace fleet_run
}  // namespace fleet_mapping
