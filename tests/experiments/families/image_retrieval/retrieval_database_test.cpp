// The image_retrieval database's framing (experiments/families/image_retrieval/retrieval_database.cpp,
// FramedPoses): cameras moved along their rays so that an object's bounding sphere spans a set share
// of the image's shorter side, measured by projecting the sphere's silhouette.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "datasets/procedural/cad_library.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments::retrieval {
namespace {

TEST(RetrievalDatabaseFraming, BoundingSphereSpansTheRequestedShareOfTheShorterSide) {
  const CadModel bottle = procedural::MakeCadModel("bottle", 0, 7).value();
  const Eigen::AlignedBox3f box = bottle.mesh->Bounds();
  const Eigen::Vector3d centre = box.center().cast<double>();
  const double radius = 0.5 * double(box.diagonal().norm());
  ViewSamplingParams views;
  views.kind = ViewKind::kYawRing;
  views.count = 4;
  views.elevation_deg = 10.0;
  views.radius_m = 0.6;
  const std::vector<Pose> ring = SampleViews(views).value();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const std::vector<Pose> framed = FramedPoses(ring, *bottle.mesh, k, 0.9);
  ASSERT_EQ(framed.size(), ring.size());
  for (size_t v = 0; v < framed.size(); ++v) {
    // Same orientation, looking at the sphere's centre.
    EXPECT_TRUE(framed[v].linear().isApprox(ring[v].linear(), 1e-12));
    const Eigen::Vector3d centre_cam = framed[v].inverse() * centre;
    EXPECT_NEAR(centre_cam.x(), 0.0, 1e-9);
    EXPECT_NEAR(centre_cam.y(), 0.0, 1e-9);
    // The silhouette of a sphere seen head-on: half-angle asin(R / d); its image radius f tan(asin(R / d)).
    const double d = centre_cam.z();
    const double silhouette_px = 2.0 * k.fy * std::tan(std::asin(radius / d));
    EXPECT_NEAR(silhouette_px, 0.9 * 480.0, 1e-6);
  }
  // Fill 0 keeps the views as sampled.
  const std::vector<Pose> same = FramedPoses(ring, *bottle.mesh, k, 0.0);
  for (size_t v = 0; v < same.size(); ++v) EXPECT_TRUE(same[v].isApprox(ring[v]));
}

}  // namespace
}  // namespace perceptbench::experiments::retrieval
