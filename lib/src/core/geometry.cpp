// SPDX-License-Identifier: Apache-2.0
// Every expression keeps Radiance's order of operations (image.c, fvect.c): a reordered sum or a
// fused multiply-add changes the last bit of a world point. The file is compiled with
// floating-point contraction off for the same reason.
#include "radiance/geometry.hpp"

#include <cmath>

namespace radiance {
namespace {

constexpr double kTiny = 1e-6;  // Radiance's FTINY in double precision
constexpr double kPi = 3.14159265358979323846;

// v1 + f * v2, Radiance's VSUM.
Vec3 add_scaled(const Vec3& v1, const Vec3& v2, double f) {
    return {v1[0] + f * v2[0], v1[1] + f * v2[1], v1[2] + f * v2[2]};
}

// z * d + x * h + y * v, the combination every view type ends with.
Vec3 combine(double z, const Vec3& d, double x, const Vec3& h, double y, const Vec3& v) {
    return {z * d[0] + x * h[0] + y * v[0], z * d[1] + x * h[1] + y * v[1],
            z * d[2] + x * h[2] + y * v[2]};
}

Status refuse(const char* why) { return Status::failure(ErrorKind::InvalidArgument, why); }

}  // namespace

double normalize(Vec3& v) {
    double d = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (d == 0.0) return 0.0;
    double len;
    if ((d <= 1.0 + kTiny) & (d >= 1.0 - kTiny)) {
        len = 0.5 + 0.5 * d;
        d = 2.0 - len;
    } else {
        len = std::sqrt(d);
        d = 1.0 / len;
    }
    v[0] *= d;
    v[1] *= d;
    v[2] *= d;
    return len;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Status ViewRays::prepare(const View& view, ViewRays* out) {
    ViewRays r;
    r.view_ = view;
    const double fore = view.fore, aft = view.aft;
    if ((fore < -kTiny) | (aft < -kTiny) || ((aft > kTiny) & (aft <= fore)))
        return refuse("illegal fore/aft clipping plane");
    r.direction_ = view.direction;
    if (normalize(r.direction_) == 0.0) return refuse("zero view direction");
    Vec3 up = view.up;
    if (normalize(up) == 0.0) return refuse("zero view up vector");
    r.horizontal_ = cross(r.direction_, up);
    if (normalize(r.horizontal_) == 0.0) return refuse("view up parallel to view direction");
    r.vertical_ = cross(r.horizontal_, r.direction_);
    const double h = view.horizontal, v = view.vertical;
    const char* ill_horiz = "illegal horizontal view size";
    const char* ill_vert = "illegal vertical view size";
    if (h <= kTiny) return refuse(ill_horiz);
    if (v <= kTiny) return refuse(ill_vert);
    switch (view.type) {
        case 'l':
            r.hn2_ = h;
            r.vn2_ = v;
            break;
        case 'v':
            if (h >= 180.0 - kTiny) return refuse(ill_horiz);
            if (v >= 180.0 - kTiny) return refuse(ill_vert);
            r.hn2_ = 2.0 * std::tan(h * (kPi / 360.));
            r.vn2_ = 2.0 * std::tan(v * (kPi / 360.));
            break;
        case 'c':
            if (h > 360.0 + kTiny) return refuse(ill_horiz);
            if (v >= 180.0 - kTiny) return refuse(ill_vert);
            r.hn2_ = h * (kPi / 180.0);
            r.vn2_ = 2.0 * std::tan(v * (kPi / 360.));
            break;
        case 'a':
            if (h > 360.0 + kTiny) return refuse(ill_horiz);
            if (v > 360.0 + kTiny) return refuse(ill_vert);
            r.hn2_ = h * (kPi / 180.0);
            r.vn2_ = v * (kPi / 180.0);
            break;
        case 'h':
            if (h > 180.0 + kTiny) return refuse(ill_horiz);
            if (v > 180.0 + kTiny) return refuse(ill_vert);
            r.hn2_ = 2.0 * std::sin(h * (kPi / 360.));
            r.vn2_ = 2.0 * std::sin(v * (kPi / 360.));
            break;
        case 's':
            if (h >= 360.0 - kTiny) return refuse(ill_horiz);
            if (v >= 360.0 - kTiny) return refuse(ill_vert);
            r.hn2_ = 2. * std::sin(h * (kPi / 360.)) / (1.0 + std::cos(h * (kPi / 360.)));
            r.vn2_ = 2. * std::sin(v * (kPi / 360.)) / (1.0 + std::cos(v * (kPi / 360.)));
            break;
        default: return refuse("unknown view type");
    }
    // The fisheyes that map by angle keep unit vectors; the others scale them by the view's size.
    if (view.type != 'a' && view.type != 's') {
        if (view.type != 'c')
            for (double& c : r.horizontal_) c *= r.hn2_;
        for (double& c : r.vertical_) c *= r.vn2_;
    }
    r.hn2_ *= r.hn2_;
    r.vn2_ *= r.vn2_;
    *out = r;
    return {};
}

bool ViewRays::ray(double x, double y, Vec3* origin, Vec3* direction) const {
    const Vec3& vp = view_.position;
    const Vec3& d = direction_;
    const Vec3& hv = horizontal_;
    const Vec3& vv = vertical_;
    const double fore = view_.fore;
    x += view_.shift - 0.5;
    y += view_.lift - 0.5;
    Vec3 dir;
    switch (view_.type) {
        case 'l':
            *origin = {vp[0] + fore * d[0] + x * hv[0] + y * vv[0],
                       vp[1] + fore * d[1] + x * hv[1] + y * vv[1],
                       vp[2] + fore * d[2] + x * hv[2] + y * vv[2]};
            *direction = d;
            return true;
        case 'v':
            dir = {d[0] + x * hv[0] + y * vv[0], d[1] + x * hv[1] + y * vv[1],
                   d[2] + x * hv[2] + y * vv[2]};
            *origin = add_scaled(vp, dir, fore);
            normalize(dir);
            *direction = dir;
            return true;
        case 'h': {
            double z = 1.0 - x * x * hn2_ - y * y * vn2_;
            if (z < 0.0) return false;
            z = std::sqrt(z);
            dir = combine(z, d, x, hv, y, vv);
            *origin = add_scaled(vp, dir, fore);
            *direction = dir;
            return true;
        }
        case 'c': {
            const double a = x * view_.horizontal * (kPi / 180.0);
            const double z = std::cos(a);
            dir = combine(z, d, std::sin(a), hv, y, vv);
            *origin = add_scaled(vp, dir, fore);
            normalize(dir);
            *direction = dir;
            return true;
        }
        case 'a': {
            x *= (1.0 / 180.0) * view_.horizontal;
            y *= (1.0 / 180.0) * view_.vertical;
            double r = x * x + y * y;
            if (r > 1.0) return false;
            r = std::sqrt(r);
            const double z = std::cos(kPi * r);
            r = r <= kTiny ? kPi : std::sqrt(1.0 - z * z) / r;
            x *= r;
            y *= r;
            dir = combine(z, d, x, hv, y, vv);
            *origin = add_scaled(vp, dir, fore);
            *direction = dir;
            return true;
        }
        case 's': {
            x *= std::sqrt(hn2_);
            y *= std::sqrt(vn2_);
            const double r = x * x + y * y;
            const double z = (1. - r) / (1. + r);
            x *= (1. + z);
            y *= (1. + z);
            dir = combine(z, d, x, hv, y, vv);
            *origin = add_scaled(vp, dir, fore);
            *direction = dir;
            return true;
        }
        default: return false;
    }
}

}  // namespace radiance
