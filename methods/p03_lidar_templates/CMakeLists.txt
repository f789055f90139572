# Paper p03 (template-alignment classification of LIDAR segments and its baselines). PCL-heavy TUs:
# alignment.cpp (registration, header-only LM), spin_images.cpp (spin image impl), fpfh.cpp.
target_sources(pb_methods PRIVATE
  segment.cpp
  alignment.cpp
  template_icp.cpp
  global_pca.cpp
  local_regions.cpp
  local_vote_classifier.cpp
  spin_images.cpp
  fpfh.cpp
)
