# Baseline methods, one folder each.
foreach(sub greedy_projection marching_cubes opencv_images poisson vfh_nn)
  add_subdirectory(${sub})
endforeach()
