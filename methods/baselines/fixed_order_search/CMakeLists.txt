target_sources(pb_methods PRIVATE fixed_order_search.cpp)
