// Helpers for the C API tests: shapes into fcg_objects, temp files.
#pragma once

#include <fcg/fcg.h>

#include <string>
#include <vector>

#include "shapes.h"

// EXPECT_CONTAINS(text, part): the message names what is wrong.
#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "\"" << (text) << "\" lacks \"" << (part) << "\""

namespace fcg::test {

// An object from a mesh's arrays; nullptr (and the status) on failure.
fcg_object *from_mesh(const fcg::shapes::Mesh &m, fcg_status *status = nullptr,
                      const fcg_load_options *opts = nullptr);

// A fresh temporary directory for one test, removed by the destructor.
class TempDir {
public:
    TempDir();
    ~TempDir();
    std::string path(const std::string &name) const { return dir_ + "/" + name; }
    std::string write(const std::string &name, const std::string &content) const;

private:
    std::string dir_;
};

// Every grasp of a plan result, each struct zeroed before it is filled.
std::vector<fcg_grasp> grasps_of(const fcg_plan_result *r);
// The same grasps, byte for byte.
void expect_same_grasps(const std::vector<fcg_grasp> &got, const std::vector<fcg_grasp> &want);

struct FaceData {
    double normal[3];
    double area;
    std::vector<std::vector<double>> loops;
    std::vector<std::vector<double>> pieces;
};
FaceData face_data(const fcg_object *obj, size_t face);

}  // namespace fcg::test
