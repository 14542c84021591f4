// Checks on a robot description made before urdfdom parses it: inputs that crash, hang or leak inside urdfdom.
#pragma once

#include <string>

namespace fleet_mapping {
namespace robot {

// Empty when urdfdom may parse the text; otherwise why it must not (the byte or the joint at fault).
std::string descriptionProblem(const std::string& urdf_xml);

}  // namespace robot
}  // namespace fleet_mapping
