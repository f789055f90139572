// The Growing Neural Gas network (Fritzke, "A Growing Neural Gas Network Learns Topologies", NIPS 1995;
// paper p14, Mueller/Hochgeschwender/Ploeger 2011, Algorithms 1 and 2) as a step-wise engine: one
// signal's adaptation (Alg. 1 steps 5-10 = Alg. 2 steps 6-11), neuron insertion (Alg. 1 step 11 /
// Alg. 2 step 12), error decay (step 12 / 13) and neuron removal (consistency check, Alg. 2 step 15).
// The epoch loop, the stopping rules and the input-side queries live in p14_gng.cpp. PCL-free.
//
// Neighbour search: neurons live in a uniform dense grid over a fixed box (cells hold neuron ids;
// insert, move and delete are O(1) amortised). The nearest two neurons of a signal are found by
// visiting Chebyshev shells of cells around the signal's cell until the second-best distance is no
// larger than the shell's lower bound; never a linear scan over all neurons (except for a signal
// outside the box). The cell size follows the neuron count (about one neuron per occupied cell on a
// surface of the hinted area) and the grid is rebuilt whenever the count has doubled or halved.
//
// Units: positions in metres (any consistent unit works); errors in metres (kDistance) or m^2
// (kSquaredDistance).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace perceptbench::p14 {

/// What a winner adds to its error counter for signal p (Alg. 1 step 7).
enum class ErrorMeasure {
  kSquaredDistance,  // ||n1 - p||^2, Fritzke 1995
  kDistance,         // ||n1 - p||, p14's text "add distance ... to error counter" with Eq. 2's norm
};

/// Fritzke's learning constants and the net's size cap. Not a Params struct (no JSON): the registered
/// methods' Params (p14_gng.h) carry these fields and fill one.
struct GngConfig {
  double eps_b = 0.2;    // winner step fraction (Fritzke 1995)
  double eps_n = 0.006;  // topological-neighbour step fraction (Fritzke 1995)
  int a_max = 50;        // edges older than this (signals) are deleted (Fritzke 1995)
  double alpha = 0.5;    // error factor of q and f at an insertion (Fritzke 1995)
  double d = 0.995;      // error decay factor per signal (Fritzke 1995)
  ErrorMeasure error_measure = ErrorMeasure::kSquaredDistance;
  int max_neurons = 1000;  // InsertAtMaxError does nothing at this size
};

class GrowingNeuralGas {
 public:
  /// `bounds`: the box the grid covers (signals and neurons are expected inside; outside is handled,
  /// slower). `surface_area_hint_m2` > 0: the sampled surface's area, sets the cell size.
  GrowingNeuralGas(const GngConfig& config, const Eigen::AlignedBox3f& bounds, double surface_area_hint_m2);

  /// Adds a neuron (no edges) and returns its id. Ids of removed neurons are reused (last removed first).
  int AddNeuron(const Eigen::Vector3f& position, double error = 0.0);
  /// Creates the edge a-b with `age`, or sets its age when it exists. REQUIRES alive a != b.
  void Connect(int a, int b, int age = 0);
  /// Removes neuron `id` and its edges; neighbours left without an edge are removed too when
  /// `remove_isolated` (the rule of Alg. 1 step 10). Returns the number of neurons removed.
  int RemoveNeuron(int id, bool remove_isolated = true);
  /// Removes every alive neuron for which `pred(position)` is true (Alg. 2 step 15, the consistency
  /// check), then the neurons left without an edge. Returns the number removed.
  int RemoveNeuronsIf(const std::function<bool(const Eigen::Vector3f&)>& pred);

  struct AdaptOutcome {
    int winner = -1;
    int second = -1;
    int edges_removed = 0;    // aged out (> a_max)
    int neurons_removed = 0;  // left without an edge
  };
  /// One signal (Alg. 1 steps 5-10): nearest n1 and second nearest n2, age n1's edges, add the error,
  /// move n1 by eps_b and its topological neighbours by eps_n towards p, connect n1-n2 (age 0),
  /// delete n1's edges older than a_max and neurons left isolated. REQUIRES NumNeurons() >= 2.
  AdaptOutcome Adapt(const Eigen::Vector3f& p);
  /// Alg. 1 step 11: inserts r halfway between q (largest error) and its neighbour f with the largest
  /// error, replaces edge q-f by q-r and r-f, scales E(q), E(f) by alpha and sets E(r) = E(q).
  /// Returns r, or -1 (nothing changed) when NumNeurons() >= max_neurons or q has no neighbour.
  int InsertAtMaxError();
  /// Alg. 1 step 12: every error *= d (O(1): a shared scale factor).
  void DecayErrors();

  /// The id with the largest error (-1 when empty) and that error.
  int MaxErrorNeuron() const;
  double MaxError() const;

  /// The alive neurons nearest and second nearest to p (second = -1 with one neuron); by grid search.
  std::pair<int, int> NearestTwo(const Eigen::Vector3f& p) const;

  int NumNeurons() const { return num_alive_; }
  int NumEdges() const { return num_edges_; }
  /// Largest id ever used + 1 (ids in [0, IdLimit()) may be dead).
  int IdLimit() const { return static_cast<int>(neurons_.size()); }
  bool Alive(int id) const { return id >= 0 && id < IdLimit() && neurons_[id].alive; }
  const Eigen::Vector3f& Position(int id) const { return neurons_[id].position; }
  double Error(int id) const { return neurons_[id].error * error_scale_; }
  /// Age of edge a-b, or -1 when not connected.
  int EdgeAge(int a, int b) const;
  bool Connected(int a, int b) const { return EdgeAge(a, b) >= 0; }
  /// Alive neighbour ids of `id`, in edge-creation order.
  std::vector<int> Neighbors(int id) const;

  /// Alive neurons in id order (compact index = rank) and the edges between them as compact indices
  /// (i < j, sorted). `ids` (optional) receives each compact index's neuron id.
  void Export(std::vector<Eigen::Vector3f>* positions, std::vector<Eigen::Vector2i>* edges,
              std::vector<int>* ids = nullptr) const;

  const GngConfig& config() const { return config_; }

 private:
  struct Neuron {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    double error = 0.0;     // scaled: real error = error * error_scale_
    std::vector<int> edges;  // edge ids
    int cell = -1;           // grid cell index
    bool alive = false;
  };
  struct Edge {
    int a = -1, b = -1;
    int age = 0;
  };

  int FindEdge(int a, int b) const;
  void RemoveEdge(int eid);
  void AddError(int id, double real_error);
  void SetError(int id, double real_error);
  void MoveTo(int id, const Eigen::Vector3f& position);
  int CellOf(const Eigen::Vector3f& p) const;
  void GridInsert(int id);
  void GridErase(int id);
  void MaybeRebuildGrid();
  void RebuildGrid();
  std::pair<int, int> NearestTwoLinear(const Eigen::Vector3f& p) const;

  GngConfig config_;
  Eigen::AlignedBox3f bounds_;
  double area_hint_m2_;

  std::vector<Neuron> neurons_;
  std::vector<int> free_neurons_;  // dead ids, reused last-in first-out
  std::vector<Edge> edges_;
  std::vector<int> free_edges_;
  int num_alive_ = 0;
  int num_edges_ = 0;

  double error_scale_ = 1.0;
  mutable int max_error_id_ = -1;  // -1: unknown, rescan on demand

  // Dense grid.
  float cell_size_ = 1.0f;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Ones();
  std::vector<std::vector<int>> cells_;
  int grid_built_for_ = 0;  // neuron count at the last rebuild
};

}  // namespace perceptbench::p14
