// Batch front end to check_wrench_space() for the independent Python check.
// Each stdin line: mu m cx cy cz L, then p_x p_y p_z n_x n_y n_z per contact
// (any number of contacts >= 1; the Python test sends 4). Each output line:
// "fc epsilon" (fc is 0 or 1, epsilon printed with %.17g), or
// "error <code> <message>" when the input is rejected.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "verify/wrench_check.h"

int main() {
    using fcg::verify::Contact;
    std::string line;
    int bad_lines = 0;
    while (std::getline(std::cin, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::istringstream in(line);
        fcg::verify::WrenchOptions opt;
        std::vector<double> rest;
        in >> opt.mu >> opt.cone_edges >> opt.center.x() >> opt.center.y() >> opt.center.z() >>
            opt.torque_scale;
        if (!in) {
            std::printf("error parse header\n");
            ++bad_lines;
            continue;
        }
        for (double x; in >> x;) rest.push_back(x);
        if (!in.eof() || rest.size() % 6 != 0) {
            std::printf("error parse contacts\n");
            ++bad_lines;
            continue;
        }
        std::vector<Contact> contacts(rest.size() / 6);
        for (std::size_t i = 0; i < contacts.size(); ++i) {
            const double *r = &rest[6 * i];
            contacts[i].point = {r[0], r[1], r[2]};
            contacts[i].normal = {r[3], r[4], r[5]};
        }
        try {
            const auto result = fcg::verify::check_wrench_space(contacts, opt);
            std::printf("%d %.17g\n", result.force_closure ? 1 : 0, result.epsilon);
        } catch (const fcg::Error &e) {
            std::printf("error %d %s\n", static_cast<int>(e.code()), e.what());
            ++bad_lines;
        }
    }
    return bad_lines == 0 ? 0 : 1;
}
