// Task family "image_retrieval" (issue 15's sanity experiment, the set-up of p07 ODUfinder and p11):
// object identification by image retrieval over procedurally textured products
// (datasets/textures/product_texture.h). Every object is rendered (OSMesa, textured, mipmapped, cached)
// from the database views under the database lighting; every registered ImageRetriever
// (methods/api/image_retriever.h) learns those images once per experiment, labelled by object id.
// A trial is one query image: one object from one query view, rendered under the query condition's
// lighting and passed through its camera effects (renderers/sensors/camera_effects.h, seeded by the
// object and view, so every condition sees the same noise draws); each method ranks the objects, and
// its row records top-1 / top-k, the rank of the true object, AP and the time per query.
//
// Two blur and two lighting levels (issue 15) are one `protocol.sweep` over `query_condition`, a name
// among `conditions`: one variant per condition, each with its own database training (the render
// cache serves the renders again).
//
// Time per query: `query` is the wall time of ImageRetriever::Query; `search` the method's own stages
// other than "image" and "features", i.e. the retrieval proper (brute-force matching, the tree's
// descent and scoring). The methods share one extraction cache, so a query image's features are
// computed by the first method that asks for them (its stage.features) and served to the others.
//
// Experiment keys (besides the common ones):
//   dataset: {kind: product_textures, categories: [box, can, bottle], instances_per_category: N,
//             texture: {style, texels_per_m, gutter_texels}}
//          | {kind: mesh_folder, path: FOLDER}   the user's models (OBJ + MTL + texture, ...; mesh_folder.h),
//             absolute or under the data root ($PERCEPTBENCH_DATA/ycb holds two textured YCB objects);
//             a model whose texture cannot be used is read in its flat colour (its dataset_models row
//             says so) unless the folder's models.yaml says `textures: error`
//   database_views / query_views: a views block (spec_readers.h), e.g. {kind: icosahedron_vertices, level: 1}
//   database_frame_fill: optional, 0 (default: cameras at database_views' radius) or the share of the
//     image's shorter side each object's bounding sphere spans (FramedPoses)
//   camera: {width, height}           Kinect v1 field of view at that size
//   database_lighting: LightingParams (direction_cam, intensity, colour, ambient)
//   conditions: {<name>: {camera_effects: CameraEffectsParams, lighting: LightingParams}, ...}
//   query_condition: <name>           the swept key
//   top_k: 5
//   methods: [{name, label, params}]  image retrievers (opencv_bf_ratio, vocabulary_tree, ...)
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanImageRetrieval(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
