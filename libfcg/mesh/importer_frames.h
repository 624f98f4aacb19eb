// What assimp 5.2.5's importers do to a file's coordinates, undone, so that
// every format gives the file's own numbers (no up-axis turn, no unit
// scale, no handedness flip). Checked on Debian's libassimp5 5.2.5 against
// the sample files of assimp-testmodels:
//   - COLLADA puts its <unit> scale into the root node: divided out, and
//     the unit named in a warning (the up axis is ignored by a property);
//   - 3DS, ASE, MD2, MD3, MDL, MDC, MD5 and IQM give the root node a turn
//     of their own (90 degrees about x; 3DS also 1 / its master scale),
//     replacing whatever it held: the root's transform is dropped;
//   - DXF turns the root by 90 degrees about x: turned back;
//   - X, B3D, LWO, LWS and Unreal .3d mirror z in every vertex and node and
//     flip the winding (assimp's MakeLeftHanded): the same step again
//     undoes it;
//   - IFC turns, scales and places the model: said in a warning, not undone.
// FBX keeps the file's numbers as long as aiProcess_GlobalScale is not
// asked for (it is not); its UnitScaleFactor is named in a warning. AMF, 3MF
// and OpenGEX ignore their unit attributes (and so does libfcg).
#pragma once

#include <string>
#include <vector>

#include <assimp/matrix4x4.h>

struct aiScene;

namespace fcg::mesh {

struct FrameFix {
    bool drop_root_transform = false;  // the root's transform is the importer's
    aiMatrix4x4 above_root;            // applied to the root's (identity: nothing)
    bool undo_left_handed = false;     // run MakeLeftHanded | FlipWindingOrder again
    std::vector<std::string> warnings;
};

// From the scene's source format (AI_METADATA_SOURCE_FORMAT).
FrameFix frame_fix(const aiScene &scene);

}  // namespace fcg::mesh
