# The LLM translator (plugin `openai`, library openai.so): OpenAI-compatible
# Chat Completions with a set-of-mark image. The rule-based translator is
# linked in (its static core) as the fallback, so no registry lookup is needed.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
gopla_add_plugin(openai SOURCES plugin.cpp openai_translator.cpp chat.cpp prompt.cpp reply.cpp set_of_mark.cpp
  reference_image.cpp
  LIBS gopla::http_client gopla_rule_based_core opencv_core opencv_imgproc opencv_imgcodecs)
