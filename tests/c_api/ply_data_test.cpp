// PLY files whose data does not match their header: every prefix of an
// ASCII, a little- and a big-endian cube is refused with FCG_E_FORMAT and a
// message (assimp 5.2.5 aborted the process on some, spun forever on a
// header without end_header, and called others "not manifold"); the whole
// files load as six faces, from a file and from memory.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "test_support.h"

namespace {

using fcg::test::TempDir;

const float kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int32_t kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::string header(const std::string &format, const std::string &extra = "") {
    return "ply\nformat " + format + " 1.0\ncomment a unit cube\n" + extra +
           "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string ascii_cube(const std::string &extra = "") {
    std::string s = header("ascii", extra);
    for (const auto &c : kCorners)
        s += std::to_string(int(c[0])) + " " + std::to_string(int(c[1])) + " " + std::to_string(int(c[2])) + "\n";
    for (const auto &q : kQuads)
        s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
             std::to_string(q[3]) + "\n";
    return s;
}

template <typename T>
void put(std::string &s, T v, bool big) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);  // this machine is little-endian (x86, arm64 as built)
    if (big)
        for (std::size_t k = 0; k < sizeof v / 2; ++k) std::swap(b[k], b[sizeof v - 1 - k]);
    s.append(b, sizeof v);
}

std::string binary_cube(bool big) {
    std::string s = header(big ? "binary_big_endian" : "binary_little_endian");
    for (const auto &c : kCorners)
        for (float x : c) put(s, x, big);
    for (const auto &q : kQuads) {
        put<uint8_t>(s, 4, big);
        for (int32_t i : q) put(s, i, big);
    }
    return s;
}

size_t faces_of(fcg_object *obj) {
    size_t n = 0;
    fcg_object_face_count(&n, obj);
    return n;
}

// Whole: six faces. Every proper prefix that cuts data the header declares
// (all of them but the one without only the last line end): FCG_E_FORMAT
// with a message that says so, from memory and from a file.
void every_prefix(const std::string &ply, const std::string &name, size_t complete_from) {
    TempDir dir;
    for (size_t n = 1; n <= ply.size(); ++n) {
        const std::string part = ply.substr(0, n);
        fcg_object *obj = nullptr;
        const fcg_status from_memory = fcg_object_load_memory(&obj, part.data(), part.size(), "ply", nullptr);
        const std::string memory_message = fcg_last_error();
        if (n >= complete_from) {
            ASSERT_EQ(from_memory, FCG_OK) << name << " " << n << ": " << memory_message;
            EXPECT_EQ(faces_of(obj), 6u);
            fcg_object_destroy(obj);
            continue;
        }
        EXPECT_EQ(from_memory, FCG_E_FORMAT) << name << " " << n;
        EXPECT_EQ(obj, nullptr);
        fcg_object *from_file = nullptr;
        const std::string path = dir.write(name, part);
        EXPECT_EQ(fcg_object_load_file(&from_file, path.c_str(), nullptr), FCG_E_FORMAT) << name << " " << n;
        const std::string file_message = fcg_last_error();
        EXPECT_NE(file_message.find(path), std::string::npos) << file_message;
        if (n >= ply.find("end_header\n") + 11) {  // past the header: what is missing
            EXPECT_NE(memory_message.find("the file is truncated or corrupt"), std::string::npos) << memory_message;
            EXPECT_NE(file_message.find("elements its header declares (8 vertex, 6 face)"), std::string::npos)
                << file_message;
        }
    }
}

TEST(PlyData, EveryPrefixOfAnAsciiCubeIsRefused) {
    const std::string ply = ascii_cube();
    every_prefix(ply, "cube.ply", ply.size() - 1);
}

TEST(PlyData, EveryPrefixOfABinaryCubeIsRefused) {
    for (bool big : {false, true}) {
        const std::string ply = binary_cube(big);
        every_prefix(ply, big ? "big.ply" : "little.ply", ply.size());
    }
}

TEST(PlyData, AHeaderWithoutEndIsRefusedNotWaitedOn) {
    TempDir dir;
    fcg_object *obj = nullptr;
    const std::string path = dir.write("open.ply", "ply\nformat ascii 1.0\nelement vertex 8\n");
    EXPECT_EQ(fcg_object_load_file(&obj, path.c_str(), nullptr), FCG_E_FORMAT);
    EXPECT_NE(std::string(fcg_last_error()).find("PLY header does not end"), std::string::npos) << fcg_last_error();
    // A megabyte of comments is not a header either.
    std::string endless = "ply\nformat ascii 1.0\n";
    while (endless.size() < (1u << 20) + 100) endless += "comment padding padding padding padding\n";
    EXPECT_EQ(fcg_object_load_memory(&obj, endless.data(), endless.size(), "ply", nullptr), FCG_E_FORMAT);
    EXPECT_NE(std::string(fcg_last_error()).find("no end_header line in its first 1048576 bytes"), std::string::npos)
        << fcg_last_error();
}

// What assimp's reader takes as PLY is walked too: "PLY" in capitals or
// "ply" with more on its line, cut in the vertices, is refused (assimp
// aborted on these), and a lone \r ends lines as \n does.
TEST(PlyData, EveryFirstLineAssimpTakesIsWalked) {
    const std::string ascii = ascii_cube();
    const std::string body = ascii.substr(3);  // after "ply"
    for (const std::string &magic : {std::string("PLY"), std::string("ply "), std::string("Ply\t")}) {
        const std::string cut = (magic + body).substr(0, ascii.find("end_header") + 40);
        fcg_object *obj = nullptr;
        EXPECT_EQ(fcg_object_load_memory(&obj, cut.data(), cut.size(), "ply", nullptr), FCG_E_FORMAT) << magic;
        EXPECT_NE(std::string(fcg_last_error()).find("elements its header declares"), std::string::npos)
            << fcg_last_error();
        const std::string open = magic + "\nformat ascii 1.0\nelement vertex 8\n";
        EXPECT_EQ(fcg_object_load_memory(&obj, open.data(), open.size(), "ply", nullptr), FCG_E_FORMAT) << magic;
    }
    std::string cr;
    for (char c : ascii) cr += c == '\n' ? '\r' : c;
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_memory(&obj, cr.data(), cr.size(), "ply", nullptr), FCG_OK) << fcg_last_error();
    EXPECT_EQ(faces_of(obj), 6u);
    fcg_object_destroy(obj);
    const std::string cr_cut = cr.substr(0, cr.size() - 20);
    EXPECT_EQ(fcg_object_load_memory(&obj, cr_cut.data(), cr_cut.size(), "ply", nullptr), FCG_E_FORMAT);
}

// Files assimp reads that a strict walker would refuse: an int64 property,
// values beyond those declared. (A comment line among the data passes the
// walk; assimp 5.2.5 then refuses it as a number it cannot parse.)
TEST(PlyData, WhatAssimpReadsIsNotRefused) {
    std::string int64 = ascii_cube();
    int64.replace(int64.find("property float z\n"), 17, "property float z\nproperty int64 id\n");
    std::string extra = ascii_cube();
    for (std::size_t at = extra.find("end_header\n") + 11; (at = extra.find('\n', at)) != std::string::npos; at += 3)
        extra.insert(at, " 7");
    std::string comment = ascii_cube();
    comment.insert(comment.find("end_header\n") + 11, "comment written by hand\n");
    // int64: one more value on each vertex line.
    for (std::size_t at = int64.find("end_header\n") + 11, v = 0; v < 8; ++v) {
        at = int64.find('\n', at);
        int64.insert(at, " 5");
        at += 3;
    }
    fcg_object *commented = nullptr;
    EXPECT_EQ(fcg_object_load_memory(&commented, comment.data(), comment.size(), "ply", nullptr), FCG_E_FORMAT);
    EXPECT_NE(std::string(fcg_last_error()).find("as a real number"), std::string::npos) << fcg_last_error();
    for (const auto &[name, ply] : {std::pair<const char *, std::string>{"int64", int64}, {"extra", extra}}) {
        fcg_object *obj = nullptr;
        ASSERT_EQ(fcg_object_load_memory(&obj, ply.data(), ply.size(), "ply", nullptr), FCG_OK)
            << name << ": " << fcg_last_error();
        EXPECT_GE(faces_of(obj), 4u) << name;
        fcg_object_destroy(obj);
    }
    // A binary file of such a type has no size to walk by: refused, saying why.
    std::string binary = binary_cube(false);
    binary.replace(binary.find("property float z"), 16, "property quad  z");
    fcg_object *obj = nullptr;
    EXPECT_EQ(fcg_object_load_memory(&obj, binary.data(), binary.size(), "ply", nullptr), FCG_E_FORMAT);
    EXPECT_NE(std::string(fcg_last_error()).find("a type PLY does not define in element 'vertex'"), std::string::npos)
        << fcg_last_error();
}

// A binary STL's 80-byte header is free text: one that starts "PLY" is
// still an STL to assimp (its extension decides) and is not walked as PLY.
TEST(PlyData, AnStlWhoseHeaderSaysPlyStaysAnStl) {
    const fcg::shapes::Mesh cube = fcg::shapes::cube(1);
    std::string stl = "PLY2STL converter";
    stl.resize(80, ' ');
    const uint32_t n = static_cast<uint32_t>(cube.triangles.size());
    put(stl, n, false);
    for (const auto &t : cube.triangles) {
        for (int k = 0; k < 3; ++k) put(stl, 0.0f, false);
        for (uint32_t v : t)
            for (double x : cube.vertices[v]) put(stl, static_cast<float>(x), false);
        put<uint16_t>(stl, 0, false);
    }
    TempDir dir;
    fcg_object *obj = nullptr;
    const std::string path = dir.write("converted.stl", stl);
    ASSERT_EQ(fcg_object_load_file(&obj, path.c_str(), nullptr), FCG_OK) << fcg_last_error();
    EXPECT_EQ(faces_of(obj), 6u);
    fcg_object_destroy(obj);
    ASSERT_EQ(fcg_object_load_memory(&obj, stl.data(), stl.size(), "stl", nullptr), FCG_OK) << fcg_last_error();
    EXPECT_EQ(faces_of(obj), 6u);
    fcg_object_destroy(obj);
}

TEST(PlyData, LineEndsAndEmptyElementsAreFine) {
    std::string crlf;
    for (char c : ascii_cube()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    fcg_object *obj = nullptr;
    ASSERT_EQ(fcg_object_load_memory(&obj, crlf.data(), crlf.size(), "ply", nullptr), FCG_OK) << fcg_last_error();
    EXPECT_EQ(faces_of(obj), 6u);
    fcg_object_destroy(obj);
    // An element of no properties takes no bytes, however many it claims.
    const std::string junk = ascii_cube("element junk 1000000000000\n");
    ASSERT_EQ(fcg_object_load_memory(&obj, junk.data(), junk.size(), "ply", nullptr), FCG_OK) << fcg_last_error();
    EXPECT_EQ(faces_of(obj), 6u);
    fcg_object_destroy(obj);
}

TEST(PlyData, BadHeadersAndListsSayWhat) {
    struct Case {
        std::string ply, message;
    };
    std::string negative = binary_cube(false);
    // The first face's length byte as a signed char count of -1.
    negative.replace(negative.find("list uchar"), 10, "list  char");
    negative[header("binary_little_endian").size() + 8 * 12] = static_cast<char>(0xff);
    std::string not_a_count = ascii_cube();  // the last face's length
    not_a_count.replace(not_a_count.rfind("\n4 ") + 1, 1, "x");
    const Case cases[] = {
        {"ply\nformat ascii 2.0x\nformat utf8 1.0\nend_header\n", "PLY format 'utf8'"},
        {"ply\nend_header\n", "no format line"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "property before any element"},
        {"ply\nformat ascii 1.0\nelement vertex many\nend_header\n", "element 'vertex' has no count"},
        {"ply\nformat ascii 1.0\nelement f 1\nproperty list float int v\nend_header\n", "whose length type is 'float'"},
        {negative, "ends after 0 of the 6 face elements"},
        {not_a_count, "face 5 of its PLY data has a list length 'x'"},
    };
    for (const Case &c : cases) {
        fcg_object *obj = nullptr;
        EXPECT_EQ(fcg_object_load_memory(&obj, c.ply.data(), c.ply.size(), "ply", nullptr), FCG_E_FORMAT) << c.message;
        EXPECT_NE(std::string(fcg_last_error()).find(c.message), std::string::npos) << fcg_last_error();
    }
}

}  // namespace
