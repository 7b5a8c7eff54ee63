gopla_add_library(stages SOURCES
  src/kinds.cpp
  src/cost_batch.cpp
  src/cost_set.cpp)
target_link_libraries(gopla_stages PUBLIC gopla::kernel gopla::types)
