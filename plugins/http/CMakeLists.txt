# What the HTTP plugins share (translator openai, detector http_open_vocab): a
# small libcurl client with retries and backoff, secret redaction, base64 and
# PNG data URLs. A static library (position independent) linked into each
# plugin and into their tests.
find_package(CURL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
file(GLOB GOPLA_HTTP_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_http_client STATIC ${GOPLA_HTTP_CLIENT_SOURCES})
add_library(gopla::http_client ALIAS gopla_http_client)
set_target_properties(gopla_http_client PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gopla_http_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gopla_http_client PUBLIC gopla::kernel gopla::types PRIVATE CURL::libcurl opencv_core opencv_imgproc
  opencv_imgcodecs)
