// Numbers in messages, formatted without the C locale (std::to_chars), so a
// host program's setlocale() never turns 0.5 into "0,5".
#pragma once

#include <string>

#include <Eigen/Core>

namespace fcg {

std::string number_text(double value, int significant = 9);
std::string point_text(const Eigen::Vector3d &p, int significant = 9);  // "(x, y, z)"

}  // namespace fcg
