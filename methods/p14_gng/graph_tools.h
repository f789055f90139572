// Graph read-outs of a grown neural gas (paper p14): triangles from the 3-cliques of the edge graph
// (the "Delaunay triangles" of Figs. 4-5) and each neuron's mean all-pairs-shortest-path length (the
// size / colour of the neurons in Figs. 1, 4). PCL-free, pure functions.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace perceptbench::p14 {

/// Every 3-clique {a, b, c} of the undirected graph with `num_vertices` vertices and `edges` (pairs
/// of vertex indices, any order, duplicates ignored), as (a, b, c) with a < b < c, sorted. REQUIRES:
/// indices in [0, num_vertices) (checked).
std::vector<Eigen::Vector3i> CliqueTriangles(int num_vertices, const std::vector<Eigen::Vector2i>& edges);

/// Orients each triangle counter-clockwise as seen from `viewpoint` (for a camera view: the sensor
/// origin), i.e. its normal (b - a) x (c - a) points towards the viewpoint. Triangles stay in place.
void OrientTowards(const std::vector<Eigen::Vector3f>& vertices, const Eigen::Vector3f& viewpoint,
                   std::vector<Eigen::Vector3i>* triangles);

/// For each vertex, the mean shortest-path length (Dijkstra, edge weight = Euclidean edge length,
/// metres) to every other vertex it can reach; 0 for a vertex that reaches none. Disconnected parts
/// are not mixed (a vertex averages over its own component only). O(V (E log V)).
std::vector<float> MeanShortestPathLengths(const std::vector<Eigen::Vector3f>& vertices,
                                           const std::vector<Eigen::Vector2i>& edges);

}  // namespace perceptbench::p14
