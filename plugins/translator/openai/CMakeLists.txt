# The LLM translator (plugin `openai`, library openai.so): OpenAI-compatible
# Chat Completions with a set-of-mark image. Its fallback translator is a
# nested stage the kernel builds from the registry (default rule_based).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
gopla_add_plugin(openai SOURCES plugin.cpp openai_translator.cpp chat.cpp prompt.cpp reply.cpp set_of_mark.cpp
  reference_image.cpp
  LIBS gopla::http_client opencv_core opencv_imgproc opencv_imgcodecs)
