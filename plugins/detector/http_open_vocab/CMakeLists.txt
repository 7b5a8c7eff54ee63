# http_open_vocab.so: objects of an RGB-D scene from an open-vocabulary
# detector server over HTTP (docs/detector-protocol.md).
gopla_add_plugin(http_open_vocab SOURCES plugin.cpp protocol.cpp categories.cpp box_masks.cpp
  LIBS gopla::http_client gopla::detector_common gopla::geometry)
