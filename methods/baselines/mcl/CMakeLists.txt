target_sources(pb_methods PRIVATE likelihood_field.cpp mcl_localizer.cpp)
