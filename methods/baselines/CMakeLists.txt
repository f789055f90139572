# Baseline methods, one folder each.
foreach(sub fixed_order_search gicp_odometry greedy_projection marching_cubes mcl opencv_images opencv_rgbd_odometry poisson thumbnail_nn vfh_nn)
  add_subdirectory(${sub})
endforeach()
