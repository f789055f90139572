# p15 (Kanezaki et al. 2011): VOSCH / ConVOSCH descriptors, LSM and SVM classifiers.
# vosch_voxelize.cpp is the only PCL-heavy TU (normals, RSD); subspace_models.cpp holds LIBSVM (PCL's copy, pcl_ml:
# a second libsvm.so would clash with its C symbols).
target_sources(pb_methods PRIVATE
  vosch_descriptor.cpp
  vosch_voxelize.cpp
  vosch_extractors.cpp
  lsm_moments.cpp
  subspace_models.cpp
  vosch_classifier.cpp
)
target_link_libraries(pb_methods PRIVATE opencv_ml opencv_core pcl_ml)
