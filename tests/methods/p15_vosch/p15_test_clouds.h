// Synthetic coloured clouds for the p15 tests (no rendering: analytic surfaces, deterministic).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <functional>
#include <random>
#include <memory>
#include <string>

#include "datasets/core/rng.h"
#include "methods/api/sample.h"

namespace perceptbench::p15::testing {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;
using ColorFn = std::function<void(double x, double y, double z, uint8_t* r, uint8_t* g, uint8_t* b)>;

inline pcl::PointXYZRGB MakePoint(double x, double y, double z, const ColorFn& color) {
  pcl::PointXYZRGB p;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.z = static_cast<float>(z);
  uint8_t r, g, b;
  color(x, y, z, &r, &g, &b);
  p.r = r;
  p.g = g;
  p.b = b;
  return p;
}

inline double Jitter(Rng& rng, double a) { return std::uniform_real_distribution<double>(-a, a)(rng); }

inline ColorFn Uniform(uint8_t r, uint8_t g, uint8_t b) {
  return [=](double, double, double, uint8_t* R, uint8_t* G, uint8_t* B) {
    *R = r;
    *G = g;
    *B = b;
  };
}

/// Full sphere surface (centre c, radius m), about `n` points, randomly jittered (seeded).
inline Cloud Sphere(double cx, double cy, double cz, double radius, int n, const ColorFn& color, uint64_t seed) {
  Cloud cloud;
  Rng rng(StreamSeed(seed, "sphere", "points"));
  const double golden = 3.14159265358979 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * i + Jitter(rng, 1e-3);
    cloud.push_back(MakePoint(cx + radius * r * std::cos(phi), cy + radius * r * std::sin(phi), cz + radius * z,
                              color));
  }
  return cloud;
}

/// Axis-aligned box surface [x0, x1] x [y0, y1] x [z0, z1] sampled on a `step` grid, jittered.
inline Cloud Box(double x0, double x1, double y0, double y1, double z0, double z1, double step, const ColorFn& color,
                 uint64_t seed) {
  Cloud cloud;
  Rng rng(StreamSeed(seed, "box", "points"));
  auto j = [&] { return Jitter(rng, 0.1 * step); };
  for (double u = x0; u <= x1 + 1e-9; u += step) {
    for (double v = y0; v <= y1 + 1e-9; v += step) {
      cloud.push_back(MakePoint(u + j(), v + j(), z0, color));
      cloud.push_back(MakePoint(u + j(), v + j(), z1, color));
    }
  }
  for (double u = x0; u <= x1 + 1e-9; u += step) {
    for (double w = z0 + step; w < z1 - 1e-9; w += step) {
      cloud.push_back(MakePoint(u + j(), y0, w + j(), color));
      cloud.push_back(MakePoint(u + j(), y1, w + j(), color));
    }
  }
  for (double v = y0 + step; v < y1 - 1e-9; v += step) {
    for (double w = z0 + step; w < z1 - 1e-9; w += step) {
      cloud.push_back(MakePoint(x0, v + j(), w + j(), color));
      cloud.push_back(MakePoint(x1, v + j(), w + j(), color));
    }
  }
  return cloud;
}

/// Camera-facing half of a vertical cylinder (axis along y, centre x = cx, z = cz), like a Kinect
/// view of a can: `step` spacing along arc and height.
inline Cloud HalfCylinder(double cx, double cz, double radius, double y0, double y1, double step, const ColorFn& color) {
  Cloud cloud;
  const int arc = static_cast<int>(std::ceil(3.14159265358979 * radius / step));
  for (double y = y0; y <= y1 + 1e-9; y += step) {
    for (int k = 0; k <= arc; ++k) {
      const double a = 3.14159265358979 * k / arc;  // 0..pi, the half facing -z
      cloud.push_back(MakePoint(cx + radius * std::cos(a), y, cz - radius * std::sin(a), color));
    }
  }
  return cloud;
}

/// `n` points drawn uniformly by area on a whole closed shape (Fig. 4's synthetic objects, paper
/// Sec. VI-B), centred at `centre`, plus isotropic Gaussian noise of `sigma_m` per coordinate.
/// Shapes: "cube" (8 cm), "sphere" (r 5 cm), "cylinder" (r 3.5 cm, h 12 cm, capped), "torus" (R 6 cm,
/// r 2 cm), "cone" (r 5 cm, h 12 cm, with base). Unknown names abort (a test bug).
inline Cloud WholeShape(const std::string& shape, int n, const std::array<double, 3>& centre, double sigma_m,
                        const ColorFn& color, uint64_t seed) {
  Rng rng(StreamSeed(seed, "whole_shape/" + shape, "points"));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double pi = 3.14159265358979;
  auto direction = [&] {
    double x, y, z, r;
    do {
      x = gauss(rng), y = gauss(rng), z = gauss(rng);
      r = std::sqrt(x * x + y * y + z * z);
    } while (r < 1e-9);
    return std::array<double, 3>{x / r, y / r, z / r};
  };
  Cloud cloud;
  for (int i = 0; i < n; ++i) {
    std::array<double, 3> p{};
    if (shape == "cube") {
      const double a = 0.04;
      const int face = std::min(5, static_cast<int>(u(rng) * 6));
      p = {a * (2 * u(rng) - 1), a * (2 * u(rng) - 1), a * (2 * u(rng) - 1)};
      p[face / 2] = face % 2 ? a : -a;
    } else if (shape == "sphere") {
      const auto d = direction();
      p = {0.05 * d[0], 0.05 * d[1], 0.05 * d[2]};
    } else if (shape == "cylinder") {
      const double r = 0.035, h = 0.12, side = 2 * pi * r * h, cap = pi * r * r;
      const double t = u(rng) * (side + 2 * cap), a = 2 * pi * u(rng);
      if (t < side) {
        p = {r * std::cos(a), r * std::sin(a), h * (u(rng) - 0.5)};
      } else {
        const double rr = r * std::sqrt(u(rng));
        p = {rr * std::cos(a), rr * std::sin(a), t < side + cap ? h / 2 : -h / 2};
      }
    } else if (shape == "torus") {
      const double R = 0.06, r = 0.02;
      double phi;
      do {
        phi = 2 * pi * u(rng);
      } while (u(rng) * (R + r) > R + r * std::cos(phi));
      const double theta = 2 * pi * u(rng), rho = R + r * std::cos(phi);
      p = {rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi)};
    } else if (shape == "cone") {
      const double r = 0.05, h = 0.12, slant = std::sqrt(r * r + h * h);
      const double side = pi * r * slant, base = pi * r * r, a = 2 * pi * u(rng);
      if (u(rng) * (side + base) < side) {
        const double t = std::sqrt(u(rng));
        p = {r * t * std::cos(a), r * t * std::sin(a), h / 2 - h * t};
      } else {
        const double rr = r * std::sqrt(u(rng));
        p = {rr * std::cos(a), rr * std::sin(a), -h / 2};
      }
    } else {
      std::abort();
    }
    for (int a = 0; a < 3; ++a) p[a] += centre[a] + (sigma_m > 0 ? sigma_m * gauss(rng) : 0.0);
    cloud.push_back(MakePoint(p[0], p[1], p[2], color));
  }
  return cloud;
}

inline Sample ToSample(const std::string& id, Cloud cloud) {
  Sample s;
  s.id = id;
  cloud.width = static_cast<uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  s.cloud = std::make_shared<const Cloud>(std::move(cloud));
  return s;
}

}  // namespace perceptbench::p15::testing
