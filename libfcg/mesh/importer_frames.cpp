#include "mesh/importer_frames.h"

#include <cmath>
#include <cstring>

#include <assimp/commonMetaData.h>
#include <assimp/scene.h>

#include "common/text.h"

namespace fcg::mesh {

namespace {

std::string source_format(const aiScene &scene) {
    aiString format;
    if (scene.mMetaData && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format)) return format.C_Str();
    return "";
}

bool named(const std::string &format, std::initializer_list<const char *> names) {
    for (const char *n : names)
        if (format == n) return true;
    return false;
}

}  // namespace

FrameFix frame_fix(const aiScene &scene) {
    FrameFix fix;
    const std::string format = source_format(scene);
    const aiNode *root = scene.mRootNode;
    if (format.find("Collada") != std::string::npos) {
        if (root && !root->mTransformation.IsIdentity()) {
            // Only the file's <unit meter="..."> scale (the up axis is
            // ignored by AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION).
            const aiMatrix4x4 &r = root->mTransformation;
            const double unit = std::cbrt(std::abs(static_cast<double>(r.Determinant())));
            fix.above_root = r;
            fix.above_root.Inverse();
            fix.warnings.push_back("the COLLADA file declares a unit of " + fcg::number_text(unit, 6) +
                                   " m; coordinates are kept in the file's units (multiply by " +
                                   fcg::number_text(unit, 6) + " for metres)");
        }
    } else if (named(format, {"Discreet 3DS Importer", "ASE Importer", "Quake III Mesh Importer",
                              "Quake II Mesh Importer", "Quake Mesh / 3D GameStudio Mesh Importer",
                              "Return To Castle Wolfenstein Mesh Importer", "Doom 3 / MD5 Mesh Importer",
                              "Inter-Quake Model Importer"})) {
        fix.drop_root_transform = true;
        if (format == "Discreet 3DS Importer" && root) {
            // Its root is the turn times 1 / the file's master scale.
            const double det = std::abs(static_cast<double>(root->mTransformation.Determinant()));
            const double master = det > 0 ? 1 / std::cbrt(det) : 1;
            if (std::abs(master - 1) > 1e-6)
                fix.warnings.push_back("the 3DS file declares a master scale of " + fcg::number_text(master, 6) +
                                       "; coordinates are kept in the file's units");
        }
    } else if (format == "Drawing Interchange Format (DXF) Importer") {
        // The importer's turn, (x, y, z) -> (x, z, -y), taken back: its
        // transpose, exact in floats (entries 0 and +-1).
        fix.above_root = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
    } else if (named(format, {"Direct3D XFile Importer", "BlitzBasic 3D Importer", "LightWave/Modo Object Importer",
                              "LightWave Scene Importer", "Unreal Mesh Importer"})) {
        fix.undo_left_handed = true;
    } else if (format == "Autodesk FBX Importer") {
        // Vertices stay in the file's units (aiProcess_GlobalScale is not
        // asked for); its unit is named as COLLADA's is. UnitScaleFactor is
        // centimetres per unit.
        float cm = 1;
        if (scene.mMetaData && scene.mMetaData->Get("UnitScaleFactor", cm) && std::isfinite(cm) && cm > 0 &&
            std::abs(cm - 1) > 1e-6)
            fix.warnings.push_back("the FBX file declares a unit of " + fcg::number_text(cm, 6) +
                                   " cm; coordinates are kept in the file's units (multiply by " +
                                   fcg::number_text(cm / 100.0, 6) + " for metres)");
    } else if (format == "Industry Foundation Classes (IFC) Importer") {
        fix.warnings.push_back("assimp's IFC importer turns the model (z up to y up), scales it to metres and "
                               "places it by the file's world coordinate system: coordinates are as it gives them, "
                               "not the file's own");
    }
    return fix;
}

}  // namespace fcg::mesh
