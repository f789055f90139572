# Baseline methods, one folder each.
foreach(sub greedy_projection marching_cubes poisson vfh_nn)
  add_subdirectory(${sub})
endforeach()
