#include "datasets/mesh_io/mesh_loader.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <unistd.h>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_files.h"
#include "datasets/core/sha256.h"
#include "datasets/mesh_io/isolated_call.h"
#include "datasets/mesh_io/ply_ascii.h"
#include "datasets/mesh_io/prescreen.h"
#include "datasets/procedural/mesh_ops.h"

// Debian's libassimp 5.2 is built with ASSIMP_BUILD_DEBUG, so its internal ai_assert() checks call
// Assimp::aiAssertViolation, which aborts the process (seen on truncated OBJ files: TriangulateProcess.cpp
// "numOut != pMesh->mNumFaces"). Every call site in libassimp goes through the PLT, so this definition in the
// executable interposes the library's and turns the abort into a C++ exception that LoadMesh catches and
// reports as a malformed file. Process-wide: any assimp user in the process gets exceptions instead of aborts.
namespace Assimp {
void aiAssertViolation(const char* failed_expression, const char* file, int line) {
  throw std::runtime_error(std::string("assimp internal check failed: ") + failed_expression + " (" + file + ":" +
                           std::to_string(line) + ")");
}
}  // namespace Assimp

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "binary PLY writing assumes a little-endian host");

constexpr int kMaxNodeDepth = 64;
constexpr size_t kMaxMeshInstances = 100000;
const Eigen::Vector3f kFallbackColor(0.7f, 0.7f, 0.7f);

std::string LowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string JoinNames(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string FormatDouble(double x, int precision = 6) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), x, std::chars_format::general, precision);
  return std::string(buf, res.ptr);
}

float SrgbToLinear(uint8_t c) {
  const double s = c / 255.0;
  return static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
}

// 8-bit BGR OpenCV image (IMREAD_COLOR) to the data model's RGB image. A plain loop rather than cv::cvtColor,
// whose parallel_for_ would wait for OpenCV's worker threads, which do not exist in an isolated (forked) child.
std::shared_ptr<RgbImage> ToRgbImage(const cv::Mat& bgr) {
  auto img = std::make_shared<RgbImage>(bgr.cols, bgr.rows, 3);
  for (int r = 0; r < bgr.rows; ++r) {
    const uint8_t* src = bgr.ptr<uint8_t>(r);
    uint8_t* dst = &img->data[size_t(r) * bgr.cols * 3];
    for (int c = 0; c < bgr.cols; ++c) {
      dst[3 * c] = src[3 * c + 2];
      dst[3 * c + 1] = src[3 * c + 1];
      dst[3 * c + 2] = src[3 * c];
    }
  }
  return img;
}

// Loads one material texture (external file or embedded); null with `*problem` saying why when it cannot
// be used (missing, empty, undecodable, over max_texture_pixels).
std::shared_ptr<RgbImage> LoadTexture(const aiScene* scene, const std::string& ref, const std::string& dir,
                                      const MeshLoadOptions& options, std::string* label, std::string* problem) {
  const auto [embedded, index] = scene->GetEmbeddedTextureAndIndex(ref.c_str());
  cv::Mat bgr;
  if (embedded != nullptr) {
    *label = "<embedded " + std::to_string(index) + ">";
    if (embedded->mHeight == 0) {  // compressed (PNG, JPEG, ...): mWidth bytes
      const cv::Mat buf(1, static_cast<int>(embedded->mWidth), CV_8UC1, embedded->pcData);
      if (embedded->mWidth > 0) bgr = cv::imdecode(buf, cv::IMREAD_COLOR);
    } else if (int64_t(embedded->mWidth) * embedded->mHeight <= options.max_texture_pixels) {
      bgr.create(static_cast<int>(embedded->mHeight), static_cast<int>(embedded->mWidth), CV_8UC3);
      for (unsigned y = 0; y < embedded->mHeight; ++y) {
        for (unsigned x = 0; x < embedded->mWidth; ++x) {
          const aiTexel& t = embedded->pcData[size_t(y) * embedded->mWidth + x];
          bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(t.b, t.g, t.r);
        }
      }
    } else {
      *problem = "texture " + *label + " (" + std::to_string(embedded->mWidth) + "x" +
                 std::to_string(embedded->mHeight) + ") exceeds max_texture_pixels";
      return nullptr;
    }
  } else {
    std::string rel = ref;
    std::replace(rel.begin(), rel.end(), '\\', '/');
    const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(dir) / rel;
    *label = p.string();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      *problem = "texture '" + p.string() + "' not found";
      return nullptr;
    }
    if (fs::file_size(p, ec) == 0 && !ec) {
      *problem = "texture '" + p.string() + "' is an empty file (0 bytes)";
      return nullptr;
    }
    bgr = cv::imread(p.string(), cv::IMREAD_COLOR);
  }
  if (bgr.empty()) {
    *problem = "texture " + *label + " could not be decoded";
    return nullptr;
  }
  if (int64_t(bgr.cols) * bgr.rows > options.max_texture_pixels) {
    *problem = "texture " + *label + " (" + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
               ") exceeds max_texture_pixels";
    return nullptr;
  }
  return ToRgbImage(bgr);
}

// Texture colour at a uv (OpenGL convention, wrapped), nearest texel, as linear RGB.
Eigen::Vector3f SampleTexture(const RgbImage& img, const Eigen::Vector2f& uv) {
  const double u = uv.x() - std::floor(uv.x()), v = uv.y() - std::floor(uv.y());
  const int col = std::clamp(static_cast<int>(u * img.width), 0, img.width - 1);
  const int row = std::clamp(static_cast<int>((1.0 - v) * img.height), 0, img.height - 1);
  return {SrgbToLinear(img.at(col, row, 0)), SrgbToLinear(img.at(col, row, 1)), SrgbToLinear(img.at(col, row, 2))};
}

// Lets assimp open only regular files no larger than the cap, read-only (an OBJ's "mtllib /dev/stdin" or a
// glTF buffer naming a FIFO or a device would otherwise block or stream forever).
class RegularFileIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit RegularFileIOSystem(int64_t max_bytes) : max_bytes_(max_bytes) {}
  /// Serves `bytes` in place of the file at `path` (the main file rewritten before import).
  void Substitute(std::string path, std::string bytes) {
    substitute_path_ = std::move(path);
    substitute_bytes_ = std::move(bytes);
  }
  bool Exists(const char* file) const override { return IsSubstitute(file) || Allowed(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (mode == nullptr || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
    if (IsSubstitute(file)) {
      return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(substitute_bytes_.data()),
                                        substitute_bytes_.size(), /*own=*/false);
    }
    if (!Allowed(file)) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }

 private:
  bool Allowed(const char* file) const {
    std::error_code ec;
    if (file == nullptr || !fs::is_regular_file(file, ec)) return false;
    const uintmax_t size = fs::file_size(file, ec);
    return !ec && size <= static_cast<uintmax_t>(max_bytes_);
  }
  bool IsSubstitute(const char* file) const { return file != nullptr && !substitute_path_.empty() && substitute_path_ == file; }
  int64_t max_bytes_;
  std::string substitute_path_, substitute_bytes_;
};

// Merges vertices whose position, normal, colour, uv and texture are all bitwise equal (importers such as
// OBJ's emit one vertex per face corner).
void WeldIdenticalVertices(Mesh& m, std::vector<Eigen::Vector2f>* uvs, std::vector<const RgbImage*>* tex) {
  using Key = std::tuple<std::array<float, 11>, const RgbImage*>;
  std::map<Key, int> index;
  std::vector<int> remap(m.vertices.size());
  Mesh out;
  std::vector<Eigen::Vector2f> out_uvs;
  std::vector<const RgbImage*> out_tex;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    std::array<float, 11> a;
    for (int k = 0; k < 3; ++k) {
      a[k] = m.vertices[i][k];
      a[3 + k] = m.normals[i][k];
      a[6 + k] = m.colors[i][k];
    }
    a[9] = (*uvs)[i].x();
    a[10] = (*uvs)[i].y();
    auto [it, inserted] = index.emplace(Key(a, (*tex)[i]), static_cast<int>(out.vertices.size()));
    if (inserted) {
      out.vertices.push_back(m.vertices[i]);
      out.normals.push_back(m.normals[i]);
      out.colors.push_back(m.colors[i]);
      out_uvs.push_back((*uvs)[i]);
      out_tex.push_back((*tex)[i]);
    }
    remap[i] = it->second;
  }
  for (auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) t[k] = remap[t[k]];
  }
  m.vertices = std::move(out.vertices);
  m.normals = std::move(out.normals);
  m.colors = std::move(out.colors);
  *uvs = std::move(out_uvs);
  *tex = std::move(out_tex);
}

struct Instance {
  const aiMesh* mesh;
  aiMatrix4x4 transform;
};

Status CollectInstances(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, int depth,
                        std::vector<Instance>* out) {
  if (depth > kMaxNodeDepth) return InvalidInput("scene graph is deeper than " + std::to_string(kMaxNodeDepth));
  const aiMatrix4x4 t = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const unsigned m = node->mMeshes[i];
    if (m >= scene->mNumMeshes) return InvalidInput("node references mesh " + std::to_string(m) + " out of range");
    if (out->size() >= kMaxMeshInstances) {
      return InvalidInput("scene has more than " + std::to_string(kMaxMeshInstances) + " mesh instances");
    }
    out->push_back({scene->mMeshes[m], t});
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    PB_RETURN_IF_ERROR(CollectInstances(scene, node->mChildren[c], t, depth + 1, out));
  }
  return Status::Ok();
}

// The path-free part of LoadMesh; the caller prefixes the path to every message.
// A warning per material library an OBJ names ("mtllib NAME", the rest of the line as assimp reads it)
// that is not a file beside it: assimp then reads the mesh without its materials, in the default grey.
void WarnMissingMaterialLibraries(const std::string& obj_bytes, const std::string& dir, std::vector<std::string>* warnings) {
  std::istringstream lines(obj_bytes);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 6, "mtllib") != 0) continue;
    const size_t name_start = line.find_first_not_of(" \t", start + 6);
    if (name_start == std::string::npos || name_start == start + 6) continue;
    const size_t name_end = line.find_last_not_of(" \t\r");
    std::string name = line.substr(name_start, name_end + 1 - name_start);
    std::replace(name.begin(), name.end(), '\\', '/');
    const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : fs::path(dir) / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) continue;
    warnings->push_back("material library '" + p.string() + "' (mtllib) not found; its materials and textures are " +
                        "missing and the mesh is read in the default grey");
  }
}

Result<Mesh> LoadMeshImpl(const std::string& path, const MeshLoadOptions& options, MeshLoadInfo* info) {
  const std::string ext = LowerExtension(path);
  info->format = ext;
  const auto supported = SupportedMeshExtensions();
  if (std::find(supported.begin(), supported.end(), ext) == supported.end()) {
    return InvalidInput("unsupported mesh extension '" + ext + "'; supported: " + JoinNames(supported));
  }
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return NotFound("no such file");
  if (!fs::is_regular_file(st)) return InvalidInput("not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return IoError("cannot stat: " + ec.message());
  if (size == 0) return InvalidInput("empty file");
  if (size > static_cast<uintmax_t>(options.max_file_bytes)) {
    return InvalidInput("file has " + std::to_string(size) + " bytes, over max_file_bytes (" +
                        std::to_string(options.max_file_bytes) + ")");
  }
  PB_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  const std::string dir = fs::path(path).parent_path().string();
  PB_RETURN_IF_ERROR(mesh_io_internal::PrescreenMeshBytes(bytes, ext, dir.empty() ? "." : dir, options.max_file_bytes));
  if (ext == "obj") WarnMissingMaterialLibraries(bytes, dir.empty() ? "." : dir, &info->warnings);

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Keep tiny but valid triangles (scanned models in metres have many below 1e-6 m^2); FindDegenerates still
  // turns triangles with repeated vertices into lines/points, which SortByPType then removes.
  importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
  auto* io = new RegularFileIOSystem(options.max_file_bytes);
  importer.SetIOHandler(io);  // the importer owns it
  if (ext == "ply" && mesh_io_internal::AssimpMisreadsBinaryPly(bytes)) {
    PB_ASSIGN_OR_RETURN(std::string ascii, mesh_io_internal::BinaryPlyToAscii(bytes));
    io->Substitute(path, std::move(ascii));
  }
  // JoinIdenticalVertices runs as a second step, and only on colourless scenes: assimp 5.2's JoinVertices
  // compares vertex colours only when a mesh has more than one colour channel, so with the usual single
  // channel it merges vertices that differ only in colour and smears colour seams. Coloured scenes are
  // welded below on exact equality of every attribute instead.
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_FindInvalidData | aiProcess_FindDegenerates |
                         aiProcess_SortByPType | aiProcess_Triangulate;
  const aiScene* scene = nullptr;
  bool weld_ourselves = false;
  try {
    scene = importer.ReadFile(path, flags);
    if (scene == nullptr) return InvalidInput(std::string("assimp rejected the file: ") + importer.GetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) return InvalidInput("assimp flagged the scene incomplete");
    if (scene->mFlags & AI_SCENE_FLAGS_VALIDATION_WARNING) {
      info->warnings.push_back("assimp ValidateDataStructure issued warnings");
    }
    if (scene->mNumMeshes == 0) return InvalidInput("no triangle meshes (empty, or points and lines only)");
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) weld_ourselves = weld_ourselves || scene->mMeshes[i]->HasVertexColors(0);
    if (!weld_ourselves) {
      scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
      if (scene == nullptr) return InvalidInput(std::string("assimp JoinIdenticalVertices failed: ") + importer.GetErrorString());
    }
  } catch (const std::exception& e) {
    return InvalidInput(std::string("assimp failed: ") + e.what());
  } catch (...) {
    return InvalidInput("assimp failed with an unknown exception");
  }

  std::vector<Instance> instances;
  if (scene->mRootNode != nullptr) {
    PB_RETURN_IF_ERROR(CollectInstances(scene, scene->mRootNode, aiMatrix4x4(), 0, &instances));
  } else {
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) instances.push_back({scene->mMeshes[i], aiMatrix4x4()});
  }
  int64_t total_faces = 0;
  for (const auto& inst : instances) total_faces += inst.mesh->mNumFaces;
  if (total_faces == 0) return InvalidInput("no triangles");
  if (total_faces > options.max_triangles) {
    return InvalidInput(std::to_string(total_faces) + " triangles, over max_triangles (" +
                        std::to_string(options.max_triangles) + ")");
  }

  // Merge.
  Mesh out;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<const RgbImage*> vertex_texture;  // per vertex: its mesh's texture (may be null)
  std::map<std::string, std::shared_ptr<RgbImage>> texture_cache;
  std::map<const RgbImage*, std::string> texture_label;
  bool all_normals = true;
  size_t skipped_faces = 0;
  for (const auto& inst : instances) {
    const aiMesh* m = inst.mesh;
    if (m->mNumVertices == 0 || m->mNumFaces == 0) continue;
    const aiMaterial* mat = m->mMaterialIndex < scene->mNumMaterials ? scene->mMaterials[m->mMaterialIndex] : nullptr;
    Eigen::Vector3f diffuse = kFallbackColor;
    aiColor4D c;
    if (mat && (mat->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || mat->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)) {
      diffuse = Eigen::Vector3f(c.r, c.g, c.b);
    }
    if (!diffuse.allFinite()) diffuse = kFallbackColor;
    diffuse = diffuse.cwiseMax(0.0f).cwiseMin(1.0f);
    std::shared_ptr<RgbImage> tex;
    aiString tex_path;
    if (options.load_texture && mat &&
        (mat->GetTexture(aiTextureType_BASE_COLOR, 0, &tex_path) == AI_SUCCESS ||
         mat->GetTexture(aiTextureType_DIFFUSE, 0, &tex_path) == AI_SUCCESS)) {
      const std::string ref = tex_path.C_Str();
      std::string problem;
      auto it = texture_cache.find(ref);
      if (!m->HasTextureCoords(0)) {
        problem = "the material names texture '" + ref + "' but the mesh has no texture coordinates (UVs)";
      } else if (it == texture_cache.end()) {
        std::string label;
        auto loaded = LoadTexture(scene, ref, dir.empty() ? "." : dir, options, &label, &problem);
        it = texture_cache.emplace(ref, loaded).first;
        if (loaded) texture_label[loaded.get()] = label;
      }
      if (!problem.empty()) {
        if (options.texture_fallback == TextureFallback::kError) return InvalidInput(problem);
        info->warnings.push_back(problem + "; using the diffuse colour");
      }
      if (m->HasTextureCoords(0)) tex = it->second;
    }
    const aiMatrix4x4& T = inst.transform;
    Eigen::Matrix4d t4;
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) t4(r, k) = T[r][k];
    }
    const Eigen::Matrix3d lin = t4.topLeftCorner<3, 3>();
    const Eigen::Matrix3d normal_matrix = lin.inverse().transpose();
    const bool mirror = lin.determinant() < 0;
    const int base = static_cast<int>(out.vertices.size());
    all_normals = all_normals && m->HasNormals();
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      const aiVector3D& p = m->mVertices[i];
      const Eigen::Vector4d q = t4 * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      out.vertices.emplace_back(q.head<3>().cast<float>());
      if (m->HasNormals()) {
        const aiVector3D& n = m->mNormals[i];
        out.normals.emplace_back((normal_matrix * Eigen::Vector3d(n.x, n.y, n.z)).normalized().cast<float>());
      } else {
        out.normals.emplace_back(Eigen::Vector3f::Zero());
      }
      Eigen::Vector3f col = diffuse;
      if (m->HasVertexColors(0)) {
        const aiColor4D& vc = m->mColors[0][i];
        col = Eigen::Vector3f(vc.r, vc.g, vc.b);
        if (!col.allFinite()) col = diffuse;
        col = col.cwiseMax(0.0f).cwiseMin(1.0f);
      }
      Eigen::Vector2f uv = Eigen::Vector2f::Zero();
      if (m->HasTextureCoords(0)) uv = Eigen::Vector2f(m->mTextureCoords[0][i].x, m->mTextureCoords[0][i].y);
      if (!uv.allFinite()) uv.setZero();
      if (tex) col = SampleTexture(*tex, uv);
      out.colors.push_back(col);
      uvs.push_back(uv);
      vertex_texture.push_back(tex.get());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_faces;
        continue;
      }
      Eigen::Vector3i tri;
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        ok = ok && face.mIndices[k] < m->mNumVertices;
        tri[k] = base + static_cast<int>(face.mIndices[k]);
      }
      if (!ok) return InvalidInput("face index out of range after import");
      if (mirror) std::swap(tri[1], tri[2]);
      out.triangles.push_back(tri);
    }
    ++info->source_meshes;
  }
  if (skipped_faces > 0) info->warnings.push_back(std::to_string(skipped_faces) + " non-triangle faces ignored");
  if (out.triangles.empty()) return InvalidInput("no triangles");

  // Finite vertices, then units, then the bounding-box checks.
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    if (!out.vertices[i].allFinite()) return InvalidInput("vertex " + std::to_string(i) + " is not finite");
  }
  Eigen::AlignedBox3d box;
  for (const auto& v : out.vertices) box.extend(v.cast<double>());
  const double largest_file_units = box.sizes().maxCoeff();
  double scale = options.unit_scale_m;
  if (options.units == MeshUnits::kAuto) scale = largest_file_units > options.auto_mm_threshold ? 0.001 : 1.0;
  info->unit_scale_m = scale;
  if (scale != 1.0) {
    for (auto& v : out.vertices) v = (v.cast<double>() * scale).cast<float>();
  }
  Eigen::Vector3d sides = box.sizes() * scale;
  std::sort(sides.data(), sides.data() + 3);
  if (!(sides[2] <= options.max_extent_m)) {
    return InvalidInput("bounding box is " + FormatDouble(sides[2]) + " m across, over max_extent_m (" +
                        FormatDouble(options.max_extent_m) + "); wrong units?");
  }
  if (sides[2] < options.min_extent_m) {
    return InvalidInput("degenerate bounding box: largest side " + FormatDouble(sides[2]) + " m");
  }
  if (sides[1] < options.min_extent_m * 1e-3) {
    return InvalidInput("degenerate bounding box: all vertices lie on a line");
  }

  // Normals: the file's when every mesh had them and they are finite, else area-weighted.
  bool normals_ok = all_normals;
  for (const auto& n : out.normals) normals_ok = normals_ok && n.allFinite() && n.squaredNorm() > 0.5f;
  info->normals_from_file = normals_ok;
  if (!normals_ok) out.ComputeVertexNormals();

  if (weld_ourselves) WeldIdenticalVertices(out, &uvs, &vertex_texture);

  // One texture for the whole mesh, or none (colours stay baked from the textures).
  const RgbImage* single = vertex_texture.empty() ? nullptr : vertex_texture[0];
  const bool uniform = std::all_of(vertex_texture.begin(), vertex_texture.end(), [&](const RgbImage* t) { return t == single; });
  if (single != nullptr && uniform) {
    for (const auto& [key, img] : texture_cache) {
      if (img.get() == single) out.texture = img;
    }
    out.uvs = std::move(uvs);
    info->texture = texture_label[single];
  } else if (single != nullptr || std::any_of(vertex_texture.begin(), vertex_texture.end(), [](auto* t) { return t; })) {
    info->warnings.push_back("meshes use different textures (or some none): colours baked per vertex, texture dropped");
  }
  PB_RETURN_IF_ERROR(out.Validate());
  return out;
}

// Appends little-endian bytes of a trivially copyable value.
template <typename T>
void Put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}
void PutText(std::string& s, float v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);  // shortest text that round-trips
  s.append(buf, res.ptr);
}

// ---- Result<Mesh> + MeshLoadInfo through the isolation pipe (same binary on both ends: native layout).
class Writer {
 public:
  template <typename T>
  void Pod(const T& v) {
    Put(s_, v);
  }
  void Str(const std::string& v) {
    Pod<uint64_t>(v.size());
    s_ += v;
  }
  template <typename T>
  void Vec(const std::vector<T>& v) {
    Pod<uint64_t>(v.size());
    s_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string Take() { return std::move(s_); }

 private:
  std::string s_;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  template <typename T>
  bool Pod(T* v) {
    if (s_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(v, s_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool Str(std::string* v) {
    uint64_t n = 0;
    if (!Pod(&n) || n > s_.size() - pos_) return false;
    v->assign(s_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <typename T>
  bool Vec(std::vector<T>* v) {
    uint64_t n = 0;
    if (!Pod(&n) || n > (s_.size() - pos_) / sizeof(T)) return false;
    v->resize(n);
    std::memcpy(static_cast<void*>(v->data()), s_.data() + pos_, n * sizeof(T));  // T is trivially copyable data
    pos_ += n * sizeof(T);
    return true;
  }
  bool Done() const { return pos_ == s_.size(); }

 private:
  const std::string& s_;
  size_t pos_ = 0;
};

std::string SerializeLoad(const Result<Mesh>& r, const MeshLoadInfo& info) {
  Writer w;
  w.Pod<uint8_t>(r.ok() ? 1 : 0);
  w.Pod<int32_t>(static_cast<int32_t>(r.status().code()));
  w.Str(r.status().message());
  w.Str(info.format);
  w.Pod(info.unit_scale_m);
  w.Pod<int32_t>(info.source_meshes);
  w.Pod<uint8_t>(info.normals_from_file);
  w.Str(info.texture);
  w.Pod<uint64_t>(info.warnings.size());
  for (const auto& x : info.warnings) w.Str(x);
  if (r.ok()) {
    const Mesh& m = *r;
    w.Vec(m.vertices);
    w.Vec(m.triangles);
    w.Vec(m.normals);
    w.Vec(m.colors);
    w.Vec(m.uvs);
    w.Pod<uint8_t>(m.texture ? 1 : 0);
    if (m.texture) {
      w.Pod<int32_t>(m.texture->width);
      w.Pod<int32_t>(m.texture->height);
      w.Pod<int32_t>(m.texture->channels);
      w.Vec(m.texture->data);
    }
  }
  return w.Take();
}

Result<Mesh> DeserializeLoad(const std::string& bytes, MeshLoadInfo* info) {
  Reader r(bytes);
  uint8_t ok = 0, normals_from_file = 0, has_texture = 0;
  int32_t code = 0, source_meshes = 0;
  uint64_t n_warnings = 0;
  std::string message;
  const Status corrupt = InternalError("isolated loader returned a malformed result");
  if (!r.Pod(&ok) || !r.Pod(&code) || !r.Str(&message) || !r.Str(&info->format) || !r.Pod(&info->unit_scale_m) ||
      !r.Pod(&source_meshes) || !r.Pod(&normals_from_file) || !r.Str(&info->texture) || !r.Pod(&n_warnings) ||
      n_warnings > bytes.size()) {
    return corrupt;
  }
  info->source_meshes = source_meshes;
  info->normals_from_file = normals_from_file != 0;
  info->warnings.resize(n_warnings);
  for (auto& x : info->warnings) {
    if (!r.Str(&x)) return corrupt;
  }
  if (!ok) {
    if (code == 0) return corrupt;
    return Status(static_cast<StatusCode>(code), message);
  }
  Mesh m;
  if (!r.Vec(&m.vertices) || !r.Vec(&m.triangles) || !r.Vec(&m.normals) || !r.Vec(&m.colors) || !r.Vec(&m.uvs) ||
      !r.Pod(&has_texture)) {
    return corrupt;
  }
  if (has_texture) {
    auto tex = std::make_shared<RgbImage>();
    if (!r.Pod(&tex->width) || !r.Pod(&tex->height) || !r.Pod(&tex->channels) || !r.Vec(&tex->data) ||
        tex->data.size() != size_t(tex->width) * tex->height * tex->channels) {
      return corrupt;
    }
    m.texture = std::move(tex);
  }
  if (!r.Done() || !m.Validate().ok()) return corrupt;
  return m;
}

Result<Mesh> LoadMeshIsolated(const std::string& path, const MeshLoadOptions& options, MeshLoadInfo* info) {
  MeshLoadOptions child_options = options;
  child_options.isolate = false;
  const auto fault = options.isolate_test_fault;
  const IsolatedCallResult res = RunIsolated(
      [&]() -> std::string {
        if (fault == MeshLoadOptions::IsolationFault::kCrash) ::raise(SIGSEGV);
        if (fault == MeshLoadOptions::IsolationFault::kHang) {
          for (;;) ::pause();
        }
        if (fault == MeshLoadOptions::IsolationFault::kExhaustMemory) {
          std::vector<std::unique_ptr<char[]>> hog;
          for (;;) {
            hog.emplace_back(new char[64 << 20]);
            std::memset(hog.back().get(), 1, 64 << 20);
          }
        }
        MeshLoadInfo child_info;
        const Result<Mesh> r = LoadMeshImpl(path, child_options, &child_info);
        return SerializeLoad(r, child_info);
      },
      options.isolate_timeout_s, options.isolate_memory_mb);
  using Outcome = IsolatedCallResult::Outcome;
  switch (res.outcome) {
    case Outcome::kOk: {
      Result<Mesh> r = DeserializeLoad(res.payload, info);
      info->isolation = r.ok() ? "ok" : "error";
      return r;
    }
    case Outcome::kCrashed:
      info->isolation = "crashed";
      return InvalidInput("the isolated loader crashed: " + res.detail);
    case Outcome::kTimeout:
      info->isolation = "timeout";
      return InvalidInput("the isolated loader timed out after " + FormatDouble(options.isolate_timeout_s) + " s");
    case Outcome::kOutOfMemory:
      info->isolation = "out_of_memory";
      return InvalidInput("the isolated loader ran out of memory (limit " + std::to_string(options.isolate_memory_mb) +
                          " MB)");
    case Outcome::kFailed:
      break;
  }
  info->isolation = "error";
  return InternalError("isolated load failed: " + res.detail);
}

bool IsSnakeCase(const std::string& s) {
  return !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos;
}

}  // namespace

Status MeshLoadOptions::Validate() const {
  if (!(unit_scale_m > 0) || !std::isfinite(unit_scale_m)) return InvalidInput("unit_scale_m must be positive and finite");
  if (!(auto_mm_threshold > 0)) return InvalidInput("auto_mm_threshold must be positive");
  if (max_file_bytes <= 0) return InvalidInput("max_file_bytes must be positive");
  if (max_triangles <= 0 || max_triangles > (1ll << 31) - 1) return InvalidInput("max_triangles must be in [1, 2^31)");
  if (!(min_extent_m > 0)) return InvalidInput("min_extent_m must be positive");
  if (!(max_extent_m > min_extent_m)) return InvalidInput("max_extent_m must exceed min_extent_m");
  if (max_texture_pixels <= 0) return InvalidInput("max_texture_pixels must be positive");
  if (texture_fallback != TextureFallback::kFlatColour && texture_fallback != TextureFallback::kError) {
    return InvalidInput("texture_fallback must be flat_colour or error");
  }
  if (!(isolate_timeout_s > 0)) return InvalidInput("isolate_timeout_s must be positive");
  return Status::Ok();
}

std::vector<std::string> SupportedMeshExtensions() { return {"glb", "gltf", "obj", "off", "ply", "stl"}; }

Result<Mesh> LoadMesh(const std::string& path, const MeshLoadOptions& options, MeshLoadInfo* info) {
  MeshLoadInfo local;
  MeshLoadInfo* i = info ? info : &local;
  *i = MeshLoadInfo();
  PB_RETURN_IF_ERROR(options.Validate().WithContext(path + ": MeshLoadOptions"));
  Result<Mesh> r = options.isolate ? LoadMeshIsolated(path, options, i) : LoadMeshImpl(path, options, i);
  if (!r.ok()) return r.status().WithContext(path);
  RecordDataFileRead(path);
  if (!i->texture.empty() && i->texture.front() != '<') RecordDataFileRead(i->texture);  // not "<embedded N>"
  return r;
}

Result<CadModel> LoadCadModel(const std::string& path, const std::string& id, const std::string& category,
                              const MeshLoadOptions& options) {
  if (!IsSnakeCase(id)) return InvalidInput(path + ": model id '" + id + "' is not snake_case ([a-z0-9_]+)");
  if (category.empty()) return InvalidInput(path + ": empty category for model '" + id + "'");
  MeshLoadInfo info;
  PB_ASSIGN_OR_RETURN(Mesh mesh, LoadMesh(path, options, &info));
  PB_ASSIGN_OR_RETURN(std::string sha, Sha256File(path));
  CadModel model;
  model.id = id;
  model.category = category;
  const bool closed = procedural::IsClosedManifold(mesh);
  const procedural::MassProperties mp = procedural::ComputeMassProperties(mesh);
  auto& md = model.metadata;
  if (closed && mp.volume_m3 > 0) {
    model.center_of_mass = mp.center_of_mass.cast<float>();
    md["center_of_mass_method"] = "closed_volume";
    md["volume_m3"] = FormatDouble(mp.volume_m3);
  } else {
    model.center_of_mass = procedural::SurfaceCentroid(mesh).cast<float>();
    md["center_of_mass_method"] = "surface_centroid";
  }
  const Eigen::Vector3f size = mesh.Bounds().sizes();
  md["source_file"] = path;
  md["source_sha256"] = sha;
  md["unit_scale_m"] = FormatDouble(info.unit_scale_m);
  md["dimensions_m"] = FormatDouble(size.x(), 5) + " " + FormatDouble(size.y(), 5) + " " + FormatDouble(size.z(), 5);
  md["closed_manifold"] = closed ? "true" : "false";
  if (!info.texture.empty()) md["texture"] = info.texture;
  if (!info.warnings.empty()) {
    std::string w;
    for (const auto& s : info.warnings) w += (w.empty() ? "" : "; ") + s;
    md["load_warnings"] = w;
  }
  model.mesh = std::make_shared<Mesh>(std::move(mesh));
  return model;
}

Status SaveMeshPly(const Mesh& mesh, const std::string& path, PlyEncoding encoding, PlyUnits units) {
  PB_RETURN_IF_ERROR(mesh.Validate().WithContext(path + ": cannot save mesh"));
  const bool binary = encoding == PlyEncoding::kBinaryLittleEndian;
  const bool has_n = !mesh.normals.empty(), has_c = !mesh.colors.empty(), has_uv = !mesh.uvs.empty();
  std::string texture_name;
  if (mesh.texture && !mesh.texture->empty()) {
    const fs::path p(path);
    texture_name = p.stem().string() + "_texture.png";
    const RgbImage& t = *mesh.texture;
    if (t.channels != 3) return InvalidInput(path + ": texture must have 3 channels");
    cv::Mat rgb(t.height, t.width, CV_8UC3, const_cast<uint8_t*>(t.data.data())), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    std::vector<uint8_t> png;
    if (!cv::imencode(".png", bgr, png)) return IoError(path + ": cannot encode the texture as PNG");
    const fs::path tex_path = p.has_parent_path() ? p.parent_path() / texture_name : fs::path(texture_name);
    PB_RETURN_IF_ERROR(WriteFileAtomic(tex_path.string(), std::string_view(reinterpret_cast<const char*>(png.data()), png.size())));
  }
  std::string s;
  s.reserve(64 * mesh.vertices.size() + 16 * mesh.triangles.size() + 512);
  s += "ply\nformat ";
  s += binary ? "binary_little_endian" : "ascii";
  s += " 1.0\ncomment written by perceptbench SaveMeshPly (units: ";
  s += units == PlyUnits::kMillimetres ? "millimetres)\n" : "metres)\n";
  if (!texture_name.empty()) s += "comment TextureFile " + texture_name + "\n";
  s += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  s += "property float x\nproperty float y\nproperty float z\n";
  if (has_n) s += "property float nx\nproperty float ny\nproperty float nz\n";
  if (has_c) s += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (has_uv) s += "property float s\nproperty float t\n";
  s += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  s += "property list uchar int vertex_indices\nend_header\n";
  auto color8 = [](float c) { return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::vector<float> f(mesh.vertices[i].data(), mesh.vertices[i].data() + 3);
    if (has_n) f.insert(f.end(), mesh.normals[i].data(), mesh.normals[i].data() + 3);
    if (binary) {
      for (int k = 0; k < 3; ++k) Put(s, f[k]);
      for (int k = 3; k < static_cast<int>(f.size()); ++k) Put(s, f[k]);
      if (has_c) {
        for (int k = 0; k < 3; ++k) Put(s, color8(mesh.colors[i][k]));
      }
      if (has_uv) {
        Put(s, mesh.uvs[i].x());
        Put(s, mesh.uvs[i].y());
      }
    } else {
      for (size_t k = 0; k < f.size(); ++k) {
        if (k) s += ' ';
        PutText(s, f[k]);
      }
      if (has_c) {
        for (int k = 0; k < 3; ++k) s += " " + std::to_string(color8(mesh.colors[i][k]));
      }
      if (has_uv) {
        s += ' ';
        PutText(s, mesh.uvs[i].x());
        s += ' ';
        PutText(s, mesh.uvs[i].y());
      }
      s += '\n';
    }
  }
  for (const auto& t : mesh.triangles) {
    if (binary) {
      Put(s, static_cast<uint8_t>(3));
      for (int k = 0; k < 3; ++k) Put(s, static_cast<int32_t>(t[k]));
    } else {
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    }
  }
  return WriteFileAtomic(path, s);
}

}  // namespace perceptbench
