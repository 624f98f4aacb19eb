// Every mesh file reaches libfcg through assimp, which reads it into 32-bit
// floats: each coordinate carries a rounding of up to kFloatRounding times
// itself (half a unit in the last place). Tolerances that must cover it grow
// with the coordinates, not with the object: a part far from its file's
// origin is rounded more, relative to its size, than one at the origin.
#pragma once

namespace fcg {

constexpr double kFloatRounding = 1.0 / 16777216.0;  // 2^-24
// The same for doubles (meshes given as double arrays whose coordinates
// are not all floats: Polyhedron::coordinate_rounding).
constexpr double kDoubleRounding = 1.0 / 9007199254740992.0;  // 2^-53

}  // namespace fcg
