#include "description_check.h"

#include <tinyxml.h>  // the parser urdfdom uses: the same texts accepted

#include <map>

namespace fleet_mapping {
namespace robot {
namespace {

// The byte offset of the first malformed UTF-8 sequence, or npos: TinyXML (under urdfdom) steps over a multi-byte
// character by its lead byte's length, so a truncated one at the end makes it read past the string.
size_t firstBadUtf8(const std::string& s) {
  for (size_t k = 0; k < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[k]);
    const size_t n = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
    if (n == 0 || k + n > s.size()) return k;
    for (size_t j = 1; j < n; ++j)
      if ((static_cast<unsigned char>(s[k + j]) & 0xC0) != 0x80) return k;
    k += n;
  }
  return std::string::npos;
}

// The byte offset of the first '%' outside an XML comment, or npos: urdfdom hands some attribute values to printf as
// the format itself (a box size of "%n" writes through a null pointer).
size_t firstPercentOutsideComments(const std::string& s) {
  for (size_t k = 0; k < s.size(); ++k) {
    if (s.compare(k, 4, "<!--") == 0) {
      k = s.find("-->", k + 4);
      if (k == std::string::npos) return std::string::npos;
    } else if (s[k] == '%') {
      return k;
    }
  }
  return std::string::npos;
}

std::string linkOf(const TiXmlElement* joint, const char* role) {
  const TiXmlElement* e = joint->FirstChildElement(role);
  const char* link = e ? e->Attribute("link") : nullptr;
  return link ? link : "";
}

// A joint on a loop of joints (child to parent), or null: urdfdom joins links by shared_ptr both ways and, finding
// no root, returns nothing and leaks them.
const TiXmlElement* jointOnALoop(const TiXmlElement* robot) {
  std::map<std::string, const TiXmlElement*> joint_above;  // by child link
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) joint_above[linkOf(j, "child")] = j;
  for (const auto& start : joint_above) {
    const TiXmlElement* j = start.second;
    for (size_t steps = 0; j; ++steps) {
      if (steps > joint_above.size()) return j;
      const auto up = joint_above.find(linkOf(j, "parent"));
      j = up == joint_above.end() ? nullptr : up->second;
    }
  }
  return nullptr;
}

}  // namespace

std::string descriptionProblem(const std::string& urdf_xml) {
  const size_t bad = firstBadUtf8(urdf_xml);
  if (bad != std::string::npos) return "robot_description is not valid UTF-8 (byte " + std::to_string(bad) + ")";
  const size_t percent = firstPercentOutsideComments(urdf_xml);
  if (percent != std::string::npos)
    return "robot_description has a '%' outside a comment (byte " + std::to_string(percent) +
           "): urdfdom would print it as a format";
  TiXmlDocument doc;
  doc.Parse(urdf_xml.c_str());
  if (doc.Error()) return std::string("robot_description is not XML: ") + doc.ErrorDesc();
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return "robot_description has no <robot> element";
  if (const TiXmlElement* j = jointOnALoop(robot)) {
    const char* name = j->Attribute("name");
    return std::string("robot_description's joints form a loop (at joint '") + (name ? name : "") + "')";
  }
  return "";
}

}  // namespace robot
}  // namespace fleet_mapping
