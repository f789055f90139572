#include "datasets/cache/view_codec.h"

#include <cstring>

namespace perceptbench {
namespace {

constexpr char kMagic[4] = {'P', 'B', 'R', 'V'};
constexpr uint32_t kVersion = 1;
// Bound on one image dimension (a 64k x 64k image is far beyond any render we make).
constexpr int32_t kMaxDim = 1 << 16;

template <typename T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <typename T>
void PutImage(std::string* out, const Image<T>& im) {
  Put<int32_t>(out, im.width);
  Put<int32_t>(out, im.height);
  Put<int32_t>(out, im.channels);
  out->append(reinterpret_cast<const char*>(im.data.data()), im.data.size() * sizeof(T));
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
  Status GetImage(const char* name, Image<T>* im) {
    int32_t w, h, c;
    if (!Get(&w) || !Get(&h) || !Get(&c)) return InvalidInput(std::string("rendered view: truncated ") + name + " header");
    if (w < 0 || h < 0 || c < 0 || w > kMaxDim || h > kMaxDim || c > 16) {
      return InvalidInput(std::string("rendered view: bad ") + name + " size " + std::to_string(w) + "x" +
                          std::to_string(h) + "x" + std::to_string(c));
    }
    const size_t n = size_t(w) * size_t(h) * size_t(c);
    if (n != 0 && (w == 0 || h == 0 || c == 0)) return InvalidInput(std::string("rendered view: bad ") + name);
    if ((b_.size() - pos_) / sizeof(T) < n) return InvalidInput(std::string("rendered view: truncated ") + name);
    im->width = w;
    im->height = h;
    im->channels = c;
    im->data.resize(n);
    std::memcpy(im->data.data(), b_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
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
  out.reserve(128 + v.depth.data.size() * 4 + v.rgb.data.size() + v.mask.data.size() * 2 + v.normals.data.size() * 4);
  out.append(kMagic, 4);
  Put<uint32_t>(&out, kVersion);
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
  if (version != kVersion) return InvalidInput("rendered view: unsupported version " + std::to_string(version));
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
  PB_RETURN_IF_ERROR(r.GetImage("depth", &v.depth));
  PB_RETURN_IF_ERROR(r.GetImage("rgb", &v.rgb));
  PB_RETURN_IF_ERROR(r.GetImage("mask", &v.mask));
  PB_RETURN_IF_ERROR(r.GetImage("normals", &v.normals));
  if (!r.AtEnd()) return InvalidInput("rendered view: trailing bytes");
  return v;
}

}  // namespace perceptbench
