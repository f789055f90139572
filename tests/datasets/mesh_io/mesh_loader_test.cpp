#include "datasets/mesh_io/mesh_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "datasets/core/data_root.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/mesh_ops.h"
#include "tests/datasets/mesh_io/mesh_fixtures.h"
#include "tests/datasets/procedural/mesh_checks.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
using test_util::IsWatertight;
using test_util::SignedVolume;
using namespace test_util::mesh_fixtures;  // NOLINT: small fixture generators

// A fresh folder per test for the fixtures written at test time.
std::string FixtureDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "pb_mesh_io" / (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string Write(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = (fs::path(dir) / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void ExpectRejected(const std::string& path, const std::string& needle = "", const MeshLoadOptions& opt = {}) {
  auto r = LoadMesh(path, opt);
  ASSERT_FALSE(r.ok()) << path << " loaded";
  EXPECT_EQ(r.status().message().rfind(path, 0), 0u) << "message does not start with the path: " << r.status().message();
  if (!needle.empty()) {
    EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
  }
}

TEST(MeshLoaderTest, GarbagePlyHeaderIsQuotedAsPrintableText) {
  const std::string dir = FixtureDir();
  const std::string path = Write(dir, "garbage.ply", std::string("ply\nformat ascii 1.0\n\x01\xfe\x7f") +
                                                         std::string(100, 'z') + "\nend_header\n");
  auto r = LoadMesh(path);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("PLY header line 3: unknown keyword '\\x01\\xfe\\x7f" + std::string(29, 'z') + "...'"),
            std::string::npos)
      << m;
  for (const char c : m) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "raw byte " << static_cast<int>(static_cast<unsigned char>(c));
}

TEST(MeshLoaderTest, SupportedExtensionsAreExactlyTheAllowedSet) {
  EXPECT_EQ(SupportedMeshExtensions(), (std::vector<std::string>{"glb", "gltf", "obj", "off", "ply", "stl"}));
}

TEST(MeshLoaderTest, EveryFormatLoadsTheTetrahedron) {
  const std::string dir = FixtureDir();
  Write(dir, "tet.mtl", kTetMtl);
  const std::vector<std::string> files = {Write(dir, "tet.obj", TetObj()), Write(dir, "tet.ply", TetPlyAscii()),
                                          Write(dir, "tet.stl", TetStlBinary()), Write(dir, "tet.off", TetOff()),
                                          Write(dir, "tet.gltf", TetGltf()), Write(dir, "tet.glb", TetGlb())};
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    MeshLoadInfo info;
    auto r = LoadMesh(f, {}, &info);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const Mesh& m = *r;
    EXPECT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.colors.size(), m.vertices.size());
    EXPECT_EQ(m.normals.size(), m.vertices.size());
    EXPECT_TRUE(IsWatertight(m));
    const bool gltf = info.format == "gltf" || info.format == "glb";
    const double s = gltf ? 2.0 : 1.0;  // node scale
    EXPECT_NEAR(SignedVolume(m), s * s * s / 6.0, 1e-6);
    EXPECT_NEAR(m.Bounds().sizes().maxCoeff(), s, 1e-6);
    if (info.format == "obj") {
      EXPECT_NEAR(m.colors[0].y(), 0.4f, 1e-6) << "Kd from the .mtl";
    }
    if (gltf) {
      EXPECT_NEAR(m.colors[0].x(), 1.0f, 1e-6) << "glTF base colour";
    }
  }
}

TEST(MeshLoaderTest, AnObjWhoseMtlIsMissingLoadsGreyWithAWarningNamingIt) {
  const std::string dir = FixtureDir();
  const std::string obj = Write(dir, "tet.obj", TetObj());  // mtllib tet.mtl, not written
  MeshLoadInfo info;
  auto r = LoadMesh(obj, {}, &info);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_EQ(info.warnings[0], "material library '" + (fs::path(dir) / "tet.mtl").string() +
                                  "' (mtllib) not found; its materials and textures are missing and the mesh is read "
                                  "in the default grey");
  EXPECT_NE(r->colors[0].y(), 0.4f) << "no Kd without the .mtl";
  auto model = LoadCadModel(obj, "tet", "tet");
  ASSERT_TRUE(model.ok()) << model.status().message();
  EXPECT_NE(model->metadata.at("load_warnings").find("(mtllib) not found"), std::string::npos);

  Write(dir, "tet.mtl", kTetMtl);  // with it: no warning
  MeshLoadInfo with_mtl;
  ASSERT_TRUE(LoadMesh(obj, {}, &with_mtl).ok());
  EXPECT_TRUE(with_mtl.warnings.empty()) << with_mtl.warnings.front();
}

TEST(MeshLoaderTest, UnitsFixedAndAuto) {
  const std::string dir = FixtureDir();
  Write(dir, "tet.mtl", kTetMtl);
  const std::string mm = Write(dir, "tet_mm.obj", TetObj(50.0f));  // a 50 mm object written in millimetres
  MeshLoadOptions opt;
  MeshLoadInfo info;
  EXPECT_NEAR(LoadMesh(mm, opt)->Bounds().sizes().maxCoeff(), 50.0, 1e-4);
  opt.unit_scale_m = 0.001;
  EXPECT_NEAR(LoadMesh(mm, opt)->Bounds().sizes().maxCoeff(), 0.05, 1e-7);
  opt = {};
  opt.units = MeshUnits::kAuto;
  EXPECT_NEAR(LoadMesh(mm, opt, &info)->Bounds().sizes().maxCoeff(), 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(info.unit_scale_m, 0.001);
  const std::string m = Write(dir, "tet_m.obj", TetObj(0.05f));  // already metres: unchanged under kAuto
  EXPECT_NEAR(LoadMesh(m, opt, &info)->Bounds().sizes().maxCoeff(), 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(info.unit_scale_m, 1.0);
  opt = {};
  opt.unit_scale_m = -1;
  ExpectRejected(m, "unit_scale_m", opt);
}

TEST(MeshLoaderTest, YcbMeshesLoadInMetresWithTheBananaTexture) {
  auto root = FindDataPath("ycb");
  if (!root.ok()) GTEST_SKIP() << root.status().message();
  const std::vector<std::string> objects = {"YcbBanana",        "YcbCrackerBox",    "YcbFoamBrick",  "YcbGelatinBox",
                                            "YcbMasterChefCan", "YcbMustardBottle", "YcbPottedMeatCan", "YcbPowerDrill",
                                            "YcbScissors",      "YcbTomatoSoupCan"};
  for (const auto& name : objects) {
    SCOPED_TRACE(name);
    const std::string path = *root + "/" + name + "/textured_simple_reoriented.obj";
    if (!fs::exists(path)) GTEST_SKIP() << "missing " << path;
    // LoadCadModel wraps LoadMesh; the textures are 4096 x 4096, so each object is loaded once.
    auto model = LoadCadModel(path, "ycb_object", "ycb");
    ASSERT_TRUE(model.ok()) << model.status().message();
    const Mesh& m = *model->mesh;
    EXPECT_EQ(model->metadata.at("source_sha256").size(), 64u);
    EXPECT_TRUE(m.Bounds().contains(model->center_of_mass));
    EXPECT_GT(m.triangles.size(), 10000u);
    const double largest = m.Bounds().sizes().maxCoeff(), smallest = m.Bounds().sizes().minCoeff();
    EXPECT_GT(largest, 0.07);  // metres: the YCB objects are 7-30 cm long
    EXPECT_LT(largest, 0.35);
    EXPECT_GT(smallest, 0.015);
    EXPECT_GT(SignedVolume(m), 0) << "faces point outward";
    const bool has_texture_file = fs::exists(*root + "/" + name + "/texture_map.png");
    EXPECT_EQ(static_cast<bool>(m.texture), has_texture_file);
    if (has_texture_file) {
      EXPECT_EQ(m.uvs.size(), m.vertices.size());
      EXPECT_GT(m.texture->width, 256);
      EXPECT_NE(model->metadata.at("texture").find("texture_map.png"), std::string::npos);
    } else {
      EXPECT_NE(model->metadata.at("load_warnings").find("not found"), std::string::npos) << "a missing texture is a warning";
      EXPECT_NEAR(m.colors[0].x(), 0.639216f, 1e-5) << "flat Kd colour";
    }
    if (name == "YcbBanana") {
      // The banana is yellow: its baked vertex colours are red+green heavy.
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& c : m.colors) mean += c.cast<double>();
      mean /= m.colors.size();
      EXPECT_GT(mean.x(), 2 * mean.z());
      EXPECT_GT(mean.y(), 2 * mean.z());
    }
  }
}

TEST(MeshLoaderTest, MalformedFilesGiveCleanErrors) {
  const std::string dir = FixtureDir();
  ExpectRejected(Write(dir, "empty.obj", ""), "empty file");
  ExpectRejected(Write(dir, "empty.ply", ""), "empty file");
  ExpectRejected((fs::path(dir) / "missing.obj").string(), "no such file");
  ExpectRejected(Write(dir, "model.fbx", "whatever"), "unsupported mesh extension 'fbx'");
  ExpectRejected(Write(dir, "model", "v 0 0 0\n"), "unsupported mesh extension");
  fs::create_directories(fs::path(dir) / "folder.obj");
  ExpectRejected((fs::path(dir) / "folder.obj").string(), "not a regular file");
  // NaN vertices (the only triangle, and one of two triangles).
  ExpectRejected(Write(dir, "nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"));
  ExpectRejected(Write(dir, "nan2.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nv 1 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 5\n"));
  {
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float v : {0.f, 0.f, 0.f, 1.f, nan, 0.f, 0.f, 1.f, 0.f}) Put(ply, v);
    Put<uint8_t>(ply, 3);
    for (int i : {0, 1, 2}) Put<int32_t>(ply, i);
    ExpectRejected(Write(dir, "nan.ply", ply));
  }
  // Out-of-range and zero face indices.
  ExpectRejected(Write(dir, "oor.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "beyond the 3 defined");
  ExpectRejected(Write(dir, "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "is 0");
  ExpectRejected(Write(dir, "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n"), "before the first");
  {
    std::string ply = TetPlyAscii();
    ply.replace(ply.rfind("3 1 2 3"), 7, "3 1 2 99");
    ExpectRejected(Write(dir, "oor.ply", ply));
  }
  ExpectRejected(Write(dir, "oor.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  // Points and lines only.
  ExpectRejected(Write(dir, "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\np 3\n"));
  ExpectRejected(Write(dir, "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"));
  // Huge declared counts.
  ExpectRejected(Write(dir, "huge.ply",
                       "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n\x01\x02\x03\x04"),
                 "declares 2000000000 'vertex' elements");
  ExpectRejected(Write(dir, "huge_ascii.ply",
                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 4000000000\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                 "'face' elements");
  ExpectRejected(Write(dir, "noheader.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "end_header");
  ExpectRejected(Write(dir, "huge.off", "OFF\n900000000 900000000 0\n0 0 0\n"), "OFF declares");
  {
    std::string stl = TetStlBinary();
    std::memcpy(&stl[80], "\xff\xff\xff\x0f", 4);
    ExpectRejected(Write(dir, "huge.stl", stl), "facets");
  }
  ExpectRejected(Write(dir, "huge_accessor.gltf", TetGltf(1000000000)), "accessors[1]");
  ExpectRejected(Write(dir, "bad_chunk.glb", TetGlb(1 << 30)), "past the end");
  ExpectRejected(Write(dir, "bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": -4}]"), "does not parse");
  // Absurd size and degenerate geometry.
  ExpectRejected(Write(dir, "huge_extent.obj", "v 0 0 0\nv 1e7 0 0\nv 0 1 0\nf 1 2 3\n"), "max_extent_m");
  ExpectRejected(Write(dir, "tiny.obj", "v 0 0 0\nv 1e-7 0 0\nv 0 1e-7 0\nf 1 2 3\n"));
  ExpectRejected(Write(dir, "collinear.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"));
  // File-size cap.
  MeshLoadOptions small;
  small.max_file_bytes = 16;
  ExpectRejected(Write(dir, "capped.off", TetOff()), "max_file_bytes", small);
}

TEST(MeshLoaderTest, TruncatedFilesNeverCrash) {
  const std::string dir = FixtureDir();
  const CadModel mug = procedural::MakeCadModel("mug", 1, 3).value();
  ASSERT_TRUE(SaveMeshPly(*mug.mesh, dir + "/mug_bin.ply").ok());
  ASSERT_TRUE(SaveMeshPly(*mug.mesh, dir + "/mug_ascii.ply", PlyEncoding::kAscii).ok());
  std::string stl(80, ' ');
  Put<uint32_t>(stl, static_cast<uint32_t>(mug.mesh->triangles.size()));
  for (const auto& t : mug.mesh->triangles) {
    for (int k = 0; k < 3; ++k) Put<float>(stl, 0.0f);
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) Put<float>(stl, mug.mesh->vertices[t[k]][c]);
    }
    Put<uint16_t>(stl, 0);
  }
  const std::vector<std::pair<std::string, std::string>> sources = {
      {"ply", ReadAll(dir + "/mug_bin.ply")}, {"ply", ReadAll(dir + "/mug_ascii.ply")}, {"stl", stl},
      {"obj", ToObj(*mug.mesh)},              {"off", TetOff()},                         {"glb", TetGlb()},
      {"gltf", TetGltf()}};
  int rejected = 0, loaded = 0;
  for (size_t s = 0; s < sources.size(); ++s) {
    const auto& [ext, bytes] = sources[s];
    const size_t n = bytes.size();
    for (size_t cut : {size_t(1), size_t(2), size_t(7), size_t(40), n / 5, n / 3, n / 2, 2 * n / 3, 4 * n / 5, n - 2, n - 1}) {
      if (cut == 0 || cut >= n) continue;
      const std::string path = Write(dir, "cut_" + std::to_string(s) + "_" + std::to_string(cut) + "." + ext, bytes.substr(0, cut));
      auto r = LoadMesh(path);
      if (r.ok()) {
        // A cut at a line boundary of a text format can be a valid, smaller mesh.
        EXPECT_TRUE(ext == "obj" || ext == "off" || ext == "ply") << path << " loaded although truncated";
        EXPECT_TRUE(r->Validate().ok());
        ++loaded;
      } else {
        EXPECT_EQ(r.status().message().rfind(path, 0), 0u) << r.status().message();
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, 50);
  RecordProperty("truncated_rejected", rejected);
  RecordProperty("truncated_loaded", loaded);
}

TEST(MeshLoaderTest, SavePlyRoundTripsGeometryColoursAndTexture) {
  const std::string dir = FixtureDir();
  for (const std::string category : {"mug", "car", "die"}) {
    const CadModel model = procedural::MakeCadModel(category, 2, 11).value();
    const Mesh& m = *model.mesh;
    for (auto enc : {PlyEncoding::kBinaryLittleEndian, PlyEncoding::kAscii}) {
      SCOPED_TRACE(category + (enc == PlyEncoding::kAscii ? " ascii" : " binary"));
      const std::string path = dir + "/" + category + (enc == PlyEncoding::kAscii ? "_a" : "_b") + ".ply";
      ASSERT_TRUE(SaveMeshPly(m, path, enc).ok());
      MeshLoadInfo info;
      auto r = LoadMesh(path, {}, &info);
      ASSERT_TRUE(r.ok()) << r.status().message();
      const Mesh& back = *r;
      EXPECT_EQ(back.triangles.size(), m.triangles.size());
      EXPECT_EQ(back.vertices.size(), m.vertices.size()) << "no vertices merged or dropped";
      EXPECT_TRUE(IsWatertight(back));
      EXPECT_NEAR(SignedVolume(back) / SignedVolume(m), 1.0, 1e-6);
      EXPECT_NEAR(back.SurfaceArea() / m.SurfaceArea(), 1.0, 1e-6);
      EXPECT_TRUE(back.Bounds().isApprox(m.Bounds(), 1e-6f));
      EXPECT_TRUE(info.normals_from_file);
      // Vertices come back in order; colours within 8-bit quantisation (when not baked from a texture).
      ASSERT_EQ(back.vertices.size(), m.vertices.size());
      float worst_pos = 0, worst_color = 0;
      for (size_t i = 0; i < m.vertices.size(); ++i) {
        worst_pos = std::max(worst_pos, (back.vertices[i] - m.vertices[i]).cwiseAbs().maxCoeff());
        if (!m.texture) worst_color = std::max(worst_color, (back.colors[i] - m.colors[i]).cwiseAbs().maxCoeff());
      }
      // Binary floats are exact; ASCII is shortest round-trip text, but assimp's fast_atof may be 1 ulp off.
      EXPECT_LE(worst_pos, enc == PlyEncoding::kAscii ? 1e-6f : 0.0f);
      EXPECT_LE(worst_color, 0.5f / 255 + 1e-6f);
      if (m.texture) {
        ASSERT_TRUE(back.texture) << "texture written beside the PLY and read back";
        EXPECT_EQ(back.texture->width, m.texture->width);
        EXPECT_EQ(back.texture->data, m.texture->data);
        ASSERT_EQ(back.uvs.size(), m.uvs.size());
      }
      auto cad = LoadCadModel(path, category + "_copy", category);
      ASSERT_TRUE(cad.ok()) << cad.status().message();
      EXPECT_EQ(cad->metadata.at("closed_manifold"), "true");
      EXPECT_EQ(cad->metadata.at("center_of_mass_method"), "closed_volume");
      EXPECT_LT((cad->center_of_mass - model.center_of_mass).norm(), 1e-5);
    }
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "temp file left behind: " << e.path();
  }
  Mesh broken = *procedural::MakeCadModel("box", 0, 1).value().mesh;
  broken.triangles[0][0] = 999;
  const Status s = SaveMeshPly(broken, dir + "/broken.ply");
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_FALSE(fs::exists(dir + "/broken.ply"));
  EXPECT_FALSE(LoadCadModel(dir + "/mug_b.ply", "Mug-Copy", "mug").ok());
}

}  // namespace
}  // namespace perceptbench

namespace perceptbench {
namespace {

// G1: the isolated loader returns the same mesh, and turns a crash, a hang and a memory blow-up in the parser
// into errors of the call (faults injected in the child).
TEST(MeshLoaderIsolationTest, IsolatedLoadMatchesInProcessLoad) {
  const std::string dir = FixtureDir();
  const CadModel die = procedural::MakeCadModel("die", 1, 4).value();
  ASSERT_TRUE(SaveMeshPly(*die.mesh, dir + "/die.ply").ok());
  MeshLoadOptions opt;
  const Mesh direct = LoadMesh(dir + "/die.ply", opt).value();
  opt.isolate = true;
  MeshLoadInfo info;
  auto r = LoadMesh(dir + "/die.ply", opt, &info);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(info.isolation, "ok");
  EXPECT_EQ(info.format, "ply");
  EXPECT_EQ(r->vertices, direct.vertices);
  EXPECT_EQ(r->triangles, direct.triangles);
  EXPECT_EQ(r->colors, direct.colors);
  EXPECT_EQ(r->uvs, direct.uvs);
  ASSERT_TRUE(r->texture);
  EXPECT_EQ(r->texture->data, direct.texture->data);
  // A rejection inside the child comes back as the same error.
  const std::string bad = Write(dir, "oor.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  auto e = LoadMesh(bad, opt, &info);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(info.isolation, "error");
  EXPECT_EQ(e.status().message(), LoadMesh(bad).status().message());
}

TEST(MeshLoaderIsolationTest, CrashHangAndMemoryBlowUpBecomeErrors) {
  const std::string dir = FixtureDir();
  const std::string path = Write(dir, "tet.off", TetOff());
  MeshLoadOptions opt;
  opt.isolate = true;
  MeshLoadInfo info;

  opt.isolate_test_fault = MeshLoadOptions::IsolationFault::kCrash;
  auto r = LoadMesh(path, opt, &info);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(info.isolation, "crashed");
  EXPECT_NE(r.status().message().find("signal 11"), std::string::npos) << r.status().message();
  EXPECT_EQ(r.status().message().rfind(path, 0), 0u);

  opt.isolate_test_fault = MeshLoadOptions::IsolationFault::kHang;
  opt.isolate_timeout_s = 0.5;
  r = LoadMesh(path, opt, &info);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(info.isolation, "timeout");
  EXPECT_NE(r.status().message().find("timed out after 0.5 s"), std::string::npos) << r.status().message();

#if !defined(__SANITIZE_ADDRESS__)
  opt.isolate_test_fault = MeshLoadOptions::IsolationFault::kExhaustMemory;
  opt.isolate_timeout_s = 30;
  opt.isolate_memory_mb = 256;
  r = LoadMesh(path, opt, &info);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(info.isolation, "out_of_memory");
  EXPECT_NE(r.status().message().find("limit 256 MB"), std::string::npos) << r.status().message();
#endif

  // The process is still fine: a normal isolated load works afterwards.
  opt = {};
  opt.isolate = true;
  EXPECT_TRUE(LoadMesh(path, opt).ok());
}

}  // namespace
}  // namespace perceptbench
