# The placement API for embedding programs: Placer / place(request) -> result.
gopla_add_library(place SOURCES src/placer.cpp src/arrange.cpp src/arrange_plan.cpp)
target_link_libraries(gopla_place PUBLIC gopla::kernel gopla::types PRIVATE gopla::geometry nlohmann_json::nlohmann_json yaml-cpp)
