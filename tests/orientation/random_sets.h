// Reproducible random normal sets for the orientation tests. A tiny
// SplitMix64 generator and explicit formulas keep the draws identical on
// every platform (std:: distributions are implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>

#include "orientation/sphere.h"

namespace fcg::orientation::testing {

class Rng {
public:
    explicit Rng(uint64_t seed) : s_(seed) {}
    uint64_t next() {
        uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return (next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    // Uniform on the unit sphere (Archimedes: z uniform in [-1, 1]).
    Vec3 direction() {
        const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2 * M_PI);
        const double s = std::sqrt(std::max(0.0, 1 - z * z));
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
    // Uniform (by area) in the cap of angular radius r around unit axis.
    Vec3 in_cap(const Vec3 &axis, double r) {
        const double z = uniform(std::cos(r), 1.0), phi = uniform(0.0, 2 * M_PI);
        return at(axis, std::acos(std::min(1.0, z)), phi);
    }
    // The direction at polar angle theta, azimuth phi about unit axis.
    static Vec3 at(const Vec3 &axis, double theta, double phi) {
        const Vec3 u = any_orthogonal(axis), w = axis.cross(u);
        return std::cos(theta) * axis +
               std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * w);
    }

private:
    uint64_t s_;
};

// Four normals uniform on the sphere (1 in 8 has 0 inside conv(n)).
inline Quad uniform_set(Rng &rng) {
    return {rng.direction(), rng.direction(), rng.direction(), rng.direction()};
}

// "Near-hemisphere" sets: each normal at a polar angle in
// [pi/2 - alpha - below, pi/2 + above] from a random centre, so that the
// smallest-cap radius sits around the spanning threshold pi/2 - alpha.
inline Quad near_hemisphere_set(Rng &rng, double alpha, double below = 0.35, double above = 0.15) {
    const Vec3 c = rng.direction();
    Quad q;
    for (Vec3 &v : q) v = Rng::at(c, rng.uniform(M_PI / 2 - alpha - below, M_PI / 2 + above),
                                  rng.uniform(0.0, 2 * M_PI));
    return q;
}

// Exact positive-spanning test for four vectors in R^3: the cofactor
// weights w_l = (-1)^l det(x without x_l) solve sum w_l x_l = 0, and the
// vectors positively span iff all four have the same strict sign, with
// |w_l| above a relative floor (rank 3).
inline bool positively_span(const Quad &x, double rel_floor = 1e-12) {
    auto det = [](const Vec3 &a, const Vec3 &b, const Vec3 &c) { return a.dot(b.cross(c)); };
    const double w[4] = {det(x[1], x[2], x[3]), -det(x[0], x[2], x[3]), det(x[0], x[1], x[3]),
                         -det(x[0], x[1], x[2])};
    double prod = 1.0;  // a 3x3 determinant scales like three norms
    for (const Vec3 &v : x) prod *= std::max(1e-300, v.norm());
    const double scale = std::pow(prod, 0.75);
    bool pos = true, neg = true;
    for (double wl : w) {
        pos = pos && wl > rel_floor * scale;
        neg = neg && wl < -rel_floor * scale;
    }
    return pos || neg;
}

}  // namespace fcg::orientation::testing
