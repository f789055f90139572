// libFuzzer target over the point-cloud loaders (datasets/clouds): every input must give a cloud or a
// Status, never a crash, hang or sanitizer report (reliability.md G2; PCL #2122, #2138, #4958).
//
// The first byte picks the path: even = PCD from memory (LoadPcdFromMemory), odd = a file on disk
// through LoadCloud (PLY when the rest starts with "ply", else PCD), which also exercises PCL's
// PLYReader. A loaded cloud is then passed through the finite-data boundary.
//
// Seeds: when PB_FUZZ_CORPUS names a folder, LLVMFuzzerInitialize writes a seed corpus there (a small
// organized XYZRGBL cloud with NaN points in all three PCD encodings, both paths; ASCII and binary PLY).
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

#include "datasets/clouds/cloud_check.h"
#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/atomic_file.h"
#include "datasets/core/check.h"

namespace {

void Exercise(const perceptbench::LoadedCloud& c) {
  using namespace perceptbench;
  PB_CHECK(c.cloud != nullptr);
  PB_CHECK(c.cloud->size() == c.num_points);
  PB_CHECK(size_t(c.width) * c.height == c.num_points);
  PB_CHECK(c.finite_points <= c.num_points);
  PB_CHECK(c.is_dense == (c.finite_points == c.num_points));
  pcl::PointCloud<pcl::PointXYZRGBL> out;
  const auto r = SanitizeCloud(*c.cloud, &out);
  if (r.ok()) {
    PB_CHECK(out.size() == c.finite_points);
    PB_CHECK(CheckCloudForAlgorithm(out, "fuzz").ok());
  }
}

void WriteSeed(const std::string& dir, const std::string& name, char selector, const std::string& bytes) {
  (void)perceptbench::WriteFileAtomic(dir + "/" + name, std::string(1, selector) + bytes);
}

void WriteSeeds(const std::string& dir) {
  using namespace perceptbench;
  std::filesystem::create_directories(dir);
  pcl::PointCloud<pcl::PointXYZRGBL> c(4, 3);
  for (size_t i = 0; i < c.size(); ++i) {
    c[i].x = 0.01f * i;
    c[i].y = -0.02f * i;
    c[i].z = 1.0f + 0.001f * i;
    c[i].rgba = 0xff000000u | static_cast<uint32_t>(i * 0x010203);
    c[i].label = 20 + static_cast<uint32_t>(i % 3);
  }
  c[5].x = c[5].y = c[5].z = std::numeric_limits<float>::quiet_NaN();
  c[5].label = 0;
  const std::string tmp = dir + "/.seed_tmp.pcd";
  const struct { PcdEncoding e; const char* name; } encodings[] = {
      {PcdEncoding::kAscii, "ascii"}, {PcdEncoding::kBinary, "binary"}, {PcdEncoding::kBinaryCompressed, "compressed"}};
  for (const auto& enc : encodings) {
    if (!SavePcd(c, tmp, enc.e).ok()) continue;
    const auto bytes = ReadFile(tmp);
    if (!bytes.ok()) continue;
    WriteSeed(dir, std::string("pcd_mem_") + enc.name, 0, *bytes);
    WriteSeed(dir, std::string("pcd_file_") + enc.name, 1, *bytes);
  }
  std::remove(tmp.c_str());
  WriteSeed(dir, "ply_ascii", 1,
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uint label\nend_header\n"
            "0 0 1 255 0 0 1\n0.5 0 1 0 255 0 20\n0 0.5 nan 0 0 255 0\n");
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[6] = {1, 2, 3, 4, 5, 6};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const unsigned char n = 3;
  const int32_t idx[3] = {0, 1, 1};
  bin.append(reinterpret_cast<const char*>(&n), 1);
  bin.append(reinterpret_cast<const char*>(idx), sizeof(idx));
  WriteSeed(dir, "ply_binary", 1, bin);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // PCL logs every rejected body
  if (const char* corpus = std::getenv("PB_FUZZ_CORPUS"); corpus && *corpus) WriteSeeds(corpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  perceptbench::CloudLoadOptions options;
  options.max_data_bytes = size_t{64} << 20;  // keep a hostile header from costing the fuzzer time
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1) == 0) {
    const auto r = perceptbench::LoadPcdFromMemory(rest, "fuzz.pcd", options);
    if (r.ok()) Exercise(*r);
    return 0;
  }
  const bool ply = rest.substr(0, 3) == "ply";
  const std::string path = "/tmp/pb_cloud_fuzz_" + std::to_string(::getpid()) + (ply ? ".ply" : ".pcd");
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(rest.data(), 1, rest.size(), f);
    std::fclose(f);
    const auto r = perceptbench::LoadCloud(path, options);
    if (r.ok()) Exercise(*r);
    std::remove(path.c_str());
  }
  return 0;
}
