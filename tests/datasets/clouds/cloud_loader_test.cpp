#include "datasets/clouds/cloud_loader.h"

#include <gtest/gtest.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_root.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

// 4 x 3 organized cloud with labels, colours and two invalid points (NaN and Inf).
pcl::PointCloud<pcl::PointXYZRGBL> MakeOrganized() {
  pcl::PointCloud<pcl::PointXYZRGBL> c(4, 3);
  for (uint32_t v = 0; v < 3; ++v) {
    for (uint32_t u = 0; u < 4; ++u) {
      auto& p = c.at(u, v);
      p.x = 0.01f * u - 0.013f;
      p.y = 0.02f * v + 0.5f;
      p.z = 1.0f + 0.001f * (u + 4 * v);
      p.r = static_cast<uint8_t>(10 * u);
      p.g = static_cast<uint8_t>(20 * v);
      p.b = 200;
      p.a = 255;
      p.label = 20 + u + v;
    }
  }
  c.at(1, 1).x = c.at(1, 1).y = c.at(1, 1).z = std::numeric_limits<float>::quiet_NaN();
  c.at(3, 2).z = std::numeric_limits<float>::infinity();
  c.is_dense = true;  // a lie: the loader must recompute it
  return c;
}

bool SameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

class CloudRoundTrip : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(CloudRoundTrip, OrganizedXyzrgblWithNanRoundTripsExactly) {
  const fs::path d = test_support::FreshTempDir("clouds_rt" + std::to_string(int(GetParam())));
  const std::string path = (d / "c.pcd").string();
  const auto in = MakeOrganized();
  ASSERT_TRUE(SavePcd(in, path, GetParam()).ok());
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "c.pcd") << "temp file left";
  const auto r = LoadCloud(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->width, 4u);
  EXPECT_EQ(r->height, 3u);
  EXPECT_TRUE(r->organized);
  EXPECT_EQ(r->num_points, 12u);
  EXPECT_EQ(r->finite_points, 10u);
  EXPECT_FALSE(r->is_dense);
  EXPECT_FALSE(r->cloud->is_dense);
  EXPECT_TRUE(r->fields.xyz);
  EXPECT_TRUE(r->fields.rgb);
  EXPECT_TRUE(r->fields.label);
  EXPECT_EQ(r->cloud->width, 4u);
  EXPECT_EQ(r->cloud->height, 3u);
  for (size_t i = 0; i < in.size(); ++i) {
    const auto& a = in[i];
    const auto& b = (*r->cloud)[i];
    EXPECT_TRUE(SameFloat(a.x, b.x) && SameFloat(a.y, b.y)) << i;
    if (std::isinf(a.z)) {
      EXPECT_FALSE(std::isfinite(b.z)) << i;
    } else {
      EXPECT_TRUE(SameFloat(a.z, b.z)) << i << " " << a.z << " " << b.z;
    }
    EXPECT_EQ(a.r, b.r);
    EXPECT_EQ(a.g, b.g);
    EXPECT_EQ(a.b, b.b);
    EXPECT_EQ(a.label, b.label);
  }
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, CloudRoundTrip,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed));

TEST(CloudLoaderTest, XyzOnlyCloudHasNoColourOrLabel) {
  const fs::path d = test_support::FreshTempDir("clouds_xyz");
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 5; ++i) c.push_back(pcl::PointXYZ(0.1f * i, 0.0f, 1.0f));
  const std::string path = (d / "xyz.pcd").string();
  ASSERT_TRUE(SavePcd(c, path, PcdEncoding::kBinary).ok());
  const auto r = LoadCloud(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->organized);
  EXPECT_TRUE(r->is_dense);
  EXPECT_EQ(r->finite_points, 5u);
  EXPECT_FALSE(r->fields.rgb);
  EXPECT_FALSE(r->fields.label);
  EXPECT_EQ(r->encoding, CloudEncoding::kPcdBinary);
  EXPECT_FLOAT_EQ((*r->cloud)[3].x, 0.3f);
  fs::remove_all(d);
}

TEST(CloudLoaderTest, OsdStyleLabelFirstAsciiAndDoubleCoordinates) {
  const fs::path d = test_support::FreshTempDir("clouds_osd");
  const std::string path = (d / "osd.pcd").string();
  ASSERT_TRUE(WriteFileAtomic(path,
                              "# .PCD v0.7\nVERSION 0.7\nFIELDS label x y z rgba\nSIZE 4 8 8 8 4\n"
                              "TYPE U F F F U\nCOUNT 1 1 1 1 1\nWIDTH 2\nHEIGHT 2\n"
                              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n"
                              "0 nan nan nan 0\n1 0.5 0.25 1.5 4278190335\n"
                              "21 0.1 0.2 0.3 4294901760\n35 -0.1 -0.2 0.9 16711680\n")
                  .ok());
  const auto r = LoadCloud(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->encoding, CloudEncoding::kPcdAscii);
  EXPECT_TRUE(r->organized);
  EXPECT_EQ(r->finite_points, 3u);
  EXPECT_TRUE(r->fields.alpha);
  EXPECT_EQ((std::vector<std::string>{"label", "x", "y", "z", "rgba"}), r->fields.names);
  EXPECT_EQ((*r->cloud)[0].label, 0u);
  EXPECT_EQ((*r->cloud)[2].label, 21u);
  EXPECT_EQ((*r->cloud)[3].label, 35u);
  EXPECT_FLOAT_EQ((*r->cloud)[1].z, 1.5f);
  EXPECT_EQ((*r->cloud)[1].b, 255);  // 0xFF0000FF: alpha 255, blue 255
  EXPECT_EQ((*r->cloud)[2].r, 255);
  EXPECT_EQ((*r->cloud)[2].a, 255);
  EXPECT_EQ((*r->cloud)[3].a, 0);  // 0x00FF0000: the file's alpha is kept for "rgba"
  fs::remove_all(d);
}

TEST(CloudLoaderTest, PlyAsciiAndBinaryWithColour) {
  const fs::path d = test_support::FreshTempDir("clouds_ply");
  const std::string ascii = (d / "a.ply").string();
  ASSERT_TRUE(WriteFileAtomic(ascii,
                              "ply\nformat ascii 1.0\ncomment test\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                              "property uchar blue\nend_header\n0 0 1 255 0 0\n0.5 0 1 0 255 0\n"
                              "0 0.5 nan 0 0 255\n")
                  .ok());
  auto r = LoadCloud(ascii);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->encoding, CloudEncoding::kPlyAscii);
  EXPECT_EQ(r->num_points, 3u);
  EXPECT_EQ(r->finite_points, 2u);
  EXPECT_TRUE(r->fields.rgb);
  EXPECT_EQ((*r->cloud)[0].r, 255);
  EXPECT_EQ((*r->cloud)[1].g, 255);
  EXPECT_FLOAT_EQ((*r->cloud)[1].x, 0.5f);

  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float xyz[6] = {1, 2, 3, 4, 5, 6};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const unsigned char n = 3;
  const int idx[3] = {0, 1, 1};
  bin.append(reinterpret_cast<const char*>(&n), 1);
  bin.append(reinterpret_cast<const char*>(idx), sizeof(idx));
  const std::string binary = (d / "b.ply").string();
  ASSERT_TRUE(WriteFileAtomic(binary, bin).ok());
  r = LoadCloud(binary);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->encoding, CloudEncoding::kPlyBinary);
  EXPECT_EQ(r->num_points, 2u);
  EXPECT_FLOAT_EQ((*r->cloud)[1].y, 5.0f);
  EXPECT_FALSE(r->fields.rgb);

  // Truncated binary body: the header promises more than the file holds.
  ASSERT_TRUE(WriteFileAtomic(binary, bin.substr(0, bin.size() - 20)).ok());
  r = LoadCloud(binary);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(binary), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("truncated"), std::string::npos) << r.status().message();
  fs::remove_all(d);
}

// Layouts PCL's PLYReader mishandles (it aborts on the first, found by tests/fuzz/cloud_loader_fuzzer)
// load cleanly here: partial colour sets are ignored, vertex list properties and elements before the
// vertex element are skipped, obj_info gives the organisation, big-endian binary is decoded.
TEST(CloudLoaderTest, PlyLayoutsPclMishandles) {
  const fs::path d = test_support::FreshTempDir("clouds_plyodd");
  const std::string path = (d / "odd.ply").string();
  ASSERT_TRUE(WriteFileAtomic(path,
                              "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\n"
                              "element extra 1\nproperty list uchar float junk\n"
                              "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                              "property uchar dif\nproperty uchar green\nproperty uchar blue\n"
                              "property list uint int neighbours\nproperty uint label\n"
                              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                              "3 1.5 2.5 3.5\n"
                              "0 0 1 255 0 0 2 1 2 1\n0.5 0 +1 0 255 0 0 20\n0 0.5 nan 0 0 255 1 3 0\n"
                              "1e-1 -2E-1 3 1 2 3 0 35\n3 0 1 2\n")
                  .ok());
  auto r = LoadCloud(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->organized);
  EXPECT_EQ(r->width, 2u);
  EXPECT_EQ(r->height, 2u);
  EXPECT_FALSE(r->fields.rgb) << "green and blue without red";
  EXPECT_TRUE(r->fields.label);
  EXPECT_EQ(r->finite_points, 3u);
  EXPECT_EQ((*r->cloud)[1].label, 20u);
  EXPECT_EQ((*r->cloud)[3].label, 35u);
  EXPECT_FLOAT_EQ((*r->cloud)[1].z, 1.0f);
  EXPECT_FLOAT_EQ((*r->cloud)[3].y, -0.2f);

  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\nproperty float y\n"
                   "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "property uchar alpha\nend_header\n";
  auto put_be = [&be](const void* p, size_t n) {
    const auto* c = static_cast<const char*>(p);
    for (size_t i = 0; i < n; ++i) be.push_back(c[n - 1 - i]);
  };
  const double x = 0.25;
  const float y = -1.5f, z = 2.0f;
  put_be(&x, 8);
  put_be(&y, 4);
  put_be(&z, 4);
  be += std::string("\x0a\x14\x1e\x80", 4);
  ASSERT_TRUE(WriteFileAtomic(path, be).ok());
  r = LoadCloud(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_DOUBLE_EQ((*r->cloud)[0].x, 0.25);
  EXPECT_FLOAT_EQ((*r->cloud)[0].y, -1.5f);
  EXPECT_FLOAT_EQ((*r->cloud)[0].z, 2.0f);
  EXPECT_TRUE(r->fields.rgb && r->fields.alpha);
  EXPECT_EQ((*r->cloud)[0].r, 10);
  EXPECT_EQ((*r->cloud)[0].b, 30);
  EXPECT_EQ((*r->cloud)[0].a, 128);
  // A list count running past the end of a binary body is an error, not a read past the buffer.
  std::string bad = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    "property float z\nproperty list uint float l\nend_header\n";
  const float v[3] = {1, 2, 3};
  bad.append(reinterpret_cast<const char*>(v), 12);
  bad += std::string("\xff\xff\xff\x7f", 4);
  ASSERT_TRUE(WriteFileAtomic(path, bad).ok());
  r = LoadCloud(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("truncated or malformed PLY vertex 0"), std::string::npos) << r.status().message();
  fs::remove_all(d);
}

struct Malformed {
  const char* name;
  std::string bytes;
  const char* expect;  // substring of the message
};

std::string Header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& width, const std::string& points, const std::string& data) {
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT 1 1 1\nWIDTH " + width +
         "\nHEIGHT 1\nPOINTS " + points + "\nDATA " + data + "\n";
}

TEST(CloudLoaderTest, MalformedFilesGiveCleanErrorsNamingTheFile) {
  const fs::path d = test_support::FreshTempDir("clouds_bad");
  std::string body12(12, '\0');
  const std::vector<Malformed> cases = {
      {"empty.pcd", "", "empty"},
      {"garbage.pcd", "\x01\x02\x03 hello\n\xff\xfe", "unknown header keyword"},
      {"nodata.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n", "no DATA"},
      {"sizecount.pcd", Header("x y z", "4 4", "F F F", "1", "1", "binary") + body12, "sizes for 3 fields"},
      {"typefirst.pcd", "FIELDS x y z\nTYPE F F F\nSIZE 4 4 4\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       "TYPE before SIZE"},
      {"badsize.pcd", Header("x y z", "4 4 3", "F F F", "1", "1", "binary") + body12, "not 1, 2, 4 or 8"},
      {"whp.pcd", Header("x y z", "4 4 4", "F F F", "2", "3", "binary") + body12, "!= POINTS"},
      {"huge.pcd", Header("x y z", "4 4 4", "F F F", "2147483648", "2147483648", "binary") + body12,
       "limit"},
      {"truncbin.pcd", Header("x y z", "4 4 4", "F F F", "100", "100", "binary") + body12, "truncated"},
      {"truncasc.pcd", Header("x y z", "4 4 4", "F F F", "100", "100", "ascii") + "1 2 3\n", "truncated"},
      {"compsize.pcd",
       Header("x y z", "4 4 4", "F F F", "1", "1", "binary_compressed") + std::string("\x04\0\0\0\x10\0\0\0", 8) +
           "abcd",
       "uncompressed size"},
      {"comptrunc.pcd",
       Header("x y z", "4 4 4", "F F F", "1", "1", "binary_compressed") + std::string("\xff\0\0\0\x0c\0\0\0", 8),
       "truncated"},
      {"compjunk.pcd",
       Header("x y z", "4 4 4", "F F F", "1", "1", "binary_compressed") + std::string("\x04\0\0\0\x0c\0\0\0", 8) +
           "\xe0\xff\xff\xff",
       "decode"},
      {"baddata.pcd", Header("x y z", "4 4 4", "F F F", "1", "1", "zip") + body12, "unknown data encoding"},
      {"noxyz.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n", "no x, y, z"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "end_header"},
      {"novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n", "no 'vertex'"},
      {"noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
       "'z'"},
      {"hugeply.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n",
       "limit"},
      {"plytrunc.ply",
       "ply\nformat ascii 1.0\nelement vertex 50\nproperty float x\nproperty float y\nproperty float z\n"
       "end_header\n1 2 3\n",
       "truncated"},
  };
  for (const auto& c : cases) {
    const std::string path = (d / c.name).string();
    ASSERT_TRUE(WriteFileAtomic(path, c.bytes).ok());
    const auto r = LoadCloud(path);
    ASSERT_FALSE(r.ok()) << c.name << " loaded";
    EXPECT_NE(r.status().message().find(path), std::string::npos) << c.name << ": " << r.status().message();
    EXPECT_NE(r.status().message().find(c.expect), std::string::npos) << c.name << ": " << r.status().message();
  }
  EXPECT_EQ(LoadCloud((d / "absent.pcd").string()).status().code(), StatusCode::kNotFound);
  EXPECT_FALSE(LoadCloud(d.string()).ok());
  fs::remove_all(d);
}

TEST(CloudLoaderTest, EmptyCloudFileLoadsAsEmpty) {
  const auto r = LoadPcdFromMemory("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA binary\n", "e");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->num_points, 0u);
  EXPECT_EQ(r->finite_points, 0u);
}

// Every truncation and a few thousand byte flips of valid files in each encoding must give either a
// cloud or an error, never a crash (the failure modes of PCL #2122, #2138, #4958).
TEST(CloudLoaderTest, TruncatedAndCorruptedFilesNeverCrash) {
  const fs::path d = test_support::FreshTempDir("clouds_flip");
  const auto in = MakeOrganized();
  std::mt19937 rng(7);
  // PCL logs every rejected body; keep the test output readable.
  const auto verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  for (PcdEncoding e : {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    const std::string path = (d / "v.pcd").string();
    ASSERT_TRUE(SavePcd(in, path, e).ok());
    const std::string bytes = ReadFile(path).value();
    for (size_t len = 0; len < bytes.size(); ++len) {
      (void)LoadPcdFromMemory(std::string_view(bytes).substr(0, len), "trunc");
    }
    for (int trial = 0; trial < 1000; ++trial) {
      std::string b = bytes;
      const int flips = 1 + trial % 4;
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<char>(rng() & 0xff);
      const auto r = LoadPcdFromMemory(b, "flip");
      if (r.ok()) EXPECT_EQ(r->num_points, r->cloud->size());
    }
  }
  pcl::console::setVerbosityLevel(verbosity);
  fs::remove_all(d);
}

TEST(CloudLoaderTest, SaveToUnwritablePlaceFailsCleanly) {
  pcl::PointCloud<pcl::PointXYZ> c;
  c.push_back(pcl::PointXYZ(0, 0, 1));
  EXPECT_FALSE(SavePcd(c, "/proc/nope/x.pcd").ok());
  EXPECT_FALSE(SavePcd(c, "/proc/nope/x.pcd", PcdEncoding::kBinary).ok());
  pcl::PointCloud<pcl::PointXYZ> empty;
  EXPECT_FALSE(SavePcd(empty, "/tmp/never.pcd").ok());
}

// PCL's own test clouds (../shared/data/pcl): sizes and organisation as shipped.
TEST(CloudLoaderTest, RealPclTestClouds) {
  const auto dir = FindDataPath("pcl");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  struct Expect {
    const char* file;
    uint32_t width, height;
    bool rgb;
  };
  for (const Expect& e : {Expect{"milk.pcd", 13704, 1, false}, Expect{"milk_color.pcd", 13704, 1, true},
                          Expect{"bunny.pcd", 397, 1, false}, Expect{"lamppost.pcd", 1771, 1, false},
                          Expect{"car6.pcd", 10031, 1, false},
                          Expect{"milk_cartoon_all_small_clorox.pcd", 640, 480, true},
                          Expect{"table_scene_mug_stereo_textured.pcd", 640, 480, true}}) {
    const auto r = LoadCloud(*dir + "/" + e.file);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->width, e.width) << e.file;
    EXPECT_EQ(r->height, e.height) << e.file;
    EXPECT_EQ(r->fields.rgb, e.rgb) << e.file;
    EXPECT_GT(r->finite_points, r->num_points / 4) << e.file;
    EXPECT_EQ(r->is_dense, r->finite_points == r->num_points) << e.file;
    if (e.height > 1) EXPECT_LT(r->finite_points, r->num_points) << e.file << ": Kinect scenes have holes";
  }
}

}  // namespace
}  // namespace perceptbench
