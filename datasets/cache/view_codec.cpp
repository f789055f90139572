#include "datasets/cache/view_codec.h"

#include <zstd.h>

#include <cstring>
#include <memory>

#include "datasets/core/check.h"

namespace perceptbench {
namespace {

constexpr char kMagic[4] = {'P', 'B', 'R', 'V'};
constexpr uint32_t kVersionRaw = 1;         // read only
constexpr uint32_t kVersionCompressed = 2;  // written
// zstd's default level. Criterion: encoding must stay well below the cost of the render it saves;
// zstd's higher levels trade several times the encode time for a few per cent of bytes.
constexpr int kZstdLevel = 3;
// Bound on one image dimension (a 64k x 64k image is far beyond any render we make).
constexpr int32_t kMaxDim = 1 << 16;

template <typename T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// The bytes of `n` elements of `size` bytes, regrouped by byte position (and back).
std::string ToPlanes(const char* raw, size_t n, size_t size) {
  std::string planes(n * size, '\0');
  for (size_t i = 0; i < n; ++i) {
    for (size_t b = 0; b < size; ++b) planes[b * n + i] = raw[i * size + b];
  }
  return planes;
}

void FromPlanes(std::string_view planes, size_t n, size_t size, char* raw) {
  for (size_t i = 0; i < n; ++i) {
    for (size_t b = 0; b < size; ++b) raw[i * size + b] = planes[b * n + i];
  }
}

template <typename T>
void PutImage(std::string* out, const Image<T>& im) {
  Put<int32_t>(out, im.width);
  Put<int32_t>(out, im.height);
  Put<int32_t>(out, im.channels);
  const std::string planes = ToPlanes(reinterpret_cast<const char*>(im.data.data()), im.data.size(), sizeof(T));
  // One compression context per thread (workers encode concurrently); frames carry a checksum, so a
  // damaged frame is an error on decode rather than different pixels.
  static thread_local std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  PB_CHECK(context != nullptr) << "zstd: cannot allocate a compression context";
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_checksumFlag, 1);
  std::string packed(ZSTD_compressBound(planes.size()), '\0');
  const size_t n = ZSTD_compress2(context.get(), packed.data(), packed.size(), planes.data(), planes.size());
  PB_CHECK(!ZSTD_isError(n)) << "zstd: " << ZSTD_getErrorName(n);  // only a too small buffer fails; the bound is exact
  Put<uint64_t>(out, n);
  out->append(packed.data(), n);
}

class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  template <typename T>
  bool Get(T* v) {
    if (b_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  template <typename T>
  Status GetImage(const char* name, Image<T>* im, bool compressed) {
    int32_t w, h, c;
    if (!Get(&w) || !Get(&h) || !Get(&c)) return InvalidInput(std::string("rendered view: truncated ") + name + " header");
    if (w < 0 || h < 0 || c < 0 || w > kMaxDim || h > kMaxDim || c > 16) {
      return InvalidInput(std::string("rendered view: bad ") + name + " size " + std::to_string(w) + "x" +
                          std::to_string(h) + "x" + std::to_string(c));
    }
    const size_t n = size_t(w) * size_t(h) * size_t(c);
    if (n != 0 && (w == 0 || h == 0 || c == 0)) return InvalidInput(std::string("rendered view: bad ") + name);
    im->width = w;
    im->height = h;
    im->channels = c;
    im->data.resize(n);
    if (!compressed) {
      if ((b_.size() - pos_) / sizeof(T) < n) return InvalidInput(std::string("rendered view: truncated ") + name);
      std::memcpy(im->data.data(), b_.data() + pos_, n * sizeof(T));
      pos_ += n * sizeof(T);
      return Status::Ok();
    }
    uint64_t packed = 0;
    if (!Get(&packed) || b_.size() - pos_ < packed) return InvalidInput(std::string("rendered view: truncated ") + name);
    const std::string_view frame = b_.substr(pos_, packed);
    pos_ += packed;
    if (ZSTD_getFrameContentSize(frame.data(), frame.size()) != n * sizeof(T)) {
      return InvalidInput(std::string("rendered view: ") + name + " frame does not hold " + std::to_string(n) + " elements");
    }
    std::string planes(n * sizeof(T), '\0');
    const size_t got = ZSTD_decompress(planes.data(), planes.size(), frame.data(), frame.size());
    if (ZSTD_isError(got) || got != planes.size()) return InvalidInput(std::string("rendered view: corrupt ") + name + " data");
    FromPlanes(planes, n, sizeof(T), reinterpret_cast<char*>(im->data.data()));
    return Status::Ok();
  }
  bool AtEnd() const { return pos_ == b_.size(); }

 private:
  std::string_view b_;
  size_t pos_ = 0;
};

}  // namespace

std::string SerializeRenderedView(const RenderedView& v) {
  std::string out;
  out.append(kMagic, 4);
  Put<uint32_t>(&out, kVersionCompressed);
  Put<int32_t>(&out, v.intrinsics.width);
  Put<int32_t>(&out, v.intrinsics.height);
  Put<double>(&out, v.intrinsics.fx);
  Put<double>(&out, v.intrinsics.fy);
  Put<double>(&out, v.intrinsics.cx);
  Put<double>(&out, v.intrinsics.cy);
  const Eigen::Matrix4d M = v.T_world_cam.matrix();
  out.append(reinterpret_cast<const char*>(M.data()), 16 * sizeof(double));
  PutImage(&out, v.depth);
  PutImage(&out, v.rgb);
  PutImage(&out, v.mask);
  PutImage(&out, v.normals);
  return out;
}

Result<RenderedView> DeserializeRenderedView(std::string_view bytes) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    return InvalidInput("rendered view: bad magic (not a serialized RenderedView)");
  }
  Reader r(bytes.substr(4));
  uint32_t version = 0;
  r.Get(&version);
  if (version != kVersionRaw && version != kVersionCompressed) {
    return InvalidInput("rendered view: unsupported version " + std::to_string(version));
  }
  const bool compressed = version == kVersionCompressed;
  RenderedView v;
  int32_t w, h;
  if (!r.Get(&w) || !r.Get(&h) || !r.Get(&v.intrinsics.fx) || !r.Get(&v.intrinsics.fy) ||
      !r.Get(&v.intrinsics.cx) || !r.Get(&v.intrinsics.cy)) {
    return InvalidInput("rendered view: truncated intrinsics");
  }
  v.intrinsics.width = w;
  v.intrinsics.height = h;
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    if (!r.Get(M.data() + i)) return InvalidInput("rendered view: truncated pose");
  }
  v.T_world_cam.matrix() = M;
  PB_RETURN_IF_ERROR(r.GetImage("depth", &v.depth, compressed));
  PB_RETURN_IF_ERROR(r.GetImage("rgb", &v.rgb, compressed));
  PB_RETURN_IF_ERROR(r.GetImage("mask", &v.mask, compressed));
  PB_RETURN_IF_ERROR(r.GetImage("normals", &v.normals, compressed));
  if (!r.AtEnd()) return InvalidInput("rendered view: trailing bytes");
  return v;
}

}  // namespace perceptbench
