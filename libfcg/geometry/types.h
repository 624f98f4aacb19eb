// Small value types shared by the geometry layer.
#pragma once

#include <Eigen/Geometry>  // Core plus cross products

namespace fcg::geometry {

// The closed half-space {x : normal . x <= offset}. Every Plane handed out by
// this layer has a unit normal; functions that accept planes normalise them
// (dividing normal and offset by |normal|), so callers may pass any scale.
struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double offset = 0.0;

    // Signed distance (for a unit normal): > 0 outside, < 0 inside.
    double distance(const Eigen::Vector3d &x) const { return normal.dot(x) - offset; }

    // Normalised copy; throws fcg::Error on a zero or non-finite normal or a
    // non-finite offset.
    Plane normalized() const;

    // The plane through `point` with outward normal `normal` (normalised).
    static Plane through(const Eigen::Vector3d &point, const Eigen::Vector3d &normal);
};

// A box {x : lo <= axes^T x <= hi}: axis-aligned unless `axes` (a rotation,
// its columns the box's edge directions) says otherwise. Used as the starting
// cell of every clip, so it must contain the set the caller cares about; it
// becomes part of the result wherever the half-spaces leave the set
// unbounded.
struct Box {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();
    Eigen::Vector3d hi = Eigen::Vector3d::Ones();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();

    // The cube of half-width `half` around `centre`, edges along `axes`.
    static Box cube(const Eigen::Vector3d &centre, double half,
                    const Eigen::Matrix3d &axes = Eigen::Matrix3d::Identity());
};

// A closed parameter interval [t0, t1] on a line x = p + t d.
struct Interval {
    double t0 = 0.0;
    double t1 = 0.0;
};

}  // namespace fcg::geometry
