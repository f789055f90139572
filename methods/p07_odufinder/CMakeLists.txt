# Paper p07: ODUfinder (vocabulary tree + TF-IDF over SIFT with keypoint over-segmentation).
target_sources(pb_methods PRIVATE
  odufinder.cpp
  over_segmentation.cpp
)
