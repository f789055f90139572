#include "methods/p14_gng/growing_neural_gas.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::p14 {
namespace {

constexpr long long kMaxCells = 1 << 18;  // grid memory cap (262144 cells)
constexpr double kRenormalizeBelow = 1e-150;  // error scale renormalisation threshold

}  // namespace

GrowingNeuralGas::GrowingNeuralGas(const GngConfig& config, const Eigen::AlignedBox3f& bounds,
                                   double surface_area_hint_m2)
    : config_(config), bounds_(bounds), area_hint_m2_(surface_area_hint_m2) {
  PB_CHECK(!bounds_.isEmpty()) << "GrowingNeuralGas: empty bounds";
  PB_CHECK(area_hint_m2_ > 0.0 && std::isfinite(area_hint_m2_)) << "GrowingNeuralGas: bad area hint";
  RebuildGrid();
}

// ---------------------------------------------------------------------------------------------
// Grid

int GrowingNeuralGas::CellOf(const Eigen::Vector3f& p) const {
  int c[3];
  for (int i = 0; i < 3; ++i) {
    const float rel = (p[i] - bounds_.min()[i]) / cell_size_;
    int k = std::isfinite(rel) ? static_cast<int>(std::floor(rel)) : 0;
    c[i] = std::clamp(k, 0, dims_[i] - 1);
  }
  return c[0] + dims_[0] * (c[1] + dims_[1] * c[2]);
}

void GrowingNeuralGas::GridInsert(int id) {
  Neuron& n = neurons_[id];
  n.cell = CellOf(n.position);
  cells_[n.cell].push_back(id);
}

void GrowingNeuralGas::GridErase(int id) {
  Neuron& n = neurons_[id];
  std::vector<int>& cell = cells_[n.cell];
  const auto it = std::find(cell.begin(), cell.end(), id);
  PB_CHECK(it != cell.end()) << "GrowingNeuralGas: neuron " << id << " missing from its cell";
  *it = cell.back();
  cell.pop_back();
  n.cell = -1;
}

void GrowingNeuralGas::RebuildGrid() {
  const int n = std::max(1, num_alive_);
  // About one neuron per occupied cell on a surface of the hinted area.
  double c = std::sqrt(area_hint_m2_ / n);
  const Eigen::Vector3f extent = bounds_.sizes();
  Eigen::Vector3i dims;
  for (int iter = 0; iter < 200; ++iter) {
    long long total = 1;
    for (int i = 0; i < 3; ++i) {
      dims[i] = std::max(1, static_cast<int>(std::ceil(extent[i] / c)));
      total *= dims[i];
    }
    if (total <= kMaxCells) break;
    c *= 1.25;
  }
  cell_size_ = static_cast<float>(c);
  dims_ = dims;
  cells_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2], {});
  for (int id = 0; id < IdLimit(); ++id) {
    if (neurons_[id].alive) GridInsert(id);
  }
  grid_built_for_ = n;
}

void GrowingNeuralGas::MaybeRebuildGrid() {
  if (num_alive_ == 0) return;
  if (num_alive_ >= 2 * grid_built_for_ || 2 * num_alive_ < grid_built_for_) RebuildGrid();
}

std::pair<int, int> GrowingNeuralGas::NearestTwoLinear(const Eigen::Vector3f& p) const {
  int best1 = -1, best2 = -1;
  float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
  for (int id = 0; id < IdLimit(); ++id) {
    if (!neurons_[id].alive) continue;
    const float d = (neurons_[id].position - p).squaredNorm();
    if (d < d1) {
      best2 = best1;
      d2 = d1;
      best1 = id;
      d1 = d;
    } else if (d < d2) {
      best2 = id;
      d2 = d;
    }
  }
  return {best1, best2};
}

std::pair<int, int> GrowingNeuralGas::NearestTwo(const Eigen::Vector3f& p) const {
  if (!bounds_.contains(p)) return NearestTwoLinear(p);  // rare: a noisy signal outside the box
  Eigen::Vector3i ci;
  for (int i = 0; i < 3; ++i) {
    ci[i] = std::clamp(static_cast<int>(std::floor((p[i] - bounds_.min()[i]) / cell_size_)), 0, dims_[i] - 1);
  }
  int kmax = 0;
  for (int i = 0; i < 3; ++i) kmax = std::max({kmax, ci[i], dims_[i] - 1 - ci[i]});
  int best1 = -1, best2 = -1;
  float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
  auto visit = [&](int x, int y, int z) {
    for (const int id : cells_[x + dims_[0] * (y + dims_[1] * z)]) {
      const float d = (neurons_[id].position - p).squaredNorm();
      if (d < d1) {
        best2 = best1;
        d2 = d1;
        best1 = id;
        d1 = d;
      } else if (d < d2) {
        best2 = id;
        d2 = d;
      }
    }
  };
  for (int k = 0; k <= kmax; ++k) {
    const int z0 = std::max(0, ci[2] - k), z1 = std::min(dims_[2] - 1, ci[2] + k);
    const int y0 = std::max(0, ci[1] - k), y1 = std::min(dims_[1] - 1, ci[1] + k);
    const int x0 = std::max(0, ci[0] - k), x1 = std::min(dims_[0] - 1, ci[0] + k);
    for (int z = z0; z <= z1; ++z) {
      for (int y = y0; y <= y1; ++y) {
        if (std::abs(z - ci[2]) == k || std::abs(y - ci[1]) == k) {
          for (int x = x0; x <= x1; ++x) visit(x, y, z);
        } else {
          if (ci[0] - k >= 0) visit(ci[0] - k, y, z);
          if (ci[0] + k < dims_[0]) visit(ci[0] + k, y, z);
        }
      }
    }
    // Every neuron not visited yet is at least k cells away: distance >= k * cell_size_.
    const float bound = static_cast<float>(k) * cell_size_;
    if (best2 >= 0 && d2 <= bound * bound) break;
  }
  return {best1, best2};
}

// ---------------------------------------------------------------------------------------------
// Neurons and edges

int GrowingNeuralGas::AddNeuron(const Eigen::Vector3f& position, double error) {
  int id;
  if (!free_neurons_.empty()) {
    id = free_neurons_.back();
    free_neurons_.pop_back();
  } else {
    id = IdLimit();
    neurons_.emplace_back();
  }
  Neuron& n = neurons_[id];
  n.position = position;
  n.error = error / error_scale_;
  n.edges.clear();
  n.alive = true;
  ++num_alive_;
  GridInsert(id);
  if (max_error_id_ >= 0 && n.error > neurons_[max_error_id_].error) max_error_id_ = id;
  MaybeRebuildGrid();
  return id;
}

int GrowingNeuralGas::FindEdge(int a, int b) const {
  for (const int eid : neurons_[a].edges) {
    const Edge& e = edges_[eid];
    if (e.a == b || e.b == b) return eid;
  }
  return -1;
}

int GrowingNeuralGas::EdgeAge(int a, int b) const {
  if (!Alive(a) || !Alive(b)) return -1;
  const int eid = FindEdge(a, b);
  return eid < 0 ? -1 : edges_[eid].age;
}

std::vector<int> GrowingNeuralGas::Neighbors(int id) const {
  std::vector<int> out;
  for (const int eid : neurons_[id].edges) out.push_back(edges_[eid].a == id ? edges_[eid].b : edges_[eid].a);
  return out;
}

void GrowingNeuralGas::Connect(int a, int b, int age) {
  PB_CHECK(Alive(a) && Alive(b) && a != b) << "GrowingNeuralGas::Connect(" << a << ", " << b << ")";
  const int existing = FindEdge(a, b);
  if (existing >= 0) {
    edges_[existing].age = age;
    return;
  }
  int eid;
  if (!free_edges_.empty()) {
    eid = free_edges_.back();
    free_edges_.pop_back();
  } else {
    eid = static_cast<int>(edges_.size());
    edges_.emplace_back();
  }
  edges_[eid] = Edge{a, b, age};
  neurons_[a].edges.push_back(eid);
  neurons_[b].edges.push_back(eid);
  ++num_edges_;
}

void GrowingNeuralGas::RemoveEdge(int eid) {
  Edge& e = edges_[eid];
  for (const int end : {e.a, e.b}) {
    std::vector<int>& list = neurons_[end].edges;
    list.erase(std::find(list.begin(), list.end(), eid));  // keeps creation order (deterministic)
  }
  e = Edge{};
  free_edges_.push_back(eid);
  --num_edges_;
}

int GrowingNeuralGas::RemoveNeuron(int id, bool remove_isolated) {
  PB_CHECK(Alive(id)) << "GrowingNeuralGas::RemoveNeuron(" << id << ")";
  std::vector<int> neighbors = Neighbors(id);
  while (!neurons_[id].edges.empty()) RemoveEdge(neurons_[id].edges.back());
  GridErase(id);
  Neuron& n = neurons_[id];
  n.alive = false;
  n.error = 0.0;
  free_neurons_.push_back(id);
  --num_alive_;
  if (max_error_id_ == id) max_error_id_ = -1;
  int removed = 1;
  if (remove_isolated) {
    for (const int nb : neighbors) {
      if (Alive(nb) && neurons_[nb].edges.empty()) removed += RemoveNeuron(nb, false);
    }
  }
  MaybeRebuildGrid();
  return removed;
}

int GrowingNeuralGas::RemoveNeuronsIf(const std::function<bool(const Eigen::Vector3f&)>& pred) {
  std::vector<int> doomed;
  for (int id = 0; id < IdLimit(); ++id) {
    if (neurons_[id].alive && pred(neurons_[id].position)) doomed.push_back(id);
  }
  int removed = 0;
  for (const int id : doomed) {
    if (Alive(id)) removed += RemoveNeuron(id, /*remove_isolated=*/false);
  }
  if (removed > 0) {
    for (int id = 0; id < IdLimit(); ++id) {
      if (neurons_[id].alive && neurons_[id].edges.empty()) removed += RemoveNeuron(id, false);
    }
  }
  return removed;
}

// ---------------------------------------------------------------------------------------------
// Errors

void GrowingNeuralGas::AddError(int id, double real_error) {
  Neuron& n = neurons_[id];
  n.error += real_error / error_scale_;
  if (max_error_id_ >= 0 && id != max_error_id_ && n.error > neurons_[max_error_id_].error) max_error_id_ = id;
}

void GrowingNeuralGas::SetError(int id, double real_error) {
  neurons_[id].error = real_error / error_scale_;
  max_error_id_ = -1;
}

void GrowingNeuralGas::DecayErrors() {
  error_scale_ *= config_.d;
  if (error_scale_ < kRenormalizeBelow) {
    for (Neuron& n : neurons_) n.error *= error_scale_;
    error_scale_ = 1.0;
  }
}

int GrowingNeuralGas::MaxErrorNeuron() const {
  if (max_error_id_ >= 0) return max_error_id_;
  int best = -1;
  for (int id = 0; id < IdLimit(); ++id) {
    if (neurons_[id].alive && (best < 0 || neurons_[id].error > neurons_[best].error)) best = id;
  }
  max_error_id_ = best;
  return best;
}

double GrowingNeuralGas::MaxError() const {
  const int id = MaxErrorNeuron();
  return id < 0 ? 0.0 : Error(id);
}

// ---------------------------------------------------------------------------------------------
// Algorithm steps

void GrowingNeuralGas::MoveTo(int id, const Eigen::Vector3f& position) {
  Neuron& n = neurons_[id];
  n.position = position;
  const int cell = CellOf(position);
  if (cell != n.cell) {
    GridErase(id);
    n.cell = cell;
    cells_[cell].push_back(id);
  }
}

GrowingNeuralGas::AdaptOutcome GrowingNeuralGas::Adapt(const Eigen::Vector3f& p) {
  PB_CHECK(num_alive_ >= 2) << "GrowingNeuralGas::Adapt needs two neurons, has " << num_alive_;
  AdaptOutcome out;
  const auto [s1, s2] = NearestTwo(p);
  out.winner = s1;
  out.second = s2;
  // Step 6: age the winner's edges.
  for (const int eid : neurons_[s1].edges) ++edges_[eid].age;
  // Step 7: the winner's error.
  const double d2 = static_cast<double>((neurons_[s1].position - p).squaredNorm());
  AddError(s1, config_.error_measure == ErrorMeasure::kSquaredDistance ? d2 : std::sqrt(d2));
  // Step 8: move the winner and its topological neighbours towards p.
  const float eps_b = static_cast<float>(config_.eps_b), eps_n = static_cast<float>(config_.eps_n);
  MoveTo(s1, neurons_[s1].position + eps_b * (p - neurons_[s1].position));
  for (const int eid : neurons_[s1].edges) {
    const int nb = edges_[eid].a == s1 ? edges_[eid].b : edges_[eid].a;
    MoveTo(nb, neurons_[nb].position + eps_n * (p - neurons_[nb].position));
  }
  // Step 9: connect winner and second (age 0).
  Connect(s1, s2, 0);
  // Step 10: delete the winner's edges older than a_max and neurons left without an edge.
  const std::vector<int> edges = neurons_[s1].edges;
  for (const int eid : edges) {
    if (edges_[eid].age <= config_.a_max) continue;
    const int nb = edges_[eid].a == s1 ? edges_[eid].b : edges_[eid].a;
    RemoveEdge(eid);
    ++out.edges_removed;
    if (neurons_[nb].edges.empty()) out.neurons_removed += RemoveNeuron(nb, false);
  }
  return out;
}

int GrowingNeuralGas::InsertAtMaxError() {
  if (num_alive_ >= config_.max_neurons) return -1;
  const int q = MaxErrorNeuron();
  if (q < 0 || neurons_[q].edges.empty()) return -1;
  int f = -1;
  for (const int nb : Neighbors(q)) {
    if (f < 0 || neurons_[nb].error > neurons_[f].error) f = nb;
  }
  const Eigen::Vector3f wq = neurons_[q].position, wf = neurons_[f].position;
  const double eq = Error(q) * config_.alpha, ef = Error(f) * config_.alpha;
  RemoveEdge(FindEdge(q, f));
  const int r = AddNeuron(0.5f * (wq + wf), 0.0);
  Connect(q, r, 0);
  Connect(r, f, 0);
  SetError(q, eq);
  SetError(f, ef);
  SetError(r, eq);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Export

void GrowingNeuralGas::Export(std::vector<Eigen::Vector3f>* positions, std::vector<Eigen::Vector2i>* edges,
                              std::vector<int>* ids) const {
  std::vector<int> compact(neurons_.size(), -1);
  if (positions != nullptr) positions->clear();
  if (ids != nullptr) ids->clear();
  int next = 0;
  for (int id = 0; id < IdLimit(); ++id) {
    if (!neurons_[id].alive) continue;
    compact[id] = next++;
    if (positions != nullptr) positions->push_back(neurons_[id].position);
    if (ids != nullptr) ids->push_back(id);
  }
  if (edges == nullptr) return;
  edges->clear();
  for (const Edge& e : edges_) {
    if (e.a < 0) continue;
    int i = compact[e.a], j = compact[e.b];
    if (i > j) std::swap(i, j);
    edges->emplace_back(i, j);
  }
  std::sort(edges->begin(), edges->end(), [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
  });
}

}  // namespace perceptbench::p14
