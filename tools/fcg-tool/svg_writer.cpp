#include "svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "number_text.h"
#include "xml_text.h"

namespace fcg::tool {
namespace {

// Panel layout (svg units): a drawing box and up to four caption lines below it.
constexpr double kPanelW = 380, kPanelH = 430, kPad = 12, kBoxH = 340;
constexpr size_t kColumns = 3;
constexpr double kArrow = 0.3;  // arrow length, of the bounding-box diagonal

struct Rgb {
    double r, g, b;
};
constexpr Rgb kBase = {0.78, 0.80, 0.83};
// Okabe-Ito colours (safe for colour-blind readers), fingers 1 to 4.
constexpr Rgb kFinger[4] = {{0.84, 0.37, 0.0}, {0.0, 0.45, 0.70}, {0.0, 0.62, 0.45}, {0.80, 0.47, 0.65}};

std::string hex(const Rgb &c, double k = 1) {
    const auto byte = [k](double v) { return static_cast<int>(std::lround(std::clamp(v * k, 0.0, 1.0) * 255)); };
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return buf;
}

Rgb tint(const Rgb &c) { return {0.6 * c.r + 0.4, 0.6 * c.g + 0.4, 0.6 * c.b + 0.4}; }

// Drawing coordinates: 3 decimals, trailing zeros dropped.
std::string num(double d) {
    std::string s = fixed_text(d, 3);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s;
}
std::string xy(const Point2 &p) { return num(p.x) + "," + num(p.y); }
std::string exact3(const double v[3]) {
    return shortest_text(v[0]) + " " + shortest_text(v[1]) + " " + shortest_text(v[2]);
}

std::string base_name(const std::string &path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// extra_height: room below the panels for a caption of more than four lines.
std::string document_start(const SvgObject &obj, size_t panels, const char *what, double extra_height = 0) {
    const size_t cols = std::min(panels, kColumns), rows = (panels + kColumns - 1) / kColumns;
    const std::string w = num(static_cast<double>(cols) * kPanelW),
                      h = num(static_cast<double>(rows) * kPanelH + extra_height);
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<!-- " + std::string(what) + " by fcg-tool " FCG_VERSION_STRING ". Each <g class=\"panel\"> draws point p\n"
           "     (file coordinates) at x = ox + s (p . right), y = oy - s (p . up), with right, up, s and (ox, oy)\n"
           "     in its data-view-right, data-view-up, data-scale and data-origin attributes. -->\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
           " " + h + "\" font-family=\"sans-serif\" font-size=\"12\" data-mesh=\"" + xml_text(obj.name) + "\">\n"
           "<title>" + xml_text(obj.name) + ": " + what + "</title>\n"
           "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
}

// The panel's corner (top left) in the grid.
Point2 panel_corner(size_t i) {
    return {static_cast<double>(i % kColumns) * kPanelW, static_cast<double>(i / kColumns) * kPanelH};
}

std::string panel_start(const Projection &pr, const char *kind, const std::string &extra) {
    const View &v = pr.view;
    return "<g class=\"panel\" data-kind=\"" + std::string(kind) + "\"" + extra + " data-view-right=\"" +
           exact3(v.right.data()) + "\" data-view-up=\"" + exact3(v.up.data()) + "\" data-scale=\"" +
           shortest_text(pr.scale) + "\" data-origin=\"" + shortest_text(pr.origin_x) + " " +
           shortest_text(pr.origin_y) + "\">\n";
}

// Faces turned to the viewer, far to near, outlined thin; finger[f] is the
// contact (0..3) on face f, or -1.
std::string draw_faces(const Projection &pr, const SvgObject &obj, const std::vector<int> &finger) {
    std::string out;
    for (size_t f : drawing_order(pr.view, obj.faces)) {
        const FaceInfo &face = obj.faces[f];
        std::string d;
        for (const auto &loop : face.loops) {
            for (size_t i = 0; i + 2 < loop.size(); i += 3) d += (i ? " L" : "M") + xy(pr.at(vec3(&loop[i])));
            d += " Z ";
        }
        if (!d.empty()) d.pop_back();
        const int k = finger.empty() ? -1 : finger[f];
        const Rgb colour = k < 0 ? kBase : tint(kFinger[k]);
        out += "<path class=\"face\" data-face=\"" + std::to_string(f) + "\" d=\"" + d + "\" fill=\"" +
               hex(colour, brightness(pr.view, face.normal)) +
               "\" fill-rule=\"evenodd\" stroke=\"#3c4650\" stroke-width=\"0.6\" stroke-linejoin=\"round\"/>\n";
    }
    return out;
}

// A small x, y, z triad at the drawing box's lower left corner.
std::string draw_axes(const View &v, const Point2 &corner) {
    const Point2 o = {corner.x + kPad + 18, corner.y + kPad + kBoxH - 18};
    std::string out = "<g class=\"axes\" stroke=\"#777777\" fill=\"#555555\" font-size=\"10\">\n";
    const char *names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const double dx = v.right[a], dy = -v.up[a];
        const double len = std::hypot(dx, dy);
        if (len < 0.1) continue;  // nearly along the view direction
        const double reach = (16 * len + 7) / len;  // the letter 7 units past the axis' end
        const Point2 end = {o.x + 16 * dx, o.y + 16 * dy}, label = {o.x + reach * dx, o.y + reach * dy};
        out += "<line x1=\"" + num(o.x) + "\" y1=\"" + num(o.y) + "\" x2=\"" + num(end.x) + "\" y2=\"" + num(end.y) +
               "\"/><text x=\"" + num(label.x) + "\" y=\"" + num(label.y) +
               "\" stroke=\"none\" text-anchor=\"middle\" dominant-baseline=\"central\">" + names[a] + "</text>\n";
    }
    return out + "</g>\n";
}

// Text broken at spaces into lines of at most `width` characters (a longer
// word keeps a line of its own), so that a long reason stays inside its
// panel; joined with spaces, the lines are the text again.
std::vector<std::string> wrapped(const std::string &text, size_t width) {
    std::vector<std::string> lines;
    std::string line;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!line.empty() && line.size() + 1 + word.size() > width) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = end + 1;
    }
    if (!line.empty() || lines.empty()) lines.push_back(line);
    return lines;
}

// Characters of caption text a panel holds on one line (font-size 12).
constexpr size_t kCaptionWidth = 52;
// Caption lines a panel has room for; the line pitch.
constexpr size_t kCaptionLines = 4;
constexpr double kCaptionPitch = 16;

std::string draw_caption(const Point2 &corner, const std::vector<std::string> &lines) {
    std::string out;
    for (size_t i = 0; i < lines.size(); ++i)
        out += "<text class=\"caption\" x=\"" + num(corner.x + kPad) + "\" y=\"" +
               num(corner.y + kPad + kBoxH + 18 + kCaptionPitch * static_cast<double>(i)) + "\">" + xml_text(lines[i]) +
               "</text>\n";
    return out;
}

// The normal of contact k's face as the faces are drawn (the grasp's own
// normal, equal to it, when the id is out of range), so that a contact is
// hidden exactly when its face is not drawn.
const double *face_normal(const SvgObject &obj, const fcg_grasp &g, int k) {
    return g.faces[k] < obj.faces.size() ? obj.faces[g.faces[k]].normal : g.normals[k];
}

// Where contact k's arrow starts: outside the object, against the force direction.
Vec3 arrow_tail(const SvgObject &obj, const fcg_grasp &g, int k) {
    return along(vec3(g.points[k]), -kArrow * obj.diagonal, vec3(g.force_directions[k]));
}

// Contact k of grasp g: the line of action through the object (dashed), the
// force direction as an arrow ending at the contact, the dot and its number.
std::string draw_contact(const Projection &pr, const SvgObject &obj, const fcg_grasp &g, int k) {
    const Vec3 p = vec3(g.points[k]), f = vec3(g.force_directions[k]);
    const bool seen = faces_viewer(pr.view, face_normal(obj, g, k));
    const std::string colour = hex(kFinger[k]), id = std::to_string(k + 1);
    const Point2 tip = pr.at(p), tail = pr.at(arrow_tail(obj, g, k));
    const Point2 far = pr.at(along(p, exit_distance(p, f, obj.faces), f));
    std::string out = "<line class=\"action\" data-contact=\"" + id + "\" x1=\"" + num(tip.x) + "\" y1=\"" +
                      num(tip.y) + "\" x2=\"" + num(far.x) + "\" y2=\"" + num(far.y) + "\" stroke=\"" + colour +
                      "\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
    const double dx = tip.x - tail.x, dy = tip.y - tail.y, len = std::hypot(dx, dy);
    Point2 label = {tip.x + 10, tip.y - 10};
    if (len > 2) {  // else the force points along the view direction: no arrow to draw
        const double ux = dx / len, uy = dy / len, head = std::min(10.0, len / 2);
        const Point2 neck = {tip.x - head * ux, tip.y - head * uy};
        const double wx = 0.4 * head * uy, wy = -0.4 * head * ux;  // half the head's width, across the arrow
        const Point2 a = {neck.x - wx, neck.y - wy}, b = {neck.x + wx, neck.y + wy};
        out += "<path class=\"force\" data-contact=\"" + id + "\" d=\"M" + xy(tail) + " L" + xy(neck) + " M" + xy(tip) +
               " L" + xy(a) + " L" + xy(b) + " Z\" stroke=\"" + colour + "\" stroke-width=\"2\" fill=\"" + colour +
               "\"" + (seen ? "" : " stroke-dasharray=\"5 3\" opacity=\"0.75\"") + "/>\n";
        label = {tail.x - 9 * ux, tail.y - 9 * uy};
    }
    out += "<circle class=\"contact" + std::string(seen ? "" : " hidden") + "\" data-contact=\"" + id +
           "\" data-face=\"" + std::to_string(g.faces[k]) + "\" data-point=\"" + exact3(g.points[k]) + "\" cx=\"" +
           num(tip.x) + "\" cy=\"" + num(tip.y) + "\" r=\"4.5\" fill=\"" + (seen ? colour : "#ffffff") +
           "\" stroke=\"" + (seen ? "#1a1a1a" : colour) + "\" stroke-width=\"1.5\"/>\n";
    out += "<text class=\"label\" data-contact=\"" + id + "\" x=\"" + num(label.x) + "\" y=\"" + num(label.y) +
           "\" fill=\"" + colour + "\" font-size=\"14\" font-weight=\"bold\" text-anchor=\"middle\" "
           "dominant-baseline=\"central\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\">" + id +
           "</text>\n";
    return out;
}

// A panel of the object from view v, with what `more` adds on top of it.
template <class More>
std::string panel(const SvgObject &obj, size_t i, const View &v, std::vector<Vec3> extent, const char *kind,
                  const std::string &attrs, const std::vector<int> &finger, const More &more,
                  const std::vector<std::string> &caption) {
    const Point2 c = panel_corner(i);
    extent.insert(extent.end(), obj.corners.begin(), obj.corners.end());
    const Projection pr = fit_view(v, extent, c.x + kPad + 14, c.y + kPad + 14, kPanelW - 2 * kPad - 28, kBoxH - 28);
    std::vector<std::string> lines = caption;
    lines.push_back(base_name(obj.name));
    lines.push_back("view from azimuth " + num(v.azimuth_deg) + ", elevation " + num(v.elevation_deg) +
                    " degrees");
    return panel_start(pr, kind, attrs) + draw_faces(pr, obj, finger) + more(pr) + draw_axes(v, c) +
           draw_caption(c, lines) + "</g>\n";
}

}  // namespace

SvgObject svg_object(const std::string &name, const fcg_object *obj) {
    SvgObject o;
    o.name = name;
    size_t nf = 0;
    fcg_object_face_count(&nf, obj);
    for (size_t f = 0; f < nf; ++f) {
        o.faces.push_back(face_info(obj, f));
        for (const auto &loop : o.faces.back().loops)
            for (size_t i = 0; i + 2 < loop.size(); i += 3) o.corners.push_back(vec3(&loop[i]));
    }
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    fcg_object_bounds(lo, hi, obj);
    o.diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    return o;
}

std::string grasp_svg(const SvgObject &obj, const GraspReport &rep) {
    const size_t ng = rep.grasps.size();
    const auto nothing = [](const Projection &) { return std::string(); };
    const std::string mu = "mu " + shortest_text(rep.mu);
    if (ng == 0) {
        // The reason is the point of this picture: all of it, wrapped, the
        // document taller when it takes more lines than a panel has.
        std::vector<std::string> caption = wrapped("no force-closure grasp: " + rep.reason, kCaptionWidth);
        caption.push_back(mu);
        const size_t lines = caption.size() + 2;  // and the mesh's name, the view
        const double extra = lines > kCaptionLines ? kCaptionPitch * static_cast<double>(lines - kCaptionLines) : 0;
        return document_start(obj, 1, "no force-closure grasp", extra) +
               panel(obj, 0, candidate_view(0), {}, "object", "", {}, nothing, caption) + "</svg>\n";
    }
    std::string out = document_start(obj, ng, "four-finger force-closure grasps");
    std::vector<View> views;
    for (size_t i = 0; i < ng; ++i) {
        const fcg_grasp &g = rep.grasps[i];
        // Grasps on the same four faces share the view chosen for the first of them.
        size_t same = 0;
        while (same < i && !std::equal(g.faces, g.faces + 4, rep.grasps[same].faces)) ++same;
        views.push_back(same < i ? views[same] : choose_view(g.points, g.normals));
        std::vector<int> finger(obj.faces.size(), -1);
        std::vector<Vec3> tails;
        std::string faces;
        for (int k = 0; k < 4; ++k) {
            if (g.faces[k] < finger.size()) finger[g.faces[k]] = k;
            tails.push_back(arrow_tail(obj, g, k));
            faces += (k ? " " : "") + std::to_string(g.faces[k]);
        }
        const auto contacts = [&](const Projection &pr) {
            std::string s;
            for (int pass = 0; pass < 2; ++pass)  // hidden contacts first, seen ones on top
                for (int k = 0; k < 4; ++k)
                    if (faces_viewer(pr.view, face_normal(obj, g, k)) == (pass == 1)) s += draw_contact(pr, obj, g, k);
            return s;
        };
        const std::string attrs =
            " data-grasp=\"" + std::to_string(i) + "\" data-type=\"" + grasp_type_name(g.type) + "\"";
        out += panel(obj, i, views[i], tails, "grasp", attrs, finger, contacts,
                     {"grasp " + std::to_string(i + 1) + " of " + std::to_string(ng) + ": " + grasp_type_name(g.type) +
                          ", faces " + faces,
                      "Q " + fixed_text(g.quality, 4) + "   epsilon " + fixed_text(g.epsilon, 5) + "   " + mu});
    }
    return out + "</svg>\n";
}

std::string faces_svg(const SvgObject &obj) {
    std::string out = document_start(obj, 2, "face ids");
    const View views[2] = {candidate_view(0), candidate_view(9)};  // 9: the opposite of 0
    const char *names[2] = {"front (the default view)", "back (the opposite view)"};
    for (size_t i = 0; i < 2; ++i) {
        const auto labels = [&](const Projection &pr) {
            std::string s;
            for (size_t f : drawing_order(pr.view, obj.faces)) {
                const auto &pieces = obj.faces[f].pieces;
                if (pieces.empty()) continue;
                const auto largest = std::max_element(pieces.begin(), pieces.end(), [](const auto &a, const auto &b) {
                    return std::fabs(polygon_area(a)) < std::fabs(polygon_area(b));
                });
                const Point2 at = pr.at(polygon_centroid(*largest));
                s += "<text class=\"face-id\" data-face=\"" + std::to_string(f) + "\" x=\"" + num(at.x) + "\" y=\"" +
                     num(at.y) + "\" text-anchor=\"middle\" dominant-baseline=\"central\" font-size=\"11\" "
                     "stroke=\"#ffffff\" stroke-width=\"2.5\" paint-order=\"stroke\">" + std::to_string(f) +
                     "</text>\n";
            }
            return s;
        };
        out += panel(obj, i, views[i], {}, "faces", "", {}, labels,
                     {std::string(names[i]) + ": ids of the faces seen here, of " +
                      std::to_string(obj.faces.size())});
    }
    return out + "</svg>\n";
}

}  // namespace fcg::tool
