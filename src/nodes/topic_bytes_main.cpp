// Counts what goes over some topics: bytes (serialised) and messages per topic, written every second to
// ~output as "topic: bytes B, messages, seconds s, bytes_per_second B/s" (seconds: wall, from the first
// message on any of them to the last), and to stdout at exit. For bandwidth figures of a run (the demo writes results/mapper_bytes.txt).
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Count {
  unsigned long long bytes = 0, messages = 0;
};

void write(std::ostream& out, const std::map<std::string, Count>& counts, double seconds) {
  for (const auto& [topic, c] : counts) {
    char line[512];
    std::snprintf(line, sizeof line, "%s: bytes %llu B, messages %llu, seconds %.1f s, bytes_per_second %.0f B/s\n",
                  topic.c_str(), c.bytes, c.messages, seconds, seconds > 0 ? c.bytes / seconds : 0.0);
    out << line;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "topic_bytes");
  ros::NodeHandle nh, pnh("~");
  std::vector<std::string> topics;
  std::string output;
  pnh.getParam("topics", topics);
  pnh.getParam("output", output);
  if (topics.empty()) {
    ROS_FATAL("topic_bytes: ~topics is empty: nothing to count");
    return 1;
  }
  std::map<std::string, Count> counts;
  std::vector<ros::Subscriber> subs;
  ros::WallTime first, last;
  for (const std::string& t : topics) {
    counts[t];
    subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(t, 100, [&, t](const topic_tools::ShapeShifter::ConstPtr& m) {
      counts[t].bytes += m->size(), ++counts[t].messages;
      last = ros::WallTime::now();
      if (first.isZero()) first = last;
    }));
  }
  auto span = [&] { return first.isZero() ? 0.0 : (last - first).toSec(); };
  ros::WallTimer tick = nh.createWallTimer(ros::WallDuration(1.0), [&](const ros::WallTimerEvent&) {
    if (output.empty()) return;
    std::ofstream out(output);
    write(out, counts, span());
  });
  ros::spin();
  std::ostringstream summary;
  write(summary, counts, span());
  std::fputs(summary.str().c_str(), stdout);
  return 0;
}
