// The vocabulary tree file (VocabularyTree::Save / Load). Layout, little-endian (the byte order of the
// x86-64 and AArch64 hosts the harness runs on):
//   char[8]  "PBVOCTRE"            magic
//   uint32   2                     format version (version 1 files, without the idf flag, are read too)
//   int32    branching, depth, kmeans_iterations, scoring_levels
//   uint8    norm, weighting, kind (0 float, 1 binary, 2 8-bit values under L2)
//   uint8    idf_on_db_vectors (0 or 1; absent in version 1, which means 1)
//   int32    columns               floats or bytes per descriptor row
//   int32    num_nodes             then per node: int32 first_child, num_children, depth
//   centres                        num_nodes x columns float32 (kinds 0, 2) or uint8 (kind 1); row 0 unused
//   int32    num_images            then per image: int32 num_words, and num_words x (int32 word, float32 count)
// Leaf and word numbers, weights and norms are derived on load, so they cannot disagree with the tree.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "datasets/core/atomic_file.h"
#include "methods/common/vocabulary_tree.h"

namespace perceptbench {
namespace {

constexpr char kMagic[8] = {'P', 'B', 'V', 'O', 'C', 'T', 'R', 'E'};
constexpr uint32_t kVersion = 2;
constexpr uint32_t kOldestVersion = 1;  // without idf_on_db_vectors

template <class T>
void Put(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Bounds-checked reads from the file's bytes; every failure names the path and what was being read.
class Reader {
 public:
  Reader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}
  template <class T>
  Status Get(T* value, const char* what) {
    PB_RETURN_IF_ERROR(Need(sizeof(T), what));
    std::memcpy(value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return Status::Ok();
  }
  Status GetBytes(void* dst, size_t n, const char* what) {
    PB_RETURN_IF_ERROR(Need(n, what));
    std::memcpy(dst, bytes_.data() + pos_, n);
    pos_ += n;
    return Status::Ok();
  }
  Status Need(size_t n, const char* what) const {
    if (bytes_.size() - pos_ >= n) return Status::Ok();
    return Error(std::string("truncated file (reading ") + what + ")");
  }
  size_t remaining() const { return bytes_.size() - pos_; }
  Status Error(const std::string& what) const {
    return InvalidInput(path_ + ": not a valid vocabulary tree file: " + what + " at byte " + std::to_string(pos_));
  }

 private:
  const std::string& path_;
  const std::string& bytes_;
  size_t pos_ = 0;
};

template <class E>
Status GetEnum(Reader* in, E* value, uint8_t count, const char* what) {
  uint8_t raw = 0;
  PB_RETURN_IF_ERROR(in->Get(&raw, what));
  if (raw >= count) return in->Error(std::string("bad ") + what + " " + std::to_string(raw));
  *value = static_cast<E>(raw);
  return Status::Ok();
}

}  // namespace

// Reads the parts of the file after the params into a tree, checking every size against the bytes left
// before allocating and every node against the tree's structure.
struct VocabularyTreeFile {
  static Status ReadNodes(Reader* in, VocabularyTree* tree);
  static Status ReadImages(Reader* in, VocabularyTree* tree);
};

Status VocabularyTreeFile::ReadNodes(Reader* in, VocabularyTree* tree) {
  int32_t columns = 0, num_nodes = 0;
  PB_RETURN_IF_ERROR(in->Get(&columns, "columns"));
  if (columns < 1 || columns > (1 << 20)) return in->Error("bad column count " + std::to_string(columns));
  tree->columns_ = columns;
  PB_RETURN_IF_ERROR(in->Get(&num_nodes, "node count"));
  if (num_nodes < 1) return in->Error("bad node count " + std::to_string(num_nodes));
  const bool is_float = tree->kind_ != VocabularyTree::DescriptorKind::kBinary;  // float centres
  const uint64_t centre_bytes = uint64_t(num_nodes) * uint64_t(columns) * (is_float ? 4 : 1);
  PB_RETURN_IF_ERROR(in->Need(uint64_t(num_nodes) * 12 + centre_bytes, "nodes and centres"));
  tree->nodes_.resize(size_t(num_nodes));
  std::vector<int> parent(size_t(num_nodes), -1);
  for (int i = 0; i < num_nodes; ++i) {
    VocabularyTree::Node& node = tree->nodes_[i];
    PB_RETURN_IF_ERROR(in->Get(&node.first_child, "node"));
    PB_RETURN_IF_ERROR(in->Get(&node.num_children, "node"));
    PB_RETURN_IF_ERROR(in->Get(&node.depth, "node"));
    const std::string name = "node " + std::to_string(i);
    const int want_depth = i == 0 ? 0 : (parent[i] < 0 ? -1 : tree->nodes_[parent[i]].depth + 1);
    if (want_depth < 0) return in->Error(name + " has no parent");
    if (node.depth != want_depth) return in->Error(name + ": depth " + std::to_string(node.depth));
    if (node.num_children == 0) {
      if (node.first_child != -1) return in->Error(name + ": a leaf with a first child");
      continue;
    }
    if (node.num_children < 2 || node.num_children > tree->params_.branching || node.depth >= tree->params_.depth ||
        node.first_child <= i || node.first_child > num_nodes - node.num_children) {
      return in->Error(name + ": bad children (" + std::to_string(node.first_child) + ", " +
                       std::to_string(node.num_children) + ")");
    }
    for (int c = node.first_child; c < node.first_child + node.num_children; ++c) {
      if (parent[c] != -1) return in->Error("node " + std::to_string(c) + " has two parents");
      parent[c] = i;
    }
  }
  if (is_float) {
    tree->float_centres_.resize(size_t(centre_bytes / 4));
    PB_RETURN_IF_ERROR(in->GetBytes(tree->float_centres_.data(), centre_bytes, "centres"));
    for (float v : tree->float_centres_) {
      if (!std::isfinite(v)) return in->Error("a centre is not finite");
    }
  } else {
    tree->binary_centres_.resize(size_t(centre_bytes));
    PB_RETURN_IF_ERROR(in->GetBytes(tree->binary_centres_.data(), centre_bytes, "centres"));
  }
  return Status::Ok();
}

Status VocabularyTreeFile::ReadImages(Reader* in, VocabularyTree* tree) {
  int32_t num_images = 0;
  PB_RETURN_IF_ERROR(in->Get(&num_images, "image count"));
  if (num_images < 0 || uint64_t(num_images) * 4 > in->remaining()) {
    return in->Error("bad image count " + std::to_string(num_images));
  }
  tree->image_words_.resize(size_t(num_images));
  for (int image = 0; image < num_images; ++image) {
    const std::string name = "image " + std::to_string(image);
    int32_t num_words = 0;
    PB_RETURN_IF_ERROR(in->Get(&num_words, "image"));
    if (num_words < 0) return in->Error(name + ": bad word count " + std::to_string(num_words));
    PB_RETURN_IF_ERROR(in->Need(uint64_t(num_words) * 8, "image words"));
    auto& words = tree->image_words_[image];
    words.resize(size_t(num_words));
    for (size_t i = 0; i < words.size(); ++i) {
      auto& [word, count] = words[i];
      PB_RETURN_IF_ERROR(in->Get(&word, "image words"));
      PB_RETURN_IF_ERROR(in->Get(&count, "image words"));
      const bool increasing = i == 0 || word > words[i - 1].first;
      if (word < 0 || word >= tree->num_words_ || !increasing || !(count > 0) || !std::isfinite(count)) {
        return in->Error(name + ": bad word (" + std::to_string(word) + ", " + std::to_string(count) + ")");
      }
    }
  }
  return Status::Ok();
}

Status VocabularyTree::Save(const std::string& path) const {
  std::string out(kMagic, sizeof(kMagic));
  Put(&out, kVersion);
  for (int32_t v : {params_.branching, params_.depth, params_.kmeans_iterations, params_.scoring_levels}) Put(&out, v);
  Put(&out, static_cast<uint8_t>(params_.norm));
  Put(&out, static_cast<uint8_t>(params_.weighting));
  Put(&out, static_cast<uint8_t>(kind_));
  Put(&out, static_cast<uint8_t>(params_.idf_on_db_vectors ? 1 : 0));
  Put(&out, static_cast<int32_t>(columns_));
  Put(&out, static_cast<int32_t>(nodes_.size()));
  for (const Node& node : nodes_) {
    Put(&out, node.first_child);
    Put(&out, node.num_children);
    Put(&out, node.depth);
  }
  if (kind_ != DescriptorKind::kBinary) {
    out.append(reinterpret_cast<const char*>(float_centres_.data()), float_centres_.size() * sizeof(float));
  } else {
    out.append(reinterpret_cast<const char*>(binary_centres_.data()), binary_centres_.size());
  }
  Put(&out, static_cast<int32_t>(image_words_.size()));
  for (const auto& words : image_words_) {
    Put(&out, static_cast<int32_t>(words.size()));
    for (const auto& [word, count] : words) {
      Put(&out, word);
      Put(&out, count);
    }
  }
  return WriteFileAtomic(path, out).WithContext("VocabularyTree::Save");
}

Result<VocabularyTree> VocabularyTree::Load(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  Reader in(path, bytes);
  char magic[sizeof(kMagic)];
  PB_RETURN_IF_ERROR(in.GetBytes(magic, sizeof(magic), "magic"));
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) return in.Error("no PBVOCTRE magic");
  uint32_t version = 0;
  PB_RETURN_IF_ERROR(in.Get(&version, "version"));
  if (version < kOldestVersion || version > kVersion) {
    return in.Error("format version " + std::to_string(version) + ", this build reads " +
                    std::to_string(kOldestVersion) + " to " + std::to_string(kVersion));
  }
  VocabularyTree tree;
  VocabularyTreeParams& p = tree.params_;
  for (int* field : {&p.branching, &p.depth, &p.kmeans_iterations, &p.scoring_levels}) {
    PB_RETURN_IF_ERROR(in.Get(field, "params"));
  }
  PB_RETURN_IF_ERROR(GetEnum(&in, &p.norm, 2, "norm"));
  PB_RETURN_IF_ERROR(GetEnum(&in, &p.weighting, 2, "weighting"));
  PB_RETURN_IF_ERROR(GetEnum(&in, &tree.kind_, 3, "descriptor kind"));
  if (version >= 2) {
    uint8_t idf_on_db = 0;
    PB_RETURN_IF_ERROR(in.Get(&idf_on_db, "idf_on_db_vectors"));
    if (idf_on_db > 1) return in.Error("idf_on_db_vectors: " + std::to_string(idf_on_db) + " is not 0 or 1");
    p.idf_on_db_vectors = idf_on_db == 1;
  }
  const Status valid = p.Validate();
  if (!valid.ok()) return in.Error("params: " + valid.message());
  PB_RETURN_IF_ERROR(VocabularyTreeFile::ReadNodes(&in, &tree));
  tree.NumberNodes();
  PB_RETURN_IF_ERROR(VocabularyTreeFile::ReadImages(&in, &tree));
  if (in.remaining() != 0) return in.Error(std::to_string(in.remaining()) + " trailing bytes");
  tree.NumberNodes();
  tree.UpdateWeights();
  return tree;
}

}  // namespace perceptbench
