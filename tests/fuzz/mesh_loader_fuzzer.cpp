// libFuzzer target over perceptbench::LoadMesh: the whole wrapper (extension allow-list, size cap, byte-level
// pre-screen, assimp with the G2 post-processing flags, merge and post-checks), not bare assimp.
//
// Input layout: byte 0 picks the extension (byte % 6 -> obj ply stl off gltf glb; bit 7 -> kAuto units), the
// rest is written to a temp file with that extension and loaded. Beyond "no crash, no hang, no OOM" the target
// checks the loader's contract: a returned mesh is valid, non-empty, finite and within the size limits, and an
// error message starts with the file path.
//
// Seeds: when PB_FUZZ_CORPUS names a folder, LLVMFuzzerInitialize writes a seed corpus there (a tetrahedron in
// every format, small procedural models as binary and ASCII PLY, OBJ and STL) before libFuzzer reads it.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "tests/datasets/mesh_io/mesh_fixtures.h"

namespace {

namespace fs = std::filesystem;
using namespace perceptbench;                             // NOLINT
using namespace perceptbench::test_util::mesh_fixtures;  // NOLINT

const char* const kExtensions[6] = {"obj", "ply", "stl", "off", "gltf", "glb"};
std::string g_dir;  // per-process scratch folder for the input file

void Cleanup() {
  std::error_code ec;
  if (!g_dir.empty()) fs::remove_all(g_dir, ec);
}

void WriteSeed(const std::string& corpus, const std::string& name, const char* ext, const std::string& bytes) {
  int index = 0;
  for (int i = 0; i < 6; ++i) {
    if (std::string(ext) == kExtensions[i]) index = i;
  }
  std::ofstream(corpus + "/" + name, std::ios::binary) << static_cast<char>(index) << bytes;
}

void WriteSeeds(const std::string& corpus) {
  fs::create_directories(corpus);
  WriteSeed(corpus, "tet_obj", "obj", TetObj());
  WriteSeed(corpus, "tet_ply", "ply", TetPlyAscii());
  WriteSeed(corpus, "tet_stl", "stl", TetStlBinary());
  WriteSeed(corpus, "tet_off", "off", TetOff());
  WriteSeed(corpus, "tet_gltf", "gltf", TetGltf());
  WriteSeed(corpus, "tet_glb", "glb", TetGlb());
  for (const char* category : {"box", "die", "cone"}) {
    const CadModel m = procedural::MakeCadModel(category, 1, 1).value();
    for (auto enc : {PlyEncoding::kBinaryLittleEndian, PlyEncoding::kAscii}) {
      const std::string tmp = g_dir + "/seed.ply";
      if (!SaveMeshPly(*m.mesh, tmp, enc).ok()) continue;
      WriteSeed(corpus, std::string(category) + (enc == PlyEncoding::kAscii ? "_ascii_ply" : "_bin_ply"), "ply",
                ReadFile(tmp).value());
    }
    WriteSeed(corpus, std::string(category) + "_obj", "obj", ToObj(*m.mesh));
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pb_mesh_fuzz_XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror("mkdtemp");
    std::abort();
  }
  g_dir = pattern;
  std::atexit(Cleanup);
  if (const char* corpus = std::getenv("PB_FUZZ_CORPUS"); corpus && *corpus) WriteSeeds(corpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string path = g_dir + "/input." + kExtensions[data[0] % 6];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  MeshLoadOptions options;
  options.max_file_bytes = 1 << 20;
  options.max_triangles = 1 << 20;
  options.units = (data[0] & 0x80) ? MeshUnits::kAuto : MeshUnits::kFixedScale;
  const Result<Mesh> r = LoadMesh(path, options);
  if (r.ok()) {
    const Mesh& m = *r;
    if (!m.Validate().ok() || m.triangles.empty()) __builtin_trap();
    const Eigen::Vector3f sides = m.Bounds().sizes();
    if (!sides.allFinite() || sides.maxCoeff() > options.max_extent_m || sides.maxCoeff() < options.min_extent_m) {
      __builtin_trap();
    }
    if (static_cast<int64_t>(m.triangles.size()) > options.max_triangles) __builtin_trap();
  } else if (r.status().message().rfind(path, 0) != 0) {
    __builtin_trap();  // every error names the file
  }
  return 0;
}
