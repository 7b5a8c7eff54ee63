add_executable(gopla
  gopla/main.cpp
  gopla/common.cpp
  gopla/output_files.cpp
  gopla/cmd_plugins.cpp
  gopla/cmd_schema.cpp
  gopla/cmd_validate.cpp
  gopla/cmd_run.cpp
  gopla/cmd_place.cpp
  gopla/cmd_arrange.cpp
  gopla/arrange_report.cpp
  gopla/cmd_demo.cpp
  gopla/place_report.cpp
  gopla/frame_image.cpp
  gopla/cmd_mesh.cpp
  gopla/cmd_scene.cpp
  gopla/cmd_datagen.cpp
  gopla/cmd_dataset.cpp
  gopla/dataset_folder.cpp
  gopla/dataset_stats.cpp
  gopla/dataset_drawing.cpp
  gopla/dataset_sheet.cpp
  gopla/cmd_bench.cpp
  gopla/bench_gallery.cpp
  gopla/confusion_picture.cpp
  gopla/progress.cpp
  gopla/text_drawing.cpp
  gopla/plan_text.cpp)
target_compile_definitions(gopla PRIVATE GOPLA_VERSION="${PROJECT_VERSION}")
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(gopla PRIVATE gopla::stages gopla::geometry gopla::datagen gopla::place gopla::evaluation gopla::placement
  opencv_core opencv_imgproc opencv_imgcodecs CLI11::CLI11 spdlog::spdlog)
install(TARGETS gopla EXPORT goplaTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# mpirun -np N gopla datagen ...: the rank is the shard (apps/gopla/datagen_mpi.hpp).
if(GOPLA_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(GOPLA_MPI AND MPI_C_FOUND)
  target_sources(gopla PRIVATE gopla/datagen_mpi.cpp)
  target_link_libraries(gopla PRIVATE MPI::MPI_C)
  set(GOPLA_MPI_BUILT ON CACHE INTERNAL "gopla datagen is built with MPI")
else()
  target_sources(gopla PRIVATE gopla/datagen_mpi_none.cpp)
  set(GOPLA_MPI_BUILT OFF CACHE INTERNAL "gopla datagen is built with MPI")
endif()

# gopla train: the training loop of core/nn (libtorch) when it is built; else a
# stub that says so (exit 2), so the subcommand and its help always exist.
if(TARGET gopla_nn)
  target_sources(gopla PRIVATE gopla/cmd_train.cpp gopla/training_plot.cpp gopla/segment_views.cpp)
  target_link_libraries(gopla PRIVATE gopla::nn)
  target_compile_definitions(gopla PRIVATE GOPLA_HAVE_NN=1)
else()
  target_sources(gopla PRIVATE gopla/cmd_train_none.cpp)
endif()
