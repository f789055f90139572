# Algorithms several papers' families share (table-top segmentation, ICP, ...): methods, not experiment code,
# so they depend only on datasets' types and PCL.
target_sources(pb_methods PRIVATE
  icp.cpp
  tabletop_segmentation.cpp
)
