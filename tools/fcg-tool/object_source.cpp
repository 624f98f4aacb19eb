#include "object_source.h"

#include <cstdio>
#include <vector>

#include "shapes.h"
#include "utf8.h"

namespace fcg::tool {

bool load_object(const std::string &path, ObjectSource &out, const fcg_load_options *options) {
    // The library's bound, said in the command line's terms (the angle may
    // come from --coplanar-angle or from a grasp document's "load").
    if (options && options->coplanar_angle_rad > 0.1 && !(options->flags & FCG_LOAD_FIT_FACE_PLANES)) {
        std::fprintf(stderr, "fcg-tool: a coplanar angle above 0.1 rad (5.7295779 degrees; --coplanar-angle, or "
                             "\"load\" in a grasp document) needs --fit-face-planes\n");
        return false;
    }
    fcg_status st;
    if (path.empty()) {
        const auto mesh = fcg::shapes::rhombicuboctahedron(1.0);
        std::vector<double> v;
        std::vector<uint32_t> t;
        for (const auto &p : mesh.vertices) v.insert(v.end(), p.begin(), p.end());
        for (const auto &tri : mesh.triangles) t.insert(t.end(), tri.begin(), tri.end());
        out.name = kExampleName;
        st = fcg_object_create(&out.object, v.data(), mesh.vertices.size(), t.data(), mesh.triangles.size(), options);
    } else {
        out.name = path;
        st = fcg_object_load_file(&out.object, path.c_str(), options);
    }
    if (st != FCG_OK) {
        // The library's message names the file already (most do): once is enough.
        const std::string message = fcg_last_error();
        if (message.find("'" + out.name + "'") != std::string::npos)
            std::fprintf(stderr, "fcg-tool: %s (%s)\n", terminal_text(message).c_str(), fcg_status_string(st));
        else
            std::fprintf(stderr, "fcg-tool: %s: %s (%s)\n", terminal_text(out.name).c_str(),
                         terminal_text(message).c_str(), fcg_status_string(st));
        return false;
    }
    return true;
}

std::vector<std::string> object_warnings(const fcg_object *obj) {
    size_t n = 0;
    fcg_object_warning_count(&n, obj);
    std::vector<std::string> w;
    for (size_t i = 0; i < n; ++i) {
        const char *s = "";
        fcg_object_warning(&s, obj, i);
        w.push_back(s);
    }
    return w;
}

}  // namespace fcg::tool
