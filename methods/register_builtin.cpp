#include "methods/register_builtin.h"

#include <string>

#include "methods/baselines/fixed_order_search/fixed_order_search.h"
#include "methods/baselines/gicp_odometry/gicp_odometry.h"
#include "methods/baselines/opencv_rgbd_odometry/opencv_rgbd_odometry.h"
#include "methods/baselines/greedy_projection/greedy_projection.h"
#include "methods/baselines/marching_cubes/marching_cubes.h"
#include "methods/baselines/mcl/mcl_localizer.h"
#include "methods/baselines/opencv_images/bf_ratio_retriever.h"
#include "methods/baselines/opencv_images/opencv_features.h"
#include "methods/baselines/opencv_images/linemod_detector.h"
#include "methods/baselines/opencv_images/template_matching.h"
#include "methods/baselines/opencv_images/vocabulary_tree_retriever.h"
#include "methods/baselines/poisson/poisson.h"
#include "methods/baselines/thumbnail_nn/thumbnail_nn.h"
#include "methods/baselines/vfh_nn/vfh_nn.h"
#include "methods/baselines/vfh_nn/vfh_nn_pose.h"
#include "methods/p01_cvfh/p01_classifier.h"
#include "methods/p01_cvfh/p01_recognizer.h"
#include "methods/p03_lidar_templates/global_pca.h"
#include "methods/p03_lidar_templates/local_descriptors.h"
#include "methods/p03_lidar_templates/template_icp.h"
#include "methods/p04_edgelets/p04_edgelets.h"
#include "methods/p07_odufinder/odufinder.h"
#include "methods/p09_milp_search/p09_planners.h"
#include "methods/p10_rgbd_mcl/p10_localizer.h"
#include "methods/p14_gng/p14_gng.h"
#include "methods/p15_vosch/vosch_classifier.h"

namespace perceptbench {
namespace {

// A p15 classifier: one of the four voxel descriptors with the linear subspace method or the SVM,
// starting from the paper's defaults for that descriptor.
MethodRegistry<ObjectClassifier>::Factory P15(p15::DescriptorKind descriptor, p15::ClassifierKind classifier) {
  if (classifier == p15::ClassifierKind::kLsm) {
    return [descriptor](const nlohmann::json& j) { return p15::VoschClassifier::CreateLsm(descriptor, j); };
  }
  return [descriptor](const nlohmann::json& j) { return p15::VoschClassifier::CreateSvm(descriptor, j); };
}

// The image task families (issue 15): OpenCV 4.6 features2d / imgproc baselines.
void RegisterImageMethods(Registries& registries) {
  registries.local_features.Add("opencv_sift", "baseline: OpenCV SIFT (Lowe 2004), 128 floats",
                                &CreateOpenCvSift);
  registries.local_features.Add("opencv_orb", "baseline: OpenCV ORB (Rublee 2011), 32 bytes (Hamming)",
                                &CreateOpenCvOrb);
  registries.local_features.Add("opencv_akaze", "baseline: OpenCV AKAZE (Alcantarilla 2013), MLDB 61 bytes (Hamming)",
                                &CreateOpenCvAkaze);
  if (LibSiftFastAvailable()) {  // built with Debian's libotbsiftfast-8.1-1 (scripts/setup.sh installs it)
    registries.local_features.Add("libsiftfast", "libsiftfast (paper p07's SIFT; Lowe's program re-implemented), 128 floats",
                                  &CreateLibSiftFast);
  }
  registries.image_retrievers.Add(BfRatioRetriever::kName,
                                  "baseline: OpenCV features (SIFT, ORB or AKAZE) + brute-force matching with Lowe's "
                                  "ratio test per database image; label score = best image's match count",
                                  &BfRatioRetriever::Create);
  registries.image_retrievers.Add(VocabularyTreeRetriever::kName,
                                  "Nister and Stewenius 2006 vocabulary tree (methods/common/vocabulary_tree.h; k = 10, "
                                  "L = 6, TF-IDF, L1) over OpenCV features; label score = -s(q, d) of its best image",
                                  &VocabularyTreeRetriever::Create);
  registries.image_retrievers.Add(p07::OduFinder::kName,
                                  "p07 ODUfinder: SIFT + vocabulary tree (K = L = 5, TF-IDF, L1) with keypoint "
                                  "over-segmentation (corrected Eq. 1) and (2 - s) votes of each cluster's top 10",
                                  &p07::OduFinder::Create);
  registries.detectors_2d.Add(TemplateMatchingDetector::kName,
                              "baseline: OpenCV template matching (normalised correlation, optional scale steps) "
                              "+ per-label greedy NMS",
                              &TemplateMatchingDetector::Create);
  registries.detectors_2d.Add(LinemodDetector::kName,
                              "baseline: OpenCV LINE-2D / LINEMOD (cv::linemod; quantised colour gradients, optional "
                              "depth normals), templates at scale steps, + per-label greedy NMS",
                              &LinemodDetector::Create);
  registries.detectors_2d.Add(p04::EdgeletDetector::kName,
                              "p04 edgelet constellations (n = 5) over 6 of 100 random fixed paths, FLD (or LSD) edgelets, "
                              "hashed (Phi, Delta) library with prefix early stop, ICE + Eq. 3 cost, greedy removal",
                              &p04::EdgeletDetector::Create);
}

// The sequence task families (issue 14): stateful, one instance per trial.
void RegisterSequenceMethods(Registries& registries) {
  registries.odometry.Add(GicpOdometry::kName,
                          "baseline: frame-to-frame PCL GICP (Segal 2009) on voxel-downsampled depth clouds, "
                          "constant-velocity guess; map = registered points averaged per 5 cm voxel",
                          &GicpOdometry::Create);
  registries.odometry.Add(OpencvRgbdOdometry::kName,
                          "baseline: OpenCV contrib cv::rgbd::RgbdICPOdometry (Steinbruecker 2011 dense photometric "
                          "RGB-D plus ICP; algorithm: rgbd for the photometric alone), frame to frame; p10's FOVIS "
                          "substitute on rendered frames",
                          &OpencvRgbdOdometry::Create);
  registries.localizers.Add(MclLocalizer::kName,
                            "baseline: MCL (Probabilistic Robotics Table 8.2) with the odometry motion model, the "
                            "likelihood-field laser model on the occupancy grid, low-variance resampling",
                            &MclLocalizer::Create);
  registries.localizers.Add(p10::P10MclLocalizer::kPlanesName,
                            "p10 Fallon 2012: RGB-D MCL, VO propagation (Eqs. 3-8), point-to-plane likelihood (Eqs. "
                            "9-11) on a 16 x 12 depth grid vs the planar map, residual resampling",
                            &p10::P10MclLocalizer::CreatePlanes);
  registries.localizers.Add(p10::P10MclLocalizer::kVoOnlyName,
                            "p10 baseline: the particle propagation of Eqs. 3-8 on visual odometry alone (no map)",
                            &p10::P10MclLocalizer::CreateVoOnly);
  registries.localizers.Add(p10::P10MclLocalizer::kPointsName,
                            "p10 beyond: the same filter, Eq. 9 to the nearest point of the planar map sampled "
                            "every 5 cm into a PCL k-d tree (dense point map)",
                            &p10::P10MclLocalizer::CreatePoints);
  registries.localizers.Add(p10::P10MclLocalizer::kProjectiveName,
                            "p10 future work: the same filter, the map rendered depth-only (OSMesa) from every "
                            "particle at the grid's size, Eq. 10 on the depth differences",
                            &p10::P10MclLocalizer::CreateProjective);
  registries.place_recognizers.Add(ThumbnailNn::kName,
                                   "baseline: zero-mean unit-norm 32 x 24 grey thumbnail (tiny images), nearest "
                                   "database frames by L2",
                                   &ThumbnailNn::Create);
  registries.searchers.Add(FixedOrderSearch::kName,
                           "baseline: start room, then rooms by ascending id; 7 headings from each room's centre; "
                           "found at the first sighting of the target",
                           &FixedOrderSearch::Create);
}

}  // namespace

void RegisterBuiltinMethods(Registries& registries) {
  // ---- classification ----
  registries.classifiers.Add(VfhNnClassifier::kName,
                             "baseline: PCL VFH (308 bins, Rusu 2010) of the view + nearest training view (L1 or "
                             "chi-square)",
                             &VfhNnClassifier::Create);
  // p01 (CVFH, Aldoma 2011): the descriptors with 1-NN on the paper's Eq. 7
  registries.classifiers.Add("p01_cvfh_nn",
                             "p01: CVFH (Eqs. 1-5, absolute counts) per stable region + 1-NN on Eq. 7 (min over "
                             "regions)",
                             &p01::P01NnClassifier::CreateCvfh);
  registries.classifiers.Add("p01_vfh_nn", "p01: the paper's VFH (PCL, 263 bins) + 1-NN on Eq. 7",
                             &p01::P01NnClassifier::CreateVfh);
  registries.classifiers.Add("p01_esf_nn", "p01: PCL ESF (640 bins, seeded) + 1-NN on Eq. 7",
                             &p01::P01NnClassifier::CreateEsf);
  // p03 (template-alignment classification of LIDAR segments, Sec. III-IV) and its baselines
  registries.classifiers.Add(TemplateIcpClassifier::kName,
                             "p03: template alignment (centroid / ground pre-alignment + ICP 3D, 2.5D, 2D or none; "
                             "params alignment, residual eq1|eq2_symmetric) + nearest template",
                             &TemplateIcpClassifier::Create);
  registries.classifiers.Add(GlobalPcaClassifier::kName,
                             "p03 baseline: [lambda_min, lambda_max of Cov(x,y), Var(z)] + 1-NN",
                             &GlobalPcaClassifier::Create);
  registries.classifiers.Add(SpinImagesClassifier::kName,
                             "p03 baseline: spin images 16x16 (PCL) at regions, Johnson-Hebert similarity, K-NN "
                             "region vote",
                             &SpinImagesClassifier::Create);
  registries.classifiers.Add(FpfhClassifier::kName,
                             "p03 baseline: FPFH (PCL, OMP 1 thread) at regions, histogram intersection, K-NN region "
                             "vote",
                             &FpfhClassifier::Create);
  // p15 (Kanezaki 2011): four voxel descriptors, each with the linear subspace method and an SVM
  {
    using p15::ClassifierKind;
    using p15::DescriptorKind;
    const std::string lsm = ", linear subspace method on 7 cm subdivisions (PCA d, subspace c)";
    const std::string svm = ", RBF C-SVC (LIBSVM)";
    const std::string grsd2 = "p15 Kanezaki 2011: GRSD2 (20 bins: additive surface-type transitions of 1 cm voxels)";
    const std::string c3hlac = "p15 Kanezaki 2011: C3-HLAC (981 bins: colour auto-correlation of 1 cm voxels)";
    const std::string convosch = "p15 Kanezaki 2011: ConVOSCH (1001 bins: GRSD2 + C3-HLAC)";
    const std::string vosch = "p15 Kanezaki 2011: VOSCH (137 bins: GRSD2 + rotation-invariant C3-HLAC)";
    registries.classifiers.Add("p15_grsd2_lsm", grsd2 + lsm, P15(DescriptorKind::kGrsd2, ClassifierKind::kLsm));
    registries.classifiers.Add("p15_grsd2_svm", grsd2 + svm, P15(DescriptorKind::kGrsd2, ClassifierKind::kSvm));
    registries.classifiers.Add("p15_c3hlac_lsm", c3hlac + lsm, P15(DescriptorKind::kC3Hlac, ClassifierKind::kLsm));
    registries.classifiers.Add("p15_c3hlac_svm", c3hlac + svm, P15(DescriptorKind::kC3Hlac, ClassifierKind::kSvm));
    registries.classifiers.Add("p15_convosch_lsm", convosch + lsm, P15(DescriptorKind::kConVosch, ClassifierKind::kLsm));
    registries.classifiers.Add("p15_convosch_svm", convosch + svm, P15(DescriptorKind::kConVosch, ClassifierKind::kSvm));
    registries.classifiers.Add("p15_vosch_lsm", vosch + lsm, P15(DescriptorKind::kVosch, ClassifierKind::kLsm));
    registries.classifiers.Add("p15_vosch_svm", vosch + svm, P15(DescriptorKind::kVosch, ClassifierKind::kSvm));
  }

  // ---- recognition with 6-DOF pose ----
  registries.pose_estimators.Add(VfhNnPoseEstimator::kName,
                                 "baseline: VFH nearest training views (PCL VFH tutorial); rotation of the view, "
                                 "translation from centroids; no roll recovery, no ICP",
                                 &VfhNnPoseEstimator::Create);
  registries.pose_estimators.Add("p01_cvfh",
                                 "p01: CVFH (Eqs. 1-5, absolute counts) + Eq. 7 exact NN, best N, CRH roll, ICP, "
                                 "ranked by ICP inliers",
                                 &p01::P01Recognizer::CreateCvfh);
  registries.pose_estimators.Add("p01_vfh",
                                 "p01: the paper's VFH baseline (PCL VFH, 263 bins) through the p01 pipeline",
                                 &p01::P01Recognizer::CreateVfh);
  registries.pose_estimators.Add("p01_our_cvfh", "p01: PCL OUR-CVFH through the p01 pipeline (CRH roll + ICP)",
                                 &p01::P01Recognizer::CreateOurCvfh);
  registries.pose_estimators.Add("p01_esf", "p01: PCL ESF (seeded) through the p01 pipeline (CRH roll + ICP)",
                                 &p01::P01Recognizer::CreateEsf);

  // ---- surface reconstruction ----
  registries.surface_reconstructors.Add(GreedyProjectionReconstructor::kName,
                                        "baseline: PCL greedy projection triangulation (Marton 2009) after voxel "
                                        "grid + normals",
                                        &GreedyProjectionReconstructor::Create);
  registries.surface_reconstructors.Add(PoissonReconstructor::kName,
                                        "baseline: PCL Poisson reconstruction (Kazhdan 2006) after voxel grid + "
                                        "normals, trimmed to the sampled area",
                                        &PoissonReconstructor::Create);
  registries.surface_reconstructors.Add(MarchingCubesReconstructor::kName,
                                        "baseline: PCL marching cubes over Hoppe's signed distance (Hoppe 1992) "
                                        "after voxel grid + normals",
                                        &MarchingCubesReconstructor::Create);
  registries.surface_reconstructors.Add(p14::FritzkeGngReconstructor::kName,
                                        "p14: Fritzke's Growing Neural Gas (Alg. 1; Fritzke 1995 constants), "
                                        "neurons + edges + 3-clique triangles",
                                        &p14::FritzkeGngReconstructor::Create);
  registries.surface_reconstructors.Add(p14::ModifiedGngReconstructor::kName,
                                        "p14: modified GNG (Alg. 2: t_gamma insertion, epochs, consistency check, "
                                        "curvature refinement, per-epoch noise; stop at eps(G) < t_alpha)",
                                        &p14::ModifiedGngReconstructor::Create);

  RegisterImageMethods(registries);
  RegisterSequenceMethods(registries);

  // ---- search planning ----
  p09::RegisterP09Planners(registries.search_planners);
}

}  // namespace perceptbench
